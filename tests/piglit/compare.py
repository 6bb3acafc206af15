#!/usr/bin/env python3
"""Compare a piglit run with tests/piglit/expected.tsv (see run.sh).

usage: compare.py EXPECTED.tsv RESULTS_DIR [--partial]   check; exit 1 on a regression
       compare.py --write EXPECTED.tsv RESULTS_DIR        record this run

A regression is a test recorded as pass (or warn) that now has another status, or a crash
that is not recorded. Tests that newly pass are listed so the file can be updated. With
--partial (a subset was run) tests absent from the run are not regressions.
Only the Python standard library is used.
"""
import bz2
import collections
import json
import os
import sys


def load_full(results_dir):
    with bz2.open(os.path.join(results_dir, "results.json.bz2"), "rt") as fh:
        return json.load(fh)["tests"]


def load(results_dir):
    return {name: t["result"] for name, t in load_full(results_dir).items()}


def show_details(results_dir, names, limit=6):
    """Print what the first regressed tests ran and printed, so a failure seen only on
    another machine (CI) can be read from its log."""
    tests = load_full(results_dir)
    for name in names[:limit]:
        t = tests.get(name) or {}
        print("--- %s: %s (exit %s)" % (name, t.get("result"), t.get("returncode")))
        print("    command: %s" % t.get("command"))
        for key in ("out", "err"):
            text = (t.get(key) or "").strip()
            if text:
                lines = text.splitlines()
                for line in lines[:12]:
                    print("    %s| %s" % (key, line[:300]))
                if len(lines) > 12:
                    print("    %s| ... (%d more lines)" % (key, len(lines) - 12))


def main(argv):
    if len(argv) == 3 and argv[0] == "--write":
        got = load(argv[2])
        with open(argv[1], "w") as fh:
            fh.write("# piglit GL 1.x set on softgl (tests/piglit/run.sh --update); test<TAB>result\n")
            for name in sorted(got):
                fh.write("%s\t%s\n" % (name, got[name]))
        print("wrote %s: %s" % (argv[1], dict(collections.Counter(got.values()))))
        return 0
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--partial"):
        print(__doc__, file=sys.stderr)
        return 2
    partial = len(argv) == 3
    expected = {}
    with open(argv[0]) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            name, result = line.rstrip("\n").split("\t")
            expected[name] = result
    got = load(argv[1])
    good = {"pass", "warn"}
    regressions, fixed, changed = [], [], []
    for name, want in sorted(expected.items()):
        have = got.get(name)
        if have is None:
            if not partial:
                regressions.append((name, want, "missing"))
            continue
        if want == "pass" and have != "pass" or want == "warn" and have not in good:
            regressions.append((name, want, have))
        elif have == "crash" and want != "crash":
            regressions.append((name, want, have))
        elif have in good and want not in good or have == "pass" and want == "warn":
            fixed.append((name, want, have))
        elif have != want:
            changed.append((name, want, have))
    for name in sorted(set(got) - set(expected)):
        changed.append((name, "(not recorded)", got[name]))
    counts = collections.Counter(got.values())
    print("piglit: %d tests: %s" % (len(got), ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    exp_counts = collections.Counter(v for k, v in expected.items() if k in got)
    print("expected:  %s" % ", ".join("%s %d" % kv for kv in sorted(exp_counts.items())))
    for title, rows in (("newly passing (update expected.tsv)", fixed),
                        ("other changes (not failures)", changed),
                        ("REGRESSIONS", regressions)):
        if rows:
            print("%s: %d" % (title, len(rows)))
            for name, want, have in rows:
                print("  %s: %s -> %s" % (name, want, have))
    if regressions:
        print("first regressions in detail:")
        show_details(argv[1], [name for name, _, have in regressions if have != "missing"])
        print("piglit: %d REGRESSIONS of %d tests (%s)" % (len(regressions), len(got), ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
    return 1 if regressions else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
