//! Cluster peripherals with behaviour beyond plain storage: the event unit and the DMA. They are
//! reached through the bus's peripheral window; they answer from the accessing core's local time
//! and report wake-ups and completions to the machine, which owns the clocks.

pub mod dma;
pub mod event_unit;
