"""Program generation for tools/diff_qemu.py: random RV32IMAFC + Zfh + Zicsr test programs, the
result log around each unit, and the platform code (console dump, trap handler) both emulators link.

Deterministic: a seed, kind and length give the same program text (see `Gen`).
"""

import random

DATA = 0x80080000  # data buffer (BUF bytes), then the dump
BUF = 1024
SP_OFF = 256  # x2 = DATA + SP_OFF
NWORDS = BUF // 4 + 32 + 32 + 1  # buffer, x0..x31, f0..f31, fcsr
LOG = DATA + 2048  # the result log: x30 points at its end (3 words per logged unit)
LOG_MAX = 680  # logged units at most (8 KiB)

# ---------------------------------------------------------------------------------------------
# Program generation

INT_EDGE = [0, 1, 2, 0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 0xFFFFFFFE, 0x80000001, 31, 32, 33, 16,
            0xFFFF, 0x8000, 0xFF, 0x80, 0xFFFF8000, 0xFFFFFF80, 0x55555555, 0xAAAAAAAA]
F_EDGE = [0x00000000, 0x80000000, 0x7F800000, 0xFF800000, 0x7FC00000, 0xFFC00000, 0x7F800001,
          0xFFA00000, 0x7FA00000, 0x7FFFFFFF, 0x7FC00001, 0x00000001, 0x80000001, 0x007FFFFF,
          0x807FFFFF, 0x00800000, 0x80800000, 0x7F7FFFFF, 0xFF7FFFFF, 0x3F800000, 0xBF800000,
          0x4F000000, 0xCF000000, 0x4F800000, 0x4EFFFFFF, 0xCF000001, 0x3F000000, 0x3FC00000,
          0x40200000, 0xBFC00000, 0xBF000000, 0x33800000, 0x00400000, 0x5F000000, 0x4B000001]
# Zfh: half values (+-0, +-inf, quiet and signalling NaNs with and without payload, subnormals
# 0x0001/0x03ff, min/max normal, 1, 0.5, 1.5, 2, +-65504, 2^15, near 1 with the last bit set, ...)
H_EDGE = [0x0000, 0x8000, 0x7C00, 0xFC00, 0x7E00, 0xFE00, 0x7D00, 0xFD00, 0x7C01, 0x7FFF, 0x7E01,
          0x0001, 0x8001, 0x03FF, 0x83FF, 0x0200, 0x0400, 0x8400, 0x0401, 0x7BFF, 0xFBFF, 0x7BFE,
          0x7800, 0x3C00, 0xBC00, 0x3800, 0x3E00, 0x4000, 0xC000, 0x3C01, 0x3BFF, 0x1400, 0x0800,
          0x5BFF, 0x6800, 0x7000, 0x77FF, 0x2000]
# upper 16 bits of an improperly NaN-boxed half (an operand that must read as the canonical NaN)
H_BADBOX = [0x0000, 0x7FFF, 0xFFFE, 0x7FC0, 0xFFEF, 0x8000, 0x3F80, 0xFF7F]
# binary32 values at the edges of binary16: 65504, the overflow midpoint 65520 and either side,
# 2^16, 2^-24 (min subnormal), 2^-25 (the midpoint to 0) and either side, 3*2^-26, 1.5*2^-24,
# 2^-14, max subnormal and the midpoint to min normal, 1+2^-11 (a midpoint), 1+3*2^-11, NaNs
S_HALF_EDGE = [0x477FE000, 0x477FF000, 0x477FEFFF, 0x477FF001, 0x47800000, 0xC77FF000, 0xC77FE000,
               0x33800000, 0x33000000, 0x33000001, 0x32FFFFFF, 0x33400000, 0x33C00000, 0xB3000000,
               0x38800000, 0x387FC000, 0x387FE000, 0x387FDFFF, 0x3F801000, 0x3F803000, 0x3F800FFF,
               0x3F801001, 0xBF801000, 0x7F800001, 0x7FA00000, 0xFFC00001, 0x7FC02000, 0x7F802000]
# integers at the edges of binary16: 65504, 65519/65520 (the overflow midpoint), 2^16, 2049 and
# 4097 (midpoints), 2051, 0xFFFF
H_INT_EDGE = [65504, 65505, 65519, 65520, 65521, 65535, 65536, 2049, 2051, 4097, 4099, 2048,
              (-65520) & 0xFFFFFFFF, (-65504) & 0xFFFFFFFF, (-2049) & 0xFFFFFFFF, 0xFFFFF001]
# x2 and x8 are the buffer's base registers, x29 and x30 the log's scratch and pointer
WRITABLE = [1, 3, 4, 5, 6, 7] + list(range(9, 29)) + [31]
CREGS = list(range(9, 16))  # x8..x15 without x8
RMS = ["rne", "rtz", "rdn", "rup", "rmm", "dyn"]
RM_VALID = [0, 1, 2, 3, 4]


