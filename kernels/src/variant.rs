//! The three precision variants of the paper (section IV-C) as types and as a runtime tag.
//!
//! | variant | particle state and weights | distance map | particle bytes (x2 buffers) | map bytes per cell |
//! |---|---|---|---|---|
//! | `fp32` | f32 | f32 | 32 | 5 (occupancy + f32 EDT) |
//! | `fp32qm` | f32 | u8 quantized over [0, r_max] | 32 | 2 |
//! | `fp16qm` | f16 (arithmetic in f32) | u8 | 16 | 2 |
//!
//! f16 ranges, for the record: positions keep 10 significant bits (8 mm steps between 8 and
//! 16 m), yaw 0.002 rad near pi. Weights are 1 after every resampling and multiplied by the
//! likelihood, at least exp(-K r_max^2 / (2 sigma_obs^2)) per update: with the defaults
//! (sigma_obs = 2 m, r_max = 1.5 m) that is exp(-4.5) for K = 16 beams and exp(-9) = 1.2e-4 for
//! K = 32, above the smallest normal f16 (6.1e-5). More beams or a sharper sigma_obs push weights
//! into f16 subnormals (down to 6e-8) and then to zero; an all-zero set resamples as the identity
//! ([`crate::resampling::Plan::degenerate`]).

use crate::fp16::F16;
use crate::map::DistanceCell;
use crate::particles::Real;

/// A precision variant at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variant {
    /// f32 particles, f32 distance map.
    Fp32,
    /// f32 particles, u8 distance map.
    Fp32Qm,
    /// f16 particles and weights, u8 distance map.
    Fp16Qm,
}

impl Variant {
    /// All variants, in the paper's order.
    pub const ALL: [Variant; 3] = [Variant::Fp32, Variant::Fp32Qm, Variant::Fp16Qm];

    /// The paper's name.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Fp32 => "fp32",
            Variant::Fp32Qm => "fp32qm",
            Variant::Fp16Qm => "fp16qm",
        }
    }

    /// The variant of a name (as printed by [`Variant::name`]).
    pub fn from_name(name: &str) -> Option<Variant> {
        Variant::ALL.into_iter().find(|v| v.name() == name)
    }

    /// Bytes per value of the particle state.
    pub fn state_bytes(self) -> usize {
        match self {
            Variant::Fp32 => <<Fp32 as VariantTypes>::State as Real>::BYTES,
            Variant::Fp32Qm => <<Fp32Qm as VariantTypes>::State as Real>::BYTES,
            Variant::Fp16Qm => <<Fp16Qm as VariantTypes>::State as Real>::BYTES,
        }
    }

    /// Bytes per particle, double-buffered (4 values, 2 buffers).
    pub fn particle_bytes(self) -> usize {
        8 * self.state_bytes()
    }

    /// Bytes per distance-map cell.
    pub fn distance_cell_bytes(self) -> usize {
        match self {
            Variant::Fp32 => <<Fp32 as VariantTypes>::Cell as DistanceCell>::BYTES,
            Variant::Fp32Qm => <<Fp32Qm as VariantTypes>::Cell as DistanceCell>::BYTES,
            Variant::Fp16Qm => <<Fp16Qm as VariantTypes>::Cell as DistanceCell>::BYTES,
        }
    }

    /// Bytes per map cell: one occupancy byte plus the distance cell.
    pub fn map_bytes_per_cell(self) -> usize {
        1 + self.distance_cell_bytes()
    }
}

/// The storage types of a variant, for code generic over variants.
pub trait VariantTypes {
    /// Particle state and weight storage.
    type State: Real;
    /// Distance map cell.
    type Cell: DistanceCell;
    /// The runtime tag.
    const VARIANT: Variant;
}

/// fp32: f32 particles, f32 distance map.
#[derive(Clone, Copy, Debug)]
pub struct Fp32;
/// fp32qm: f32 particles, u8 distance map.
#[derive(Clone, Copy, Debug)]
pub struct Fp32Qm;
/// fp16qm: f16 particles and weights, u8 distance map.
#[derive(Clone, Copy, Debug)]
pub struct Fp16Qm;

impl VariantTypes for Fp32 {
    type State = f32;
    type Cell = f32;
    const VARIANT: Variant = Variant::Fp32;
}
impl VariantTypes for Fp32Qm {
    type State = f32;
    type Cell = u8;
    const VARIANT: Variant = Variant::Fp32Qm;
}
impl VariantTypes for Fp16Qm {
    type State = F16;
    type Cell = u8;
    const VARIANT: Variant = Variant::Fp16Qm;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_figures_match_the_paper() {
        assert_eq!(Variant::Fp32.particle_bytes(), 32);
        assert_eq!(Variant::Fp16Qm.particle_bytes(), 16);
        assert_eq!(Variant::Fp32.map_bytes_per_cell(), 5);
        assert_eq!(Variant::Fp32Qm.map_bytes_per_cell(), 2);
        for v in Variant::ALL {
            assert_eq!(Variant::from_name(v.name()), Some(v));
        }
        assert_eq!(Variant::from_name("fp64"), None);
    }
}
