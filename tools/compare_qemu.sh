#!/usr/bin/env bash
# Emulator speed of mclsim against QEMU's TCG on the same program (a manual tool, not part of CI).
#
# Usage: tools/compare_qemu.sh [VARIANT...]        (default: int full)
#   int    benches/programs/mips.s assembled with INT_ONLY (integer, multiply, loads/stores,
#          branches: runs on mclsim before the F arithmetic lands)
#   full   benches/programs/mips.s as the criterion bench runs it (with flw, fmul.s, fmadd.s); when
#          mclsim cannot run it (no F arithmetic yet), only QEMU is timed and mclsim is reported
#          as SKIPPED
#   int-codepage, full-codepage   the same with CODE_PAGE_DATA: the data on the code's 4 KiB page,
#          so every store of the loop takes both emulators' self-modifying-code checks
# Environment: RUNS (timed runs per configuration, default 5); N1, N2 (the two outer-loop lengths,
#   default 40000 and 400000: 8.5 and 85 million instructions); QN1, QN2 (longer lengths for QEMU,
#   default 400000 and 10000000, since QEMU runs the loop so fast that N2 - N1 takes only a few
#   times its start-up jitter; QEMU is timed at both pairs); QEMU (default qemu-system-riscv32).
# Exit status: 0 when every variant was measured on both, 1 when mclsim skipped one, 2 on an error.
#
# What it does, per variant:
#  1. Assembles the program with the Rust toolchain's llc and rust-lld (llvm-tools, as
#     tests/common/mod.rs does), for mclsim (exit through `tohost`) and for QEMU's `virt` machine
#     (QEMU_VIRT: exit through the SiFive test device; see tests/programs/macros.inc), with each
#     outer-loop length.
#  2. Checks that the measured loop (from `outer` to `loop_end`) is byte-identical in all the ELFs.
#  3. Checks that both emulators execute the same number of instructions per outer iteration: mclsim
#     reports its retired instructions; QEMU runs two short programs one instruction per translation
#     block (-singlestep -d nochain,exec), so its log has one line per executed instruction.
#  4. Times each configuration RUNS times, interleaved, takes the median wall time, and computes
#     MIPS = (instructions(N2) - instructions(N1)) / (time(N2) - time(N1)), which removes the
#     start-up cost (process start, ELF load, QEMU machine creation) from both.
# QEMU runs with one vCPU under TCG (its default accelerator here): the guest code runs on one host
# thread, as mclsim's functional model does (QEMU's main-loop thread is idle meanwhile).
set -euo pipefail

die() {
    echo "compare_qemu.sh: $*" >&2
    exit 2
}

REPO=$(cd "$(dirname "$0")/.." && pwd)
RUNS=${RUNS:-5}
N1=${N1:-40000}
N2=${N2:-400000}
QN1=${QN1:-400000}
QN2=${QN2:-10000000}
QEMU=${QEMU:-qemu-system-riscv32}
VARIANTS=("$@")
[ ${#VARIANTS[@]} -gt 0 ] || VARIANTS=(int full)
for v in "${VARIANTS[@]}"; do
    case $v in int | full | int-codepage | full-codepage) ;;
    *) die "unknown variant '$v' (expected: int, full, int-codepage, full-codepage)" ;;
    esac
done
[ "$N2" -gt "$N1" ] || die "N2 ($N2) must be larger than N1 ($N1)"
[ "$QN2" -gt "$QN1" ] || die "QN2 ($QN2) must be larger than QN1 ($QN1)"

command -v "$QEMU" >/dev/null ||
    die "$QEMU not found: install QEMU (Debian/Ubuntu: apt-get install qemu-system-misc)"
command -v rustc >/dev/null || die "rustc not found (the Rust toolchain provides llc and rust-lld)"
HOST=$(rustc -vV | sed -n 's/^host: //p')
LLVM_BIN="$(rustc --print sysroot)/lib/rustlib/$HOST/bin"
for t in llc rust-lld llvm-objdump llvm-nm; do
    [ -x "$LLVM_BIN/$t" ] ||
        die "$t not found in $LLVM_BIN: run \`rustup component add llvm-tools\`"
done

(cd "$REPO" && cargo build --release --quiet --bin mclsim) || die "cargo build --release failed"
MCLSIM="${CARGO_TARGET_DIR:-$REPO/target}/release/mclsim"
[ -x "$MCLSIM" ] || die "$MCLSIM not found after cargo build"

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# assemble NAME DEFINE...: $WORK/NAME.elf from macros.inc + mips.s, each DEFINE ("SYM, VALUE")
# becoming a `.set` in front; same translation to LLVM module asm as tests/common/mod.rs.
assemble() {
    local name=$1
    shift
    {
        for d in "$@"; do echo ".set $d"; done
        cat "$REPO/tests/programs/macros.inc" "$REPO/benches/programs/mips.s"
    } | sed -e 's/#.*//' -e 's/\\/\\5C/g' -e 's/"/\\22/g' -e 's/.*/module asm "&"/' >"$WORK/$name.ll"
    "$LLVM_BIN/llc" -mtriple=riscv32 \
        -mattr=+m,+a,+f,+c,+zfh,+zicsr,+zifencei,+xcvalu,+xcvmem,+xcvsimd,+xcvelw,+xcvmac,+xcvbi,+xcvbitmanip \
        -filetype=obj -o "$WORK/$name.o" "$WORK/$name.ll" || die "llc failed for $name"
    "$LLVM_BIN/rust-lld" -flavor gnu -T "$REPO/tests/programs/link.ld" "$WORK/$name.o" \
        -o "$WORK/$name.elf" || die "link failed for $name"
}

