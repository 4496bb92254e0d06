//! The exact path: a software implementation of IEEE 754 binary32/binary16 arithmetic for every
//! rounding mode and every operand, with the RISC-V rules for NaNs and flags (unprivileged spec
//! v20191213 chapter 11; tininess after rounding, section 11.4).
//!
//! Every operation first handles NaNs, infinities and zeros, then computes the exact result (or, for
//! division and square root, a truncated result with a "sticky" bit recording a nonzero remainder)
//! as a [`Num`] — sign × integer significand × 2^exponent — and rounds it once with [`round_pack`].

use super::{is_snan, nx, rm, Format, Fp};
use crate::hart::fflags::{DZ, NV, NX, OF, UF};

/// A finite nonzero value: (−1)^`sign` × `sig` × 2^`exp`. A sticky bit, when there is one, is the
/// least significant bit of `sig`, far below the rounding position (see [`round_pack`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Num {
    pub sign: bool,
    pub exp: i32,
    pub sig: u128,
}

/// An operand, classified.
#[derive(Clone, Copy, Debug)]
enum Val {
    Nan,
    Inf(bool),
    Zero(bool),
    Num(Num),
}

#[inline]
fn unpack<F: Format>(b: u32) -> Val {
    let sign = b & F::SIGN != 0;
    let e = ((b & F::INF) >> F::MAN) as i32;
    let frac = (b & F::MAN_MASK) as u128;
    if e == (F::INF >> F::MAN) as i32 {
        return if frac == 0 { Val::Inf(sign) } else { Val::Nan };
    }
    if e == 0 {
        if frac == 0 {
            return Val::Zero(sign);
        }
        return Val::Num(Num {
            sign,
            exp: F::EMIN - F::MAN as i32,
            sig: frac,
        });
    }
    Val::Num(Num {
        sign,
        exp: e - F::BIAS - F::MAN as i32,
        sig: frac | 1 << F::MAN,
    })
}

#[inline]
fn sign_bit<F: Format>(sign: bool) -> u32 {
    if sign {
        F::SIGN
    } else {
        0
    }
}

/// The canonical NaN, with NV if any of `ops` is a signaling NaN.
fn nan_result<F: Format>(ops: &[u32]) -> Fp {
    let nv = ops.iter().any(|&b| is_snan::<F>(b));
    Fp {
        bits: F::NAN,
        flags: if nv { NV } else { 0 },
    }
}

/// The invalid-operation result: canonical NaN and NV.
fn invalid<F: Format>() -> Fp {
    Fp {
        bits: F::NAN,
        flags: NV,
    }
}

/// Where the discarded part of a significand lies relative to half an ulp of what is kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Rest {
    Zero,
    BelowHalf,
    Half,
    AboveHalf,
}

/// `sig >> shift` and what was discarded (`shift` may exceed the width).
#[inline]
fn shift_round(sig: u128, shift: i32) -> (u128, Rest) {
    if shift <= 0 {
        return (sig << -shift, Rest::Zero);
    }
    let len = 128 - sig.leading_zeros() as i32;
    if shift > len {
        return (
            0,
            if sig == 0 {
                Rest::Zero
            } else {
                Rest::BelowHalf
            },
        );
    }
    // Here 1 <= shift <= len <= 127.
    let rest = sig & ((1u128 << shift) - 1);
    let half = 1u128 << (shift - 1);
    let r = match rest {
        0 => Rest::Zero,
        r if r < half => Rest::BelowHalf,
        r if r == half => Rest::Half,
        _ => Rest::AboveHalf,
    };
    (sig >> shift, r)
}

/// Does rounding the kept value `q` (magnitude) with discarded part `rest` increment it?
#[inline]
fn increments(rm: u8, sign: bool, q: u128, rest: Rest) -> bool {
    match rm {
        rm::RNE => rest == Rest::AboveHalf || (rest == Rest::Half && q & 1 == 1),
        rm::RTZ => false,
        rm::RDN => sign && rest != Rest::Zero,
        rm::RUP => !sign && rest != Rest::Zero,
        _ => rest >= Rest::Half, // RMM
    }
}

