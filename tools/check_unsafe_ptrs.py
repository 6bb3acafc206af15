#!/usr/bin/env python3
"""Every C entry point (`pub extern "C" fn` in src/capi and src/glx) that takes a raw
pointer or a handle that is one must be an `unsafe fn`: a safe Rust caller could otherwise
pass a dangling pointer without writing `unsafe` (issue 23). Their contract is the `# Safety`
section of src/capi/mod.rs (and each function's own, where it says more). Prints the
offenders; exit status 1 if there are any."""
import glob, os, re, sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Pointer-like parameter types: raw pointers and the C handle types that are pointers.
POINTERISH = re.compile(r"\*(const|mut)\b|\b(GLXContext|GLXFBConfig|OSMesaContext|XVisualInfo|Display)\b")
bad = []
for f in sorted(glob.glob(os.path.join(REPO, "src", "capi", "*.rs")) + glob.glob(os.path.join(REPO, "src", "glx", "*.rs"))):
    text = open(f).read()
    for m in re.finditer(r'pub (unsafe )?extern "C" fn (\w+)\(', text):
        depth, i = 1, m.end()
        while depth and i < len(text):
            depth += {"(": 1, ")": -1}.get(text[i], 0)
            i += 1
        params = text[m.end() : i - 1]
        if POINTERISH.search(params):
            if not m.group(1):
                bad.append(f"{os.path.relpath(f, REPO)}: {m.group(2)} takes a pointer but is safe")
for b in bad:
    print(b)
print(f"{len(bad)} entry point(s) to fix")
sys.exit(1 if bad else 0)
