#!/usr/bin/env python3
"""Run the RISC-V architectural tests (riscv-arch-test) on mclsim and compare the signatures.

A manual tool, not CI: the test sources are public code that is read and run but never committed,
so they live outside the repository (default /tmp/arch, laid out as the riscv-arch-test repo:
riscv-test-suite/env/{arch_test.h,test_macros.h,encoding.h} and
riscv-test-suite/rv32i_m/SUITE/{src/*.S,references/*.reference_output}).

Usage: python3 tools/arch_test.py [--root DIR] [--suites I,M,C,F,A,Zifencei,privilege]
                                  [--only SUBSTRING] [--timing] [--keep]

For each test it
 1. reads the `def NAME=VALUE` items of the test's RVTEST_CASE strings (as RISCOF does) and the
    ISA of RVTEST_ISA (which sets the LLVM -mattr list: +c only for tests of C, and so on);
 2. preprocesses with Debian's `cpp -x assembler-with-cpp` (-DXLEN=32 -DFLEN=32, this directory's
    arch_test/model_test.h first on the include path), assembles with rustup's llvm-tools `llc`
    (the source wrapped in LLVM IR `module asm` lines, as tests/common/mod.rs does: this LLVM has no
    llvm-mc) and links with `rust-lld -flavor gnu -T tools/arch_test/link.ld`;
 3. runs `mclsim run --functional --signature` (`--timing`: with the timing model);
 4. runs the same ELF on QEMU (`qemu-system-riscv32 -machine virt -cpu rv32,d=false,h=false,
    s=false,u=false`, an M-mode-only RV32IMAFC like the modelled core; QEMU_CPU overrides) with its
    gdb stub, stops it with a breakpoint at the model header's `rvmodel_halt` label and reads
    begin_signature..end_signature through the stub (a minimal gdb remote protocol client below;
    no gdb needed);
 5. compares mclsim's signature with QEMU's (the pass criterion: it needs no reference made from
    the same version of the test and headers) and with the stored reference signature, when the
    test has one: `same`, `prefix` (the reference holds our words and more: it was made from a
    version of the test with a longer signature area) or `differs`.

It prints one line per test and a table per suite; build products go to target/arch-test/
(the ELFs and signatures; the intermediate files too with --keep). Exit status 0 when every
test passed.
"""

import argparse
import os
import pathlib
import re
import socket
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
HERE = ROOT / "tools" / "arch_test"
OUT = ROOT / "target" / "arch-test"
SUITES = ["I", "M", "C", "F", "A", "Zifencei", "privilege"]


def llvm_bin(tool):
    sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True, text=True).stdout.strip()
    vv = subprocess.run(["rustc", "-vV"], capture_output=True, text=True).stdout
    host = next(l.split(": ")[1] for l in vv.splitlines() if l.startswith("host: "))
    p = pathlib.Path(sysroot) / "lib" / "rustlib" / host / "bin" / tool
    if not p.exists():
        sys.exit(f"arch_test.py: {p} not found: run `rustup component add llvm-tools`")
    return str(p)


def defines(src):
    """The -D options of the test's RVTEST_CASE strings: every `def NAME=VALUE`."""
    out = []
    for case in re.findall(r'RVTEST_CASE\([^"]*"([^"]*)"', src):
        for name, val in re.findall(r"def\s+(\w+)\s*=\s*(\w+)", case):
            out.append(f"-D{name}={val}")
    return sorted(set(out))


def attrs(src):
    """LLVM -mattr from RVTEST_ISA("RV32IMC_Zifencei"...): the named extensions, plus Zicsr."""
    m = re.search(r'RVTEST_ISA\("RV32([A-Za-z_0-9]*)', src)
    isa = (m.group(1) if m else "I").lower()
    base, *zs = isa.split("_")
    out = ["+zicsr"]
    for ext, attr in (("m", "+m"), ("a", "+a"), ("f", "+f"), ("c", "+c")):
        if ext in base[1:]:
            out.append(attr)
    for z in zs:
        if z in ("zifencei", "zicsr"):
            out.append("+" + z)
    return ",".join(sorted(set(out)))


