#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The DEM's shape (docs/dem_design.md), checked: precompute/dem has no include cycle; within it
only the reader (case_file.cpp) includes the case parser's header; system.hpp is at most 150
lines; no function in precompute/ is over 80 lines.

  dem_structure.py SOURCE_DIR"""
import glob
import os
import re
import sys

MAX_FUNCTION_LINES = 80
MAX_SYSTEM_HPP_LINES = 150


def includes(path):
    with open(path) as f:
        return re.findall(r'^#include "([^"]+)"', f.read(), re.M)


def function_lengths(path):
    """(first line, length, signature) of every function defined at column 0 (free functions and
    out-of-class member definitions), from its signature to its closing brace at column 0."""
    lines = open(path).read().split("\n")
    out, i = [], 0
    skip = ("#", "//", "}", "namespace", "using", "struct", "class", "enum", "template", "static_assert", "inline constexpr")
    while i < len(lines):
        line = lines[i]
        if line and not line[0].isspace() and not line.startswith(skip) and "(" in line:
            j = i
            while j < len(lines) and j < i + 6 and not lines[j].rstrip().endswith(("{", ";")):
                j += 1
            if j < len(lines) and lines[j].rstrip().endswith("{"):
                k = j + 1
                while k < len(lines) and lines[k] != "}":
                    k += 1
                out.append((i + 1, k - i + 1, line.strip()[:80]))
                i = k
        i += 1
    return out


def main():
    src = sys.argv[1]
    dem = os.path.join(src, "precompute", "dem")
    problems = []
    # The include graph of precompute/dem, by file name (its headers include each other by name or contact/ path).
    graph = {}
    for path in glob.glob(os.path.join(dem, "**", "*.[ch]pp"), recursive=True):
        rel = os.path.relpath(path, dem)
        graph[rel] = [h for h in includes(path) if os.path.exists(os.path.join(dem, h))]
        if "case_file.hpp" in graph[rel] and rel not in ("case_file.cpp",):
            problems.append(f"precompute/dem/{rel} includes the case parser (case_file.hpp); below the reader only case.hpp")
    state = {}

    def visit(node, stack):
        state[node] = 1
        for h in graph.get(node, []):
            if state.get(h) == 1:
                problems.append("include cycle: " + (" -> ".join(stack[stack.index(h):] + [h]) if h in stack else node + " -> " + h))
            elif h not in state:
                visit(h, stack + [h])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    n = sum(1 for _ in open(os.path.join(dem, "system.hpp")))
    if n > MAX_SYSTEM_HPP_LINES:
        problems.append(f"precompute/dem/system.hpp has {n} lines (at most {MAX_SYSTEM_HPP_LINES})")
    for path in sorted(glob.glob(os.path.join(src, "precompute", "**", "*.[ch]pp"), recursive=True)):
        for first, length, sig in function_lengths(path):
            if length > MAX_FUNCTION_LINES:
                problems.append(f"{os.path.relpath(path, src)}:{first}: {length} lines (at most {MAX_FUNCTION_LINES}): {sig}")
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    print(f"precompute/dem: {len(graph)} files, no include cycle; system.hpp {n} lines; no function over {MAX_FUNCTION_LINES} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