/// The result of an overflow in mode `rm`: ±∞ or the largest finite magnitude.
fn overflow<F: Format>(sign: bool, rm: u8) -> Fp {
    let to_inf = match rm {
        rm::RTZ => false,
        rm::RDN => sign,
        rm::RUP => !sign,
        _ => true,
    };
    Fp {
        bits: sign_bit::<F>(sign) | if to_inf { F::INF } else { F::MAX },
        flags: OF | NX,
    }
}

/// Round `n` to the format in mode `rm` and encode it, with the flags IEEE 754 and RISC-V define:
/// NX if inexact; OF (and NX) if the result rounded with an unbounded exponent exceeds the largest
/// finite number; UF if the result is tiny — the value rounded to the format's precision with an
/// unbounded exponent is below the smallest normal (tininess after rounding) — and inexact.
///
/// Requirement: a sticky bit in `n.sig`, if any, lies at least two bits below the rounding position,
/// which holds whenever `n.sig` carries at least `MAN + 3` significant bits.
pub fn round_pack<F: Format>(n: Num, rm: u8) -> Fp {
    let man = F::MAN as i32;
    let len = 128 - n.sig.leading_zeros() as i32;
    let e_top = n.exp + len - 1; // the value lies in [2^e_top, 2^(e_top + 1))
                                 // Exponent of the least significant kept bit: the precision is MAN + 1 bits for a normal
                                 // result, and the subnormal spacing below 2^EMIN.
    let mut lsb = (e_top - man).max(F::EMIN - man);
    let (mut q, rest) = shift_round(n.sig, lsb - n.exp);
    if increments(rm, n.sign, q, rest) {
        q += 1;
        if q >> (man + 1) != 0 {
            q >>= 1; // carried to the next power of two; the shifted-out bit is 0
            lsb += 1;
        }
    }
    let inexact = rest != Rest::Zero;
    let bits = if q >> man == 0 {
        q as u32 // subnormal or zero
    } else {
        let biased = lsb + man + F::BIAS;
        if biased >= (F::INF >> F::MAN) as i32 {
            return overflow::<F>(n.sign, rm);
        }
        ((biased as u32) << F::MAN) | (q as u32 & F::MAN_MASK)
    };
    let mut flags = nx(inexact);
    if inexact && e_top < F::EMIN {
        // Tiny unless rounding to MAN + 1 bits with an unbounded exponent carries up to 2^EMIN.
        let carries = e_top == F::EMIN - 1 && {
            let (qu, ru) = shift_round(n.sig, e_top - man - n.exp);
            increments(rm, n.sign, qu, ru) && (qu + 1) >> (man + 1) != 0
        };
        if !carries {
            flags |= UF;
        }
    }
    Fp {
        bits: sign_bit::<F>(n.sign) | bits,
        flags,
    }
}

/// The exact sum of two values whose significands have at most 64 bits; `None` when it is zero.
/// The result may carry a sticky bit, at least 60 bits below its most significant bit.
pub fn add_exact(a: Num, b: Num) -> Option<Num> {
    let len = |n: &Num| 128 - n.sig.leading_zeros() as i32;
    let (mut a, mut b) = if a.exp + len(&a) >= b.exp + len(&b) {
        (a, b)
    } else {
        (b, a)
    };
    // Put a's leading bit at bit 125, leaving room for a carry.
    let sh = 126 - len(&a);
    a.sig <<= sh;
    a.exp -= sh;
    let d = a.exp - b.exp;
    if d <= 0 {
        // b's leading bit is not above a's, so the left shift fits.
        b.sig <<= -d;
    } else if d >= 127 {
        b.sig = 1; // only sticky
    } else {
        // b is below a's last bit by d; b's 64 bits end more than 60 bits below a's leading bit.
        let lost = b.sig & ((1u128 << d) - 1) != 0;
        b.sig = (b.sig >> d) | lost as u128;
    }
    let (sign, sig) = if a.sign == b.sign {
        (a.sign, a.sig + b.sig)
    } else if a.sig >= b.sig {
        (a.sign, a.sig - b.sig)
    } else {
        (b.sign, b.sig - a.sig)
    };
    (sig != 0).then_some(Num {
        sign,
        exp: a.exp,
        sig,
    })
}