class Gen:
    def __init__(self, seed, kind, length):
        self.r = random.Random(f"{kind}:{seed}")
        self.kind = kind
        self.length = length
        self.nlabel = 0
        self.nlog = 0
        self.p_log = self.r.choice([0.5, 0.9, 0.9])

    def ival(self):
        r = self.r
        c = r.random()
        if c < 0.45:
            return r.choice(INT_EDGE)
        if c < 0.6:
            return r.randrange(0, 64)
        if c < 0.7:
            return (-r.randrange(1, 64)) & 0xFFFFFFFF
        return r.getrandbits(32)

    def fval(self):
        r = self.r
        c = r.random()
        if c < 0.45:
            return r.choice(F_EDGE)
        if c < 0.75:  # "nice" numbers around 1, conversions see their rounding
            return (r.getrandbits(1) << 31) | (r.randrange(118, 160) << 23) | r.getrandbits(23)
        if c < 0.8:  # values with few mantissa bits (exact halves, products on midpoints)
            man = 0
            for _ in range(r.randrange(4)):
                man |= 1 << r.randrange(23)
            if r.random() < 0.3:
                man |= r.getrandbits(12) << 11
            return (r.getrandbits(1) << 31) | (r.randrange(120, 160) << 23) | man
        if c < 0.88:  # near the ends of the exponent range (underflow, overflow, subnormals)
            e = r.choice([0, 0, 1, 1, 2, r.randrange(1, 40), 254, 253, r.randrange(200, 255),
                          r.randrange(60, 70), r.randrange(185, 195)])
            man = r.choice([0, 0x7FFFFF, 0x400000, 1, r.getrandbits(23)])
            return (r.getrandbits(1) << 31) | (e << 23) | man
        return r.getrandbits(32)

    def x(self):
        """A destination: a writable register, rarely x0."""
        if self.r.random() < 0.03:
            return "x0"
        return f"x{self.r.choice(WRITABLE)}"

    def t(self):
        """A scratch register that holds an address or a value for the next instruction."""
        return f"x{self.r.choice(WRITABLE)}"

    def xs(self):  # any source, including x0, x2, x8
        return f"x{self.r.randrange(32)}"

    def f(self):
        return f"f{self.r.randrange(32)}"

    def rm(self):
        return self.r.choice(RMS)

    def label(self):
        self.nlabel += 1
        return f".Lf{self.nlabel}"

    def simm(self, bits):
        r = self.r
        lo, hi = -(1 << (bits - 1)), (1 << (bits - 1)) - 1
        return r.choice([lo, hi, 0, 1, -1, r.randrange(lo, hi + 1), r.randrange(lo, hi + 1)])

    # Each generator returns a unit: a list of lines (kept or dropped together when shrinking),
    # optionally with a forward label to place a few units later.

    def g_alu(self):
        r = self.r
        op = r.choice(["add", "sub", "sll", "slt", "sltu", "xor", "srl", "sra", "or", "and"])
        return [f"{op} {self.x()}, {self.xs()}, {self.xs()}"]

    def g_alui(self):
        r = self.r
        op = r.choice(["addi", "slti", "sltiu", "xori", "ori", "andi", "slli", "srli", "srai"])
        imm = r.randrange(32) if op in ("slli", "srli", "srai") else self.simm(12)
        return [f"{op} {self.x()}, {self.xs()}, {imm}"]

    def g_upper(self):
        r = self.r
        op = r.choice(["lui", "auipc"])
        return [f"{op} {self.x()}, {r.choice([0, 1, 0xFFFFF, 0x80000, 0x7FFFF, r.randrange(1 << 20)])}"]

    def g_li(self):
        return [f"li {self.x()}, {self.ival()}"]

    def g_mul(self):
        op = self.r.choice(["mul", "mulh", "mulhsu", "mulhu", "div", "divu", "rem", "remu"])
        return [f"{op} {self.x()}, {self.xs()}, {self.xs()}"]

    def mem_addr(self, size):
        """(base register, offset) of an aligned access inside the buffer, sometimes through a
        computed address in a scratch register (returns the setup line too)."""
        r = self.r
        off = r.randrange(0, BUF // size) * size
        c = r.random()
        if c < 0.5:
            return [], "x8", off
        if c < 0.7:
            return [], "x2", off - SP_OFF
        t = self.t()
        split = r.randrange(-64, 64) * size
        return [f"addi {t}, x8, {off - split}"], t, split

    def g_load(self):
        r = self.r
        op, size = r.choice([("lb", 1), ("lbu", 1), ("lh", 2), ("lhu", 2), ("lw", 4)])
        pre, base, off = self.mem_addr(size)
        return pre + [f"{op} {self.x()}, {off}({base})"]

    def g_store(self):
        r = self.r
        op, size = r.choice([("sb", 1), ("sh", 2), ("sw", 4)])
        pre, base, off = self.mem_addr(size)
        return pre + [f"{op} {self.xs()}, {off}({base})"]

    def g_branch(self):
        r = self.r
        L = self.label()
        c = r.random()
        if c < 0.6:
            op = r.choice(["beq", "bne", "blt", "bge", "bltu", "bgeu"])
            a = self.xs()
            b = a if r.random() < 0.15 else self.xs()
            return [f"{op} {a}, {b}, {L}"], L
        if c < 0.8:
            return [f"jal {r.choice(['x0', self.x()])}, {L}"], L
        # jalr to a forward label, sometimes with bit 0 of the target set (cleared by jalr),
        # sometimes with rd == rs1
        t = self.t()
        rd = r.choice(["x0", self.x(), t])
        A = self.label()
        odd = r.choice([0, 0, 1])
        return [f"{A}: auipc {t}, %pcrel_hi({L})", f"addi {t}, {t}, %pcrel_lo({A})",
                f"jalr {rd}, {odd}({t})"], L

    # --- A
    def g_amo(self):
        r = self.r
        op = r.choice(["amoswap.w", "amoadd.w", "amoxor.w", "amoand.w", "amoor.w", "amomin.w",
                       "amomax.w", "amominu.w", "amomaxu.w"])
        op += r.choice(["", "", ".aq", ".rl", ".aqrl"])
        t = self.t()
        off = r.randrange(0, BUF // 4) * 4
        rd = r.choice([self.x(), self.x(), "x0", t])
        return [f"addi {t}, x8, {off}", f"{op} {rd}, {self.xs()}, ({t})"]

    def g_lrsc(self):
        r = self.r
        t = self.t()
        off = r.randrange(0, BUF // 4 - 1) * 4
        lines = [f"addi {t}, x8, {off}", f"lr.w{r.choice(['', '.aq', '.aqrl'])} {self.x_not(t)}, ({t})"]
        for _ in range(r.randrange(3)):  # ALU work in between, never a store or a write of t
            lines.append(f"add {self.x_not(t)}, {self.xs()}, {self.xs()}")
        c = r.random()
        if c < 0.15:  # an SC to another address: must fail, and so must the next SC (spec 8.2)
            u = t
            while u in (t, "x0"):
                u = self.x_not(t)
            lines.append(f"addi {u}, {t}, 4")
            lines.append(f"sc.w {self.x_not(t)}, {self.xs()}, ({u})")
        elif c < 0.25:  # an SC in between: the second one must fail
            lines.append(f"sc.w {self.x_not(t)}, {self.xs()}, ({t})")
        sc = r.choice([".w", ".w.rl", ".w.aqrl"])
        rd = r.choice([self.x(), t, "x0"])
        lines.append(f"sc{sc} {rd}, {self.xs()}, ({t})")
        return lines

    def x_not(self, t):
        while True:
            x = self.x()
            if x != t:
                return x

    # --- F
    def g_farith(self):
        r = self.r
        c = r.random()
        if c < 0.35:
            op = r.choice(["fadd.s", "fsub.s", "fmul.s", "fdiv.s"])
            return [f"{op} {self.f()}, {self.f()}, {self.f()}, {self.rm()}"]
        if c < 0.45:
            return [f"fsqrt.s {self.f()}, {self.f()}, {self.rm()}"]
        if c < 0.65:
            op = r.choice(["fmadd.s", "fmsub.s", "fnmsub.s", "fnmadd.s"])
            return [f"{op} {self.f()}, {self.f()}, {self.f()}, {self.f()}, {self.rm()}"]
        if c < 0.8:
            op = r.choice(["fmin.s", "fmax.s", "fsgnj.s", "fsgnjn.s", "fsgnjx.s"])
            return [f"{op} {self.f()}, {self.f()}, {self.f()}"]
        op = r.choice(["feq.s", "flt.s", "fle.s"])
        return [f"{op} {self.x()}, {self.f()}, {self.f()}"]

    def g_fconv(self):
        r = self.r
        c = r.random()
        if c < 0.4:
            op = r.choice(["fcvt.w.s", "fcvt.wu.s"])
            return [f"{op} {self.x()}, {self.f()}, {self.rm()}"]
        if c < 0.65:
            op = r.choice(["fcvt.s.w", "fcvt.s.wu"])
            return [f"{op} {self.f()}, {self.xs()}, {self.rm()}"]
        if c < 0.75:
            return [f"fclass.s {self.x()}, {self.f()}"]
        if c < 0.87:
            return [f"fmv.x.w {self.x()}, {self.f()}"]
        return [f"fmv.w.x {self.f()}, {self.xs()}"]

    def g_fmem(self):
        r = self.r
        pre, base, off = self.mem_addr(4)
        if r.random() < 0.5:
            return pre + [f"flw {self.f()}, {off}({base})"]
        return pre + [f"fsw {self.f()}, {off}({base})"]

    def g_fli(self):  # a fresh special value in an f register
        t = self.t()
        return [f"li {t}, {self.fval()}", f"fmv.w.x {self.f()}, {t}"]

    def g_csr(self):
        r = self.r
        c = r.random()
        t = self.t()
        if c < 0.2:
            return [f"csrr {self.x()}, {r.choice(['fcsr', 'fflags', 'frm'])}"]
        if c < 0.35:  # fcsr with a valid frm; bits 31:8 must be ignored (spec 11.2)
            v = (r.choice(RM_VALID) << 5) | r.getrandbits(5)
            if r.random() < 0.3:
                v |= r.getrandbits(24) << 8
            return [f"li {t}, {v}", f"csrrw {r.choice(['x0', self.x()])}, fcsr, {t}"]
        if c < 0.5:
            v = r.choice(RM_VALID)
            if r.random() < 0.2:
                v |= r.getrandbits(29) << 3
            return [f"li {t}, {v}", f"csrrw {r.choice(['x0', self.x()])}, frm, {t}"]
        if c < 0.6:
            return [f"csrrwi {r.choice(['x0', self.x()])}, frm, {r.choice(RM_VALID)}"]
        if c < 0.75:  # fflags with arbitrary bits: only bits 4:0 exist
            op = r.choice(["csrrw", "csrrs", "csrrc"])
            return [f"{op} {r.choice(['x0', self.x()])}, fflags, {self.xs()}"]
        if c < 0.85:
            op = r.choice(["csrrwi", "csrrsi", "csrrci"])
            return [f"{op} {r.choice(['x0', self.x()])}, {r.choice(['fflags', 'fcsr'])}, {r.randrange(32)}"]
        if c < 0.92:  # clearing frm bits keeps frm valid
            return [f"csrrc {r.choice(['x0', self.x()])}, {r.choice(['fcsr', 'frm'])}, {self.xs()}"]
        return [f"csrrci {r.choice(['x0', self.x()])}, frm, {r.randrange(32)}"]

    # --- Zfh (the `half` kind)
    def hval(self):
        """A binary16 value (16 bits)."""
        r = self.r
        c = r.random()
        if c < 0.45:
            return r.choice(H_EDGE)
        if c < 0.72:  # numbers around 1
            return (r.getrandbits(1) << 15) | (r.randrange(8, 23) << 10) | r.getrandbits(10)
        if c < 0.8:  # few mantissa bits: exact halves, products and sums on midpoints
            man = 0
            for _ in range(r.randrange(4)):
                man |= 1 << r.randrange(10)
            return (r.getrandbits(1) << 15) | (r.randrange(8, 23) << 10) | man
        if c < 0.9:  # near the ends of the exponent range
            e = r.choice([0, 0, 1, 1, 2, r.randrange(1, 8), 30, 30, 29, r.randrange(24, 31)])
            man = r.choice([0, 0x3FF, 0x200, 1, r.getrandbits(10)])
            return (r.getrandbits(1) << 15) | (e << 10) | man
        return r.getrandbits(16)

    def hsval(self):
        """A binary32 value whose conversion to binary16 is interesting."""
        r = self.r
        c = r.random()
        if c < 0.4:
            return r.choice(S_HALF_EDGE)
        if c < 0.8:  # inside binary16's range, the 13 bits binary16 drops near a midpoint
            low = r.choice([0x1000, 0x1000, 0x0FFF, 0x1001, 0, 0x1FFF, r.getrandbits(13)])
            return (r.getrandbits(1) << 31) | (r.randrange(98, 146) << 23) | (r.getrandbits(10) << 13) | low
        return self.fval()

    def hreg(self):
        """A register value for the half kind: mostly a properly NaN-boxed half, sometimes an
        improperly boxed one (reads as the canonical NaN), sometimes a single."""
        r = self.r
        c = r.random()
        if c < 0.78:
            return 0xFFFF0000 | self.hval()
        if c < 0.88:
            return (r.choice(H_BADBOX + [r.getrandbits(16)]) << 16) | self.hval()
        return self.hsval()

    def g_harith(self):
        r = self.r
        f = self.f
        c = r.random()
        if c < 0.32:
            op = r.choice(["fadd.h", "fsub.h", "fmul.h", "fdiv.h"])
            return [f"{op} {f()}, {f()}, {f()}, {self.rm()}"]
        if c < 0.4:
            return [f"fsqrt.h {f()}, {f()}, {self.rm()}"]
        if c < 0.6:
            op = r.choice(["fmadd.h", "fmsub.h", "fnmsub.h", "fnmadd.h"])
            return [f"{op} {f()}, {f()}, {f()}, {f()}, {self.rm()}"]
        if c < 0.8:
            op = r.choice(["fmin.h", "fmax.h", "fsgnj.h", "fsgnjn.h", "fsgnjx.h"])
            a = f()
            return [f"{op} {f()}, {a}, {a if r.random() < 0.15 else f()}"]  # rs1 == rs2: fmv/fneg/fabs
        op = r.choice(["feq.h", "flt.h", "fle.h"])
        return [f"{op} {self.x()}, {f()}, {f()}"]

    def g_hconv(self):
        r = self.r
        c = r.random()
        if c < 0.2:
            return [f"fcvt.h.s {self.f()}, {self.f()}, {self.rm()}"]
        if c < 0.32:
            rm = r.choice(["", "", f", {self.rm()}"])  # exact: the rounding mode does not matter
            return [f"fcvt.s.h {self.f()}, {self.f()}{rm}"]
        if c < 0.55:
            op = r.choice(["fcvt.w.h", "fcvt.wu.h"])
            return [f"{op} {self.x()}, {self.f()}, {self.rm()}"]
        if c < 0.72:
            op = r.choice(["fcvt.h.w", "fcvt.h.wu"])
            if r.random() < 0.5:
                t = self.t()
                return [f"li {t}, {r.choice(H_INT_EDGE + INT_EDGE)}", f"{op} {self.f()}, {t}, {self.rm()}"]
            return [f"{op} {self.f()}, {self.xs()}, {self.rm()}"]
        if c < 0.82:
            return [f"fclass.h {self.x()}, {self.f()}"]
        if c < 0.91:
            return [f"fmv.x.h {self.x()}, {self.f()}"]
        return [f"fmv.h.x {self.f()}, {self.xs()}"]

    def g_hmem(self):
        pre, base, off = self.mem_addr(2)
        if self.r.random() < 0.5:
            return pre + [f"flh {self.f()}, {off}({base})"]
        return pre + [f"fsh {self.f()}, {off}({base})"]

    def g_hli(self):
        """A fresh half in an f register: boxed (fmv.w.x of 0xffffxxxx, or fmv.h.x of a value
        with any upper bits) or improperly boxed (fmv.w.x), or a binary32 edge of binary16."""
        r = self.r
        t = self.t()
        c = r.random()
        if c < 0.4:
            return [f"li {t}, {(r.getrandbits(16) << 16) | self.hval()}", f"fmv.h.x {self.f()}, {t}"]
        if c < 0.75:
            return [f"li {t}, {0xFFFF0000 | self.hval()}", f"fmv.w.x {self.f()}, {t}"]
        if c < 0.9:
            return [f"li {t}, {(r.choice(H_BADBOX) << 16) | self.hval()}", f"fmv.w.x {self.f()}, {t}"]
        return [f"li {t}, {self.hsval()}", f"fmv.w.x {self.f()}, {t}"]

    # --- C (explicit compressed forms)
    def cx(self):
        return f"x{self.r.choice(CREGS)}"

    def cxs(self):
        return f"x{self.r.randrange(8, 16)}"

    def nz(self, bits):
        while True:
            v = self.r.randrange(-(1 << (bits - 1)), 1 << (bits - 1))
            if v:
                return v

    def g_c(self):
        r = self.r
        c = r.randrange(22)
        x = self.t()
        if c == 0:
            return [f"c.addi {x}, {self.nz(6)}"]
        if c == 1:
            return [f"c.li {x}, {r.randrange(-32, 32)}"]
        if c == 2:
            while x in ("x2",):
                x = self.t()
            v = r.choice([1, 0x1F, 0xFFFFF, 0xFFFE0, r.randrange(1, 32), r.randrange(0xFFFE0, 0x100000)])
            return [f"c.lui {x}, {v}"]
        if c == 3:
            s = f"x{r.choice([i for i in range(1, 32)])}"
            return [f"c.mv {x}, {s}"]
        if c == 4:
            return [f"c.add {x}, x{r.randrange(1, 32)}"]
        if c in (5, 6):
            op = r.choice(["c.sub", "c.xor", "c.or", "c.and"])
            return [f"{op} {self.cx()}, {self.cxs()}"]
        if c == 7:
            return [f"c.andi {self.cx()}, {r.randrange(-32, 32)}"]
        if c == 8:
            return [f"c.slli {x}, {r.randrange(1, 32)}"]
        if c == 9:
            return [f"{r.choice(['c.srli', 'c.srai'])} {self.cx()}, {r.randrange(1, 32)}"]
        if c == 10:
            return [f"c.lw {self.cx()}, {r.randrange(32) * 4}(x8)"]
        if c == 11:
            return [f"c.sw {self.cxs()}, {r.randrange(32) * 4}(x8)"]
        if c == 12:
            return [f"c.lwsp {x}, {r.randrange(64) * 4}(sp)"]
        if c == 13:
            return [f"c.swsp x{r.randrange(32)}, {r.randrange(64) * 4}(sp)"]
        if c == 14:
            return [f"c.flw f{r.randrange(8, 16)}, {r.randrange(32) * 4}(x8)"]
        if c == 15:
            return [f"c.fsw f{r.randrange(8, 16)}, {r.randrange(32) * 4}(x8)"]
        if c == 16:
            return [f"c.flwsp {self.f()}, {r.randrange(64) * 4}(sp)"]
        if c == 17:
            return [f"c.fswsp {self.f()}, {r.randrange(64) * 4}(sp)"]
        if c == 18:
            return [f"c.addi4spn {self.cx()}, sp, {r.randrange(1, 256) * 4}"]
        if c == 19:
            L = self.label()
            return [f"{r.choice(['c.beqz', 'c.bnez'])} {self.cxs()}, {L}"], L
        if c == 20:
            L = self.label()
            return [f"{r.choice(['c.j', 'c.jal'])} {L}"], L
        # c.jr / c.jalr to a forward label
        L = self.label()
        A = self.label()
        t = self.t()
        return [f"{A}: auipc {t}, %pcrel_hi({L})", f"addi {t}, {t}, %pcrel_lo({A})",
                f"{r.choice(['c.jr', 'c.jalr'])} {t}"], L

    def g_illegal(self):
        """An instruction whose rounding mode is invalid (static rm 5 or 6, or dyn with frm 5..7):
        an illegal-instruction trap (spec 11.2); a CSR write of such an frm is itself legal."""
        r = self.r
        rd, a, b = r.randrange(32), r.randrange(32), r.randrange(32)
        if self.kind == "hillegal":  # the .h forms, fcvt.h.s, fcvt.s.h (exact, but has rm) and fmadd.h
            funct7 = r.choice([0x02, 0x06, 0x0A, 0x0E, 0x2E, 0x62, 0x6A, 0x22, 0x20, "r4"])
            b = {0x2E: 0, 0x22: 0, 0x20: 2}.get(funct7, r.randrange(2) if funct7 in (0x62, 0x6A) else b)
        else:
            funct7 = r.choice([0x00, 0x04, 0x08, 0x0C, 0x2C, 0x60, 0x68])  # add sub mul div sqrt cvt.w cvt.s.w
        if funct7 in (0x2C,):
            b = 0
        if funct7 in (0x60, 0x68):
            b = r.randrange(2)
        lines = []
        if r.random() < 0.5:
            rm = r.choice([5, 6])
        else:
            rm = 7
            t = self.t()
            v = r.choice([5, 6, 7])
            lines += r.choice([[f"csrwi frm, {v}"], [f"li {t}, {v << 5}", f"csrw fcsr, {t}"]])
            lines += [f"csrr {self.t()}, frm"]
        if funct7 == "r4":  # fmadd.h .. fnmadd.h: rs3, fmt 2
            op = r.choice([0x43, 0x47, 0x4B, 0x4F])
            word = (r.randrange(32) << 27) | (2 << 25) | (b << 20) | (a << 15) | (rm << 12) | (rd << 7) | op
            return lines + [f".word {word:#010x}"]
        word = (funct7 << 25) | (b << 20) | (a << 15) | (rm << 12) | (rd << 7) | 0x53
        return lines + [f".word {word:#010x}"]

    WEIGHTS = {
        "int": {"g_alu": 6, "g_alui": 6, "g_upper": 1, "g_li": 2, "g_mul": 5, "g_load": 3,
                "g_store": 3, "g_branch": 2},
        "float": {"g_alu": 1, "g_alui": 1, "g_li": 1, "g_farith": 10, "g_fconv": 6, "g_fmem": 2,
                  "g_fli": 2, "g_csr": 3, "g_branch": 1},
        "compressed": {"g_c": 12, "g_alu": 2, "g_alui": 3, "g_load": 1, "g_store": 1,
                       "g_branch": 1, "g_farith": 1, "g_li": 1},
        "atomic": {"g_amo": 6, "g_lrsc": 3, "g_load": 3, "g_store": 3, "g_alu": 2, "g_alui": 2,
                   "g_li": 1},
        "loop": None,  # mixed, the body run 2..4 times (backward branch; decoded code reused)
        "illegal": {"g_alu": 1, "g_farith": 4, "g_fconv": 2, "g_csr": 1},
        "hillegal": {"g_alu": 1, "g_harith": 4, "g_hconv": 2, "g_hli": 1, "g_farith": 1, "g_csr": 1},
        "half": {"g_alu": 1, "g_li": 1, "g_harith": 10, "g_hconv": 6, "g_hmem": 2, "g_hli": 3,
                 "g_farith": 3, "g_fconv": 2, "g_fli": 1, "g_fmem": 1, "g_csr": 2, "g_branch": 1},
        "mixed": {"g_alu": 3, "g_alui": 3, "g_upper": 1, "g_li": 1, "g_mul": 3, "g_load": 2,
                  "g_store": 2, "g_branch": 2, "g_amo": 2, "g_lrsc": 1, "g_farith": 5,
                  "g_fconv": 3, "g_fmem": 1, "g_fli": 1, "g_csr": 2, "g_c": 4},
    }

    def program(self):
        r = self.r
        rvc = {"int": False, "compressed": True}.get(self.kind, r.random() < 0.5)
        w = {k: v for k, v in (self.WEIGHTS[self.kind] or self.WEIGHTS["mixed"]).items()
             if rvc or k != "g_c"}
        names = list(w)
        weights = [w[n] for n in names]
        half = self.kind == "half"
        init_x = {i: (r.choice(H_INT_EDGE) if half and r.random() < 0.2 else self.ival()) for i in WRITABLE}
        init_f = {i: (self.hreg() if half else self.fval()) for i in range(32)}
        frm = r.choice(RM_VALID)
        data = [r.getrandbits(32) if r.random() < 0.6 else r.choice(INT_EDGE + F_EDGE)
                for _ in range(BUF // 4)]
        if half:  # two halves per word, mostly
            data = [(self.hval() << 16) | self.hval() if r.random() < 0.7 else v for v in data]
        body = []  # units: {"lines": [...], "label": None | name placed after}
        pending = []  # (units to go, label)
        for _ in range(self.length):
            u = getattr(self, r.choices(names, weights)[0])()
            if isinstance(u, tuple):
                lines, L = u
                pending.append([r.randrange(0, 6), L])
            else:
                lines = u
            if self.nlog < LOG_MAX and r.random() < self.p_log:
                lines = lines + log_lines(lines[-1], len(body))
                self.nlog += 1
            body.append({"lines": lines})
            for p in pending:
                p[0] -= 1
            for p in [p for p in pending if p[0] < 0]:
                body.append({"label": p[1]})
                pending.remove(p)
        for p in pending:
            body.append({"label": p[1]})
        if self.kind in ("illegal", "hillegal"):
            body.append({"lines": self.g_illegal()})
        loops = r.randrange(2, 5) if self.kind == "loop" else 1
        return {"rvc": rvc, "loops": loops, "init_x": init_x, "init_f": init_f, "frm": frm, "data": data,
                "body": body}


NO_DEST = ("sb", "sh", "sw", "fsw", "fsh", "c.sw", "c.swsp", "c.fsw", "c.fswsp", "beq", "bne", "blt",
           "bge", "bltu", "bgeu", "c.beqz", "c.bnez", "c.j", "c.jal", "c.jr", "c.jalr", "jal", "jalr")
NO_FLAGS = ("flw", "fsw", "fmv.x.w", "fmv.w.x", "fsgnj.s", "fsgnjn.s", "fsgnjx.s", "fclass.s",
            "flh", "fmv.x.h", "fmv.h.x", "fsgnj.h", "fsgnjn.h", "fsgnjx.h", "fclass.h")


def log_lines(line, uid):
    """Lines that append (unit id, destination value, fflags read and cleared) to the log after the
    instruction `line`; none after a store or a jump."""
    op, _, rest = line.partition(" ")
    if ":" in op or op in NO_DEST:
        return []
    rd = rest.split(",")[0].strip()
    out = [f"li x29, {uid}", "sw x29, 0(x30)"]
    if rd.startswith("f"):
        out.append(f"fsw {rd}, 4(x30)")
    else:
        out.append(f"sw {rd}, 4(x30)")
    if op.startswith(("f", "c.f")) and op not in NO_FLAGS and not op.startswith("c.f"):
        out += ["csrrci x29, fflags, 31", "sw x29, 8(x30)"]
    else:
        out.append("sw x0, 8(x30)")
    out.append("addi x30, x30, 12")
    return out


def render(p):
    """The assembly text of program p (a dict from Gen.program or parse_program)."""
    o = []
    o.append(f"# diff_qemu program; rvc={int(p['rvc'])} loops={p.get('loops', 1)}")
    o.append(".section .text.init, \"ax\"")
    o.append(".globl _start")
    o.append("_start:")
    o.append(".option norvc")
    o.append("la t0, trap_handler")
    o.append("csrw mtvec, t0")
    o.append("li t0, 0x2000")
    o.append("csrs mstatus, t0")
    o.append(f"li x8, {DATA}")
    o.append(f"li x2, {DATA + SP_OFF}")
    o.append(f"li x30, {LOG}")
    o.append("li x29, 0")
    for i, v in sorted(p["init_f"].items()):
        o.append(f"li x1, {v}")
        o.append(f"fmv.w.x f{i}, x1")
    o.append("csrwi fcsr, 0")
    o.append(f"csrwi frm, {p['frm']}")
    for i, v in sorted(p["init_x"].items()):
        o.append(f"li x{i}, {v}")
    loops = p.get("loops", 1)
    if loops > 1:  # the iteration counter lives in the dump's unused x0 slot
        o.append(f"li x29, {loops}")
        o.append(f"sw x29, {BUF}(x8)")
        o.append("body_top:")
    o.append("# body")
    o.append(".option rvc" if p["rvc"] else ".option norvc")
    for u in p["body"]:
        if "label" in u:
            o.append(f"{u['label']}:")
        else:
            o.append("\n".join("  " + l for l in u["lines"]) + "   #u")
    o.append("# end")
    o.append(".option norvc")
    if loops > 1:
        o += [f"lw x29, {BUF}(x8)", "addi x29, x29, -1", f"sw x29, {BUF}(x8)", "bnez x29, body_top"]
    o += SAVE_STATE
    o.append("j dump")
    o.append(PLAT_CODE)
    o.append(".section .data")
    o.append(".globl buffer")
    o.append("buffer:")
    for i in range(0, len(p["data"]), 8):
        o.append(".word " + ", ".join(f"0x{v:08x}" for v in p["data"][i:i + 8]))
    o.append(f".space {LOG - DATA - BUF + 12 * LOG_MAX}")
    o.append(".section .tohost, \"aw\"")
    o.append(".globl tohost")
    o.append("tohost: .word 0, 0")
    o.append(".globl fromhost")
    o.append("fromhost: .word 0, 0")
    return "\n".join(o) + "\n"


SAVE_STATE = ([f"sw x{i}, {BUF + 4 * i}(x8)" for i in range(1, 32)]
              + [f"fsw f{i}, {BUF + 128 + 4 * i}(x8)" for i in range(32)]
              + ["csrr x1, fcsr", f"sw x1, {BUF + 256}(x8)"])

# The platform code: the same bytes for both, only the linked symbols CONSOLE, EXIT_ADDR and
# EXIT_VAL differ.
PLAT_CODE = f"""
.section .plat, "ax"
.option norvc
# putc a0 (clobbers t0)
putc:
    lui t0, %hi(CONSOLE)
    addi t0, t0, %lo(CONSOLE)
    sb a0, 0(t0)
    ret
# puthex a1: 8 hex digits and a newline (clobbers a0, a2, a3, t0, t1)
puthex:
    mv t1, ra
    li a2, 28
1:  srl a0, a1, a2
    andi a0, a0, 15
    li a3, 10
    blt a0, a3, 2f
    addi a0, a0, 87
    j 3f
2:  addi a0, a0, 48
3:  call putc
    addi a2, a2, -4
    bge a2, zero, 1b
    li a0, 10
    call putc
    mv ra, t1
    ret
putstr: # a4 = string
    mv t2, ra
1:  lbu a0, 0(a4)
    beqz a0, 2f
    call putc
    addi a4, a4, 1
    j 1b
2:  mv ra, t2
    ret
dump:
    la a4, s_dump
    call putstr
    li s1, {DATA}
    li s2, {NWORDS}
1:  lw a1, 0(s1)
    call puthex
    addi s1, s1, 4
    addi s2, s2, -1
    bnez s2, 1b
    li s1, {LOG}
    li s2, {DATA + BUF + 30 * 4}
    lw s2, 0(s2)
    la a4, s_log
    call putstr
2:  bgeu s1, s2, 3f
    lw a1, 0(s1)
    call puthex
    addi s1, s1, 4
    j 2b
3:
finish:
    la a4, s_end
    call putstr
    lui t0, %hi(EXIT_ADDR)
    addi t0, t0, %lo(EXIT_ADDR)
    lui t1, %hi(EXIT_VAL)
    addi t1, t1, %lo(EXIT_VAL)
    sw t1, 0(t0)
2:  j 2b
.balign 4
trap_handler:
    """ + "\n    ".join(SAVE_STATE) + f"""
    la a4, s_trap
    call putstr
    csrr a1, mcause
    call puthex
    csrr a1, mepc
    call puthex
    csrr a1, mtval
    call puthex
    j dump
s_dump: .asciz "@@DUMP\\n"
s_trap: .asciz "@@TRAP\\n"
s_end: .asciz "@@END\\n"
s_log: .asciz "@@LOG\\n"
"""
