#!/usr/bin/env python3
"""Differential testing of mclsim's functional ISA model against QEMU (a manual tool, not CI).
The program generator is tools/diff_qemu_gen.py.

Usage: python3 tools/diff_qemu.py [--count N] [--seed S] [--kinds int,float,half,compressed,...]
                                  [--jobs J] [--len L] [--max-shrinks M] [--no-shrink]
                                  [--only-seed SEED --kind KIND] [--replay FILE.s]

  --count N        programs per kind (default 200); program i of kind K uses seed S*1000003+i
                   (deterministic: the same seed, kind and length give the same program)
  --kinds          comma-separated subset of: int (RV32IM, no compressed encodings), float (F
                   arithmetic, conversions, compares, fcsr/frm/fflags accesses, static and dynamic
                   rounding modes), compressed (explicit C forms plus .option rvc), atomic (A:
                   AMOs, LR/SC, with loads and stores), mixed (everything), illegal (float
                   code ending in an instruction with an invalid rounding mode,
                   static or through frm, which must trap on both: mcause and mepc compared),
                   loop (mixed, the body repeated 2..4 times by a backward branch), half (Zfh:
                   every .h instruction, flh/fsh, fcvt between h, s and w/wu, fmv.x.h/fmv.h.x,
                   mixed with F; edge halves, binary32 and integer values at binary16's edges,
                   registers not properly NaN-boxed as half operands), hillegal (half code ending
                   in a .h instruction, fcvt.h.s or fcvt.s.h with an invalid rounding mode);
                   default: all
  --jobs J         parallel programs (default: number of CPUs)
  --len L          random body units per program (default 120)
  --max-shrinks M  shrink at most M mismatching programs (default 40; later ones are saved as
                   generated)
  --replay FILE.s  assemble an already generated or shrunk program and compare once
Environment: QEMU (default qemu-system-riscv32), QEMU_CPU (default rv32,d=false,Zfh=true: QEMU 7.2
  spells the property `Zfh`), MCLSIM (default target/release/mclsim, built by
  `cargo build --release --bin mclsim` when missing).

What it does, per program:
 1. Generates a straight-line block of random RV32I/M/A/F/Zfh/C instructions, Zicsr accesses to
    fcsr/fflags/frm, aligned loads/stores/AMOs into a 1 KiB data buffer (x8 and x2 point into it
    and are never written), and forward branches/jumps (beq.., jal, jalr, c.j, c.jal, c.beqz..).
    Registers start at random values with edge cases (0, -1, INT_MIN, INT_MAX, shift amounts;
    floats: +-0, +-inf, quiet and signalling NaNs, subnormals, min/max normal, 2^31, ...; in the
    half kinds mostly NaN-boxed halves: +-0, +-inf, 0x7e00/0x7d00 and other NaNs, 0x0001/0x03ff,
    0x0400, 0x7bff, values near overflow/underflow and rounding midpoints, and some registers
    improperly boxed, i.e. upper 16 bits not all ones, which half operations must read as the
    canonical NaN while the transfers fsh/fmv.x.h take the low 16 bits as they are).
    Avoided on purpose: cycle/time/instret CSRs, misaligned accesses, traps (but for the
    `illegal` and `hillegal` kinds' last instruction), invalid frm values (only controlled values reach frm;
    the bits above fcsr's 8 and frm's 3, which must be ignored, are written at random), SC.W
    without its LR.W, stores between LR.W and SC.W (either outcome is allowed).
 2. After most units, the unit's id, its destination register and fflags (read and cleared) are
    appended to a result log (x30 points at its end, x29 is its scratch), so that a wrong value
    or flag is seen even when a later instruction overwrites it.
    The end stores x1..x31, f0..f31 (fsw: all 32 bits, a half's box included) and fcsr after the buffer and
    prints the buffer and the dump as hex words on a console, then exits. The program text is the
    same object for both: only the link differs (--defsym CONSOLE/EXIT_ADDR/EXIT_VAL): mclsim's
    console register 0x102000F0 and `tohost`, or QEMU virt's ns16550 UART at 0x10000000 and the
    SiFive test device at 0x100000. Both install the same trap handler (saves the registers, prints
    mcause, mepc, mtval, then the same dump, and exits).
 3. Runs `mclsim run --functional` and `qemu-system-riscv32 -machine virt -cpu rv32,d=false,Zfh=true`
    (FLEN = 32: no D, so singles are not boxed; halves are boxed to 32 bits, and all 32 bits of
    every f register are compared, in the log and the final state) with timeouts, compares the
    dumps, and on a mismatch shrinks the program (delta debugging over the body's units, then
    zeroing initial values) while a mismatch on one of the originally differing slots persists
    (when the log differs: the same first differing unit). Results go to target/qemu-diff/:
    <kind>-<seed>.s (generated), <kind>-<seed>.min.s (shrunk, with both outputs in its header)
    and summary-<seed>-<kinds>.json.
Exit status: 0 when no mismatch, 1 when some, 2 on an error.
"""

