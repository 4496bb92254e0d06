//! The update gate: a new observation is only used when the drone moved more than d_xy or
//! turned more than d_theta since the last filter update (paper, section III-C-2).
//!
//! The gate compares the current odometry pose with the one of the last update (straight-line
//! displacement, squared so there is no square root; rotation wrapped to [-pi, pi)). When it
//! opens it returns the odometry increment since that update, for the motion model, and
//! remembers the current pose.

use crate::math::wrap_angle;
use crate::motion::OdomIncrement;
use crate::params::MclParams;
use crate::particles::Pose;

/// Decides when to run a filter update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UpdateGate {
    last: Pose,
    d_xy_squared: f32,
    d_theta: f32,
}

impl UpdateGate {
    /// A gate whose last update happened at odometry pose `start`.
    pub fn new(start: Pose, d_xy: f32, d_theta: f32) -> Self {
        UpdateGate {
            last: start,
            d_xy_squared: d_xy * d_xy,
            d_theta,
        }
    }

    /// A gate with the thresholds of `params`.
    pub fn from_params(start: Pose, params: &MclParams) -> Self {
        Self::new(start, params.d_xy, params.d_theta)
    }

    /// The odometry pose of the last update.
    pub fn last(&self) -> Pose {
        self.last
    }

    /// True if `odom` is far enough from the last update (moved more than d_xy or turned more
    /// than d_theta).
    pub fn is_open(&self, odom: Pose) -> bool {
        let dx = odom.x - self.last.x;
        let dy = odom.y - self.last.y;
        let turn = wrap_angle(odom.yaw - self.last.yaw).abs();
        dx * dx + dy * dy > self.d_xy_squared || turn > self.d_theta
    }

    /// If the gate is open at `odom`, the increment since the last update (and `odom` becomes
    /// the last update); otherwise None.
    pub fn check(&mut self, odom: Pose) -> Option<OdomIncrement> {
        if self.is_open(odom) {
            let inc = OdomIncrement::between(self.last, odom);
            self.last = odom;
            Some(inc)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::PI;

    fn pose(x: f32, y: f32, yaw: f32) -> Pose {
        Pose { x, y, yaw }
    }

    #[test]
    fn opens_on_distance_or_rotation_only() {
        let mut g = UpdateGate::from_params(pose(1.0, 1.0, 0.0), &MclParams::default());
        assert_eq!(g.check(pose(1.06, 1.07, 0.05)), None); // 0.092 m, 0.05 rad
        assert_eq!(g.check(pose(1.0, 1.0, -0.099)), None);
        let inc = g.check(pose(1.08, 1.07, 0.0)).expect("0.106 m opens"); // 0.106 m
        assert!((inc.forward - 0.08).abs() < 1e-6 && (inc.lateral - 0.07).abs() < 1e-6);
        assert_eq!(g.last(), pose(1.08, 1.07, 0.0));
        // Measured from the new reference.
        assert_eq!(g.check(pose(1.1, 1.1, 0.0)), None);
        assert!(g.check(pose(1.08, 1.07, 0.11)).is_some());
        // Rotation across the +-pi seam is small.
        let mut g = UpdateGate::new(pose(0.0, 0.0, PI - 0.02), 0.1, 0.1);
        assert_eq!(g.check(pose(0.0, 0.0, -PI + 0.02)), None);
        assert!(g.check(pose(0.0, 0.0, -PI + 0.09)).is_some());
    }
}
