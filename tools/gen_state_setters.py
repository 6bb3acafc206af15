#!/usr/bin/env python3
"""Generate the list of GL 1.5 state setters for the differential state test (tests/state.rs).

Run from the repository root:  python3 tools/gen_state_setters.py [--functions PATH] [--out DIR]

Reads ../shared/gl-1x-functions.tsv (name, version, return type, parameters) and writes
(deterministically: the same input gives byte-identical files):

  tests/state/setters.tsv    every GL 1.0-1.5 entry point with its class:
                               setter     a state setter with hand-written cases in
                                          tests/state/state_diff.c
                               attribute  a current-attribute or raster-position setter
                                          (glColor3b, glRasterPos2i, ...) whose cases are
                                          generated below
                               other      not a state setter, with the reason
  tests/state/attr_cases.h   one C case per attribute setter: two value sets converted to the
                             entry point's type (normalized integer colors and normals,
                             integer-valued coordinates), called as the signature says

tests/state.rs fails when a setter or attribute entry point of the list has no case in the
program's output, so a function added to the table must be classified here and covered there.
Only the Python standard library is used.
"""
import argparse
import os
import re
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FUNCTIONS = os.path.join(REPO, "..", "shared", "gl-1x-functions.tsv")
VERSIONS = {"1.0", "1.1", "1.2", "1.3", "1.4", "1.5"}

# Entry points that set no state a later draw reads, each class with its reason.
OTHER = [
    (r"^glGet|^glIs|^glAreTexturesResident$", "query"),
    (r"^gl(Begin|End|Vertex[234][sifd]v?|EvalCoord[12][fd]v?|EvalPoint[12]|EvalMesh[12]|ArrayElement"
     r"|DrawArrays|DrawElements|DrawRangeElements|MultiDrawArrays|MultiDrawElements|Rect[sifd]v?"
     r"|Bitmap|DrawPixels|CopyPixels|Clear|Accum|CallLists?)$",
     "draws with the state (the scenes call it)"),
    (r"^gl(ReadPixels|Finish|Flush)$", "reads back or synchronizes"),
    (r"^gl(GenLists|GenTextures|GenQueries|GenBuffers|NewList|EndList|DeleteLists|DeleteQueries)$",
     "name or list management: no state a draw reads"),
    (r"^gl(Push|Pop)(Client)?Attrib$", "attribute stack: the push/pop mode of every case uses it"),
    (r"^gl(Push|Pop)Matrix$", "matrix stack: changes no value a fresh context could start with"),
    (r"^gl(FeedbackBuffer|SelectBuffer|RenderMode|InitNames|LoadName|PushName|PopName|PassThrough)$",
     "selection and feedback: writes no pixels (tests/api/select_feedback.c)"),
    (r"^gl(BeginQuery|EndQuery)$", "occlusion queries: writes no pixels (tests/api/occlusion.c)"),
    (r"^glCompressedTex", "no compressed format (GL_NUM_COMPRESSED_TEXTURE_FORMATS 0): every call is an error"),
]

ATTR = re.compile(r"^gl(Color|SecondaryColor|Normal|TexCoord|MultiTexCoord|FogCoord|Index|EdgeFlag|RasterPos|WindowPos)"
                  r"([1-4]?)(b|s|i|f|d|ub|us|ui)?(v?)$")

C_TYPE = {"b": "GLbyte", "s": "GLshort", "i": "GLint", "f": "GLfloat", "d": "GLdouble",
          "ub": "GLubyte", "us": "GLushort", "ui": "GLuint"}
# 2.7 / table 2.9: the largest value of each integer type, to which 1.0 converts.
TYPE_MAX = {"b": 127, "s": 32767, "i": 2147483647, "ub": 255, "us": 65535, "ui": 4294967295}