import argparse
import concurrent.futures
import json
import os
import pathlib
import random
import re
import subprocess
import sys
import tempfile
import threading

# The program generator lives beside this file (tools/diff_qemu_gen.py).
from diff_qemu_gen import (
    BUF,
    Gen,
    LOG,
    NWORDS,
    render,
)

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "target" / "qemu-diff"
QEMU = os.environ.get("QEMU", "qemu-system-riscv32")
MCLSIM = pathlib.Path(os.environ.get("MCLSIM", str(ROOT / "target" / "release" / "mclsim")))
ATTRS = "+m,+a,+f,+c,+zfh,+zicsr,+zifencei"
# QEMU 7.2 spells the extension property "Zfh" (`zfh` is not found); mclsim always has Zfh
QEMU_CPU = os.environ.get("QEMU_CPU", "rv32,d=false,Zfh=true")



def llvm_bin(tool):
    sysroot = subprocess.run(["rustc", "--print", "sysroot"], capture_output=True, text=True, check=True).stdout.strip()
    vv = subprocess.run(["rustc", "-vV"], capture_output=True, text=True, check=True).stdout
    host = re.search(r"^host: (\S+)", vv, re.M).group(1)
    p = pathlib.Path(sysroot) / "lib/rustlib" / host / "bin" / tool
    if not p.exists():
        sys.exit(f"diff_qemu.py: {p} not found: run `rustup component add llvm-tools`")
    return str(p)


LLC = LLD = None

LINK_LD = """ENTRY(_start)
SECTIONS
{
  . = 0x80000000;
  .text.init : { *(.text.init) }
  .text : { *(.text .text.*) }
  . = 0x80040000;
  .plat : { *(.plat) }
  . = 0x80080000;
  .data : { *(.data .data.*) }
  . = 0x80090000;
  .tohost : { *(.tohost) }
}
"""

PLATFORMS = {
    "mclsim": ["--defsym=CONSOLE=0x102000F0", "--defsym=EXIT_ADDR=tohost", "--defsym=EXIT_VAL=1"],
    "qemu": ["--defsym=CONSOLE=0x10000000", "--defsym=EXIT_ADDR=0x100000", "--defsym=EXIT_VAL=0x5555"],
}

