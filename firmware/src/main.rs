//! mclsim's MCL firmware for the emulated GAP9 cluster: the `kernels` crate plus a thin runtime.
//!
//! | module | what |
//! |---|---|
//! | [`image`] | the statics the host sees: mailbox `MCLSIM_MAILBOX`, L2 and L1 arenas |
//! | [`controller`] | core 8: configuration, memory plan, placement, one fork per update |
//! | [`team`] | fork/join through the event unit's dispatch FIFO and hardware barriers |
//! | [`step`] | one update on the workers: motion, observation, resampling, pose |
//! | [`likelihood`] | the robust model's table and cost map, built by the workers |
//! | [`stream`] | particles in L2 through double-buffered L1 chunks (DMA) |
//! | [`chunks`] | the streamed set's transfers, chunk cuts, double-buffered loads and stores |
//! | [`dma`] | DMA transfers and waits |
//! | [`hw`] | cluster registers: event unit, DMA, markers, console, end of computation |
//!
//! The interface with the host (mailbox fields, arena records, status codes, region ids, the
//! memory plan) is the `mailbox` crate, shared with the host runner `mclsim::mcl`.
//!
//! Start-up (`_start`): every core reads its id from `mhartid[4:0]`, takes a 1 KiB stack below
//! the top of L1 (core c's ends c KiB below the top), and calls `main_core`: core 8 runs the
//! controller, cores 0-7 serve forks as workers. If the host wrote no configuration
//! (`host_version` = 0, e.g. `mclsim run` of the bare image) core 0 says so on the console and
//! ends the run with status 3; the other cores sleep.
#![no_std]
#![no_main]

mod chunks;
mod controller;
mod dma;
mod hw;
mod image;
mod likelihood;
mod step;
mod stream;
mod team;

use core::arch::global_asm;

use mailbox::status;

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

#[no_mangle]
extern "C" fn main_core(core: u32) -> ! {
    if !image::configured() {
        if core == 0 {
            hw::print(
                "mclsim firmware: MCLSIM_MAILBOX holds no configuration; \
                 run it through the MCL runner (mclsim::mcl)\n",
            );
            image::set_output(|o| o.status = status::NOT_CONFIGURED);
            hw::exit(status::NOT_CONFIGURED);
        }
        hw::sleep_forever();
    }
    match core {
        team::CONTROLLER => controller::main(),
        0..team::CONTROLLER => team::worker_loop(core),
        _ => hw::sleep_forever(),
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hw::print("mclsim firmware: panic\n");
    image::set_output(|o| o.status = status::PANIC);
    hw::exit(status::PANIC)
}
