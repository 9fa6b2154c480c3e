#!/usr/bin/env python3
"""Mutation testing of granflux: each mutant of mutants.txt (a small plausible bug, as exact
replacements) is applied alone to a copy of the committed tree, rebuilt, and the quick tests run; a
mutant is killed when the build or a test fails. Prints the kill rate per layer. Slow (a rebuild and
the quick label per mutant): a tool for contributors, not part of the test command.

    /usr/bin/python3 tests/mutation/run.py [--check] [--only N,M,...] [--label quick] [--jobs 2] [--keep DIR]

--check only verifies that every mutant still applies (each OLD text occurs once), in seconds.
"""
import argparse
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def parse(path):
    mutants, cur = [], None
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if line.startswith("#") or not line.strip():
            continue
        if line.startswith("@ "):
            layer, file, what = (x.strip() for x in line[2:].split("|", 2))
            cur = {"layer": layer, "file": file, "what": what, "pairs": [], "line": n}
            mutants.append(cur)
        elif line.startswith("- ") and cur is not None:
            cur["pairs"].append([line[2:], None])
        elif line.startswith("+ ") and cur is not None and cur["pairs"] and cur["pairs"][-1][1] is None:
            cur["pairs"][-1][1] = line[2:]
        else:
            sys.exit(f"{path}:{n}: expected '@ LAYER | FILE | WHAT', '- OLD' or '+ NEW'")
    for m in mutants:
        if not m["pairs"] or any(new is None for _, new in m["pairs"]):
            sys.exit(f"{path}:{m['line']}: a mutant needs '- OLD' / '+ NEW' pairs")
    return mutants


def mutated(tree, m):
    """The mutant's file text, or an error saying why it does not apply."""
    text = (tree / m["file"]).read_text()
    for old, new in m["pairs"]:
        count = text.count(old)
        if count != 1:
            return None, f"'{old}' occurs {count} times in {m['file']}"
        text = text.replace(old, new)
    return text, ""


def run(cmd, cwd, timeout, log=None):
    try:
        r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout"
    if log is not None:
        log.extend(line for line in r.stdout.splitlines() if "***" in line or "(Failed)" in line)
    return r.returncode


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--only", default="")
    ap.add_argument("--label", default="quick")
    ap.add_argument("--jobs", default="2")
    ap.add_argument("--keep", default="", help="build in this directory (kept for the next run)")
    a = ap.parse_args()
    mutants = parse(HERE / "mutants.txt")
    if a.check:
        bad = [(i, why) for i, m in enumerate(mutants) if mutated(ROOT, m)[0] is None for why in [mutated(ROOT, m)[1]]]
        for i, why in bad:
            print(f"mutant {i} ({mutants[i]['what']}): {why}")
        print(f"{len(mutants) - len(bad)} of {len(mutants)} mutants apply")
        return 1 if bad else 0
    chosen = [int(x) for x in a.only.split(",") if x] or range(len(mutants))
    work = pathlib.Path(a.keep) if a.keep else pathlib.Path(tempfile.mkdtemp(prefix="granflux_mutation_"))
    work.mkdir(parents=True, exist_ok=True)
    # The committed tree, so that local edits do not count.
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", "HEAD"], capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(work)], input=archive, check=True)
    print(f"tree: {work}", flush=True)
    if run(["cmake", "--preset", "release"], work, 600) != 0 or run(["cmake", "--build", "--preset", "release"], work, 3600) != 0:
        sys.exit("the unmutated tree does not build")
    failed = []
    if run(["ctest", "--preset", "release", "-L", a.label, "-j", a.jobs], work, 3600, failed) != 0:
        sys.exit(f"the unmutated tree fails its {a.label} tests: " + "; ".join(failed))
    results = []
    for i in chosen:
        m = mutants[i]
        target = work / m["file"]
        original = target.read_text()
        text, why = mutated(work, m)
        if text is None:
            sys.exit(f"mutant {i}: {why}")
        start = time.time()
        target.write_text(text)
        try:
            rc = run(["cmake", "--build", "--preset", "release"], work, 3600)
            how = "build" if rc != 0 else None
            if how is None:
                failed = []
                # mutants_apply fails on every mutant by design (its OLD text is gone): not a kill.
                rc = run(["ctest", "--preset", "release", "-L", a.label, "-E", "^mutants_apply$", "-j", a.jobs,
                          "--stop-on-failure"], work, 3600, failed)
                how = None if rc == 0 else ("timeout" if rc == "timeout" else "test: " + (failed[0].split()[3]
                                                                                          if failed else "?"))
        finally:
            target.write_text(original)
        results.append((m, how))
        print(f"[{i:2d}] {m['layer']:<10} {'killed (' + how + ')' if how else 'SURVIVED':<40} {m['what']} "
              f"({time.time() - start:.0f} s)", flush=True)
    run(["cmake", "--build", "--preset", "release"], work, 3600)  # back to the unmutated binaries
    print(f"\n{'layer':<10} {'mutants':>7} {'killed':>7} {'rate':>6}")
    layers = sorted({m["layer"] for m, _ in results})
    for layer in layers:
        rows = [h for m, h in results if m["layer"] == layer]
        killed = sum(h is not None for h in rows)
        print(f"{layer:<10} {len(rows):>7} {killed:>7} {100 * killed / len(rows):>5.0f}%")
    survivors = [m for m, h in results if h is None]
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
