//! The firmware's statics that the host sees: the mailbox `MCLSIM_MAILBOX` (L2 `.data`, its
//! header filled in at link time with the arenas' addresses and sizes), the L2 arena
//! `MCLSIM_ARENA` (L2 `.bss`: inputs and outputs) and the L1 arena `MCLSIM_L1_ARENA` (`.l1`:
//! working buffers). Memory map of L1: the arena from 0x10000000, then the 9 stacks of
//! `mailbox::STACK_BYTES` at the top (core c's stack ends at the top minus c KiB; `_start` and
//! `link.x` use the same figures, and `link.x` checks that the arena stays below the stacks).
//!
//! The mailbox record is `mailbox::Mailbox`; the image here only differs in declaring the two
//! arena addresses as pointers (so the linker fills them in), with the same size and offsets on
//! this 32-bit target (checked at compile time).

use core::cell::UnsafeCell;
use core::mem::{offset_of, size_of};
use core::ptr::{addr_of, addr_of_mut};

use mailbox::{status, Config, Mailbox, Output, MAGIC, STACKS, STACK_BYTES, VERSION};
/// L1 arena bytes: all of L1 below the stacks.
pub const L1_ARENA_SIZE: usize = (128 * 1024 - STACKS * STACK_BYTES) as usize;
/// L2 arena bytes (code and data take the rest of the 1.5 MiB of shared L2).
pub const L2_ARENA_SIZE: usize = 1280 * 1024;

/// A static the cores and the host share; accessed through raw pointers only.
#[repr(transparent)]
pub struct Shared<T>(UnsafeCell<T>);

// SAFETY: the firmware's protocol (fork/join, barriers) orders every access.
unsafe impl<T> Sync for Shared<T> {}

/// An arena: 8-byte aligned bytes.
#[repr(C, align(8))]
pub struct Arena<const N: usize>([u8; N]);

/// The L2 arena.
#[no_mangle]
pub static MCLSIM_ARENA: Shared<Arena<L2_ARENA_SIZE>> =
    Shared(UnsafeCell::new(Arena([0; L2_ARENA_SIZE])));

/// The L1 arena.
#[no_mangle]
#[link_section = ".l1"]
pub static MCLSIM_L1_ARENA: Shared<Arena<L1_ARENA_SIZE>> =
    Shared(UnsafeCell::new(Arena([0; L1_ARENA_SIZE])));

/// `mailbox::Mailbox` with the arena addresses as pointers.
#[repr(C)]
pub struct MailboxImage {
    magic: u32,
    version: u32,
    l2_arena: *const u8,
    l2_arena_size: u32,
    l1_arena: *const u8,
    l1_arena_size: u32,
    config: Config,
    output: Output,
}

const _: () = {
    assert!(size_of::<MailboxImage>() == Mailbox::BYTES);
    assert!(offset_of!(MailboxImage, config) == Mailbox::CONFIG_OFFSET);
    assert!(offset_of!(MailboxImage, output) == Mailbox::OUTPUT_OFFSET);
};

/// The mailbox.
#[no_mangle]
pub static MCLSIM_MAILBOX: Shared<MailboxImage> = Shared(UnsafeCell::new(MailboxImage {
    magic: MAGIC,
    version: VERSION,
    l2_arena: addr_of!(MCLSIM_ARENA) as *const u8,
    l2_arena_size: L2_ARENA_SIZE as u32,
    l1_arena: addr_of!(MCLSIM_L1_ARENA) as *const u8,
    l1_arena_size: L1_ARENA_SIZE as u32,
    // SAFETY: all-zero words are a valid (unconfigured) configuration.
    config: unsafe { core::mem::zeroed() },
    output: Output {
        status: status::NOT_STARTED,
        error_detail: 0,
        error_needed: 0,
        error_available: 0,
        steps_done: 0,
        final_particles: 0,
        final_stride: 0,
    },
}));

/// The mailbox as its shared record.
pub fn mailbox() -> *mut Mailbox {
    MCLSIM_MAILBOX.0.get() as *mut Mailbox
}

/// Address of the L2 arena.
pub fn l2_arena() -> u32 {
    MCLSIM_ARENA.0.get() as u32
}

/// Address of the L1 arena.
pub fn l1_arena() -> u32 {
    MCLSIM_L1_ARENA.0.get() as u32
}

/// The configuration the host wrote.
pub fn config() -> Config {
    // SAFETY: the host writes the configuration before the cores start; nothing writes it after.
    unsafe { addr_of!((*mailbox()).config).read_volatile() }
}

/// True if the host wrote a configuration.
pub fn configured() -> bool {
    // SAFETY: as for `config`.
    unsafe { addr_of!((*mailbox()).config.host_version).read_volatile() != 0 }
}

/// Write the outputs (status last is the caller's business).
pub fn set_output(f: impl FnOnce(&mut Output)) {
    // SAFETY: only the controller (or a panicking core, which stops the run) writes the outputs.
    unsafe {
        let p = addr_of_mut!((*mailbox()).output);
        let mut o = p.read_volatile();
        f(&mut o);
        p.write_volatile(o);
    }
}
