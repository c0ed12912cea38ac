#!/usr/bin/env python3
"""Import circles between the library's files: every `crate::a::b` and
`super::x` path a file names (in `use` lines and in code) is a dependency on
the deepest module file it reaches; a circle is a strongly connected set of
two or more files. Prints each circle, and their count.

    python3 scripts/import_cycles.py [src]
"""
import os, re, sys

root = sys.argv[1] if len(sys.argv) > 1 else "src"

def module_of(path):
    rel = os.path.relpath(path, root)[:-3].split(os.sep)
    if rel[-1] in ("mod", "lib"):
        rel = rel[:-1]
    return tuple(rel)

files = {}
for d, _, names in os.walk(root):
    for n in names:
        if n.endswith(".rs") and n != "main.rs" and not d.startswith(os.path.join(root, "cmd")):
            files[module_of(os.path.join(d, n))] = os.path.join(d, n)

def resolve(parts):
    # The deepest prefix that is a module file.
    for k in range(len(parts), 0, -1):
        if tuple(parts[:k]) in files:
            return tuple(parts[:k])
    return None

edges = {m: set() for m in files}
for m, path in files.items():
    text = open(path).read()
    # Test modules may use anything of their parent.
    text = re.split(r"#\[cfg\(test\)\]\s*mod tests", text)[0]
    is_dir_module = os.path.basename(path) == "mod.rs"
    for chain in re.findall(r"\b((?:crate|super|self)(?:::[A-Za-z_][A-Za-z0-9_]*)+)", text):
        parts = chain.split("::")
        if parts[0] == "crate":
            target = parts[1:]
        else:
            base = list(m) if (is_dir_module or parts[0] == "self") else list(m[:-1])
            k = 0
            while k < len(parts) and parts[k] in ("super", "self"):
                if parts[k] == "super":
                    base = base[:-1] if is_dir_module or k > 0 else base
                k += 1
            target = base + parts[k:]
        t = resolve(target)
        if t and t != m:
            edges[m].add(t)

# Tarjan's strongly connected components.
index, low, stack, on, sccs, counter = {}, {}, [], set(), [], [0]
def visit(v):
    index[v] = low[v] = counter[0]; counter[0] += 1
    stack.append(v); on.add(v)
    for w in edges[v]:
        if w not in index:
            visit(w); low[v] = min(low[v], low[w])
        elif w in on:
            low[v] = min(low[v], index[w])
    if low[v] == index[v]:
        comp = []
        while True:
            w = stack.pop(); on.discard(w); comp.append(w)
            if w == v: break
        if len(comp) > 1:
            sccs.append(comp)
sys.setrecursionlimit(10000)
for v in files:
    if v not in index:
        visit(v)
# A parent module re-exporting its children is not a circle of ideas: only
# circles among files that are not each other's parent are counted.
def is_family(comp):
    return all(any(a[:len(b)] == b or b[:len(a)] == a for b in comp if b != a) for a in comp) and len(comp) == 2
circles = [c for c in sccs if not is_family(c)]
for c in circles:
    print("circle:", ", ".join("::".join(x) or "crate" for x in sorted(c)))
print(f"{len(circles)} import circles")
