//! The interface between the host and the MCL firmware of the emulated GAP9 cluster, shared by
//! both sides so that neither can drift from the other: the firmware links it for riscv32, the
//! host runner (`mclsim::mcl`) for the host.
//!
//! | module | what |
//! |---|---|
//! | [`layout`] | the mailbox (ELF symbol [`SYMBOL`]) field by field, with offsets, and its codes |
//! | [`records`] | the per-step records in the arena (odometry and beams in, pose out) |
//! | [`regions`] | marker region ids (per-step, per-core cycles) |
//! | [`status`] | status codes the firmware reports |
//! | [`plan`] | the memory plan: where every buffer goes, and whether it fits (the footprint) |
//!
//! How a run goes: the host loads the firmware ELF, reads the mailbox header (arena addresses
//! and sizes, written at link time), checks its configuration with [`plan::plan`], writes the
//! inputs into the L2 arena at the offsets of the plan and the configuration into the mailbox,
//! and starts the cluster. The firmware checks the same configuration with the same function,
//! refuses it with a status if it does not fit, otherwise runs the steps and writes the
//! per-step outputs into the arena and the final status into the mailbox.
//!
//! Every record is a sequence of little-endian 32-bit words (`u32` or `f32`), `#[repr(C)]` with
//! no padding, so its layout is the same on the 32-bit target and on a 64-bit host; the host
//! converts records to and from bytes with `write_le` / `read_le`.
#![no_std]

pub mod layout;
pub mod plan;
pub mod records;
pub mod regions;
pub mod status;

pub use layout::{
    Config, Header, Mailbox, MapPlacement, Output, ParticleLayout, ParticlePlacement, MAX_BEAMS,
    STACKS, STACK_BYTES,
};

/// The ELF symbol of the mailbox.
pub const SYMBOL: &str = "MCLSIM_MAILBOX";
/// Magic word of the mailbox header: the bytes "MCLM".
pub const MAGIC: u32 = u32::from_le_bytes(*b"MCLM");
/// Version of this interface; the host writes the version it speaks into
/// [`Config::host_version`].
pub const VERSION: u32 = 5;

/// A 32-bit word of a record: `u32` or `f32` (by its bits).
pub trait Word: Copy {
    /// The word's bits.
    fn to_word(self) -> u32;
    /// The value of these bits.
    fn from_word(w: u32) -> Self;
}

impl Word for u32 {
    fn to_word(self) -> u32 {
        self
    }
    fn from_word(w: u32) -> Self {
        w
    }
}

impl Word for f32 {
    fn to_word(self) -> u32 {
        self.to_bits()
    }
    fn from_word(w: u32) -> Self {
        f32::from_bits(w)
    }
}

/// A `#[repr(C)]` record of 32-bit words with `WORDS`, `BYTES`, `write_le` and `read_le`, and a
/// compile-time check that it has no padding.
macro_rules! word_record {
    (
        $(#[$m:meta])*
        pub struct $name:ident {
            $( $(#[$fm:meta])* pub $f:ident : $t:ty ),* $(,)?
        }
    ) => {
        $(#[$m])*
        #[repr(C)]
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $name {
            $( $(#[$fm])* pub $f: $t ),*
        }

        impl $name {
            /// Number of 32-bit words.
            pub const WORDS: usize = [$(stringify!($f)),*].len();
            /// Size in bytes.
            pub const BYTES: usize = Self::WORDS * 4;

            /// The record as little-endian bytes into `out[..BYTES]`.
            pub fn write_le(&self, out: &mut [u8]) {
                let mut i = 0;
                $(
                    out[i..i + 4].copy_from_slice(&$crate::Word::to_word(self.$f).to_le_bytes());
                    i += 4;
                )*
                let _ = i;
            }

            /// The record from little-endian bytes `b[..BYTES]`.
            pub fn read_le(b: &[u8]) -> Self {
                let mut i = 0;
                $(
                    let $f = <$t as $crate::Word>::from_word(u32::from_le_bytes([
                        b[i], b[i + 1], b[i + 2], b[i + 3],
                    ]));
                    i += 4;
                )*
                let _ = i;
                $name { $($f),* }
            }
        }

        const _: () = assert!(core::mem::size_of::<$name>() == $name::BYTES);
    };
}
pub(crate) use word_record;