# The bytes and disassembly of the measured loop, without addresses (branch targets by label).
loop_bytes() {
    local elf=$1 start stop
    start=$("$LLVM_BIN/llvm-nm" "$elf" | awk '$3 == "outer" { print "0x" $1 }')
    stop=$("$LLVM_BIN/llvm-nm" "$elf" | awk '$3 == "loop_end" { print "0x" $1 }')
    [ -n "$start" ] && [ -n "$stop" ] || die "no outer/loop_end symbols in $elf"
    "$LLVM_BIN/llvm-objdump" -d --start-address="$start" --stop-address="$stop" "$elf" |
        sed -n -e 's/0x[0-9a-f]* <\([a-z_]*\)>/<\1>/' -e 's/^ *[0-9a-f]*: *//p'
}

qemu_cmd() {
    echo "$QEMU" -machine virt -cpu rv32 -smp 1 -m 64M -nographic -bios none -kernel "$1"
}

# mclsim_instructions ELF: retired instructions of a passing run (empty output when it fails).
mclsim_instructions() {
    local out
    out=$("$MCLSIM" run --max-cycles 100000000000 "$1") || {
        echo "$out" | tail -n 1 >"$WORK/mclsim_failure"
        return 0
    }
    echo "$out" | awk '$1 == "all" { print $2 }'
}

# qemu_instructions ELF: instructions QEMU executes from the program's entry on (one log line per
# instruction with -singlestep; the lines below 0x80000000 are the reset vector in the boot ROM).
qemu_instructions() {
    local log=$WORK/qemu_exec.log
    rm -f "$log"
    timeout 60 $(qemu_cmd "$1") -singlestep -d nochain,exec -D "$log" </dev/null >/dev/null ||
        return 0
    awk '/^Trace/ { split($0, a, "/"); if (a[2] ~ /^8/) n++ } END { print n + 0 }' "$log"
}

now() { echo "$EPOCHREALTIME"; }

# time_run CMD...: wall seconds of one run; fails if the command fails.
time_run() {
    local t0 t1
    t0=$(now)
    "$@" </dev/null >/dev/null 2>&1 || return 1
    t1=$(now)
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.6f\n", b - a }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "host: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) CPUs"
echo "mclsim: $(git -C "$REPO" rev-parse --short HEAD)$(git -C "$REPO" diff --quiet || echo '+dirty') ($MCLSIM)"
echo "qemu: $("$QEMU" --version | head -n 1)"
echo "load before: $(uptime)"
echo "runs per configuration: $RUNS; outer iterations: mclsim $N1 and $N2, QEMU also $QN1 and $QN2"
echo

# mips_of INSTRUCTIONS FILE1 FILE2: MIPS from the median times in two files of timings.
mips_of() {
    local a b
    a=$(median <"$2")
    b=$(median <"$3")
    awk -v d="$1" -v a="$a" -v b="$b" 'BEGIN { printf "%.1f", d / (b - a) / 1e6 }'
}

# report LABEL INSTRUCTIONS FILE1 FILE2: one result line (no MIPS figure when the two medians
# differ by less than 50 ms, which start-up jitter can swamp).
report() {
    local a b result
    a=$(median <"$3")
    b=$(median <"$4")
    result=$(awk -v d="$2" -v a="$a" -v b="$b" 'BEGIN {
        if (b - a < 0.05) printf "(difference under 50 ms: too short to measure)"
        else printf "%7.1f MIPS", d / (b - a) / 1e6
    }')
    printf '%-32s median %7.4f s and %7.4f s (runs: %s) -> %s\n' "$1" "$a" "$b" \
        "$(sort -g "$4" | tr '\n' ' ')" "$result"
}

