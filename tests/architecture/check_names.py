#!/usr/bin/python3
"""The naming rules of docs/architecture.md ("Names"), checked on the tree.

    - a C++ file under tests/ that defines GoogleTest cases (TEST, TEST_F, TEST_P) is named test_<what>.cpp;
    - a program built under tests/ whose name says it is a test is named test_<folder>_<what>;
    - a public header (any include/ tree) opens with a `/// \\file` block;
    - Doxygen commands are written with a backslash (`\\file`), never with `@`.

Usage:  check_names.py [--root DIR]     check the tree at DIR (default: this checkout); exit 1 with one
                                        line 'file:line: ...' per file that breaks a rule
        check_names.py --self-test      the checker on a small tree that breaks each rule once
"""

import argparse
import os
import re
import sys
import tempfile

TEST_CASE_RE = re.compile(r"^\s*TEST(_F|_P)?\s*\(", re.M)
EXECUTABLE_RE = re.compile(r"add_executable\(\s*([A-Za-z0-9_\-]+)")
AT_COMMAND_RE = re.compile(r"^\s*(///|//!|\*|/\*\*).*@(file|brief|param|tparam|return|note|see|code|endcode)\b")
SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h")
SKIPPED_FOLDERS = {".git", "node_modules"}


def tracked_files(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIPPED_FOLDERS and not d.startswith("build")]
        for name in files:
            yield os.path.relpath(os.path.join(folder, name), root)


def check_file(root, rel):
    """The rule breaks of one file, as 'rel:line: message'."""
    path = os.path.join(root, rel)
    name = os.path.basename(rel)
    parts = rel.split(os.sep)
    problems = []
    if name == "CMakeLists.txt" and parts[0] == "tests":
        with open(path, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                for exe in EXECUTABLE_RE.findall(line):
                    if "test" in exe and not exe.startswith("test_"):
                        problems.append(f"{rel}:{number}: test program '{exe}' is not named test_<folder>_<what>")
        return problems
    if not name.endswith(SOURCE_EXTENSIONS):
        return problems
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    lines = text.splitlines()
    if parts[0] == "tests" and name.endswith(".cpp") and TEST_CASE_RE.search(text) and not name.startswith("test_"):
        problems.append(f"{rel}:1: defines GoogleTest cases but is not named test_<what>.cpp")
    if "include" in parts[:-1] and name.endswith((".hpp", ".h")) and not any(
            line.strip() == "/// \\file" for line in lines[:4]):
        problems.append(f"{rel}:1: a public header that does not open with a '/// \\file' block")
    for number, line in enumerate(lines, 1):
        if AT_COMMAND_RE.match(line):
            problems.append(f"{rel}:{number}: Doxygen command written with '@' (write it with a backslash)")
    return problems


def check_tree(root):
    problems = []
    for rel in sorted(tracked_files(root)):
        problems += check_file(root, rel)
    return problems


def self_test():
    """Each rule broken once in a small tree, and one file of each kind that keeps the rules."""
    files = {
        "tests/a/rows_test.cpp": "TEST(Rows, Size) {}\n",
        "tests/a/test_rows.cpp": "TEST_F(Rows, Size) {}\n",
        "tests/a/support.cpp": "int helper() { return 1; }\n",
        "tests/a/CMakeLists.txt": "add_executable(stride_rows_tests rows_test.cpp)\nadd_executable(test_a_rows x.cpp)\n"
                                  "add_executable(stride-bench-rows bench.cpp)\n",
        "framework/x/include/stride/x/bare.hpp": "#pragma once\nint f();\n",
        "framework/x/include/stride/x/good.hpp": "#pragma once\n/// \\file\n/// Good.\nint g();\n",
        "framework/x/src/tagged.cpp": "/// @file\nint h() { return 0; }\n",
    }
    expected = {
        "tests/a/rows_test.cpp:1: defines GoogleTest cases but is not named test_<what>.cpp",
        "tests/a/CMakeLists.txt:1: test program 'stride_rows_tests' is not named test_<folder>_<what>",
        "framework/x/include/stride/x/bare.hpp:1: a public header that does not open with a '/// \\file' block",
        "framework/x/src/tagged.cpp:1: Doxygen command written with '@' (write it with a backslash)",
    }
    with tempfile.TemporaryDirectory() as root:
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        found = set(check_tree(root))
    if found != expected:
        print("self-test failed\n  missed: %s\n  unexpected: %s" % (sorted(expected - found), sorted(found - expected)))
        return 1
    print(f"self-test passed: {len(expected)} rule breaks found, none invented")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    problems = check_tree(os.path.abspath(args.root))
    for line in problems:
        print(line)
    if problems:
        print(f"{len(problems)} names break the rules of docs/architecture.md (Names)")
        return 1
    print("names: every test file, test program, public header and Doxygen command follows docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
