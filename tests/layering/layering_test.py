#!/usr/bin/env python3
"""The layering test: every `#include "ssv/<module>/..."` and every include of Bullet, OpenGL,
GLFW, Dear ImGui or MuJoCo in every source and header must be an arrow the allowed graph permits.

The graph is stated once, in docs/design.md, in the fenced block that follows the line
`<!-- layers -->`; this test parses it, so the doc and the test cannot disagree. Its syntax:

    A, B ← C ← D      D may include C, A and B; C may include A and B (arrows chain, and what
                      a module may include, its includers may include too)
    everything ← X    X may include every module
    Bullet ← sim/src  names with a `/` are folders (path prefixes); external libraries are
                      Bullet, OpenGL, GLFW, ImGui, MuJoCo

Text after three spaces on a line, and lines that start with a space, are comments.

A file's module is the folder it lives in (MODULE_OF_FOLDER below). Violations are reported as
`file:line: <module> includes <target> (...)`; exit 1 when there is any.

Usage: layering_test.py ROOT          check the tree at ROOT
       layering_test.py --self-test   check that synthetic violations are found (and clean trees pass)
"""

import os
import re
import sys
import tempfile

# Folder prefix → module, most specific first.
MODULE_OF_FOLDER = [
    ("approx/geometry/", "geometry"),
    ("approx/io/", "io"),
    ("approx/", "approx"),
    ("sim/", "sim"),
    ("scenes/", "scenes"),
    ("viewer/", "viewer"),
    ("cli/", "cli"),
    ("tests/fuzz/", "fuzz"),
    ("tests/", "tests"),
    ("benchmarks/", "benchmarks"),
    ("examples/", "examples"),
    ("python/", "python"),
]
# Arrows the tree still has while the approximation API moves its own types out of io (the
# house issue's part B): reported, not failed. An entry that no longer occurs fails the test, so
# the list is emptied as soon as the arrow is gone.
PENDING_ARROWS = set()
EXTERNALS = ["Bullet", "OpenGL", "GLFW", "ImGui", "MuJoCo"]
# System include path (as written between <>) → external library.
EXTERNAL_INCLUDES = [
    (re.compile(r"^(Bullet[A-Za-z]*|LinearMath|HACD)/|^bt[A-Z]\w*\.h$"), "Bullet"),
    (re.compile(r"^GL/|^glad/|^GLES\d*/"), "OpenGL"),
    (re.compile(r"^GLFW/"), "GLFW"),
    (re.compile(r"^imgui|^backends/imgui"), "ImGui"),
    (re.compile(r"^mujoco/"), "MuJoCo"),
]
SOURCE_EXTENSIONS = (".h", ".hpp", ".cpp", ".cc")
SKIP_FOLDERS = {"build", "data", "node_modules", ".git", "corpus"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
ARROW = "←"


def module_of(path):
    for prefix, module in MODULE_OF_FOLDER:
        if path.startswith(prefix):
            return module
    return None


def parse_graph(design_text):
    """The allowed graph from design.md: {includer (module or folder): set of includables}."""
    lines = design_text.splitlines()
    try:
        start = next(i for i, l in enumerate(lines) if l.strip() == "<!-- layers -->")
    except StopIteration:
        raise ValueError("docs/design.md has no <!-- layers --> marker")
    i = start + 1
    while i < len(lines) and not lines[i].startswith("```"):
        i += 1
    if i == len(lines):
        raise ValueError("no fenced block after <!-- layers -->")
    block = []
    for line in lines[i + 1:]:
        if line.startswith("```"):
            break
        block.append(line)
    else:
        raise ValueError("the layers block is not closed")
    modules = sorted({m for _, m in MODULE_OF_FOLDER})
    direct = {}
    for line in block:
        if not line.strip() or line[0].isspace():
            continue
        arrows = re.split(r"\s{3,}", line.strip())[0]
        if ARROW not in arrows:
            raise ValueError("layers line without an arrow: " + line)
        levels = [[n.strip() for n in part.split(",") if n.strip()] for part in arrows.split(ARROW)]
        for names in levels:
            for n in names:
                if n not in modules and n not in EXTERNALS and n != "everything" and "/" not in n:
                    raise ValueError("unknown name in the layers block: " + n)
        for lower, upper in zip(levels, levels[1:]):
            for u in upper:
                for l in lower:
                    direct.setdefault(u, set()).update(modules if l == "everything" else [l])
    # Transitive closure over modules (externals and folders are leaves or includers only).
    allowed = {k: set(v) for k, v in direct.items()}
    changed = True
    while changed:
        changed = False
        for k, v in allowed.items():
            extra = set()
            for t in v:
                extra |= {x for x in allowed.get(t, ()) if x not in EXTERNALS}
            if not extra <= v:
                v |= extra
                changed = True
    return allowed


def may_include(allowed, path, module, target):
    """Whether the file `path` (in `module`) may include `target` (a module or an external)."""
    if target == module or target in allowed.get(module, ()):
        return True
    return any("/" in includer and path.startswith(includer.rstrip("/") + "/") and target in targets
               for includer, targets in allowed.items())


def source_files(root):
    for folder, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_FOLDERS and not d.startswith("build"))
        for f in sorted(files):
            if f.endswith(SOURCE_EXTENSIONS):
                yield os.path.relpath(os.path.join(folder, f), root).replace(os.sep, "/")


