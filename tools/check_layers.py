#!/usr/bin/env python3
"""Check softgl's import graph against its layer order (issue 20).

Run from anywhere:  python3 tools/check_layers.py [--allowlist PATH] [--write-allowlist]

The layers, top (calls in) to bottom (is called):

    capi, glx, api  ->  context  ->  vertex  ->  raster  ->  fragment  ->  texture, framebuffer  ->  pixel  ->  base, gl

A file may use what lives in its own layer or below. The graph has one node per file of
src/ (src/bin and lib.rs excluded) and an edge A -> B when A names an item of B: a `use`
tree (braces expanded) or a `crate::`, `super::` or `self::` path anywhere in the code, after
comments and string literals are removed. `#[cfg(test)]` modules are left out: unit tests may
reach anywhere. A path resolves to the deepest file the module path names (crate::context::
texture::MAX_UNITS -> src/context/texture.rs; crate::context::State -> src/context/mod.rs).

Violations:
  up     an edge from a file to a file of a higher layer (back up the pipeline)
  cycle  a set of stage modules (context and below) that import each other (a strongly
         connected component of the module graph), which also covers siblings of one layer
         (texture <-> framebuffer); capi, glx and api sit side by side above them

The script prints the graph's figures, the file-level cycles (strongly connected components of
more than one file), every violation, and fails (exit 1) only on violations that are not in
the allowlist (tools/layers_allowlist.txt, one "up A -> B" or "cycle m1 m2 ..." per line; a
cycle within an allowed one passes), so
the graph cannot get worse while the layering refactor is under way. Entries that no longer
occur are listed so they can be removed. --write-allowlist rewrites the allowlist with the
current violations. Only the Python standard library is used.
"""
import argparse
import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(REPO, "src")
DEFAULT_ALLOWLIST = os.path.join(REPO, "tools", "layers_allowlist.txt")

LAYERS = [["capi", "glx", "egl", "api"], ["context"], ["vertex"], ["raster"], ["fragment"],
          ["texture", "framebuffer"], ["pixel"], ["base", "gl", "test_rng"]]
LAYER = {m: i for i, ms in enumerate(LAYERS) for m in ms}

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"