/// The sign of an exact zero sum of operands of different signs: −0 when rounding down, +0 otherwise.
#[inline]
fn zero_sum<F: Format>(rm: u8) -> Fp {
    Fp::exact(if rm == rm::RDN { F::SIGN } else { 0 })
}

/// `a + b`.
pub fn add<F: Format>(a: u32, b: u32, rm: u8) -> Fp {
    match (unpack::<F>(a), unpack::<F>(b)) {
        (Val::Nan, _) | (_, Val::Nan) => nan_result::<F>(&[a, b]),
        (Val::Inf(x), Val::Inf(y)) if x != y => invalid::<F>(),
        (Val::Inf(_), _) => Fp::exact(a),
        (_, Val::Inf(_)) => Fp::exact(b),
        (Val::Zero(x), Val::Zero(y)) if x == y => Fp::exact(a),
        (Val::Zero(_), Val::Zero(_)) => zero_sum::<F>(rm),
        (Val::Zero(_), _) => Fp::exact(b),
        (_, Val::Zero(_)) => Fp::exact(a),
        (Val::Num(x), Val::Num(y)) => match add_exact(x, y) {
            Some(s) => round_pack::<F>(s, rm),
            None => zero_sum::<F>(rm),
        },
    }
}

/// `a × b`.
pub fn mul<F: Format>(a: u32, b: u32, rm: u8) -> Fp {
    let sign = (a ^ b) & F::SIGN;
    match (unpack::<F>(a), unpack::<F>(b)) {
        (Val::Nan, _) | (_, Val::Nan) => nan_result::<F>(&[a, b]),
        (Val::Inf(_), Val::Zero(_)) | (Val::Zero(_), Val::Inf(_)) => invalid::<F>(),
        (Val::Inf(_), _) | (_, Val::Inf(_)) => Fp::exact(sign | F::INF),
        (Val::Zero(_), _) | (_, Val::Zero(_)) => Fp::exact(sign),
        (Val::Num(x), Val::Num(y)) => round_pack::<F>(product(x, y), rm),
    }
}

/// The exact product of two unpacked operands (significands of at most 24 bits each).
#[inline]
fn product(x: Num, y: Num) -> Num {
    Num {
        sign: x.sign != y.sign,
        exp: x.exp + y.exp,
        sig: x.sig * y.sig,
    }
}

/// `a × b + c` with one rounding. RISC-V raises NV for ∞ × 0 even when `c` is a quiet NaN.
pub fn fma<F: Format>(a: u32, b: u32, c: u32, rm: u8) -> Fp {
    let (ua, ub, uc) = (unpack::<F>(a), unpack::<F>(b), unpack::<F>(c));
    if matches!(ua, Val::Nan) || matches!(ub, Val::Nan) {
        return nan_result::<F>(&[a, b, c]);
    }
    let psign = (a ^ b) & F::SIGN != 0;
    let prod = match (ua, ub) {
        (Val::Inf(_), Val::Zero(_)) | (Val::Zero(_), Val::Inf(_)) => return invalid::<F>(),
        (Val::Inf(_), _) | (_, Val::Inf(_)) => Val::Inf(psign),
        (Val::Zero(_), _) | (_, Val::Zero(_)) => Val::Zero(psign),
        (Val::Num(x), Val::Num(y)) => Val::Num(product(x, y)),
        _ => unreachable!("NaN operands handled above"),
    };
    match (prod, uc) {
        (_, Val::Nan) => nan_result::<F>(&[c]),
        (Val::Inf(x), Val::Inf(y)) if x != y => invalid::<F>(),
        (Val::Inf(x), _) => Fp::exact(sign_bit::<F>(x) | F::INF),
        (_, Val::Inf(_)) => Fp::exact(c),
        (Val::Zero(x), Val::Zero(y)) if x == y => Fp::exact(c),
        (Val::Zero(_), Val::Zero(_)) => zero_sum::<F>(rm),
        (Val::Zero(_), _) => Fp::exact(c),
        (Val::Num(p), Val::Zero(_)) => round_pack::<F>(p, rm),
        (Val::Num(p), Val::Num(z)) => match add_exact(p, z) {
            Some(s) => round_pack::<F>(s, rm),
            None => zero_sum::<F>(rm),
        },
        (Val::Nan, _) => unreachable!("the product of non-NaNs is not NaN"),
    }
}

