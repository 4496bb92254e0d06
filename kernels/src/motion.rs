//! The motion model: sample each particle's new pose from the odometry increment plus Gaussian
//! noise (the prediction step of MCL, the paper's p(x_t | x_{t-1}, u_t) with sigma_odom).
//!
//! The increment between two odometry poses is expressed in the frame of the earlier one
//! (forward, lateral, rotation). Each particle applies it in its own heading frame after adding
//! independent noise to each component:
//!
//! ```text
//! f = forward + s_f n1,  l = lateral + s_l n2,  r = rotation + s_r n3
//! x += cos(yaw) f - sin(yaw) l,  y += sin(yaw) f + cos(yaw) l,  yaw = wrap(yaw + r)
//! ```
//!
//! n1, n2 come from one Box-Muller pair and n3 from a single Box-Muller output, drawn from the
//! counter-based generator at (particle index, [`STREAM_MOTION_XY`]) and
//! (particle index, [`STREAM_MOTION_YAW`]); so the result does not depend on which core handles
//! which particle. Per particle: one sine/cosine pair of the yaw, two 32-bit draws, one
//! [`normal_pair`] and one [`normal`], about 180 instructions in all.

use crate::math::{sincos, wrap_angle};
use crate::particles::{ParticleWrite, Pose};
use crate::rng::{normal, normal_pair, StepRng, STREAM_MOTION_XY, STREAM_MOTION_YAW};

/// The motion between two odometry poses, in the frame of the first one.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct OdomIncrement {
    /// Displacement along the earlier heading, metres.
    pub forward: f32,
    /// Displacement to the left of the earlier heading, metres.
    pub lateral: f32,
    /// Change of heading, radians in [-pi, pi).
    pub rotation: f32,
}

impl OdomIncrement {
    /// The increment that takes odometry pose `prev` to `cur`.
    pub fn between(prev: Pose, cur: Pose) -> Self {
        let dx = cur.x - prev.x;
        let dy = cur.y - prev.y;
        let (s, c) = sincos(prev.yaw);
        OdomIncrement {
            forward: c * dx + s * dy,
            lateral: c * dy - s * dx,
            rotation: wrap_angle(cur.yaw - prev.yaw),
        }
    }

    /// `pose` moved by this increment (no noise).
    pub fn apply(&self, pose: Pose) -> Pose {
        let (s, c) = sincos(pose.yaw);
        Pose {
            x: pose.x + (c * self.forward - s * self.lateral),
            y: pose.y + (s * self.forward + c * self.lateral),
            yaw: wrap_angle(pose.yaw + self.rotation),
        }
    }
}

/// Standard deviations of the odometry noise, per update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionNoise {
    /// Forward noise, metres.
    pub sigma_forward: f32,
    /// Lateral noise, metres.
    pub sigma_lateral: f32,
    /// Rotation noise, radians.
    pub sigma_rotation: f32,
}

impl Default for MotionNoise {
    /// The paper's sigma_odom = (0.1 m, 0.1 m, 0.1 rad).
    fn default() -> Self {
        MotionNoise {
            sigma_forward: 0.1,
            sigma_lateral: 0.1,
            sigma_rotation: 0.1,
        }
    }
}

/// One particle's new pose: `pose` moved by `inc` plus noise from the draws `xy_bits` (forward and
/// lateral) and `yaw_bits` (rotation).
#[inline(always)]
pub fn sample_pose(
    pose: Pose,
    inc: &OdomIncrement,
    noise: &MotionNoise,
    xy_bits: u32,
    yaw_bits: u32,
) -> Pose {
    let (n1, n2) = normal_pair(xy_bits);
    let n3 = normal(yaw_bits);
    let f = inc.forward + noise.sigma_forward * n1;
    let l = inc.lateral + noise.sigma_lateral * n2;
    let r = inc.rotation + noise.sigma_rotation * n3;
    let (s, c) = sincos(pose.yaw);
    Pose {
        x: pose.x + (c * f - s * l),
        y: pose.y + (s * f + c * l),
        yaw: wrap_angle(pose.yaw + r),
    }
}

