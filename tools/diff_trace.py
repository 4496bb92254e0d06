#!/usr/bin/env python3
"""Differential test of the timing model's two paths (a manual tool, not CI): the fast timed loop
of a plain `mclsim run` against the general step a timing trace takes (`--trace-timing`).

Usage: python3 tools/diff_trace.py [--count N] [--seed S] [--cores C] [--len L] [--kinds K,...]

Programs come from tools/diff_qemu_gen.py (the same random RV32IMAFC/Zfh/C blocks as
tools/diff_qemu.py; every core runs the program on the same data, so the cores race on the
buffer, the console and the FPU instances, and ties decide). Each is assembled with rustup's LLVM
tools, run with `mclsim run --json --cores C` with and without `--trace-timing`, and the two JSON
results (every core's counters, the regions, the console, the exit; not the host time) must be
equal. Differences are printed; the exit status is 1 if there is any.
Environment: MCLSIM (default target/release/mclsim).
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import diff_qemu as dq  # noqa: E402
from diff_qemu_gen import Gen, render  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
MCLSIM = os.environ.get("MCLSIM", str(ROOT / "target/release/mclsim"))


def run(elf, cores, trace):
    args = [MCLSIM, "run", str(elf), "--cores", str(cores), "--json", "--max-cycles", "2000000"]
    if trace:
        args.append("--trace-timing")
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    try:
        j = json.loads(r.stdout)
    except json.JSONDecodeError:
        return {"error": r.stdout[-300:] + r.stderr[-300:]}
    j.pop("host_seconds", None)
    return j


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cores", type=int, default=9)
    ap.add_argument("--len", type=int, default=120)
    ap.add_argument("--kinds", default="mixed,float,atomic,loop,compressed,int,half")
    a = ap.parse_args()
    dq.LLC, dq.LLD = dq.llvm_bin("llc"), dq.llvm_bin("rust-lld")
    ran = bad = 0
    with tempfile.TemporaryDirectory() as td:
        td = pathlib.Path(td)
        for i in range(a.count):
            for kind in a.kinds.split(","):
                seed = a.seed * 1000003 + i
                try:
                    elf = dq.build(render(Gen(seed, kind, a.len).program()), td)["mclsim"]
                except RuntimeError as e:
                    print(f"{kind}-{seed}: build error: {e}", file=sys.stderr)
                    continue
                plain, traced = run(elf, a.cores, False), run(elf, a.cores, True)
                ran += 1
                if plain != traced:
                    bad += 1
                    keys = sorted(k for k in set(plain) | set(traced) if plain.get(k) != traced.get(k))
                    print(f"{kind}-{seed}: DIFFERENT {', '.join(keys)}")
    print(f"{ran} programs on {a.cores} cores, {bad} different")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