status=0
for v in "${VARIANTS[@]}"; do
    defs=()
    case $v in int*) defs+=("INT_ONLY, 1") ;; esac
    case $v in *-codepage) defs+=("CODE_PAGE_DATA, 1") ;; esac
    lengths=$(printf '%s\n' 2 4 "$N1" "$N2" "$QN1" "$QN2" | sort -nu)
    for n in $lengths; do
        assemble "$v-mclsim-$n" "${defs[@]}" "OUTER, $n"
        assemble "$v-qemu-$n" "${defs[@]}" "OUTER, $n" "QEMU_VIRT, 1"
    done

    # 2. The same loop everywhere.
    ref=$(loop_bytes "$WORK/$v-mclsim-$N1.elf")
    for n in $lengths; do
        for e in "$v-mclsim-$n" "$v-qemu-$n"; do
            [ "$(loop_bytes "$WORK/$e.elf")" = "$ref" ] ||
                die "$v: the loop in $e.elf differs from the one in $v-mclsim-$N1.elf"
        done
    done
    loop_len=$(echo "$ref" | wc -l)

    # 3. The same instruction counts.
    q2=$(qemu_instructions "$WORK/$v-qemu-2.elf")
    q4=$(qemu_instructions "$WORK/$v-qemu-4.elf")
    [ -n "$q2" ] && [ -n "$q4" ] ||
        die "$v: QEMU failed on the short program: $(qemu_cmd "$WORK/$v-qemu-2.elf")"
    per_outer=$(((q4 - q2) / 2))
    rm -f "$WORK/mclsim_failure"
    m2=$(mclsim_instructions "$WORK/$v-mclsim-2.elf")
    m4=$(mclsim_instructions "$WORK/$v-mclsim-4.elf")
    mclsim_ok=1
    if [ -z "$m2" ] || [ -z "$m4" ]; then
        echo "$v: mclsim SKIPPED: it does not run this program: $(cat "$WORK/mclsim_failure" 2>/dev/null)"
        echo "$v: loop of $loop_len instructions (outer..loop_end); $per_outer instructions per outer" \
            "iteration on QEMU (short runs, OUTER 2 and 4: $q2 and $q4 from the entry point on)"
        mclsim_ok=0
        status=1
    else
        [ $((q4 - q2)) -eq $((m4 - m2)) ] ||
            die "$v: instructions per outer iteration differ: mclsim $(((m4 - m2) / 2)), QEMU $per_outer"
        i1=$(mclsim_instructions "$WORK/$v-mclsim-$N1.elf")
        i2=$(mclsim_instructions "$WORK/$v-mclsim-$N2.elf")
        [ -n "$i1" ] && [ -n "$i2" ] || die "$v: mclsim failed on the long program"
        [ $((i2 - i1)) -eq $(((N2 - N1) * per_outer)) ] ||
            die "$v: mclsim's instruction counts do not scale with OUTER"
        echo "$v: loop of $loop_len instructions (outer..loop_end), byte-identical in every build;" \
            "$per_outer instructions per outer iteration on both emulators (short runs, OUTER 2 and 4:" \
            "mclsim $m2 and $m4, QEMU $q2 and $q4 from the entry point on; the start-up and exit code differ)"
        echo "$v: mclsim retires $i1 and $i2 instructions for OUTER = $N1 and $N2"
    fi

    # 4. Timing, interleaved.
    for r in $(seq "$RUNS"); do
        if [ $mclsim_ok = 1 ]; then
            for n in "$N1" "$N2"; do
                time_run "$MCLSIM" run --max-cycles 100000000000 "$WORK/$v-mclsim-$n.elf" \
                    >>"$WORK/t-$v-mclsim-$n" || die "$v: mclsim run failed"
            done
        fi
        for n in $(printf '%s\n' "$N1" "$N2" "$QN1" "$QN2" | sort -nu); do
            time_run timeout 600 $(qemu_cmd "$WORK/$v-qemu-$n.elf") >>"$WORK/t-$v-qemu-$n" ||
                die "$v: QEMU run failed: $(qemu_cmd "$WORK/$v-qemu-$n.elf")"
        done
    done
    d=$(((N2 - N1) * per_outer))
    dq=$(((QN2 - QN1) * per_outer))
    [ $mclsim_ok = 1 ] && report "$v: mclsim, OUTER $N1/$N2" $d "$WORK/t-$v-mclsim-$N1" "$WORK/t-$v-mclsim-$N2"
    report "$v: QEMU, OUTER $N1/$N2" $d "$WORK/t-$v-qemu-$N1" "$WORK/t-$v-qemu-$N2"
    report "$v: QEMU, OUTER $QN1/$QN2" $dq "$WORK/t-$v-qemu-$QN1" "$WORK/t-$v-qemu-$QN2"
    if [ $mclsim_ok = 1 ]; then
        m=$(mips_of $d "$WORK/t-$v-mclsim-$N1" "$WORK/t-$v-mclsim-$N2")
        q=$(mips_of $dq "$WORK/t-$v-qemu-$QN1" "$WORK/t-$v-qemu-$QN2")
        awk -v v="$v" -v m="$m" -v q="$q" 'BEGIN {
            printf "%s: mclsim %.1f MIPS, QEMU %.1f MIPS: mclsim / QEMU = %.3f (%s)\n", v, m, q, m / q,
                (m >= q ? "mclsim faster" : "QEMU faster")
        }'
    fi
    echo
done
echo "load after: $(uptime)"
exit $status