/// The motion kernel: move every particle of the view by `inc` with noise. `first_index` is the
/// global index of the view's first particle (it keys the random draws), so core k passes the
/// window of its own particles and the index where that window starts.
pub fn predict<P: ParticleWrite>(
    parts: &mut P,
    first_index: usize,
    inc: &OdomIncrement,
    noise: &MotionNoise,
    rng: &StepRng,
) {
    for i in 0..parts.len() {
        let g = (first_index + i) as u32;
        let p = sample_pose(
            parts.pose(i),
            inc,
            noise,
            rng.bits(g, STREAM_MOTION_XY),
            rng.bits(g, STREAM_MOTION_YAW),
        );
        parts.set_pose(i, p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::PI;
    use crate::particles::{ParticleRead, SoaMut};
    use crate::rng::Rng;
    use std::vec;

    #[test]
    fn increment_round_trips_between_poses() {
        let a = Pose {
            x: 1.0,
            y: -2.0,
            yaw: 3.0,
        };
        let b = Pose {
            x: 0.7,
            y: -1.6,
            yaw: -3.0,
        };
        let inc = OdomIncrement::between(a, b);
        assert!((inc.rotation - (-6.0 + 2.0 * PI)).abs() < 1e-6, "{inc:?}");
        let c = inc.apply(a);
        assert!((c.x - b.x).abs() < 1e-6 && (c.y - b.y).abs() < 1e-6);
        assert!((c.yaw - b.yaw).abs() < 1e-6);
        // Pure forward motion along a heading of 90 degrees moves +y.
        let inc = OdomIncrement {
            forward: 1.0,
            lateral: 0.0,
            rotation: 0.0,
        };
        let p = inc.apply(Pose {
            x: 0.0,
            y: 0.0,
            yaw: PI / 2.0,
        });
        assert!(p.x.abs() < 1e-6 && (p.y - 1.0).abs() < 1e-6);
    }

    #[test]
    fn noise_statistics_match_sigma_odom_in_the_particle_frame() {
        let n = 100_000usize;
        let yaw0 = 0.7f32;
        let (mut x, mut y) = (vec![2.0f32; n], vec![-1.0f32; n]);
        let (mut t, mut w) = (vec![yaw0; n], vec![1.0f32; n]);
        let mut parts = SoaMut::new(&mut x, &mut y, &mut t, &mut w);
        let inc = OdomIncrement {
            forward: 0.3,
            lateral: -0.1,
            rotation: 0.2,
        };
        let noise = MotionNoise {
            sigma_forward: 0.1,
            sigma_lateral: 0.05,
            sigma_rotation: 0.08,
        };
        predict(&mut parts, 0, &inc, &noise, &Rng::new(11).step(1));
        // Back into the start frame: forward/lateral components.
        let (s0, c0) = ((yaw0 as f64).sin(), (yaw0 as f64).cos());
        let mut f = vec![0.0f64; n];
        let mut l = vec![0.0f64; n];
        let mut r = vec![0.0f64; n];
        for i in 0..n {
            let p = parts.pose(i);
            let dx = p.x as f64 - 2.0;
            let dy = p.y as f64 + 1.0;
            f[i] = c0 * dx + s0 * dy;
            l[i] = c0 * dy - s0 * dx;
            r[i] = p.yaw as f64 - yaw0 as f64;
        }
        let stats = |v: &[f64]| {
            let m = v.iter().sum::<f64>() / n as f64;
            let var = v.iter().map(|a| (a - m) * (a - m)).sum::<f64>() / n as f64;
            (m, var.sqrt())
        };
        let cov = |a: &[f64], b: &[f64]| {
            let (ma, sa) = stats(a);
            let (mb, sb) = stats(b);
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - ma) * (y - mb))
                .sum::<f64>()
                / n as f64
                / sa
                / sb
        };
        for (name, v, mean, sd) in [
            ("forward", &f, 0.3, 0.1),
            ("lateral", &l, -0.1, 0.05),
            ("rotation", &r, 0.2, 0.08),
        ] {
            let (m, s) = stats(v);
            // 5 standard errors of the mean and of the sd.
            let se = sd / (n as f64).sqrt();
            assert!((m - mean).abs() < 5.0 * se + 1e-6, "{name} mean {m}");
            assert!(
                (s - sd).abs() < 5.0 * se / 2f64.sqrt() + 1e-6,
                "{name} sd {s}"
            );
        }
        assert!(cov(&f, &l).abs() < 0.02 && cov(&f, &r).abs() < 0.02 && cov(&l, &r).abs() < 0.02);
    }

    #[test]
    fn yaw_is_wrapped_and_draws_follow_the_global_index() {
        let n = 64usize;
        let make = || {
            (
                vec![0.0f32; n],
                vec![0.0f32; n],
                vec![PI - 0.01; n],
                vec![1.0f32; n],
            )
        };
        let inc = OdomIncrement {
            forward: 0.0,
            lateral: 0.0,
            rotation: 0.5,
        };
        let rng = Rng::new(1).step(0);
        let (mut x, mut y, mut t, mut w) = make();
        let mut all = SoaMut::new(&mut x, &mut y, &mut t, &mut w);
        predict(&mut all, 0, &inc, &MotionNoise::default(), &rng);
        for i in 0..n {
            assert!((-PI..PI).contains(&all.pose(i).yaw));
        }
        // The same particles through two windows with their global offsets.
        let (mut x2, mut y2, mut t2, mut w2) = make();
        let mut split = SoaMut::new(&mut x2, &mut y2, &mut t2, &mut w2);
        predict(
            &mut split.window(0, 20),
            0,
            &inc,
            &MotionNoise::default(),
            &rng,
        );
        predict(
            &mut split.window(20, n),
            20,
            &inc,
            &MotionNoise::default(),
            &rng,
        );
        for i in 0..n {
            assert_eq!(all.pose(i), split.pose(i));
        }
    }
}
