#!/usr/bin/python3
"""The house rules of docs/architecture.md, checked on the include graph and on the CMake link graph.

Every C++ file under framework/, plugins/ and sim/ belongs to a room: framework/<library>, plugins/<family>
or sim/<part>. Each `#include "..."` and `#include <...>` of such a file is resolved to the room that holds
the header (the file next to the includer, else the room whose include/ tree has that path) or to a
third-party library (by its include prefix); each Stride target named in a CMakeLists.txt's
target_link_libraries / add_dependencies / stride_add_plugin(... LINK ...) is resolved to the room that
defines it. A room may use itself and what its line of RULES allows, nothing else:

    the solver, the model and the geometry use no other Stride library; the core knows no plugin; a
    plugin family uses the framework and plugins/interfaces, never another family and never the
    simulator; the simulator uses the framework and sim/ode, never a plugin.

Usage:  check_includes.py [--root DIR]     check the tree at DIR (default: this checkout); exit 1 with
                                           one line 'file:line: ...' per forbidden use
        check_includes.py --self-test      the checker on a small tree with known violations
"""

import argparse
import os
import re
import sys
import tempfile

FRAMEWORK = {"framework/model", "framework/hqp", "framework/geometry", "framework/core", "framework/log"}

# room -> (Stride rooms it may use besides itself, third-party libraries it may use). `plugins/*` is every
# family but plugins/interfaces. Kept equal to the "may use" column of docs/architecture.md.
RULES = {
    "framework/model": (set(), {"Eigen", "urdfdom", "TinyXML"}),
    "framework/hqp": (set(), {"Eigen"}),
    "framework/geometry": (set(), {"Eigen"}),
    "framework/core": ({"framework/model", "framework/hqp"}, {"Eigen", "tinyxml2", "spdlog"}),
    "framework/log": ({"framework/core", "framework/model", "framework/hqp"}, {"Eigen", "zstd", "spdlog"}),
    "framework/testing": ({"framework/core", "framework/model", "framework/hqp"}, {"Eigen"}),
    "plugins/interfaces": (set(), set()),
    "plugins/*": (FRAMEWORK | {"plugins/interfaces"}, {"Eigen", "spdlog", "tinyxml2"}),
    "sim/ode": (set(), {"Eigen", "ODE", "urdfdom", "spdlog"}),
    "sim/host": (FRAMEWORK | {"sim/ode", "sim/live"}, {"Eigen", "tinyxml2", "spdlog"}),
    "sim/live": (set(), {"Boost", "nlohmann/json", "spdlog"}),
    "framework/python": ({"framework/model", "framework/hqp", "framework/core", "framework/log"}, {"Eigen", "pybind11"}),
    "sim/python": (FRAMEWORK | {"framework/python", "sim/ode", "sim/host"}, {"Eigen", "pybind11", "spdlog"}),
    "sim/viewer": (set(), set()),  # JavaScript and Python: no C++ include, no Stride target
}

# Third-party libraries by the include path's first component (or whole name).
LIBRARIES = {
    "Eigen": "Eigen", "unsupported": "Eigen",
    "urdf_parser": "urdfdom", "urdf_model": "urdfdom", "urdf_world": "urdfdom", "urdf_exception": "urdfdom",
    "console_bridge": "urdfdom", "tinyxml.h": "TinyXML",
    "tinyxml2.h": "tinyxml2",
    "spdlog": "spdlog", "fmt": "spdlog",
    "ode": "ODE",
    "zstd.h": "zstd",
    "pybind11": "pybind11",
    "boost": "Boost", "nlohmann": "nlohmann/json",
    "gtest": "GoogleTest", "gmock": "GoogleTest", "benchmark": "Google Benchmark", "mujoco": "MuJoCo",
}
# Angle includes of the C++ and C standard libraries and of the system: a bare name (<vector>, <unistd.h>,
# <dlfcn.h>, <emmintrin.h>) or one of these folders.
SYSTEM_FOLDERS = {"sys", "bits", "linux", "asm"}

SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc", ".hh", ".cxx", ".ipp", ".inl")
TOP_FOLDERS = ("framework", "plugins", "sim")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def room_of(rel):
    """framework/<lib>, plugins/<family> or sim/<part> of a path relative to the root; None outside them."""
    parts = rel.split("/")
    if len(parts) < 3 or parts[0] not in TOP_FOLDERS:
        return None
    return parts[0] + "/" + parts[1]


def rule_of(room):
    if room in RULES:
        return RULES[room]
    if room.startswith("plugins/"):
        return RULES["plugins/*"]
    return None


def walk_sources(root):
    for top in TOP_FOLDERS:
        for folder, dirs, files in os.walk(os.path.join(root, top)):
            dirs[:] = sorted(d for d in dirs if not d.startswith(".") and d != "__pycache__")
            for name in sorted(files):
                yield os.path.relpath(os.path.join(folder, name), root)