# The two value sets of each family (the same first values in every variant of a family):
# colors and normals in [-1, 1], converted to integer types as normalized values;
# texture coordinates and positions integer-valued so that every type holds them exactly.
VALUES = {
    "Color": ([0.2, 0.6, 1.0, 1.0], [1.0, 0.4, 0.0, 0.6]),
    "SecondaryColor": ([0.0, 0.8, 0.2], [0.6, 0.0, 0.9]),
    "Normal": ([0.0, 0.0, 1.0], [0.6, 0.0, 0.8]),
    "TexCoord": ([0, 0, 0, 1], [1, 1, 0, 1]),
    "MultiTexCoord": ([0, 1, 0, 1], [1, 0, 0, 1]),
    "FogCoord": ([0.25], [1.5]),
    "Index": ([3], [7]),
    "EdgeFlag": ([1], [0]),
    "RasterPos": ([4, 6, 0, 1], [12, 3, 0, 1]),
    "WindowPos": ([4, 6, 0], [12, 3, 0]),
}
# What each family's cases need of the scene (flags of tests/state/state_diff.c).
FAMILY_FLAGS = {
    "Color": "O_COLOR",
    "SecondaryColor": "O_SECONDARY | U_COLOR_SUM",
    "Normal": "O_NORMAL | U_LIT",
    "TexCoord": "O_TEXCOORD | U_TEX",
    "MultiTexCoord": "O_MTC | U_TEX1",
    "FogCoord": "O_FOGCOORD | U_FOG_COORD",
    "Index": "PROBE",
    "EdgeFlag": "O_EDGE | U_POLY_LINE",
    # The raster color is the current color at glRasterPos: the geometry leaves it alone.
    "RasterPos": "S_PIXELS | U_WIN_ORTHO | O_COLOR",
    "WindowPos": "S_PIXELS | O_COLOR",
}
FAMILY_PROBE = {"Index": "probe_current_index"}


def classify(name):
    for pat, why in OTHER:
        if re.search(pat, name):
            return "other", why
    if ATTR.match(name):
        return "attribute", "current attribute or raster position (generated case)"
    return "setter", "hand-written case in tests/state/state_diff.c"


def c_value(family, typ, x):
    if family == "EdgeFlag":
        return "GL_TRUE" if x else "GL_FALSE"
    if typ in ("f", "d") or typ is None:
        return repr(float(x)) + ("f" if typ == "f" else "")
    if family in ("Color", "SecondaryColor", "Normal"):
        v = round(x * TYPE_MAX[typ])
    else:
        v = int(x)
    return f"{v}u" if typ == "ui" else str(v)


def attr_case(name, params):
    m = ATTR.match(name)
    family, count, typ, vec = m.group(1), m.group(2), m.group(3), m.group(4) == "v"
    if family == "EdgeFlag":
        n, ctype = 1, "GLboolean"
    else:
        n = int(count) if count else 1
        ctype = C_TYPE[typ]
    sets = [[c_value(family, typ, x) for x in vs[:n]] for vs in VALUES[family]]
    prefix = "GL_TEXTURE1, " if family == "MultiTexCoord" else ""
    table = ", ".join("{" + ", ".join(s) + "}" for s in sets)
    if vec:
        call = f"{name}({prefix}d[v])"
    else:
        call = f"{name}({prefix}" + ", ".join(f"d[v][{k}]" for k in range(n)) + ")"
    # The signature the table gives must be the one called.
    nparams = len([p for p in params.split(",") if p.strip()])
    expect = (1 if vec else n) + (1 if prefix else 0)
    if nparams != expect:
        sys.exit(f"{name}: {nparams} parameters in the table, the generator calls it with {expect}")
    fn = f"static void gen_{name}(int v) {{\n    static const {ctype} d[2][{n}] = {{{table}}};\n    {call};\n}}\n"
    probe = FAMILY_PROBE.get(family, "NULL")
    entry = f'    {{"{name}", "{family.lower()} value", {FAMILY_FLAGS[family]}, gen_{name}, {probe}}},\n'
    return fn, entry


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--functions", default=DEFAULT_FUNCTIONS)
    ap.add_argument("--out", default=os.path.join(REPO, "tests", "state"),
                    help="output directory (tests/state.rs regenerates into a scratch one and compares)")
    args = ap.parse_args()
    rows, fns, entries = [], [], []
    with open(args.functions) as f:
        for line in f.read().splitlines()[1:]:
            name, version, _ret, params = (line.split("\t") + [""])[:4]
            if version not in VERSIONS:
                continue
            cls, why = classify(name)
            rows.append(f"{name}\t{version}\t{cls}\t{why}\n")
            if cls == "attribute":
                fn, entry = attr_case(name, params)
                fns.append(fn)
                entries.append(entry)
    out = args.out
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "setters.tsv"), "w") as f:
        f.write("# Generated by tools/gen_state_setters.py from shared/gl-1x-functions.tsv; do not edit.\n")
        f.write("name\tversion\tclass\treason\n")
        f.writelines(rows)
    with open(os.path.join(out, "attr_cases.h"), "w") as f:
        f.write("/* Generated by tools/gen_state_setters.py from shared/gl-1x-functions.tsv; do not edit.\n"
                " * One case per current-attribute / raster-position entry point of GL 1.0-1.5. */\n\n")
        f.writelines(fns)
        f.write("\nstatic const Case ATTR_CASES[] = {\n")
        f.writelines(entries)
        f.write("};\n")
    counts = {}
    for r in rows:
        counts[r.split("\t")[2]] = counts.get(r.split("\t")[2], 0) + 1
    print(", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))


if __name__ == "__main__":
    main()
