//! Shared resources of the GAP9 cluster (gap9-timing.md, "Cluster"; pulp-cluster-map.md).

/// TCDM access latency in cycles from a cluster core (RTL: 1 cycle).
pub const TCDM_LATENCY: u64 = 1;
/// Cycles one TCDM bank is held by a granted request; a losing requester retries the next cycle
/// (EST: round-robin arbitration, about +1 cycle for each losing requester per cycle).
pub const TCDM_BANK_BUSY: u64 = 1;

/// L2 access latency from a cluster core: cluster interconnect 2 + AXI 12 = 14 cycles, not
/// pipelined (MODEL).
pub const L2_LATENCY: u64 = 14;
/// Number of L2 shared banks (MODEL: 1.5 MiB interleaved in 4 banks).
pub const L2_BANKS: u32 = 4;

/// Latency of a cluster-peripheral register access (event unit, DMA, timer, control)
/// (EST: the peripheral interconnect is one hop from the cores, as for the TCDM, plus a register
/// stage).
pub const PERIPH_LATENCY: u64 = 2;

/// Latency of the RAM at 0x80000000 used by RISC-V test programs (not a GAP9 memory: modelled as
/// single-cycle, like TCDM without banks).
pub const TEST_RAM_LATENCY: u64 = 1;

/// Shared FPU instances; core i uses instance i % 4 (MODEL).
pub const FPU_INSTANCES: u32 = 4;
/// FPU add/mul/fma/convert latency in pipeline stages (MODEL: latency 1).
pub const FPU_LATENCY: u64 = 1;
/// Cycles an FPU instance is occupied per operation (MODEL: one issue per cycle per instance).
pub const FPU_OCCUPANCY: u64 = 1;

/// fp32 divide/square-root: latency and occupancy of the cluster's single shared unit (MODEL).
pub const FDIV_F32: u64 = 14;
/// fp16 divide/square-root: latency and occupancy (MODEL).
pub const FDIV_F16: u64 = 10;

/// Instruction cache size: 4 KiB shared by the cores (MODEL).
pub const ICACHE_BYTES: u32 = 4096;
/// Ways of the instruction cache (MODEL).
pub const ICACHE_WAYS: u32 = 4;
/// Line size of the instruction cache (MODEL).
pub const ICACHE_LINE: u32 = 16;
/// Cycles to refill a line from L2 on a miss (MODEL / EST: about 18-20 cycles; the middle of the
/// range is taken).
pub const ICACHE_REFILL: u64 = 19;

/// Cycles from a core's event-unit wait to its sleep request (MODEL: about 6).
pub const EU_SLEEP_REQUEST: u64 = 6;
/// Cycles to re-clock a core once its event arrives (MODEL: 2).
pub const EU_WAKEUP: u64 = 2;
/// Values the event unit's dispatch FIFO holds for a core (RTL params: `DISP_FIFO_DEPTH` = 8 in
/// the PULP event unit, `event_unit_top` of event_unit_flex, which `pulp_cluster` instantiates
/// with its default; pulp-cluster-map.md). `hw_dispatch` has no overflow management: a push into
/// a full FIFO overwrites a value not yet popped.
pub const DISPATCH_FIFO_DEPTH: u32 = 8;
/// Cycles from the last core reaching a hardware barrier to every participant running again,
/// whatever the number of cores (MODEL / papers: about 11).
pub const BARRIER: u64 = 11;

/// DMA bandwidth on the 64-bit AXI side, bytes per cycle (RTL params + MODEL: about 8 B/cycle).
pub const DMA_BYTES_PER_CYCLE: u32 = 8;
/// Largest DMA burst in bytes (RTL params: 256 B).
pub const DMA_BURST: u32 = 256;
/// Transfer ids of the DMA: transfers that can be outstanding (pulp-cluster-map.md: 16 ids).
pub const DMA_IDS: u32 = 16;
/// Cycles from a pushed command to the first data beat: one L2 access latency (MODEL: the AXI
/// read goes to L2 like a core's access).
pub const DMA_SETUP: u64 = L2_LATENCY;