def parse_program(text):
    """Inverse of render (for --replay and for shrinking saved files)."""
    first = next(l for l in text.splitlines() if l.startswith("# diff_qemu program"))
    m = re.search(r"loops=(\d+)", first)
    p = {"rvc": "rvc=1" in first, "loops": int(m.group(1)) if m else 1, "init_x": {}, "init_f": {}, "frm": 0, "data": [],
         "body": []}
    lines = text.splitlines()
    i = lines.index("# body")
    j = lines.index("# end")
    pre = lines[:i]
    k = 0
    while k < len(pre):
        l = pre[k]
        m = re.match(r"li x1, (\d+)$", l)
        if m and k + 1 < len(pre) and pre[k + 1].startswith("fmv.w.x"):
            p["init_f"][int(pre[k + 1].split()[1][1:-1])] = int(m.group(1))
            k += 2
            continue
        m = re.match(r"li x(\d+), (-?\d+)$", l)
        if m and int(m.group(1)) not in (2, 8):
            p["init_x"][int(m.group(1))] = int(m.group(2))
        m = re.match(r"csrwi frm, (\d+)", l)
        if m:
            p["frm"] = int(m.group(1))
        k += 1
    cur = []
    for l in lines[i + 1:j]:
        if l.startswith(".option"):
            continue
        if l.endswith(":") and not l.startswith(" "):
            p["body"].append({"label": l[:-1]})
        elif l.endswith("   #u"):
            cur.append(l[2:-5])
            p["body"].append({"lines": cur})
            cur = []
        else:
            cur.append(l.strip())
    for l in lines[j:]:
        if l.startswith(".word"):
            p["data"] += [int(v, 16) for v in l[5:].split(",")]
    return p


# ---------------------------------------------------------------------------------------------
# Building and running

def build(text, tmp):
    """Assemble once, link for both platforms: {platform: elf path} or raises with the error."""
    ll = tmp / "p.ll"
    with open(ll, "w") as f:
        for line in text.splitlines():
            line = line.split("#")[0]
            esc = line.replace("\\", "\\5C").replace('"', "\\22")
            f.write(f'module asm "{esc}"\n')
    obj = tmp / "p.o"
    r = subprocess.run([LLC, "-mtriple=riscv32", f"-mattr={ATTRS}", "-filetype=obj", "-o", str(obj), str(ll)],
                       capture_output=True, text=True)
    if r.returncode:
        raise RuntimeError("llc: " + r.stderr[-2000:])
    ld = tmp / "link.ld"
    ld.write_text(LINK_LD)
    elfs = {}
    for plat, syms in PLATFORMS.items():
        elf = tmp / f"p-{plat}.elf"
        r = subprocess.run([LLD, "-flavor", "gnu", "-T", str(ld), *syms, str(obj), "-o", str(elf)],
                           capture_output=True, text=True)
        if r.returncode:
            raise RuntimeError("rust-lld: " + r.stderr[-2000:])
        elfs[plat] = elf
    return elfs


def parse_dump(out):
    """('ok', [words], [log entries]) | ('trap', [mcause, mepc, mtval], [words], [log entries]) |
    ('noexit', tail of the output)."""
    t = re.search(r"@@TRAP\n([0-9a-f]{8})\n([0-9a-f]{8})\n([0-9a-f]{8})\n@@DUMP", out)
    m = re.search(r"@@DUMP\n((?:[0-9a-f]{8}\n)*)@@LOG\n((?:[0-9a-f]{8}\n)*)@@END", out)
    if m:
        words = [int(w, 16) for w in m.group(1).split()]
        log = [int(w, 16) for w in m.group(2).split()]
        if len(words) == NWORDS and len(log) % 3 == 0:
            log = [tuple(log[i:i + 3]) for i in range(0, len(log), 3)]
            if t:
                return ("trap", [int(g, 16) for g in t.groups()], words, log)
            return ("ok", words, log)
    return ("noexit", out[-600:])


def run_both(elfs):
    res = {}
    try:
        r = subprocess.run([str(MCLSIM), "run", "--functional", "--max-cycles", "200000", str(elfs["mclsim"])],
                           capture_output=True, text=True, timeout=30)
        res["mclsim"] = parse_dump(r.stdout + r.stderr)
    except subprocess.TimeoutExpired:
        res["mclsim"] = ("noexit", "timeout")
    try:
        r = subprocess.run([QEMU, "-machine", "virt", "-cpu", QEMU_CPU, "-smp", "1", "-m", "64M",
                            "-nographic", "-bios", "none", "-kernel", str(elfs["qemu"])],
                           capture_output=True, text=True, timeout=20, stdin=subprocess.DEVNULL)
        res["qemu"] = parse_dump(r.stdout + r.stderr)
    except subprocess.TimeoutExpired:
        res["qemu"] = ("noexit", "timeout")
    return res