/// `a ÷ b`.
pub fn div<F: Format>(a: u32, b: u32, rm: u8) -> Fp {
    let sign = (a ^ b) & F::SIGN;
    match (unpack::<F>(a), unpack::<F>(b)) {
        (Val::Nan, _) | (_, Val::Nan) => nan_result::<F>(&[a, b]),
        (Val::Inf(_), Val::Inf(_)) | (Val::Zero(_), Val::Zero(_)) => invalid::<F>(),
        (Val::Inf(_), _) => Fp::exact(sign | F::INF),
        (_, Val::Inf(_)) | (Val::Zero(_), _) => Fp::exact(sign),
        (_, Val::Zero(_)) => Fp {
            bits: sign | F::INF,
            flags: DZ,
        },
        (Val::Num(x), Val::Num(y)) => {
            // Dividend's leading bit at bit 63 of a u64, divisor of at most 24 bits: the quotient
            // has at least 40 bits, plus a sticky bit for a nonzero remainder.
            let sh = x.sig.leading_zeros() as i32 - 64;
            let num = (x.sig as u64) << sh;
            let den = y.sig as u64;
            let q = num / den;
            let sticky = !num.is_multiple_of(den) as u64;
            round_pack::<F>(
                Num {
                    sign: sign != 0,
                    exp: x.exp - sh - y.exp,
                    sig: (q | sticky) as u128,
                },
                rm,
            )
        }
    }
}

/// `√a`: NV for a negative nonzero operand (including −∞); √−0 = −0.
pub fn sqrt<F: Format>(a: u32, rm: u8) -> Fp {
    match unpack::<F>(a) {
        Val::Nan => nan_result::<F>(&[a]),
        Val::Zero(_) | Val::Inf(false) => Fp::exact(a),
        Val::Inf(true) | Val::Num(Num { sign: true, .. }) => invalid::<F>(),
        Val::Num(x) => {
            // Scale the (at most 24-bit) significand up to 62 or 63 bits of a u64 by a shift that
            // leaves the exponent even, so the integer square root has 31 or 32 bits (at least
            // MAN + 3); a nonzero remainder is the sticky bit.
            let sig = x.sig as u64;
            let mut sh = sig.leading_zeros() as i32 - 2;
            if (x.exp - sh) & 1 != 0 {
                sh += 1;
            }
            let n = sig << sh;
            let r = isqrt(n);
            let sticky = (r * r != n) as u64;
            round_pack::<F>(
                Num {
                    sign: false,
                    exp: (x.exp - sh) / 2,
                    sig: (r | sticky) as u128,
                },
                rm,
            )
        }
    }
}

/// `⌊√n⌋`: the host's binary64 square root as an estimate (within a few units), then corrected
/// until `r² ≤ n < (r + 1)²`.
#[inline]
fn isqrt(n: u64) -> u64 {
    let sq = |r: u64| r as u128 * r as u128;
    let mut r = (n as f64).sqrt() as u64;
    while sq(r) > n as u128 {
        r -= 1;
    }
    while sq(r + 1) <= n as u128 {
        r += 1;
    }
    r
}

/// Convert between formats; NaNs become the canonical NaN of the destination (NV if signaling).
pub fn convert<From: Format, To: Format>(a: u32, rm: u8) -> Fp {
    match unpack::<From>(a) {
        Val::Nan => Fp {
            bits: To::NAN,
            flags: if is_snan::<From>(a) { NV } else { 0 },
        },
        Val::Inf(s) => Fp::exact(sign_bit::<To>(s) | To::INF),
        Val::Zero(s) => Fp::exact(sign_bit::<To>(s)),
        Val::Num(x) => round_pack::<To>(x, rm),
    }
}

