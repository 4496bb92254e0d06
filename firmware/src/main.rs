//! mclsim's bare-metal firmware for the emulated GAP9 cluster.
//!
//! Start-up (`_start`): every core reads its core id from `mhartid[4:0]`, takes a 1 KiB stack
//! below the top of L1, and calls `main_core`. For now core 0 runs a small self-checking demo
//! (integer and float work, console output) and ends the run through the cluster's
//! end-of-computation register; the other cores sleep in `wfi`. The MCL step driver replaces the
//! demo with the kernel issue.
#![no_std]
#![no_main]

use core::arch::global_asm;
use core::ptr::write_volatile;

global_asm!(
    r#"
    .section .text.start, "ax"
    .globl _start
_start:
    csrr t0, mhartid
    andi t0, t0, 0x1f
    la sp, __stack_top
    slli t1, t0, 10
    sub sp, sp, t1
    mv a0, t0
    call main_core
1:  wfi
    j 1b
"#
);

/// End-of-computation register of the cluster control block: a store ends the run with that code.
const EOC: *mut u32 = 0x1020_0000 as *mut u32;
/// Console register of the emulator: each byte stored is printed.
const CONSOLE: *mut u8 = 0x1020_00f0 as *mut u8;

fn print(s: &str) {
    for b in s.bytes() {
        // SAFETY: a device register of the emulated cluster.
        unsafe { write_volatile(CONSOLE, b) };
    }
}

fn print_u32(mut v: u32) {
    let mut buf = [0u8; 10];
    let mut n = 0;
    loop {
        buf[n] = b'0' + (v % 10) as u8;
        n += 1;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    while n > 0 {
        n -= 1;
        // SAFETY: a device register of the emulated cluster.
        unsafe { write_volatile(CONSOLE, buf[n]) };
    }
}

fn exit(code: u32) -> ! {
    // SAFETY: a device register of the emulated cluster.
    unsafe { write_volatile(EOC, code) };
    loop {
        core::hint::spin_loop();
    }
}

/// Integer and float work with a known answer: the sum of squares 1..=n, in u32 and in f32.
fn demo(n: u32) -> (u32, f32) {
    let mut si = 0u32;
    let mut sf = 0.0f32;
    for k in 1..=n {
        si = si.wrapping_add(k * k);
        let x = core::hint::black_box(k as f32);
        sf += x * x;
    }
    (si, sf)
}

#[no_mangle]
extern "C" fn main_core(core: u32) -> u32 {
    if core != 0 {
        return 0; // back to _start, which sleeps
    }
    let n = core::hint::black_box(1000);
    let (si, sf) = demo(n);
    let expected = n * (n + 1) * (2 * n + 1) / 6;
    print("mclsim firmware: sum of squares 1..");
    print_u32(n);
    print(" = ");
    print_u32(si);
    print(" (f32: ");
    print_u32(sf as u32);
    print(")\n");
    // f32 has a 24-bit significand: the float sum is exact up to 2^24 and then accumulates
    // rounding errors of at most n/2 ulp, under 1e-4 relative for n = 1000.
    let close = (sf - expected as f32).abs() <= expected as f32 * 1e-4;
    exit(if si == expected && close { 0 } else { 1 })
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    print("firmware panic\n");
    exit(101)
}
