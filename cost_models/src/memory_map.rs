//! The GAP9/PULP cluster memory map (pulp-cluster-map.md, "Memory map"; gap9-timing.md, "Cluster").

/// Cluster TCDM (L1) base address (pulp-cluster-map.md).
pub const L1_BASE: u32 = 0x1000_0000;
/// Cluster TCDM size: 128 KiB (gap9-timing.md, MODEL).
pub const L1_SIZE: u32 = 128 * 1024;
/// Number of word-interleaved TCDM banks, bank = addr[5:2] (gap9-timing.md, MODEL).
pub const L1_BANKS: u32 = 16;

/// Cluster peripherals base (pulp-cluster-map.md).
pub const PERIPH_BASE: u32 = 0x1020_0000;
/// Size of the cluster peripheral window decoded by the emulator.
pub const PERIPH_SIZE: u32 = 0x1_0000;
/// Cluster control block offset within the peripherals (pulp-cluster-map.md).
pub const CLUSTER_CTRL: u32 = 0x000;
/// Timer offset (pulp-cluster-map.md).
pub const TIMER: u32 = 0x400;
/// Event unit, shared view (pulp-cluster-map.md).
pub const EVENT_UNIT_SHARED: u32 = 0x800;
/// Icache control (pulp-cluster-map.md).
pub const ICACHE_CTRL: u32 = 0x1400;
/// DMA shared port (pulp-cluster-map.md).
pub const DMA_SHARED: u32 = 0x1800;
/// Event unit, each core's own view (pulp-cluster-map.md).
pub const EVENT_UNIT_CORE: u32 = 0x4000;
/// DMA, each core's own channel (pulp-cluster-map.md).
pub const DMA_CORE: u32 = 0x4400;

/// L2 base: two 32 KiB private banks at 0x1C000000 and 0x1C008000, then 1.5 MiB interleaved at
/// 0x1C010000 (gap9-timing.md, MODEL; pulp-cluster-map.md).
pub const L2_BASE: u32 = 0x1c00_0000;
/// L2 private banks, 2 x 32 KiB.
pub const L2_PRIVATE_SIZE: u32 = 64 * 1024;
/// L2 shared interleaved size, 1.5 MiB.
pub const L2_SHARED_SIZE: u32 = 1536 * 1024;
/// Total L2 window.
pub const L2_SIZE: u32 = L2_PRIVATE_SIZE + L2_SHARED_SIZE;

/// Worker cores in the GAP9 cluster (gap9-timing.md, MODEL).
pub const WORKER_CORES: u32 = 8;
/// Cores in the cluster: 8 workers + the cluster controller, core 8 (gap9-timing.md, MODEL).
pub const CLUSTER_CORES: u32 = 9;

/// Base address of the RAM used by programs in the style of the official RISC-V ISA tests (they
/// link at 0x80000000). Not a GAP9 memory: an emulator convenience, off the GAP9 map.
pub const TEST_RAM_BASE: u32 = 0x8000_0000;
/// Default size of that RAM.
pub const TEST_RAM_SIZE: u32 = 16 * 1024 * 1024;
/// Largest size of that RAM: from 0x80000000 to the end of the 32-bit address space, 2 GiB.
pub const TEST_RAM_MAX: u32 = 0u32.wrapping_sub(TEST_RAM_BASE);
