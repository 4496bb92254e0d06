//! The simulated sensors against the map and the fitted models.

use kernels::edt::{distance_transform, scratch_len};
use kernels::map::{DistanceMap, OccupancyGrid};
use kernels::observation::{log_likelihood, to_grid_beams, Beam, GridBeam, ObservationModel};
use kernels::particles::Pose;
use kernels::tof::{tof_beams, TofConfig};
use mclsim::eval::scenarios::standard;
use mclsim::scenario::maze::world;

#[test]
fn beams_of_simulated_frames_end_on_walls_at_the_true_pose() {
    let map = world();
    let g = map.geometry;
    let grid = OccupancyGrid::new(g, &map.cells).unwrap();
    let mut out = vec![0f32; DistanceMap::<f32>::storage_len(&g)];
    let mut scratch = vec![0u32; scratch_len(&g)];
    let dm = distance_transform(&grid, 1.5, &mut out, &mut scratch).unwrap();
    let seq = standard(&map, 0).truncated(20.0);
    let model = ObservationModel::new(0.1, &dm);
    let cfg = TofConfig::default();
    let (mut at_truth, mut off, mut n) = (0.0f64, 0.0f64, 0usize);
    for f in &seq.frames {
        let mut beams = [Beam::default(); 16];
        let nb = tof_beams(f.front.as_ref(), f.rear.as_ref(), &cfg, &mut beams);
        let mut gb = [GridBeam::default(); 16];
        let ng = to_grid_beams(&beams[..nb], &dm, &mut gb);
        let p = f.truth.unwrap();
        at_truth += log_likelihood(p, &dm, &gb[..ng], &model) as f64 / ng.max(1) as f64;
        let q = Pose { x: p.x + 0.3, ..p };
        off += log_likelihood(q, &dm, &gb[..ng], &model) as f64 / ng.max(1) as f64;
        n += 1;
    }
    let (at_truth, off) = (at_truth / n as f64, off / n as f64);
    // At the true pose the mean beam ends within ~2 cm of a wall: exponent > -0.2 per beam.
    assert!(
        at_truth > -0.2,
        "per-beam log-likelihood at the truth {at_truth}, 0.3 m off {off}"
    );
    assert!(off < 3.0 * at_truth, "truth {at_truth} off {off}");
}