def build(test, src_path, work):
    """Preprocess, assemble and link one test; (elf, error text)."""
    src = src_path.read_text()
    env_dir = src_path.parents[3] / "env"
    pre = work / f"{test}.s"
    r = subprocess.run(["cpp", "-x", "assembler-with-cpp", "-P", "-nostdinc", f"-I{HERE}", f"-I{env_dir}",
                        "-DXLEN=32", "-DFLEN=32", "-D__riscv_xlen=32", *defines(src), str(src_path), "-o", str(pre)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return None, "cpp: " + r.stderr.strip().splitlines()[-1]
    ll = work / f"{test}.ll"
    with open(ll, "w") as f:
        for line in pre.read_text().splitlines():
            esc = line.replace("\\", "\\5C").replace('"', "\\22")
            f.write(f'module asm "{esc}"\n')
    obj = work / f"{test}.o"
    r = subprocess.run([llvm_bin("llc"), "-mtriple=riscv32", f"-mattr={attrs(src)}", "-filetype=obj",
                        "-o", str(obj), str(ll)], capture_output=True, text=True)
    if r.returncode != 0:
        errs = [l for l in r.stderr.splitlines() if "error" in l]
        return None, "llc: " + (errs[0] if errs else r.stderr.strip()[:300])
    elf = work / f"{test}.elf"
    r = subprocess.run([llvm_bin("rust-lld"), "-flavor", "gnu", "-T", str(HERE / "link.ld"), str(obj),
                        "-o", str(elf)], capture_output=True, text=True)
    if r.returncode != 0:
        return None, "ld: " + r.stderr.strip()[:300]
    return elf, None


def symbols(elf):
    out = subprocess.run([llvm_bin("llvm-nm"), str(elf)], capture_output=True, text=True).stdout
    syms = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3:
            syms[parts[2]] = int(parts[0], 16)
    return syms


def run_mclsim(elf, sig, timing):
    exe = ROOT / "target" / "release" / "mclsim"
    cmd = [str(exe), "run", str(elf), "--signature", str(sig), "--max-cycles", "50000000"]
    if not timing:
        cmd.append("--functional")
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    lines = [l for l in (r.stdout + r.stderr).splitlines() if l and not l.startswith("host:")]
    return r.returncode, (lines[-1] if lines else "")


class Gdb:
    """The few gdb remote serial protocol packets needed: breakpoint, continue, read memory, kill."""

    def __init__(self, port):
        for _ in range(100):
            try:
                self.s = socket.create_connection(("127.0.0.1", port), timeout=60)
                break
            except OSError:
                time.sleep(0.05)
        else:
            raise RuntimeError("cannot connect to QEMU's gdb stub")
        self.buf = b""

    def send(self, payload):
        sum_ = sum(payload.encode()) & 0xFF
        self.s.sendall(f"${payload}#{sum_:02x}".encode())

    def reply(self):
        while True:
            start = self.buf.find(b"$")
            end = self.buf.find(b"#", start + 1) if start >= 0 else -1
            if start >= 0 and end >= 0 and len(self.buf) >= end + 3:
                data = self.buf[start + 1:end].decode()
                self.buf = self.buf[end + 3:]
                self.s.sendall(b"+")
                return data
            chunk = self.s.recv(65536)
            if not chunk:
                raise RuntimeError("QEMU's gdb stub closed the connection")
            self.buf += chunk

    def cmd(self, payload):
        self.send(payload)
        return self.reply()

    def read(self, addr, length):
        data = b""
        while len(data) < length:
            n = min(1024, length - len(data))
            hexs = self.cmd(f"m{addr + len(data):x},{n:x}")
            if hexs.startswith("E"):
                raise RuntimeError(f"QEMU cannot read 0x{addr + len(data):x}")
            data += bytes.fromhex(hexs)
        return data


def run_qemu(elf, port):
    """QEMU's signature of `elf` as text in the reference format, or None with a reason."""
    syms = symbols(elf)
    begin, end, halt = syms.get("begin_signature"), syms.get("end_signature"), syms.get("rvmodel_halt")
    if None in (begin, end, halt):
        return None, "no begin_signature/end_signature/rvmodel_halt symbols"
    qemu = subprocess.Popen([os.environ.get("QEMU", "qemu-system-riscv32"), "-machine", "virt", "-cpu",
                             os.environ.get("QEMU_CPU", "rv32,d=false,h=false,s=false,u=false"), "-nographic", "-bios", "none",
                             "-kernel", str(elf), "-S", "-gdb", f"tcp:127.0.0.1:{port}"],
                            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        g = Gdb(port)
        g.cmd(f"Z0,{halt:x},4")
        g.send("c")
        g.s.settimeout(30)
        try:
            stop = g.reply()
        except socket.timeout:
            return None, "QEMU did not reach rvmodel_halt in 30 s"
        if not stop.startswith(("S05", "T05")):
            return None, f"QEMU stopped with {stop!r}"
        data = g.read(begin, end - begin)
        g.send("k")
        return "".join(f"{int.from_bytes(data[k:k + 4], 'little'):08x}\n" for k in range(0, len(data), 4)), None
    finally:
        qemu.kill()
        qemu.wait()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=os.environ.get("ARCH_TEST_ROOT", "/tmp/arch"))
    ap.add_argument("--suites", default=",".join(SUITES))
    ap.add_argument("--only", default="")
    ap.add_argument("--timing", action="store_true", help="run mclsim with the timing model")
    ap.add_argument("--keep", action="store_true", help="keep the build products")
    a = ap.parse_args()
    if subprocess.run(["cargo", "build", "--release", "-q"], cwd=ROOT).returncode != 0:
        sys.exit("arch_test.py: cargo build --release failed")
    suite_root = pathlib.Path(a.root) / "riscv-test-suite" / "rv32i_m"
    table = []
    port = 21000 + os.getpid() % 2000
    for suite in a.suites.split(","):
        srcs = sorted((suite_root / suite / "src").glob("*.S"))
        srcs = [s for s in srcs if a.only in s.name]
        if not srcs:
            continue
        work = OUT / suite
        work.mkdir(parents=True, exist_ok=True)
        passed = failed = 0
        refs = {"same": 0, "prefix": 0, "differs": 0, "none": 0}
        for src in srcs:
            test = src.stem
            ref_path = suite_root / suite / "references" / f"{test}.reference_output"
            ref = ref_path.read_text() if ref_path.exists() else None
            elf, err = build(test, src, work)
            if elf is None:
                print(f"{suite:>9} {test:<28} FAIL build: {err}")
                failed += 1
                continue
            sig = work / f"{test}.signature"
            code, ending = run_mclsim(elf, sig, a.timing)
            got = sig.read_text() if sig.exists() else ""
            verdicts, ok = [], code == 0
            if ref is not None:
                state = compare_ref(got, ref)
                verdicts.append(f"ref {state}")
                refs[state.split()[0]] += 1
            else:
                refs["none"] += 1
            port += 1
            qsig, why = run_qemu(elf, port)
            if qsig is None:
                verdicts.append(f"qemu: {why}")
                ok = False
            else:
                same = got.split() == qsig.split()
                verdicts.append("qemu " + ("same" if same else first_diff(got, qsig)))
                ok = ok and same
            words = got.count("\n")
            print(f"{suite:>9} {test:<28} {'pass' if ok else 'FAIL'} {words:5} words, mclsim: {ending}; "
                  + "; ".join(verdicts))
            passed += ok
            failed += not ok
        table.append((suite, passed + failed, passed, failed, refs))
    print()
    print("pass: mclsim's signature equals QEMU's; ref: against the stored reference signature")
    print(f"{'suite':<10} {'tests':>5} {'pass':>5} {'fail':>5}  {'ref same':>8} {'prefix':>6} {'differs':>7} {'no ref':>6}")
    for suite, n, p, f, r in table:
        print(f"{suite:<10} {n:>5} {p:>5} {f:>5}  {r['same']:>8} {r['prefix']:>6} {r['differs']:>7} {r['none']:>6}")
    if not a.keep:
        for p in OUT.glob("*/*"):
            if p.suffix in (".s", ".ll", ".o"):
                p.unlink()
    sys.exit(0 if all(row[3] == 0 for row in table) else 1)


def compare_ref(got, ref):
    """`same`; `prefix` when the reference holds our words and more (a reference made from another
    version of the test, with a longer signature area); else `differs ...`."""
    g, r = got.split(), ref.split()
    if g == r:
        return "same"
    # Our last line or three may be the zero padding to 16 bytes that ends the region.
    for pad in range(4):
        core = g[:len(g) - pad]
        if all(w == "00000000" for w in g[len(core):]) and len(r) > len(core) and r[:len(core)] == core:
            return f"prefix (same {len(core)} words; the reference has {len(r) - len(core)} more)"
    return first_diff(got, ref)


def first_diff(got, want):
    g, w = got.splitlines(), want.splitlines()
    for k, (x, y) in enumerate(zip(g, w)):
        if x != y:
            return f"differs at word {k} (offset 0x{4 * k:x}): {x} vs {y}"
    return f"differs in length: {len(g)} vs {len(w)} words"


if __name__ == "__main__":
    main()
