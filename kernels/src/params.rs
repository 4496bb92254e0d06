//! The algorithm parameters of the paper (section IV-A) in one place, with its values as
//! defaults: sigma_odom = (0.1 m, 0.1 m, 0.1 rad), sigma_obs = 2.0, r_max = 1.5 m,
//! d_xy = 0.1 m, d_theta = 0.1 rad, on a 0.05 m grid.
//!
//! The unit of sigma_obs: the paper gives none. Here it is metres, like the distance transform
//! (DESIGN.md: "EDT in metres"). Read that way the beam end-point model is very flat: a beam
//! ending r_max = 1.5 m from any obstacle still keeps exp(-1.5^2 / 8) = 0.75 of the likelihood
//! of a perfect hit, so 16 beams separate the best from the worst particle by a factor of at most
//! e^4.5 = 90 per update. If the lineage's distance transform was in cells instead, sigma_obs =
//! 2 cells = 0.1 m, four hundred times sharper in the exponent (factor e^112 per beam at
//! r_max, so most weights underflow to the floor of [`crate::math::exp`], and to zero in f16).
//! Pass `sigma_obs = 0.1` to test that reading; the kernels do not care.
//!
//! The decision, from the likelihood's behaviour on the simulated flights (`mclsim localize`,
//! README: a sweep of sigma_obs from 0.1 to 2.0 m): read in metres, 2.0 is so flat that nothing
//! converges; read in cells (0.1 m) it locks onto the first good match. Localization therefore
//! uses 0.35 m by default (`DEFAULT_SIGMA_OBS` of the host runner). These defaults keep the
//! paper's 2.0, which `mclsim profile` uses (its cycles depend on the value only through the
//! data-dependent paths, such as a degenerate resampling plan).

use crate::motion::MotionNoise;

/// Map resolution used in all the paper's experiments, metres per cell.
pub const PAPER_RESOLUTION: f32 = 0.05;

/// Filter parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MclParams {
    /// Odometry noise (forward, lateral in metres; rotation in radians), one standard deviation
    /// per update.
    pub sigma_odom: MotionNoise,
    /// Standard deviation of the beam end-point model, metres (see the module doc).
    pub sigma_obs: f32,
    /// Truncation distance of the distance transform, metres.
    pub r_max: f32,
    /// Update gate: minimum displacement since the last update, metres.
    pub d_xy: f32,
    /// Update gate: minimum rotation since the last update, radians.
    pub d_theta: f32,
}

impl Default for MclParams {
    fn default() -> Self {
        MclParams {
            sigma_odom: MotionNoise::default(),
            sigma_obs: 2.0,
            r_max: 1.5,
            d_xy: 0.1,
            d_theta: 0.1,
        }
    }
}