def slot_name(i):
    if i < BUF // 4:
        return f"mem[{i * 4:#x}]"
    i -= BUF // 4
    if i < 32:
        return f"x{i}"
    i -= 32
    if i < 32:
        return f"f{i}"
    return "fcsr"


def diff(res):
    """Set of differing slot names ('status' when the two did not end the same way); a log
    difference is named by the first differing entry: 'log:<unit id>'."""
    a, b = res["mclsim"], res["qemu"]
    if a[0] == "noexit" or b[0] == "noexit":
        return {"noexit"}
    if a[0] != b[0]:
        return {"status"}
    d = set()
    if a[0] == "trap":
        # mtval of an illegal instruction may be 0 or the instruction (privileged spec 3.1.16)
        if not (a[1][:2] == b[1][:2] and (a[1][2] == b[1][2] or a[1][0] == 2)):
            d.add("trap")
        a, b = a[1:], b[1:]
    d |= {slot_name(i) for i, (u, v) in enumerate(zip(a[1], b[1])) if u != v}
    for u, v in zip(a[2], b[2]):
        if u != v:
            d.add(f"log:{u[0]}" if u[0] == v[0] else "log:path")
            break
    else:
        if len(a[2]) != len(b[2]):
            d.add("log:length")
    return d


def first_log_diff(res):
    a, b = res["mclsim"], res["qemu"]
    if a[0] == b[0] == "trap":
        a, b = a[1:], b[1:]
    if a[0] == b[0]:
        for u, v in zip(a[2], b[2]):
            if u != v:
                return u, v
    return None


def describe(res, slots):
    lines = []
    for plat in ("mclsim", "qemu"):
        kind, val = res[plat][:2]
        if kind == "trap":
            lines.append(f"{plat:6}: trap mcause={val[0]:#x} mepc={val[1]:#x} mtval={val[2]:#x}")
            kind, val = "ok", res[plat][2]
        if kind == "ok":
            d = {slot_name(i): v for i, v in enumerate(val)}
            fl = first_log_diff(res)
            if fl:
                u = fl[0] if plat == "mclsim" else fl[1]
                lines.append(f"{plat:6}: first differing log entry: unit {u[0]}: value {u[1]:08x}, fflags {u[2]:02x}")
            lines.append(f"{plat:6}: " + " ".join(f"{s}={d[s]:08x}" for s in sorted(slots, key=slot_key) if s in d))
        else:
            lines.append(f"{plat:6}: no exit: {val!r}")
    return lines


def slot_key(s):
    m = re.match(r"([a-z]+)\[?(0x[0-9a-f]+|\d+)?", s)
    order = {"x": 0, "f": 1, "fcsr": 2, "mem": 3}.get(m.group(1), 4)
    n = m.group(2)
    return (order, int(n, 0) if n else 0)


class Runner:
    def __init__(self):
        self.local = threading.local()

    def tmp(self):
        if not hasattr(self.local, "dir"):
            self.local.dir = pathlib.Path(tempfile.mkdtemp(prefix="diff_qemu."))
        return self.local.dir

    def run(self, p):
        text = render(p)
        elfs = build(text, self.tmp())
        return run_both(elfs)


def referenced(p):
    """Register names the body mentions."""
    s = set()
    for u in p["body"]:
        for l in u.get("lines", []):
            s |= set(re.findall(r"\b([xf]\d+)\b", l))
            if "sp)" in l:
                s.add("x2")
    return s


