#!/usr/bin/env python3
"""Module dependencies run one way: core <- {precompute, raster, baseline} <- {examples, benchmarks};
tests may use every library but not the application (examples/). raster/gl (folar_gl, the GLSL
port's host) is part of the raster module. Reads the quoted includes of every
source file and the target_link_libraries of every CMakeLists.txt; prints each arrow that runs
back and exits 1 if there is one."""
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
MODULES = ["core", "precompute", "raster", "baseline", "examples", "benchmarks", "tests"]
LIBS = {"folar_core": "core", "folar_precompute": "precompute", "folar_raster": "raster", "folar_baseline": "baseline",
        "folar_gl": "raster"}
ALLOWED = {
    "core": {"core"},
    "precompute": {"core", "precompute"},
    "raster": {"core", "raster"},
    "baseline": {"core", "baseline"},
    "examples": {"core", "precompute", "raster", "baseline", "examples"},
    "benchmarks": {"core", "precompute", "raster", "baseline", "benchmarks"},
    "tests": {"core", "precompute", "raster", "baseline", "tests"},
}


def files(module, suffixes):
    for root, _, names in os.walk(os.path.join(ROOT, module)):
        for n in names:
            if n.endswith(suffixes):
                yield os.path.join(root, n)


# Which module owns each header (by file name: the build puts every module folder on the path).
owner = {}
for m in MODULES:
    for p in files(m, (".h", ".hpp", ".inl")):
        owner.setdefault(os.path.basename(p), set()).add(m)

bad = []
for m in MODULES:
    for p in files(m, (".h", ".hpp", ".cpp", ".cc", ".inl")):
        for i, line in enumerate(open(p, errors="replace"), 1):
            inc = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not inc:
                continue
            targets = owner.get(os.path.basename(inc.group(1)), set())
            if targets and m not in targets and not targets & ALLOWED[m]:
                bad.append(f"{os.path.relpath(p, ROOT)}:{i} includes {inc.group(1)} ({', '.join(sorted(targets))})")
    for cmake in files(m, ("CMakeLists.txt",)):
        text = open(cmake).read()
        for call in re.findall(r"target_link_libraries\(([^)]*)\)", text):
            for lib, lm in LIBS.items():
                if re.search(r"\b%s\b" % lib, call) and lm not in ALLOWED[m]:
                    bad.append(f"{os.path.relpath(cmake, ROOT)} links {lib} ({lm})")
for b in bad:
    print(b)
print(f"dependency arrows back: {len(bad)}")
sys.exit(1 if bad else 0)