def header_index(root, files):
    """'stride/x/y.hpp' -> room, for every header under a room's include/ folder."""
    index = {}
    for rel in files:
        room = room_of(rel)
        if room is None:
            continue
        inner = rel[len(room) + 1:]
        if inner.startswith("include/"):
            index.setdefault(inner[len("include/"):], set()).add(room)
    return index


def resolve_include(root, rel, quote, path, index, files_of_room):
    """('room', name) for a Stride header, ('library', name) for a third-party one, ('system', path) or
    ('unknown', path)."""
    if quote == '"':
        beside = os.path.normpath(os.path.join(os.path.dirname(rel), path))
        if os.path.isfile(os.path.join(root, beside)):
            return ("room", room_of(beside) or beside)
    if path in index:
        rooms = index[path]
        own = room_of(rel)
        return ("room", own if own in rooms else sorted(rooms)[0])
    if quote == '"':
        # A private header of the includer's own room on one of its include directories.
        own = room_of(rel)
        if any(f.endswith("/" + path) for f in files_of_room.get(own, ())):
            return ("room", own)
    first = path.split("/")[0]
    if first in LIBRARIES:
        return ("library", LIBRARIES[first])
    if first == "stride":
        return ("unknown", path)
    if quote == "<" and ("/" not in path or first in SYSTEM_FOLDERS):
        return ("system", path)
    return ("unknown", path)


def describe(allowed_rooms, allowed_libraries):
    parts = sorted(allowed_rooms) + sorted(allowed_libraries)
    return ", ".join(parts) if parts else "nothing outside itself"


def check_includes(root, files, index, errors):
    files_of_room = {}
    for rel in files:
        files_of_room.setdefault(room_of(rel), []).append(rel)
    count = 0
    for rel in files:
        room = room_of(rel)
        if room is None or not rel.endswith(SOURCE_EXTENSIONS):
            continue
        rule = rule_of(room)
        if rule is None:
            errors.append(f"{rel}:1: room {room} has no line in the house rules (tests/architecture/check_includes.py)")
            continue
        allowed_rooms, allowed_libraries = rule
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
        in_comment = False
        for number, line in enumerate(lines, 1):
            if in_comment:
                if "*/" not in line:
                    continue
                line = line.split("*/", 1)[1]
                in_comment = False
            if line.lstrip().startswith("/*") and "*/" not in line:
                in_comment = True
                continue
            m = INCLUDE_RE.match(line)
            if not m:
                continue
            count += 1
            quote, path = m.group(1), m.group(2)
            written = f"#include {quote}{path}{'>' if quote == '<' else quote}"
            kind, name = resolve_include(root, rel, quote, path, index, files_of_room)
            if kind == "room":
                if name != room and name not in allowed_rooms:
                    errors.append(f"{rel}:{number}: {written}: {room} may not use {name} "
                                  f"(it may use {describe(allowed_rooms, allowed_libraries)})")
            elif kind == "library":
                if name not in allowed_libraries:
                    errors.append(f"{rel}:{number}: {written}: {room} may not use {name} "
                                  f"(it may use {describe(allowed_rooms, allowed_libraries)})")
            elif kind == "unknown":
                errors.append(f"{rel}:{number}: {written}: no room of the tree holds this header and it is not "
                              f"a known library (tests/architecture/check_includes.py, LIBRARIES)")
    return count


LINK_RE = re.compile(r"\b(target_link_libraries|add_dependencies|stride_add_plugin)\s*\(([^)]*)\)", re.S)
TARGET_RE = re.compile(r"\b(?:add_library|add_executable|stride_add_plugin|pybind11_add_module)\s*\(\s*([A-Za-z0-9_.+-]+)")


def cmake_without_comments(text):
    return "\n".join(re.sub(r"#.*", "", line) for line in text.splitlines())


def check_links(root, files, errors):
    """Every Stride target a room's CMakeLists.txt links or depends on must be one of a room it may use."""
    lists = [rel for rel in files if os.path.basename(rel) == "CMakeLists.txt" and room_of(rel)]
    texts = {}
    target_room = {}
    for rel in lists:
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            texts[rel] = f.read()
        for m in TARGET_RE.finditer(cmake_without_comments(texts[rel])):
            target_room.setdefault(m.group(1), room_of(rel))
    count = 0
    for rel in lists:
        room = room_of(rel)
        rule = rule_of(room)
        if rule is None:
            continue
        allowed_rooms, allowed_libraries = rule
        text = cmake_without_comments(texts[rel])
        for m in LINK_RE.finditer(text):
            number = text.count("\n", 0, m.start()) + 1
            words = m.group(2).split()
            if m.group(1) == "stride_add_plugin":
                words = words[words.index("LINK") + 1:] if "LINK" in words else []
            else:
                words = words[1:]  # the target being linked
            for word in words:
                name = word[len("stride::"):] if word.startswith("stride::") else word
                used = target_room.get(name) or target_room.get("stride_" + name)
                if used is None:
                    continue
                count += 1
                if used != room and used not in allowed_rooms:
                    errors.append(f"{rel}:{number}: {m.group(1)}(... {word} ...): {room} may not use {used} "
                                  f"(it may use {describe(allowed_rooms, allowed_libraries)})")
    return count


