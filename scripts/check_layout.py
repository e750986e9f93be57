#!/usr/bin/env python3
"""Checks the shape of the source tree; prints each problem and exits 1 if there is one.

- The library graph: folder A includes a header of library B exactly when A's CMake target
  links B (the link graph equals the include graph), and the graph has no cycle.
- Sizes: no source file over 500 lines and no function over 80 lines, unless the file says
  why in a comment starting "Long file:" (or, above the function, "Long function:").
- Self-containment: no text file points outside the repository or at an issue or a session.

Usage: check_layout.py [ROOT]   (default: the repository holding this script)
"""
import pathlib
import re
import sys

LIBRARIES = ["core", "ensemble", "analysis", "plot", "dem", "lab", "continuum", "calibrate", "inverse", "compare", "bench", "sweep", "network",
             "apps", "python"]
TARGET_OF = {lib: "granlab_" + lib for lib in LIBRARIES}
TARGET_OF["apps"] = "granlab"
MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 80
OUTSIDE = re.compile(r"\.\./shared|[Ii]ssue #?[0-9]|[Ss]ession [0-9]")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.M)


def sources(folder):
    return sorted(p for p in folder.rglob("*") if p.suffix in (".cc", ".h", ".cpp", ".hpp"))


def cmake_links(folder):
    """granlab libraries that the folder's own targets link, from its CMakeLists.txt."""
    text = (folder / "CMakeLists.txt").read_text()
    own = set(re.findall(r"(?:add_library|add_executable|pybind11_add_module)\(\s*([A-Za-z0-9_]+)", text))
    links = set()
    for target, body in re.findall(r"target_link_libraries\(\s*([A-Za-z0-9_]+)([^)]*)\)", text):
        if target in own:
            links |= set(re.findall(r"\bgranlab_[a-z]+\b", body))
    return links - own


def includes(folder, lib):
    used = set()
    for f in sources(folder):
        for dep in INCLUDE.findall(f.read_text(errors="replace")):
            if dep in TARGET_OF and dep != lib:
                used.add(TARGET_OF[dep])
    return used


def check_graph(root, problems):
    graph = {}
    for lib in LIBRARIES:
        folder = root / lib
        if not (folder / "CMakeLists.txt").exists():
            continue
        inc, link = includes(folder, lib), cmake_links(folder)
        for t in sorted(inc - link):
            problems.append(f"{lib}/: includes headers of {t} but its CMake target does not link it")
        for t in sorted(link - inc):
            problems.append(f"{lib}/: links {t} but includes none of its headers")
        graph[TARGET_OF[lib]] = inc
    state = {}

    def visit(node, path):
        if state.get(node) == "done":
            return
        if state.get(node) == "open":
            problems.append("library cycle: " + " -> ".join(path + [node]))
            return
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            visit(nxt, path + [node])
        state[node] = "done"

    for node in sorted(graph):
        visit(node, [])


def long_functions(lines):
    """Top-level function bodies (an opening line at column 0 ending in '{', closed by '}' at
    column 0) longer than the limit, unless a "Long function:" comment stands above."""
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        starts = (line and not line[0].isspace() and line.rstrip().endswith("{")
                  and not re.match(r"(namespace|struct|class|enum|union|extern|#|//|template\s*<[^>]*>\s*(struct|class))", line))
        if starts:
            j = i + 1
            while j < len(lines) and not lines[j].startswith("}"):
                j += 1
            length = j - i + 1
            head = i
            while head > 0 and (lines[head - 1].startswith("//") or lines[head - 1].startswith("template")):
                head -= 1
            told = any("Long function:" in lines[k] for k in range(head, i + 1))
            if length > MAX_FUNCTION_LINES and not told:
                out.append((i + 1, length))
            i = j
        i += 1
    return out


def check_sizes(root, problems):
    for lib in LIBRARIES:
        folder = root / lib
        if not folder.is_dir():
            continue
        for f in sources(folder):
            text = f.read_text(errors="replace")
            lines = text.split("\n")
            rel = f.relative_to(root)
            if len(lines) > MAX_FILE_LINES and "Long file:" not in text:
                problems.append(f"{rel}: {len(lines)} lines (over {MAX_FILE_LINES}, and no 'Long file:' reason)")
            for at, length in long_functions(lines):
                problems.append(f"{rel}:{at}: a function of {length} lines (over {MAX_FUNCTION_LINES}, and no 'Long function:' reason)")


def check_outside(root, problems):
    skip_dirs = {".git", "build", "out"}
    for f in root.rglob("*"):
        rel = f.relative_to(root)
        if not f.is_file() or rel.parts[0] in skip_dirs or rel.parts[0].startswith("build") or f.suffix in (".json", ".csv", ".png", ".h5"):
            continue
        if f.name == "check_layout.py":
            continue
        try:
            text = f.read_text()
        except UnicodeDecodeError:
            continue
        for n, line in enumerate(text.split("\n"), 1):
            if OUTSIDE.search(line):
                problems.append(f"{rel}:{n}: points outside the repository or at an issue or session: {line.strip()[:80]}")


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems = []
    check_graph(root, problems)
    check_sizes(root, problems)
    check_outside(root, problems)
    for p in problems:
        print(p)
    print(f"check_layout: {len(problems)} problem(s)")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
