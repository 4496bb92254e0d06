#!/usr/bin/env python3
"""Build the riscv-tests ISA tests (p environment, RV32) and run them on mclsim (a manual tool, not CI).

Usage: python3 tools/riscv_tests.py [RISCV_TESTS] [--suites rv32ui,rv32um,...] [--only NAME,...]
                                    [--cores N] [--keep DIR] [--timeout S]

  RISCV_TESTS   a checkout of riscv-software-src/riscv-tests with its env submodule
                (riscv-test-env) at env/; default: the RISCV_TESTS environment variable
  --suites      default rv32ui,rv32um,rv32ua,rv32uf,rv32uzfh,rv32uc,rv32mi
  --only        run only these tests (names as in the table, e.g. rv32mi-p-csr)
  --cores N     also run every test with --cores N (the other harts spin in
                RISCV_MULTICORE_DISABLE until hart 0 writes tohost)
  --keep DIR    where the preprocessed sources, objects and ELFs go (default target/riscv-tests)
  --timeout S   seconds per run (default 60)
Environment: MCLSIM (default target/release/mclsim, built with `cargo build --release --bin mclsim`
  when missing).

No riscv-tests code is part of this repository: the tests are read from the checkout. Per test:
 1. The test list of a suite is its Makefrag's `<suite>_sc_tests` (the single-core p tests).
 2. `cpp` (Debian's, as for GCC's `-x assembler-with-cpp`) with -I env/p -I isa/macros/scalar
    and the macros GCC would define for -march=rv32g[_zfh] -mabi=ilp32 (__riscv_xlen=32,
    __riscv_flen=32: mclsim has F but not D).
 3. What GNU as accepts and LLVM's assembler does not is rewritten: `.weak X` is dropped where
    the test also says `.global X` (GNU as lets the later binding win, LLVM refuses); `.float16 V`
    becomes `.half` (V rounded to binary16 to nearest even; a 0x... value is taken as the bit
    pattern, as the `_HEX` Zfh macros mean it), and the GNU raw float forms `0h:HEX`, `0f:HEX`,
    `0d:HEX` in `.float16`/`.float`/`.double` become the integer they spell.
 4. llc (rustup's llvm-tools have no llvm-mc; the source becomes LLVM IR module-level assembly,
    as in tests/common/mod.rs) -mtriple=riscv32 -mattr=+m,+a,+f,+zicsr,+zifencei (+zfh for
    rv32uzfh), no C: like upstream's -march=rv32g, the rv32uc and trap tests switch compressed
    encodings on with `.option rvc` where they want them; linked with rust-lld and env/p/link.ld.
 5. `mclsim run --json` (timing model) and `mclsim run --json --functional`: `pass`, or
    `FAIL n` with n the number of the failing test case (TESTNUM), or how else the run ended.
Tests that use D instructions do not assemble (build error in the table): mclsim has no D.
"""

import argparse
import json
import os
import re
import struct
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SUITES = ["rv32ui", "rv32um", "rv32ua", "rv32uf", "rv32uzfh", "rv32uc", "rv32mi"]


def llvm_tool(name):
    sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True, text=True,
                             check=True).stdout.strip()
    vv = subprocess.run(["rustc", "-vV"], capture_output=True, text=True, check=True).stdout
    host = next(l.split(": ", 1)[1] for l in vv.splitlines() if l.startswith("host: "))
    p = Path(sysroot) / "lib/rustlib" / host / "bin" / name
    if not p.exists():
        sys.exit(f"{p} not found: run `rustup component add llvm-tools`")
    return str(p)


def test_names(root, suite):
    """The single-core tests of a suite, from its Makefrag (else every .S file of the folder)."""
    frag = root / "isa" / suite / "Makefrag"
    if frag.exists():
        text = frag.read_text().replace("\\\n", " ")
        m = re.search(rf"^{suite}_sc_tests\s*=(.*)$", text, re.M)
        if m:
            return m.group(1).split()
    return sorted(p.stem for p in (root / "isa" / suite).glob("*.S"))


def raw_float(tok):
    """`0h:7e00`-style GNU raw float literals as an integer string, else None."""
    m = re.fullmatch(r"0[hfd]:([0-9a-fA-F]+)", tok)
    return f"0x{m.group(1)}" if m else None


def half_bits(tok):
    raw = raw_float(tok)
    if raw is not None:
        return raw
    if re.fullmatch(r"0x[0-9a-fA-F]{1,4}", tok):
        return tok  # a binary16 bit pattern (the _HEX forms of some Zfh tests)
    low = tok.lower()
    v = {"inf": float("inf"), "+inf": float("inf"), "-inf": float("-inf"),
         "nan": float("nan")}.get(low)
    if v is None:
        v = float(tok)
    if v != v:
        return "0x7e00"
    try:
        return "0x%04x" % struct.unpack("<H", struct.pack("<e", v))[0]
    except OverflowError:
        return "0xfc00" if v < 0 else "0x7c00"


