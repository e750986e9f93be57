#!/usr/bin/env python3
"""Diffs the JSON files of two folders number by number, wall times aside.

A key whose name says it is a wall time (wall, elapsed, seconds, per_second, timing) or the
date of the run (date_utc) is skipped. Prints one line per file and every difference; exits 1 when any number differs."""
import json
import pathlib
import re
import sys

SKIP = re.compile(r"wall|elapsed|seconds|per_second|timing|_ms$|runs_per_s|date_utc")


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if SKIP.search(k):
                continue
            if k not in a or k not in b:
                out.append(f"{path}/{k}: only in {'after' if k not in a else 'before'}")
                continue
            walk(a[k], b[k], f"{path}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(f"{path}: {len(a)} items before, {len(b)} after")
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", out)
    elif a != b:
        rel = ""
        if isinstance(a, (int, float)) and isinstance(b, (int, float)) and a:
            rel = f" (relative {abs(b - a) / abs(a):.2e})"
        out.append(f"{path}: {a!r} -> {b!r}{rel}")


def main():
    before, after = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    bad = 0
    for f in sorted(before.glob("*.json")):
        g = after / f.name
        if not g.exists():
            print(f"{f.name}: missing after")
            bad += 1
            continue
        out = []
        walk(json.loads(f.read_text()), json.loads(g.read_text()), "", out)
        print(f"{f.name}: {'identical' if not out else str(len(out)) + ' differences'}")
        for line in out[:40]:
            print("  " + line)
        bad += bool(out)
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