def violations(root, allowed):
    found = []
    for path in source_files(root):
        module = module_of(path)
        if module is None:
            continue
        with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                kind, name = m.groups()
                target = None
                if name.startswith("ssv/"):
                    parts = name.split("/")
                    target = parts[1] if len(parts) > 2 else None
                elif kind == "<":
                    target = next((lib for rx, lib in EXTERNAL_INCLUDES if rx.search(name)), None)
                if target and not may_include(allowed, path, module, target):
                    found.append((module, target,
                                  f"{path}:{number}: {module} includes {target} ({name}), which "
                                  f"the layers block of docs/design.md does not allow"))
    return found


def failures_of(found, pending):
    """The violations that fail the check, and the pending notes to print."""
    failing = [text for module, target, text in found if (module, target) not in pending]
    notes = ["pending: " + text for module, target, text in found if (module, target) in pending]
    for module, target in sorted(pending):
        if not any((m, t) == (module, target) for m, t, _ in found):
            failing.append(f"PENDING_ARROWS lists {module} → {target}, which no file has any "
                           f"more: delete it from tests/layering/layering_test.py")
    return failing, notes


def check(root, pending=PENDING_ARROWS):
    with open(os.path.join(root, "docs", "design.md"), encoding="utf-8") as f:
        allowed = parse_graph(f.read())
    failing, notes = failures_of(violations(root, allowed), pending)
    for n in notes:
        print(n)
    for v in failing:
        print(v)
    if notes:
        print(f"layering: {len(notes)} include(s) of a pending arrow (PENDING_ARROWS)")
    return failing


GRAPH = """# Design
<!-- layers -->
```
geometry ← approx ← io            approx never includes ssv/io
geometry ← sim
Bullet ← sim/src
                                  a comment line
everything ← cli
```
"""


def self_test():
    """Synthetic trees: a clean one passes, each forbidden arrow is reported with file:line."""
    clean = {
        "docs/design.md": GRAPH,
        "approx/src/a.cpp": '#include "ssv/approx/a.h"\n#include "ssv/geometry/ssv.h"\n',
        "approx/io/src/w.cpp": '#include "ssv/approx/a.h"\n#include "ssv/geometry/ssv.h"\n',
        "sim/src/w.cpp": '#include <BulletDynamics/btRigidBody.h>\n#include "ssv/geometry/x.h"\n',
        "cli/main.cpp": '#include "ssv/sim/world.h"\n#include "ssv/io/ssv_json.h"\n',
    }
    cases = {
        "approx includes io": ("approx/src/b.cpp", '#include <vector>\n#include "ssv/io/ssv_json.h"\n',
                               "approx/src/b.cpp:2: approx includes io"),
        "geometry includes approx": ("approx/geometry/src/c.cpp", '#include "ssv/approx/fit.h"\n',
                                     "approx/geometry/src/c.cpp:1: geometry includes approx"),
        "sim includes approx": ("sim/include/ssv/sim/x.h", '\n\n#include "ssv/approx/fit.h"\n',
                                "sim/include/ssv/sim/x.h:3: sim includes approx"),
        "Bullet in a sim header": ("sim/include/ssv/sim/world.h",
                                   "#include <LinearMath/btVector3.h>\n",
                                   "sim/include/ssv/sim/world.h:1: sim includes Bullet"),
        "Bullet in cli": ("cli/x.cpp", "  #  include <BulletCollision/btBox.h>\n",
                          "cli/x.cpp:1: cli includes Bullet"),
        "OpenGL in cli": ("cli/y.cpp", "#include <GL/gl.h>\n", "cli/y.cpp:1: cli includes OpenGL"),
        "an unknown module": ("docs/design.md", GRAPH.replace("geometry ← sim", "geometry ← simm"),
                              "unknown name in the layers block: simm"),
        "no block": ("docs/design.md", "# Design\n", "no <!-- layers --> marker"),
    }
    failures = []
    for name, (path, text, expected) in [("clean", (None, None, None))] + list(cases.items()):
        with tempfile.TemporaryDirectory() as root:
            files = dict(clean)
            if path:
                files[path] = text
            for p, t in files.items():
                os.makedirs(os.path.dirname(os.path.join(root, p)), exist_ok=True)
                with open(os.path.join(root, p), "w", encoding="utf-8") as f:
                    f.write(t)
            try:
                with open(os.path.join(root, "docs", "design.md"), encoding="utf-8") as f:
                    found = [text for _, _, text in violations(root, parse_graph(f.read()))]
            except ValueError as e:
                found = [str(e)]
            if expected is None and found:
                failures.append(f"{name}: expected no violation, got {found}")
            if expected is not None and not any(v.startswith(expected) or expected in v
                                                for v in found):
                failures.append(f"{name}: expected '{expected}', got {found}")
            if expected is not None and len(found) != 1:
                failures.append(f"{name}: expected exactly one violation, got {found}")
    # Pending arrows: reported but not failing while they occur; failing once they are gone.
    found = [("approx", "io", "approx/src/b.cpp:2: approx includes io")]
    if failures_of(found, {("approx", "io")})[0]:
        failures.append("pending: an occurring pending arrow failed")
    if not failures_of(found, set())[0]:
        failures.append("pending: an arrow that is not pending passed")
    if not failures_of([], {("approx", "io")})[0]:
        failures.append("pending: a pending arrow that no longer occurs passed")
    for f in failures:
        print("self-test:", f)
    return failures


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        failures = self_test()
        print("layering self-test:", "FAILED" if failures else "ok (synthetic trees and pending arrows)")
        return 1 if failures else 0
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    found = check(sys.argv[1])
    if found:
        print(f"layering: {len(found)} forbidden include(s)")
        return 1
    print("layering ok: every ssv/, Bullet, OpenGL, GLFW, ImGui and MuJoCo include is allowed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