def fix_floats(text):
    # GNU as lets `.global X` override an earlier `.weak X` (riscv_test.h declares the trap
    # handlers weak, tests define them global); LLVM refuses to change the binding.
    for name in set(re.findall(r"\.glob[a]?l\s+(\w+)", text)):
        text = re.sub(rf"\.weak\s+{name}\s*(;|$)", "", text, flags=re.M)

    def directive(m):
        kind, args = m.group(1), [t.strip() for t in m.group(2).split(",")]
        if kind == "float16":
            return ".half " + ", ".join(half_bits(t) for t in args)
        raws = [raw_float(t) for t in args]
        if any(r is None for r in raws):
            return m.group(0)
        return (".word " if kind == "float" else ".quad ") + ", ".join(raws)

    return re.sub(r"\.(float16|float|double)\b[ \t]+([^;\n]+)", directive, text)


def build(root, suite, name, out):
    src = root / "isa" / suite / f"{name}.S"
    if not src.exists():
        return None, f"no {src.relative_to(root)}"
    attrs = "+m,+a,+f,+zicsr,+zifencei" + (",+zfh" if "zfh" in suite else "")
    defs = ["-D__riscv_xlen=32", "-D__riscv_flen=32", "-D__riscv=1"]
    if "zfh" in suite:
        defs.append("-D__riscv_zfh=1000000")
    stem = out / f"{suite}-p-{name}"
    cpp = subprocess.run(["cpp", "-x", "assembler-with-cpp", "-P", *defs,
                          "-I", str(root / "env/p"), "-I", str(root / "isa/macros/scalar"),
                          str(src)], capture_output=True, text=True)
    if cpp.returncode != 0:
        return None, "cpp: " + cpp.stderr.strip().splitlines()[-1]
    s = stem.with_suffix(".s")
    s.write_text(fix_floats(cpp.stdout))
    # rustup's llvm-tools have no llvm-mc: the source goes to llc as module-level assembly.
    ll = stem.with_suffix(".ll")
    ll.write_text("".join('module asm "%s"\n' % l.replace("\\", "\\5C").replace('"', "\\22")
                          for l in s.read_text().splitlines()))
    obj = stem.with_suffix(".o")
    mc = subprocess.run([llvm_tool("llc"), "-mtriple=riscv32", f"-mattr={attrs}",
                         "-filetype=obj", "-o", str(obj), str(ll)], capture_output=True, text=True)
    if mc.returncode != 0:
        err = next((l for l in mc.stderr.splitlines() if "error" in l), mc.stderr.strip())
        return None, "llc: " + err.split("error: ", 1)[-1]
    elf = stem.with_suffix(".elf")
    ld = subprocess.run([llvm_tool("rust-lld"), "-flavor", "gnu", "-T",
                         str(root / "env/p/link.ld"), str(obj), "-o", str(elf)],
                        capture_output=True, text=True)
    if ld.returncode != 0:
        return None, "rust-lld: " + ld.stderr.strip().splitlines()[0]
    return elf, None


def run(mclsim, elf, extra, timeout):
    """`pass`, `FAIL n` (the test's failing case), or how else the run ended."""
    try:
        r = subprocess.run([mclsim, "run", "--json", *extra, str(elf)], capture_output=True,
                           text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout"
    try:
        out = json.loads(r.stdout)
    except ValueError:
        return f"exit {r.returncode}: " + (r.stderr.strip().splitlines() or [""])[-1][:50]
    if out.get("status") == "pass":
        return "pass"
    if out.get("status") == "fail":
        return f"FAIL {out['detail']['test']}"
    return f"{out.get('status')}: {out.get('message', '')}"[:60]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("root", nargs="?", default=os.environ.get("RISCV_TESTS"))
    ap.add_argument("--suites", default=",".join(SUITES))
    ap.add_argument("--only", default="")
    ap.add_argument("--cores", type=int, default=0)
    ap.add_argument("--keep", default=str(REPO / "target/riscv-tests"))
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    if not a.root:
        sys.exit("give the riscv-tests checkout as an argument or in RISCV_TESTS")
    root = Path(a.root).resolve()
    if not (root / "env/p/riscv_test.h").exists():
        sys.exit(f"{root}/env/p/riscv_test.h not found (is the env submodule checked out?)")
    mclsim = os.environ.get("MCLSIM", str(REPO / "target/release/mclsim"))
    if not Path(mclsim).exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "mclsim"], cwd=REPO, check=True)
    out = Path(a.keep)
    out.mkdir(parents=True, exist_ok=True)
    only = set(filter(None, a.only.split(",")))
    cols = ["functional", "timing"] + ([f"--cores {a.cores}"] if a.cores else [])
    print(f"{'test':28} " + " ".join(f"{c:26}" for c in cols))
    counts = {c: 0 for c in cols}
    total = 0
    for suite in a.suites.split(","):
        for name in test_names(root, suite):
            label = f"{suite}-p-{name}"
            if only and label not in only:
                continue
            total += 1
            elf, err = build(root, suite, name, out)
            if elf is None:
                print(f"{label:28} build error: {err}")
                continue
            res = [run(mclsim, elf, ["--functional"], a.timeout), run(mclsim, elf, [], a.timeout)]
            if a.cores:
                res.append(run(mclsim, elf, ["--cores", str(a.cores)], a.timeout))
            for c, r in zip(cols, res):
                counts[c] += r == "pass"
            print(f"{label:28} " + " ".join(f"{r:26}" for r in res), flush=True)
    print(f"{total} tests; passed: " + ", ".join(f"{c} {n}" for c, n in counts.items()))


if __name__ == "__main__":
    main()