def shrink(runner, p, target):
    """Delta debugging (ddmin) over the body's units, then zeroing initial values; the mismatch
    must persist on one of the target slots."""
    runs = [0]

    def still(q):
        runs[0] += 1
        try:
            res = runner.run(q)
        except RuntimeError:
            return None
        d = diff(res)
        if d & target and "noexit" not in d:
            return res
        return None

    def with_body(units):
        q = dict(p)
        q["body"] = units
        return q

    units = [u for u in p["body"] if "lines" in u]
    labels_at = []  # keep labels after their unit index
    body = p["body"]
    # index each unit; labels stay at their place relative to the kept units
    tagged = []
    ui = 0
    for u in body:
        if "lines" in u:
            tagged.append(("u", ui, u))
            ui += 1
        else:
            tagged.append(("l", None, u))

    def assemble_body(keep):
        out = []
        for t, i, u in tagged:
            if t == "l" or i in keep:
                out.append(u)
        return out

    keep = list(range(len(units)))
    last = None
    n = 2
    while len(keep) >= 2:
        chunk = max(1, len(keep) // n)
        subsets = [keep[i:i + chunk] for i in range(0, len(keep), chunk)]
        reduced = False
        for s in subsets:
            comp = [k for k in keep if k not in s]
            res = still(with_body(assemble_body(set(comp))))
            if res is not None:
                keep, last = comp, res
                n = max(n - 1, 2)
                reduced = True
                break
        if not reduced:
            if n >= len(keep):
                break
            n = min(len(keep), n * 2)
    # one-by-one pass
    changed = True
    while changed and len(keep) > 1:
        changed = False
        for k in list(keep):
            comp = [x for x in keep if x != k]
            res = still(with_body(assemble_body(set(comp))))
            if res is not None:
                keep, last, changed = comp, res, True
    q = with_body(assemble_body(set(keep)))
    # drop labels no longer referenced
    refs = " ".join(l for u in q["body"] for l in u.get("lines", []))
    q["body"] = [u for u in q["body"] if "lines" in u or u["label"] in refs]
    # zero the initial values the body does not mention, then each remaining one
    refd = referenced(q)
    q2 = dict(q)
    q2["init_x"] = {i: (v if f"x{i}" in refd else 0) for i, v in q["init_x"].items()}
    q2["init_f"] = {i: (v if f"f{i}" in refd else 0) for i, v in q["init_f"].items()}
    res = still(q2)
    if res is not None:
        q, last = q2, res
    for kind in ("init_x", "init_f"):
        for i, v in list(q[kind].items()):
            if v == 0:
                continue
            q2 = dict(q)
            q2[kind] = dict(q[kind])
            q2[kind][i] = 0
            res = still(q2)
            if res is not None:
                q, last = q2, res
    if q["frm"] != 0:
        q2 = dict(q)
        q2["frm"] = 0
        res = still(q2)
        if res is not None:
            q, last = q2, res
    if last is None:
        last = runner.run(q)
    return q, last, runs[0]


def body_text(p):
    out = []
    for u in p["body"]:
        if "label" in u:
            out.append(f"{u['label']}:")
        else:
            out += ["    " + l for l in u["lines"]]
    return out


def init_text(p):
    refd = referenced(p)
    s = [f"x{i}={v & 0xFFFFFFFF:#010x}" for i, v in sorted(p["init_x"].items()) if f"x{i}" in refd]
    s += [f"f{i}={v:#010x}" for i, v in sorted(p["init_f"].items()) if f"f{i}" in refd]
    s.append(f"frm={p['frm']}")
    return " ".join(s)


def main():
    global LLC, LLD
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--kinds", default="int,float,compressed,atomic,mixed,loop,illegal,half,hillegal")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--len", type=int, default=120)
    ap.add_argument("--max-shrinks", type=int, default=40)
    ap.add_argument("--no-shrink", action="store_true")
    ap.add_argument("--only-seed", type=int)
    ap.add_argument("--kind")
    ap.add_argument("--replay")
    a = ap.parse_args()
    LLC, LLD = llvm_bin("llc"), llvm_bin("rust-lld")
    if not MCLSIM.exists():
        r = subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "mclsim"], cwd=ROOT)
        if r.returncode or not MCLSIM.exists():
            sys.exit("diff_qemu.py: cargo build --release failed")
    OUT.mkdir(parents=True, exist_ok=True)
    runner = Runner()

    if a.replay:
        p = parse_program(pathlib.Path(a.replay).read_text())
        res = runner.run(p)
        d = diff(res)
        print("\n".join(describe(res, d or {"fcsr"})))
        print("MISMATCH: " + ", ".join(sorted(d, key=slot_key)) if d else "same")
        return 1 if d else 0

    kinds = a.kinds.split(",")
    for k in kinds:
        if k not in Gen.WEIGHTS:
            sys.exit(f"diff_qemu.py: unknown kind {k!r}")
    jobs = []
    if a.only_seed is not None:
        jobs = [(a.kind or "mixed", a.only_seed)]
    else:
        for i in range(a.count):
            for k in kinds:
                jobs.append((k, a.seed * 1000003 + i))

    stats = {k: {"run": 0, "same": 0, "mismatch": 0, "both_trap": 0, "error": 0} for k in kinds + [a.kind or "mixed"]}
    found = []
    lock = threading.Lock()
    shrinks = [0]

    def one(job):
        kind, seed = job
        p = Gen(seed, kind, a.len).program()
        try:
            res = runner.run(p)
        except RuntimeError as e:
            with lock:
                stats[kind]["error"] += 1
                print(f"{kind}-{seed}: build error: {e}", file=sys.stderr)
            return
        d = diff(res)
        with lock:
            stats[kind]["run"] += 1
            if not d:
                if res["mclsim"][0] == "trap":
                    stats[kind]["both_trap"] += 1
                else:
                    stats[kind]["same"] += 1
                return
            stats[kind]["mismatch"] += 1
            name = f"{kind}-{seed}"
            (OUT / f"{name}.s").write_text(render(p))
            do_shrink = not a.no_shrink and shrinks[0] < a.max_shrinks
            if do_shrink:
                shrinks[0] += 1
        print(f"{name}: MISMATCH {', '.join(sorted(d, key=slot_key)[:8])}", flush=True)
        entry = {"name": name, "kind": kind, "seed": seed, "slots": sorted(d, key=slot_key)}
        if do_shrink:
            # the first differing log entry names the unit that went wrong first: keep that one
            target = {x for x in d if re.match(r"log:\d+$", x)} or d
            q, last, nruns = shrink(runner, p, target)
            d2 = diff(last)
            head = [f"# minimal reproduction of {name} ({nruns} runs to shrink)",
                    f"# initial values: {init_text(q)}"]
            head += ["# " + l for l in describe(last, d2)]
            head += ["# body:"] + ["#   " + l for l in body_text(q)]
            (OUT / f"{name}.min.s").write_text("\n".join(head) + "\n" + render(q))
            entry.update({"min": f"{name}.min.s", "body": body_text(q), "init": init_text(q),
                          "outputs": describe(last, d2)})
            print(f"{name}: shrunk to {len(body_text(q))} lines:\n    " + "\n    ".join(body_text(q))
                  + "\n    " + "\n    ".join(describe(last, d2)), flush=True)
        with lock:
            found.append(entry)

    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        done = 0
        for f in concurrent.futures.as_completed([ex.submit(one, j) for j in jobs]):
            f.result()
            done += 1
            if done % 500 == 0:
                print(f"... {done}/{len(jobs)} programs, {len(found)} mismatches", flush=True)

    stats = {k: v for k, v in stats.items() if v["run"] or v["error"]}
    summary = {"stats": stats, "mismatches": sorted(found, key=lambda e: e["name"])}
    sname = f"summary-{a.seed}-{a.kinds.replace(',', '_')}.json" if a.only_seed is None else "summary-one.json"
    (OUT / sname).write_text(json.dumps(summary, indent=1))
    print("\nkind        run   same  mismatch  both-trap  build-error")
    for k, v in stats.items():
        print(f"{k:10} {v['run']:5} {v['same']:6} {v['mismatch']:9} {v['both_trap']:10} {v['error']:12}")
    print(f"details: {OUT / sname}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