def strip_code(text):
    """Remove comments, string and char literals (keeping line count irrelevant)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith("/*", i):
                    depth, i = depth + 1, i + 2
                elif text.startswith("*/", i):
                    depth, i = depth - 1, i + 2
                else:
                    i += 1
        elif c == "r" and re.match(r'r#*"', text[i:i + 10]) and (i == 0 or not re.match(r"\w", text[i - 1])):
            m = re.match(r'r(#*)"', text[i:])
            end = '"' + m.group(1)
            j = text.find(end, i + len(m.group(0)))
            i = n if j < 0 else j + len(end)
            out.append('""')
        elif c == '"' or (c == "b" and text.startswith('b"', i) and (i == 0 or not re.match(r"\w", text[i - 1]))):
            i += 2 if c == "b" else 1
            while i < n and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
            i += 1
            out.append('""')
        elif c == "'":
            # A char literal ('a', '\n', '\u{..}') or a lifetime ('a): only the former is skipped.
            m = re.match(r"'(\\.[^']*|[^'\\])'", text[i:])
            if m:
                i += len(m.group(0))
                out.append("' '")
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def drop_test_modules(code):
    """Remove `#[cfg(test)] mod name { ... }` blocks (code already stripped)."""
    while True:
        m = re.search(r"#\[cfg\(test\)\]\s*(pub(\([^)]*\))?\s+)?mod\s+" + IDENT + r"\s*\{", code)
        if not m:
            return code
        depth, i = 1, m.end()
        while i < len(code) and depth:
            depth += {"{": 1, "}": -1}.get(code[i], 0)
            i += 1
        code = code[:m.start()] + code[i:]


def use_paths(tree, prefix=""):
    """Expand a use tree ("crate::a::{b::C, d as e, self}") into full paths."""
    tree = tree.strip()
    m = re.match(r"^((?:" + IDENT + r"\s*::\s*)*)\{(.*)\}$", tree, re.S)
    if m:
        base = prefix + re.sub(r"\s", "", m.group(1))
        parts, depth, cur = [], 0, ""
        for ch in m.group(2):
            if ch == "," and depth == 0:
                parts.append(cur)
                cur = ""
                continue
            depth += {"{": 1, "}": -1}.get(ch, 0)
            cur += ch
        parts.append(cur)
        out = []
        for p in parts:
            if p.strip() == "self":
                out.append(base.rstrip(":"))
            elif p.strip():
                out += use_paths(p, base)
        return out
    path = re.split(r"\s+as\s+", tree)[0]
    return [prefix + re.sub(r"\s", "", path)]


def module_of(path):
    """Module path (list) of a source file, relative to src/."""
    rel = os.path.relpath(path, SRC)[:-3].split(os.sep)
    if rel[-1] == "mod":
        rel = rel[:-1]
    return rel


def file_of(segments):
    """The deepest file that module path `segments` names, or None."""
    best = None
    for k in range(1, len(segments) + 1):
        base = os.path.join(SRC, *segments[:k])
        if os.path.isfile(base + ".rs"):
            best = base + ".rs"
        elif os.path.isfile(os.path.join(base, "mod.rs")):
            best = os.path.join(base, "mod.rs")
        else:
            break
    return best


def children(f):
    """Names of the modules declared in file `f` (`mod x;` with a file of its own)."""
    d = os.path.dirname(f) if f.endswith("mod.rs") else f[:-3]
    if not os.path.isdir(d):
        return []
    names = [n[:-3] for n in os.listdir(d) if n.endswith(".rs") and n != "mod.rs"]
    names += [n for n in os.listdir(d) if os.path.isfile(os.path.join(d, n, "mod.rs"))]
    return sorted(names)


def resolve(path, mod, is_mod_rs):
    """Resolve a crate::/super::/self:: path used in module `mod` to a file."""
    segs = path.split("::")
    if segs[0] == "crate":
        full = segs[1:]
    else:
        cur = list(mod)
        while segs and segs[0] in ("super", "self"):
            if segs[0] == "super":
                cur = cur[:-1]
            segs = segs[1:]
        full = cur + segs
    return file_of(full) if full else None


def graph():
    files = []
    for root, dirs, names in os.walk(SRC):
        dirs[:] = [d for d in dirs if d != "bin"]
        files += [os.path.join(root, n) for n in names if n.endswith(".rs")]
    files = sorted(f for f in files if os.path.relpath(f, SRC) != "lib.rs")
    edges = {}
    for f in files:
        with open(f) as fh:
            code = drop_test_modules(strip_code(fh.read()))
        mod = module_of(f)
        paths = []
        for m in re.finditer(r"\buse\s+([^;]*);", code):
            tree = m.group(1).strip()
            if re.match(r"(crate|super|self)\b", tree):
                paths += use_paths(tree)
        code_wo_use = re.sub(r"\buse\s+[^;]*;", "", code)
        paths += re.findall(r"\b(?:crate|super|self)(?:::" + IDENT + r")+", code_wo_use)
        # A child module named without `self::` (`use texture::X`, `texture::f()` in mod.rs).
        for child in children(f):
            for m in re.finditer(r"\buse\s+(" + child + r"\s*::[^;]*);", code):
                paths += ["self::" + p for p in use_paths(m.group(1))]
            paths += ["self::" + p for p in re.findall(r"(?<![:\w])" + child + r"(?:::" + IDENT + r")+", code_wo_use)]
        targets = set()
        for p in paths:
            t = resolve(p, mod, f.endswith("mod.rs"))
            if t and t != f:
                targets.add(t)
        edges[f] = targets
    return files, edges


def top(f):
    return module_of(f)[0] if module_of(f) else ""


def sccs(nodes, edges):
    """Tarjan's strongly connected components."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]
    sys.setrecursionlimit(10000)

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(sorted(comp))

    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def rel(f):
    return os.path.relpath(f, REPO)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--allowlist", default=DEFAULT_ALLOWLIST)
    ap.add_argument("--write-allowlist", action="store_true")
    args = ap.parse_args()

    files, edges = graph()
    unknown = sorted({top(f) for f in files} - set(LAYER))
    if unknown:
        sys.exit(f"modules without a layer in tools/check_layers.py: {unknown}")
    nedges = sum(len(t) for t in edges.values())
    print(f"{len(files)} files, {nedges} file imports")

    file_cycles = [c for c in sccs(files, edges) if len(c) > 1]
    for c in file_cycles:
        mods = sorted({top(f) for f in c})
        print(f"file cycle: {len(c)} files in {', '.join(mods)}")
        for f in c:
            print(f"    {rel(f)}")

    violations = []
    up = sorted((rel(a), rel(b)) for a, ts in edges.items() for b in ts if LAYER[top(b)] < LAYER[top(a)])
    for a, b in up:
        violations.append(f"up {a} -> {b}")
    mod_edges = {}
    for a, ts in edges.items():
        for b in ts:
            if top(a) != top(b):
                mod_edges.setdefault(top(a), set()).add(top(b))
    mods = sorted({top(f) for f in files})
    # Cycles among the stage modules; capi, glx and api sit side by side above them.
    stages = [m for m in mods if LAYER[m] > 0]
    stage_edges = {m: {x for x in mod_edges.get(m, ()) if LAYER[x] > 0} for m in stages}
    mod_cycles = [c for c in sccs(stages, stage_edges) if len(c) > 1]
    for c in mod_cycles:
        violations.append("cycle " + " ".join(c))

    print("module imports (layer order):")
    for m in sorted(mods, key=lambda m: (LAYER[m], m)):
        outs = sorted(mod_edges.get(m, ()), key=lambda x: (LAYER[x], x))
        marks = [f"{x}{' (UP)' if LAYER[x] < LAYER[m] else ''}" for x in outs]
        print(f"    {m:<12} -> {', '.join(marks) if marks else '-'}")
    n_up = len(up)
    print(f"{n_up} upward file imports, {len(mod_cycles)} module cycle(s), {len(file_cycles)} file cycle(s) "
          f"(largest {max((len(c) for c in file_cycles), default=0)} files)")

    if args.write_allowlist:
        with open(args.allowlist, "w") as fh:
            fh.write("# Layer violations tolerated until the issue-20 refactor removes them\n"
                     "# (tools/check_layers.py fails on any other). One per line.\n")
            fh.writelines(v + "\n" for v in violations)
        print(f"wrote {len(violations)} entries to {rel(args.allowlist)}")
        return 0
    allowed = set()
    if os.path.exists(args.allowlist):
        with open(args.allowlist) as fh:
            allowed = {l.strip() for l in fh if l.strip() and not l.startswith("#")}
    # A cycle within an allowed one (a refactor broke part of it) is no worse.
    allowed_cycles = [set(a.split()[1:]) for a in allowed if a.startswith("cycle ")]

    def ok(v):
        return v in allowed or (v.startswith("cycle ") and any(set(v.split()[1:]) <= c for c in allowed_cycles))

    new = [v for v in violations if not ok(v)]
    gone = sorted(allowed - set(violations))
    for v in violations:
        print(f"{'NEW ' if v in new else 'allowed '}{v}")
    for v in gone:
        print(f"no longer occurs (remove it from {rel(args.allowlist)}): {v}")
    print(f"{len(violations)} violation(s): {len(violations) - len(new)} allowed, {len(new)} new")
    return 1 if new else 0


if __name__ == "__main__":
    sys.exit(main())
