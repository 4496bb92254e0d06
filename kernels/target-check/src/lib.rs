//! Every kernel instantiated for every variant and both layouts, as `#[no_mangle]` functions, so
//! that `check.sh` can disassemble the riscv32 code and prove it has no double-precision
//! instruction and no soft-float/libm call.
#![no_std]

use kernels::driver::{run_step, DrawSplit, StepInput, StepReport, StepScratch};
use kernels::edt::distance_transform;
use kernels::gate::UpdateGate;
use kernels::map::{DistanceMap, MapError, OccupancyGrid};
use kernels::observation::Beam;
use kernels::particles::{AosBuffers, Pose, Record, SoaBuffers};
use kernels::tof::{tof_beams, TofConfig, TofFrame};
use kernels::variant::{Fp16Qm, Fp32, Fp32Qm, VariantTypes};

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

macro_rules! step_fns {
    ($soa:ident, $aos:ident, $v:ty) => {
        /// One step with the SoA layout.
        #[no_mangle]
        pub fn $soa(
            bufs: &mut SoaBuffers<'_, <$v as VariantTypes>::State>,
            input: &StepInput<'_, '_, <$v as VariantTypes>::Cell>,
            cores: usize,
            by_source: bool,
            scratch: &mut StepScratch<'_>,
        ) -> StepReport {
            let split = if by_source {
                DrawSplit::BySource
            } else {
                DrawSplit::ByDestination
            };
            run_step(bufs, input, cores, split, scratch)
        }
        /// One step with the AoS layout.
        #[no_mangle]
        pub fn $aos(
            bufs: &mut AosBuffers<'_, <$v as VariantTypes>::State>,
            input: &StepInput<'_, '_, <$v as VariantTypes>::Cell>,
            cores: usize,
            by_source: bool,
            scratch: &mut StepScratch<'_>,
        ) -> StepReport {
            let split = if by_source {
                DrawSplit::BySource
            } else {
                DrawSplit::ByDestination
            };
            run_step(bufs, input, cores, split, scratch)
        }
    };
}

step_fns!(step_fp32_soa, step_fp32_aos, Fp32);
step_fns!(step_fp32qm_soa, step_fp32qm_aos, Fp32Qm);
step_fns!(step_fp16qm_soa, step_fp16qm_aos, Fp16Qm);

/// Distance transforms for both cell types.
#[no_mangle]
pub fn edt_f32<'a>(
    grid: &OccupancyGrid,
    r_max: f32,
    out: &'a mut [f32],
    scratch: &mut [u32],
) -> Result<DistanceMap<'a, f32>, MapError> {
    distance_transform(grid, r_max, out, scratch)
}

/// See [`edt_f32`].
#[no_mangle]
pub fn edt_u8<'a>(
    grid: &OccupancyGrid,
    r_max: f32,
    out: &'a mut [u8],
    scratch: &mut [u32],
) -> Result<DistanceMap<'a, u8>, MapError> {
    distance_transform(grid, r_max, out, scratch)
}

/// Beams from two frames.
#[no_mangle]
pub fn beams(front: &TofFrame, rear: &TofFrame, cfg: &TofConfig, out: &mut [Beam]) -> usize {
    tof_beams(Some(front), Some(rear), cfg, out)
}

/// The update gate.
#[no_mangle]
pub fn gate(g: &mut UpdateGate, odom: Pose) -> bool {
    g.check(odom).is_some()
}

/// Keep the record type referenced.
#[no_mangle]
pub fn record_size() -> usize {
    core::mem::size_of::<Record<kernels::fp16::F16>>()
}

/// The per-core kernels alone, for reading their inner loops.
pub mod per_core {
    use kernels::fp16::F16;
    use kernels::map::DistanceMap;
    use kernels::motion::{predict, MotionNoise, OdomIncrement};
    use kernels::observation::{weigh, GridBeam, ObservationModel};
    use kernels::particles::SoaMut;
    use kernels::rng::StepRng;

    /// Observation, fp32.
    #[no_mangle]
    pub fn observe_fp32_soa(
        p: &mut SoaMut<'_, f32>,
        m: &DistanceMap<'_, f32>,
        b: &[GridBeam],
        o: &ObservationModel,
    ) {
        weigh(p, m, b, o)
    }
    /// Observation, fp32qm.
    #[no_mangle]
    pub fn observe_fp32qm_soa(
        p: &mut SoaMut<'_, f32>,
        m: &DistanceMap<'_, u8>,
        b: &[GridBeam],
        o: &ObservationModel,
    ) {
        weigh(p, m, b, o)
    }
    /// Motion, fp32.
    #[no_mangle]
    pub fn predict_fp32_soa(
        p: &mut SoaMut<'_, f32>,
        first: usize,
        inc: &OdomIncrement,
        n: &MotionNoise,
        r: &StepRng,
    ) {
        predict(p, first, inc, n, r)
    }
    /// Motion, fp16.
    #[no_mangle]
    pub fn predict_fp16_soa(
        p: &mut SoaMut<'_, F16>,
        first: usize,
        inc: &OdomIncrement,
        n: &MotionNoise,
        r: &StepRng,
    ) {
        predict(p, first, inc, n, r)
    }
}
