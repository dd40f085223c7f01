"""The code blocks of docs/authoring-plugins.md are the example's files, verbatim.

Each `### <file>` heading of the guide followed by a code block names a file of tests/core/sdk_example/; the
block must be that whole file, so the test that builds the example out of tree (core_sdk_out_of_tree)
builds exactly what the guide shows. Usage: check_guide_code.py GUIDE EXAMPLE_DIR
"""
import pathlib
import re
import sys


def blocks(guide: str):
    """(file name, code, line) of each `### name` heading directly followed by a fenced block."""
    pattern = re.compile(r"^### (\S+)\n\n```[a-z]*\n(.*?)^```\n", re.S | re.M)
    for m in pattern.finditer(guide):
        yield m.group(1), m.group(2), guide.count("\n", 0, m.start()) + 1


def main() -> int:
    guide_path, example = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    guide = guide_path.read_text()
    checked, failures = [], []
    for name, code, line in blocks(guide):
        path = example / name
        if not path.is_file():
            failures.append(f"{guide_path}:{line}: '### {name}' names no file of {example}")
            continue
        if path.read_text() != code:
            failures.append(f"{guide_path}:{line}: the block under '### {name}' differs from {path}")
        checked.append(name)
    expected = sorted(p.name for p in example.iterdir() if p.is_file())
    missing = [n for n in expected if n not in checked]
    for n in missing:
        failures.append(f"{guide_path}: no '### {n}' block shows {example / n}")
    for f in failures:
        print(f)
    print(f"checked {len(checked)} blocks: {', '.join(checked)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