/// Convert a signed or unsigned 32-bit integer; zero converts to +0.
pub fn from_int<F: Format>(x: u32, signed: bool, rm: u8) -> Fp {
    let neg = signed && (x as i32) < 0;
    let mag = if neg { x.wrapping_neg() } else { x };
    if mag == 0 {
        return Fp::exact(0);
    }
    round_pack::<F>(
        Num {
            sign: neg,
            exp: 0,
            sig: mag as u128,
        },
        rm,
    )
}

/// Convert to a signed or unsigned 32-bit integer, rounding in mode `rm`. Out-of-range values
/// (after rounding), infinities and NaNs raise NV (and not NX) and give the saturated value of
/// table 11.4: NaN and positive overflow the maximum, negative overflow the minimum.
pub fn to_int<F: Format>(a: u32, signed: bool, rm: u8) -> Fp {
    let (min, max) = if signed {
        (0x8000_0000, 0x7fff_ffff)
    } else {
        (0, u32::MAX)
    };
    let sat = |neg: bool| Fp {
        bits: if neg { min } else { max },
        flags: NV,
    };
    let x = match unpack::<F>(a) {
        Val::Nan => return sat(false),
        Val::Inf(s) => return sat(s),
        Val::Zero(_) => return Fp::exact(0),
        Val::Num(x) => x,
    };
    let len = 128 - x.sig.leading_zeros() as i32;
    if x.exp + len > 32 {
        return sat(x.sign); // at least 2^32 in magnitude
    }
    let (mut mag, rest) = shift_round(x.sig, -x.exp);
    if increments(rm, x.sign, mag, rest) {
        mag += 1;
    }
    let fits = match (signed, x.sign) {
        (true, false) => mag < 1 << 31,
        (true, true) => mag <= 1 << 31,
        (false, false) => mag <= u32::MAX as u128,
        (false, true) => mag == 0,
    };
    if !fits {
        return sat(x.sign);
    }
    let bits = if x.sign {
        (mag as u32).wrapping_neg()
    } else {
        mag as u32
    };
    Fp {
        bits,
        flags: nx(rest != Rest::Zero),
    }
}

#[cfg(test)]
mod tests {
    use super::super::{F16, F32};
    use super::*;

    #[test]
    fn round_pack_directed_modes_on_one_third() {
        // 1/3 = 0x3eaaaaab in RNE and RUP, 0x3eaaaaaa in RTZ and RDN, and RMM like RNE.
        let third = |m| div::<F32>(0x3f80_0000, 0x4040_0000, m);
        assert_eq!(
            third(rm::RNE),
            Fp {
                bits: 0x3eaa_aaab,
                flags: NX
            }
        );
        assert_eq!(
            third(rm::RTZ),
            Fp {
                bits: 0x3eaa_aaaa,
                flags: NX
            }
        );
        assert_eq!(
            third(rm::RDN),
            Fp {
                bits: 0x3eaa_aaaa,
                flags: NX
            }
        );
        assert_eq!(
            third(rm::RUP),
            Fp {
                bits: 0x3eaa_aaab,
                flags: NX
            }
        );
        assert_eq!(
            third(rm::RMM),
            Fp {
                bits: 0x3eaa_aaab,
                flags: NX
            }
        );
    }

