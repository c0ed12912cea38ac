#!/usr/bin/env python3
"""Functions longer than a bound (default 100 lines) in the Rust sources, by
brace matching from each `fn` line (string and character literals and line
comments taken out first; a raw string holding braces could still mislead
it), longest first; and the longest `run` in src/cmd/. A function whose doc
comment says `Its length is its format` (a parser or writer that follows a
file format line by line) is listed apart.

    python3 scripts/long_functions.py [BOUND] [src]
"""
import os, re, sys

bound = int(sys.argv[1]) if len(sys.argv) > 1 else 100
root = sys.argv[2] if len(sys.argv) > 2 else "src"
found, formats, runs = [], [], []
for d, _, names in os.walk(root):
    for n in names:
        if not n.endswith(".rs"):
            continue
        path = os.path.join(d, n)
        raw = open(path).read().split("\n")
        strip = lambda l: re.sub(r"//.*$", "", re.sub(r"'(\\.|[^'\\])'", "''", re.sub(r'"(\\.|[^"\\])*"', '""', l)))
        lines = [strip(l) for l in raw]
        for i, line in enumerate(lines):
            m = re.match(r"\s*(pub(\([a-z]+\))?\s+)?(const\s+)?fn\s+([a-z_0-9]+)", line)
            if not m:
                continue
            depth, started, j = 0, False, i
            while j < len(lines):
                depth += lines[j].count("{") - lines[j].count("}")
                if "{" in lines[j]:
                    started = True
                if started and depth <= 0:
                    break
                if not started and lines[j].rstrip().endswith(";"):
                    break
                j += 1
            length = j - i + 1
            # The doc comment above the fn (attributes skipped).
            k = i - 1
            doc = []
            while k >= 0 and (raw[k].strip().startswith("///") or raw[k].strip().startswith("#[")):
                doc.append(raw[k])
                k -= 1
            formatted = any("Its length is its format" in d for d in doc)
            if length > bound:
                (formats if formatted else found).append((length, f"{path}:{i + 1}", m.group(4)))
            if m.group(4) == "run" and os.sep + "cmd" + os.sep in path:
                runs.append((length, path))
for length, where, name in sorted(found, reverse=True):
    print(f"{length:5}  {name}  {where}")
print(f"{len(found)} functions over {bound} lines")
for length, where, name in sorted(formats, reverse=True):
    print(f"{length:5}  {name}  {where}  (its length is its format)")
print(f"{len(formats)} parsers and writers over {bound} lines whose length is their format")
if runs:
    length, path = max(runs)
    print(f"longest cmd run: {length} lines ({path})")
