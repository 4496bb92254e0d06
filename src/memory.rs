//! The memory planner (the paper's Fig. 8): whether a configuration fits the firmware's memory,
//! where its buffers go and how many bytes it has to spare or lacks, and how many particles fit
//! for a map of a given size. Every answer comes from the firmware's own plan
//! (`mailbox::plan::plan`, which the firmware checks again on what the host wrote) in the arenas
//! the firmware image declares ([`crate::mcl::capacity`]: L1 and L2 less the firmware's stacks,
//! code, data and mailbox), so `mclsim memory`, `mclsim profile`'s refusals and the firmware
//! agree by construction.
//!
//! The map goes in L1 when it fits there beside everything else, else in L2 (as
//! [`crate::profile::measure`] places it); a configuration fits if either does.

use crate::mcl::RunConfig;
use kernels::map::GridGeometry;
use kernels::params::ObsModel;
use kernels::variant::Variant;
use mailbox::plan::{plan, Capacity, Layout, Memory, PlanError, Shape};
use mailbox::{MapPlacement, ParticleLayout, ParticlePlacement};

/// A configuration to place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Query {
    pub variant: Variant,
    pub particles: u32,
    pub cores: u32,
    pub placement: ParticlePlacement,
    pub layout: ParticleLayout,
    /// Updates whose inputs and outputs the host writes into L2 before the run.
    pub steps: u32,
    /// Beam slots per update (both sensors).
    pub max_beams: u32,
    pub geometry: GridGeometry,
    /// Distance map truncation, metres.
    pub r_max: f32,
    /// The observation model: the robust one adds its table (L1) and its cost map (w h + 1
    /// bytes, in the arena of the map: `mailbox::plan`).
    pub obs_model: ObsModel,
}

/// Where a configuration that fits puts its buffers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fit {
    /// Where the map goes.
    pub map_at: MapPlacement,
    /// The plan (every buffer's offset and size; arena bytes used).
    pub layout: Layout,
    /// The arenas' sizes.
    pub capacity: Capacity,
}

impl Fit {
    /// Bytes left in the L1 and L2 arenas.
    pub fn spare(&self) -> (u32, u32) {
        (
            self.capacity.l1 - self.layout.l1_total,
            self.capacity.l2 - self.layout.l2_total,
        )
    }
}

/// The shape of `q` with the map at `map_at`, through the mailbox configuration the host would
/// write for the run [`crate::profile::config`] makes (so the firmware's own field checks apply).
fn shape(q: &Query, map_at: MapPlacement) -> Result<Shape, PlanError> {
    let run = RunConfig {
        particles_at: q.placement,
        layout: q.layout,
        map_at,
        obs_model: q.obs_model,
        ..RunConfig::new(q.variant, q.cores)
    };
    Shape::from_config(&run.mailbox_config_for(
        q.particles,
        q.steps,
        q.max_beams,
        &q.geometry,
        q.r_max,
    ))
}

/// Place `q` in arenas of `cap`: the map in L1 if it fits there, else in L2. When neither fits,
/// the error is the map-in-L2 plan's (the smallest footprint: what it needs and lacks).
pub fn fit(q: &Query, cap: &Capacity) -> Result<Fit, PlanError> {
    let with_map = |map_at| plan(&shape(q, map_at)?, cap);
    let (map_at, layout) = match with_map(MapPlacement::L1) {
        Ok(l) => (MapPlacement::L1, l),
        Err(_) => (MapPlacement::L2, with_map(MapPlacement::L2)?),
    };
    Ok(Fit {
        map_at,
        layout,
        capacity: *cap,
    })
}

/// By how many bytes a refused configuration misses (`needed - available` of its arena), or
/// `None` for a refusal that is not about size.
pub fn shortfall(e: &PlanError) -> Option<(Memory, u64)> {
    match *e {
        PlanError::NoFit {
            memory,
            needed,
            available,
        } => Some((memory, needed as u64 - available as u64)),
        _ => None,
    }
}

/// The most particles (a multiple of 8, at most 1,048,576) of `q`'s configuration that fit, and
/// where the map then goes; `None` if not even 8 fit.
pub fn max_particles(q: &Query, cap: &Capacity) -> Option<(u32, MapPlacement)> {
    let fits = |n: u32| {
        fit(
            &Query {
                particles: 8 * n,
                ..*q
            },
            cap,
        )
        .ok()
    };
    // Blocks of 8 particles: the largest count k in 1..=2^17 with fits(k).
    let (mut lo, mut hi) = (0u32, 1 << 17);
    fits(1)?;
    while lo < hi {
        let mid = (lo + hi).div_ceil(2);
        if fits(mid).is_some() {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    fits(lo).map(|f| (8 * lo, f.map_at))
}

/// A square map of `area` m^2 at `resolution` m per cell (side rounded up to whole cells).
pub fn square_map(area: f64, resolution: f32) -> Option<GridGeometry> {
    let side = (area.sqrt() / resolution as f64).ceil();
    if !(1.0..=kernels::map::MAX_SIDE as f64).contains(&side) {
        return None;
    }
    GridGeometry::new(side as u32, side as u32, resolution, 0.0, 0.0).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn query(particles: u32, placement: ParticlePlacement) -> Query {
        Query {
            variant: Variant::Fp32,
            particles,
            cores: 8,
            placement,
            layout: ParticleLayout::Aos,
            steps: 1,
            max_beams: 16,
            geometry: GridGeometry::new(80, 80, 0.05, 0.0, 0.0).unwrap(),
            r_max: 1.5,
            obs_model: ObsModel::Gaussian,
        }
    }

    #[test]
    fn the_robust_model_counts_its_table_and_cost_map() {
        let cap = Capacity {
            l1: 121_856,
            l2: 1_400_000,
        };
        let g = query(1024, ParticlePlacement::L1);
        let r = Query {
            obs_model: ObsModel::ROBUST,
            ..g
        };
        let (fg, fr) = (fit(&g, &cap).unwrap(), fit(&r, &cap).unwrap());
        assert_eq!((fg.map_at, fr.map_at), (MapPlacement::L1, MapPlacement::L1));
        // One f32 table (1,025 bytes) and one cost map of 80 x 80 + 1 bytes, 8-byte aligned.
        assert_eq!(fr.layout.table.len, 1025);
        assert_eq!(fr.layout.l1_cost_map.len, 6401);
        let grown = fr.layout.l1_total - fg.layout.l1_total;
        assert!((1025 + 6401..1025 + 6401 + 16).contains(&grown), "{grown}");
        assert_eq!(fr.layout.l2_total, fg.layout.l2_total);
    }

    #[test]
    fn the_largest_count_fits_and_eight_more_do_not() {
        let cap = Capacity {
            l1: 121_856,
            l2: 1_400_000,
        };
        for placement in ParticlePlacement::ALL {
            let q = query(0, placement);
            let (n, _) = max_particles(&q, &cap).unwrap();
            assert!(fit(&query(n, placement), &cap).is_ok(), "{placement:?} {n}");
            let e = fit(&query(n + 8, placement), &cap).unwrap_err();
            assert!(shortfall(&e).is_some(), "{placement:?}: {e}");
        }
    }
}