    #[test]
    fn tininess_after_rounding() {
        let num = |sig: u128, exp| Num {
            sign: false,
            exp,
            sig,
        };
        // 2^-126 - 2^-150 = 0x7fffff.8 subnormal ulps: rounds (tie to even) to the smallest normal,
        // but is exact with 24 bits and an unbounded exponent, so it is tiny: UF.
        let x = num((0x7f_ffff << 1) | 1, -150);
        assert_eq!(
            round_pack::<F32>(x, rm::RNE),
            Fp {
                bits: 0x0080_0000,
                flags: NX | UF
            }
        );
        // 0x7fffff.c subnormal ulps: a 24-bit rounding ties to 2^-126 too, so it is not tiny.
        let x = num((0x7f_ffff << 2) | 3, -151);
        assert_eq!(
            round_pack::<F32>(x, rm::RNE),
            Fp {
                bits: 0x0080_0000,
                flags: NX
            }
        );
        let x = num((0xff_ffff << 2) | 3, -152);
        assert_eq!(
            round_pack::<F32>(x, rm::RNE),
            Fp {
                bits: 0x0080_0000,
                flags: NX
            }
        );
        // Directed: 0xfffffe.8 × 2^-150 rounds up to 2^-126 but to 0xffffff × 2^-150 unbounded.
        let x = num((0xff_fffe << 1) | 1, -151);
        assert_eq!(
            round_pack::<F32>(x, rm::RUP),
            Fp {
                bits: 0x0080_0000,
                flags: NX | UF
            }
        );
        assert_eq!(
            round_pack::<F32>(x, rm::RTZ),
            Fp {
                bits: 0x007f_ffff,
                flags: NX | UF
            }
        );
        // Half: 0x3ff.8 subnormal ulps.
        let x = Num {
            sign: true,
            exp: -25,
            sig: (0x3ff << 1) | 1,
        };
        assert_eq!(
            round_pack::<F16>(x, rm::RNE),
            Fp {
                bits: 0x8400,
                flags: NX | UF
            }
        );
        assert_eq!(
            round_pack::<F16>(x, rm::RDN),
            Fp {
                bits: 0x8400,
                flags: NX | UF
            }
        );
        assert_eq!(
            round_pack::<F16>(x, rm::RUP),
            Fp {
                bits: 0x83ff,
                flags: NX | UF
            }
        );
        // An exact subnormal result is not an underflow.
        assert_eq!(round_pack::<F16>(num(3, -24), rm::RNE), Fp::exact(3));
    }

    #[test]
    fn integer_square_root() {
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        for k in 0..100_000u64 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            for n in [x, x >> (k % 64), k, u64::MAX - k, (k * k).wrapping_sub(1)] {
                assert_eq!(isqrt(n), n.isqrt(), "{n}");
            }
        }
    }

    #[test]
    fn to_int_table() {
        let cvt = |a, s, m| to_int::<F32>(a, s, m);
        assert_eq!(
            cvt(0x4f00_0000, true, rm::RNE),
            Fp {
                bits: 0x7fff_ffff,
                flags: NV
            }
        ); // 2^31
        assert_eq!(cvt(0xcf00_0000, true, rm::RNE), Fp::exact(0x8000_0000)); // -2^31
        assert_eq!(
            cvt(0xcf00_0001, true, rm::RNE),
            Fp {
                bits: 0x8000_0000,
                flags: NV
            }
        );
        assert_eq!(
            cvt(0x4f80_0000, false, rm::RNE),
            Fp {
                bits: u32::MAX,
                flags: NV
            }
        ); // 2^32
        assert_eq!(cvt(0x4f7f_ffff, false, rm::RNE), Fp::exact(0xffff_ff00));
        assert_eq!(cvt(0xbf00_0000, false, rm::RTZ), Fp { bits: 0, flags: NX }); // -0.5
        assert_eq!(cvt(0xbf00_0000, false, rm::RDN), Fp { bits: 0, flags: NV }); // -> -1
        assert_eq!(cvt(0xbf80_0000, false, rm::RTZ), Fp { bits: 0, flags: NV }); // -1
        assert_eq!(
            cvt(0x7fc0_0000, false, rm::RNE),
            Fp {
                bits: u32::MAX,
                flags: NV
            }
        );
        assert_eq!(
            cvt(0xff80_0000, true, rm::RNE),
            Fp {
                bits: 0x8000_0000,
                flags: NV
            }
        );
        assert_eq!(cvt(0x3fc0_0000, true, rm::RNE), Fp { bits: 2, flags: NX }); // 1.5
        assert_eq!(cvt(0x4020_0000, true, rm::RNE), Fp { bits: 2, flags: NX }); // 2.5
        assert_eq!(cvt(0x4020_0000, true, rm::RMM), Fp { bits: 3, flags: NX });
        assert_eq!(
            cvt(0xc020_0000, true, rm::RDN),
            Fp {
                bits: (-3i32) as u32,
                flags: NX
            }
        );
        assert_eq!(cvt(0x0000_0001, true, rm::RUP), Fp { bits: 1, flags: NX });
    }
}
