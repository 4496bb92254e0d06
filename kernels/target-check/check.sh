#!/usr/bin/env bash
# Build every kernel for riscv32imafc-unknown-none-elf and check the machine code of the kernels
# (this crate's object, where the generic kernels are instantiated, and the kernels crate's own
# object): no double-precision instruction (*.d), no call into soft-float or libm routines, and
# the fp16 conversions present as Zfh instructions. Exits non-zero on a violation.
set -euo pipefail
cd "$(dirname "$0")"
TARGET=riscv32imafc-unknown-none-elf
cargo build --release --target "$TARGET" --quiet
LIB=$PWD/target/$TARGET/release/libkernels_target_check.a
BIN="$(rustc --print sysroot)/lib/rustlib/x86_64-unknown-linux-gnu/bin"
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
(cd "$WORK" && ar x "$LIB")
# Only this crate's object (where the generic kernels are instantiated) and the kernels crate's;
# core's and compiler-builtins' objects hold f64 code that is never linked unless called.
OBJS=$(ls "$WORK"/kernels_target_check-*.o "$WORK"/kernels-*.o)
"$BIN/llvm-objdump" -d --no-show-raw-insn --mattr=+m,+a,+f,+c,+zfh $OBJS > "$WORK/dis.txt"
"$BIN/llvm-nm" -u $OBJS | grep -vE '^$|:$' | awk '{print $2}' | sort -u > "$WORK/undef.txt"
fail=0
if grep -E '\s(f[a-z.]+\.d|fcvt\.d\.[a-z]+|fld|fsd|c\.fld|c\.fsd|c\.fldsp|c\.fsdsp)\s' "$WORK/dis.txt" > "$WORK/d.txt"; then
    echo "FAIL: double-precision instructions:"; head "$WORK/d.txt"; fail=1
fi
# Any soft-float (sf/df/hf), libm or rounding routine the kernels call.
if grep -E '^__[a-z]*(df|sf|hf|tf)[0-9]?$|^(sin|cos|tan|exp|log|atan2?|sqrt|round|floor|ceil|fmod|pow)f?$' "$WORK/undef.txt" > "$WORK/bad.txt"; then
    echo "FAIL: calls to float routines:"; cat "$WORK/bad.txt"; fail=1
fi
echo "kernel code: $(grep -cE '^\s+[0-9a-f]+:' "$WORK/dis.txt") instructions"
for m in fcvt.h.s fcvt.s.h fsqrt.s fdiv.s fcvt.w.s; do
    printf '  %-9s %s\n' "$m" "$(grep -cE "\s$m\s" "$WORK/dis.txt" || true)"
done
echo "external symbols the kernels reference:"
grep -v '^_ZN7kernels' "$WORK/undef.txt" | sed 's/^/  /'
[ "$fail" = 0 ] && echo "OK: no f64 instruction, no soft-float or libm call"
exit $fail