def check(root):
    files = list(walk_sources(root))
    index = header_index(root, files)
    errors = []
    includes = check_includes(root, files, index, errors)
    links = check_links(root, files, errors)
    return errors, includes, links


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def self_test():
    """A tree that breaks each kind of rule once, and one that keeps them: the checker must name each
    forbidden use with its file and line, and pass the clean tree."""
    with tempfile.TemporaryDirectory() as root:
        write(root, "framework/hqp/include/stride/hqp/solver.hpp", "#pragma once\n#include <Eigen/Core>\n")
        write(root, "framework/core/include/stride/core/plugin.hpp", "#pragma once\n#include <stride/hqp/solver.hpp>\n")
        write(root, "framework/geometry/include/stride/geometry/shapes.hpp", "#pragma once\n#include <Eigen/Core>\n")
        write(root, "plugins/interfaces/include/stride/plugins/support_state.hpp", "#pragma once\n#include <string>\n")
        write(root, "plugins/walking/include/stride/walking/preview.hpp",
              "#pragma once\n#include <stride/core/plugin.hpp>\n#include <stride/plugins/support_state.hpp>\n")
        write(root, "plugins/walking/src/private.hpp", "#pragma once\n")
        write(root, "plugins/walking/src/preview.cpp", '#include "private.hpp"\n#include <stride/walking/preview.hpp>\n')
        write(root, "plugins/collision/CMakeLists.txt", "add_library(stride_collision_rows STATIC src/a.cpp)\n")
        write(root, "sim/host/src/obstacles.cpp",
              "// obstacles\n#include <stride/geometry/shapes.hpp>\n#include <vector>\n")
        write(root, "sim/host/CMakeLists.txt", "add_library(stride_sim_host SHARED src/obstacles.cpp)\n"
              "target_link_libraries(stride_sim_host\n  PUBLIC stride::core stride_geometry)\n")
        errors, _, _ = check(root)
        if errors:
            print("self-test: the clean tree fails:\n  " + "\n  ".join(errors))
            return 1
        write(root, "framework/hqp/src/solver.cpp", "#include <stride/hqp/solver.hpp>\n\n#include <tinyxml2.h>\n")
        write(root, "framework/geometry/src/distance.cpp", "#include <stride/core/plugin.hpp>\n")
        write(root, "framework/core/src/loader.cpp", "#include <stride/core/plugin.hpp>\n#include <stride/walking/preview.hpp>\n")
        write(root, "plugins/collision/plugin/model.cpp",
              "#include <stride/geometry/shapes.hpp>\n/* #include <stride/walking/preview.hpp> */\n"
              '#include "../../walking/src/private.hpp"\n')
        write(root, "sim/host/src/host.cpp", "#include <vector>\n\n\n#include <stride/walking/preview.hpp>\n")
        write(root, "sim/host/CMakeLists.txt", "add_library(stride_sim_host SHARED src/obstacles.cpp)\n"
              "target_link_libraries(stride_sim_host\n  PUBLIC stride::core stride_geometry\n  PRIVATE stride_collision_rows)\n")
        errors, _, _ = check(root)
        expected = [
            "framework/core/src/loader.cpp:2: #include <stride/walking/preview.hpp>: framework/core may not use plugins/walking",
            "framework/geometry/src/distance.cpp:1: #include <stride/core/plugin.hpp>: framework/geometry may not use framework/core",
            "framework/hqp/src/solver.cpp:3: #include <tinyxml2.h>: framework/hqp may not use tinyxml2",
            'plugins/collision/plugin/model.cpp:3: #include "../../walking/src/private.hpp": plugins/collision may not use plugins/walking',
            "sim/host/src/host.cpp:4: #include <stride/walking/preview.hpp>: sim/host may not use plugins/walking",
            "sim/host/CMakeLists.txt:2: target_link_libraries(... stride_collision_rows ...): sim/host may not use plugins/collision",
        ]
        failed = 0
        for e in expected:
            if not any(line.startswith(e) for line in errors):
                print(f"self-test: missing the error '{e}'")
                failed = 1
        if len(errors) != len(expected):
            print(f"self-test: {len(errors)} errors, expected {len(expected)}:\n  " + "\n  ".join(errors))
            failed = 1
        if not failed:
            print(f"self-test: the {len(expected)} forbidden uses are reported with file and line; the clean tree passes")
        return failed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    errors, includes, links = check(args.root)
    for e in errors:
        print(e)
    if errors:
        print(f"{len(errors)} use(s) break the house rules of docs/architecture.md")
        return 1
    print(f"{includes} includes and {links} CMake links under framework/, plugins/, sim/ keep the house rules "
          f"of docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
