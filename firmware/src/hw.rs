//! The cluster's registers as the firmware uses them (pulp-cluster-map.md; the emulator's
//! `devices::event_unit`, `devices::dma` and `memory` document the same offsets):
//!
//! - event unit, each core's own view at 0x10204000: event mask (0x00, 0x04 AND-NOT, 0x08 OR),
//!   wait and clear (0x3C), dispatch FIFO (0x80) and team mask (0x84), barriers at
//!   0x200 + 0x20 n (+0x00 participants, +0x0C target, +0x1C trigger, wait and clear);
//! - DMA, each core's own channel at 0x10204400: CMD (+0x0; a load allocates an id, stores
//!   give the command word, TCDM address, external address and for 2D the row length and
//!   stride), STATUS (+0x4; busy ids, a store of 1 << id frees it); completion raises event 8
//!   on the issuing core;
//! - emulator markers (0x102000F8 begin, 0x102000FC end region id), console (0x102000F0),
//!   end of computation (0x10200000).
//!
//! Every access is an `asm!` load or store without `nomem`, so the compiler neither removes it
//! nor moves ordinary memory accesses across it: a barrier or a DMA wait orders the particle
//! loads and stores around it.

use core::arch::asm;

const EU: u32 = 0x1020_4000;
const DMA: u32 = 0x1020_4400;
const EOC: u32 = 0x1020_0000;
const CONSOLE: u32 = 0x1020_00f0;
const MARKER_BEGIN: u32 = 0x1020_00f8;
const MARKER_END: u32 = 0x1020_00fc;

/// Event line of DMA completions.
pub const EVT_DMA: u32 = 8;

#[inline(always)]
fn load(addr: u32) -> u32 {
    let v: u32;
    // SAFETY: a device register of the cluster (or, for the callers below, memory they own).
    unsafe { asm!("lw {v}, 0({a})", v = out(reg) v, a = in(reg) addr, options(nostack)) };
    v
}

#[inline(always)]
fn store(addr: u32, v: u32) {
    // SAFETY: a device register of the cluster.
    unsafe { asm!("sw {v}, 0({a})", v = in(reg) v, a = in(reg) addr, options(nostack)) };
}

#[inline(always)]
fn store_byte(addr: u32, v: u8) {
    // SAFETY: a device register of the cluster.
    unsafe { asm!("sb {v}, 0({a})", v = in(reg) v as u32, a = in(reg) addr, options(nostack)) };
}

/// Set these bits of this core's event mask.
#[inline(always)]
pub fn mask_or(bits: u32) {
    store(EU + 0x08, bits);
}

/// Clear these bits of this core's event mask.
#[inline(always)]
pub fn mask_and_not(bits: u32) {
    store(EU + 0x04, bits);
}

/// Sleep until an event of the mask has arrived; clear and return those events.
#[inline(always)]
pub fn wait_and_clear() -> u32 {
    load(EU + 0x3c)
}

/// Set the dispatch team (core mask).
#[inline(always)]
pub fn set_team(mask: u32) {
    store(EU + 0x84, mask);
}

/// Push a value to every core of the team.
#[inline(always)]
pub fn dispatch_push(v: u32) {
    store(EU + 0x80, v);
}

/// Pop this core's next dispatched value (sleeping while there is none).
#[inline(always)]
pub fn dispatch_pop() -> u32 {
    load(EU + 0x80)
}

/// Configure barrier `n`: the cores that must arrive and the cores it wakes.
#[inline(always)]
pub fn barrier_setup(n: u32, participants: u32, target: u32) {
    store(EU + 0x200 + 0x20 * n, participants);
    store(EU + 0x20c + 0x20 * n, target);
}

/// Arrive at barrier `n` and sleep until every participant has arrived.
#[inline(always)]
pub fn barrier_wait(n: u32) {
    let _ = load(EU + 0x21c + 0x20 * n);
}

/// Allocate a DMA transfer id (0xFFFF_FFFF if none is free).
#[inline(always)]
pub fn dma_alloc() -> u32 {
    load(DMA)
}

/// Write one command word of the transfer being set up.
#[inline(always)]
pub fn dma_word(v: u32) {
    store(DMA, v);
}

/// Ids of the transfers still in flight.
#[inline(always)]
pub fn dma_busy() -> u32 {
    load(DMA + 4)
}

/// Free a transfer id.
#[inline(always)]
pub fn dma_free(id: u32) {
    store(DMA + 4, 1 << id);
}

/// Begin region `id` on this core (emulator marker).
#[inline(always)]
pub fn region_begin(id: u32) {
    store(MARKER_BEGIN, id);
}

/// End region `id` on this core.
#[inline(always)]
pub fn region_end(id: u32) {
    store(MARKER_END, id);
}

/// Print a string on the console.
pub fn print(s: &str) {
    for b in s.bytes() {
        store_byte(CONSOLE, b);
    }
}

/// End the run with this exit code.
pub fn exit(code: u32) -> ! {
    store(EOC, code);
    loop {
        // SAFETY: waiting for the end of the run.
        unsafe { asm!("wfi", options(nomem, nostack)) };
    }
}

/// Sleep for good (a core with nothing to do).
pub fn sleep_forever() -> ! {
    loop {
        // SAFETY: sleeping.
        unsafe { asm!("wfi", options(nomem, nostack)) };
    }
}
