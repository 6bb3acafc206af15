#!/usr/bin/env python3
"""Every piglit test of the GL 1.x set that passes on Mesa and not on softgl, with its reason.

usage: differences.py [--markdown] [RESULTS]   RESULTS: a results dir or a .tsv (default
                                               tests/piglit/expected.tsv)

Reads Mesa's results (tests/piglit/mesa.tsv) and the reasons (tests/piglit/reasons.tsv:
a regular expression matched against the whole test name, a tab, the reason). Prints each
such test with the first reason whose pattern matches; --markdown prints the table that
docs/COVERAGE.md carries. Exits 1 when a test has no reason, so the list stays complete.
"""
import bz2
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def read_tsv(path):
    out = {}
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            k, v = line.rstrip("\n").split("\t", 1)
            out[k] = v
    return out


def load(path):
    if os.path.isdir(path):
        with bz2.open(os.path.join(path, "results.json.bz2"), "rt") as fh:
            return {k: t["result"] for k, t in json.load(fh)["tests"].items()}
    return read_tsv(path)


def main(argv):
    md = "--markdown" in argv
    args = [a for a in argv if a != "--markdown"]
    softgl = load(args[0] if args else os.path.join(HERE, "expected.tsv"))
    mesa = read_tsv(os.path.join(HERE, "mesa.tsv"))
    reasons = [(re.compile(p + r"\Z"), r) for p, r in read_tsv(os.path.join(HERE, "reasons.tsv")).items()]
    rows, missing = [], []
    for name in sorted(mesa):
        if mesa[name] not in ("pass", "warn") or softgl.get(name) in ("pass", "warn"):
            continue
        reason = next((r for p, r in reasons if p.match(name)), None)
        if reason is None:
            missing.append(name)
        rows.append((name, softgl.get(name, "not run"), reason or "NO REASON RECORDED"))
    if md:
        groups = {}
        for name, res, reason in rows:
            groups.setdefault(reason, []).append((name, res))
        print("| tests (softgl's result) | reason |")
        print("|---|---|")
        for reason, tests in sorted(groups.items(), key=lambda kv: -len(kv[1])):
            if len(tests) > 6:
                names = "%d tests, e.g. %s" % (len(tests), ", ".join("`%s` (%s)" % t for t in tests[:3]))
            else:
                names = ", ".join("`%s` (%s)" % t for t in tests)
            print("| %s | %s |" % (names, reason))
    else:
        for name, res, reason in rows:
            print("%s\t%s\t%s" % (name, res, reason))
    print("%d tests pass on Mesa and not on softgl; %d without a recorded reason" % (len(rows), len(missing)),
          file=sys.stderr)
    for name in missing:
        print("  no reason: %s" % name, file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
