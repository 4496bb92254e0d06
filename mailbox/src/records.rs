//! The per-update records in the L2 arena (offsets in [`crate::plan::Layout`]):
//!
//! - `steps_in`: one [`StepIn`] per update (16 bytes): the odometry increment and how many of
//!   the update's beam slots are valid;
//! - `beams`: `max_beams` [`BeamIn`] slots per update (8 bytes each), update s at
//!   `s * max_beams`: beam end points in the drone frame, metres; the first `StepIn::beams`
//!   slots are used;
//! - `steps_out`: one [`StepOut`] per update (24 bytes), written by the firmware.
//!
//! The particle sets are structure-of-arrays: x, y, yaw and w, each an array of N values of the
//! variant's storage type (f32, or f16 bits for fp16qm), one after the other at
//! [`crate::plan::Layout::stride`] bytes. The distance map is `width * height + 1` cells of the
//! variant's cell type (f32 metres or u8 quantized over [0, r_max]) row by row, then the r_max
//! sentinel.

use kernels::motion::OdomIncrement;
use kernels::observation::Beam;
use kernels::particles::Pose;

use crate::word_record;

word_record! {
    /// One update's input.
    pub struct StepIn {
        /// Odometry increment: forward, metres.
        pub forward: f32,
        /// Odometry increment: lateral, metres.
        pub lateral: f32,
        /// Odometry increment: rotation, radians.
        pub rotation: f32,
        /// Valid beam slots of this update (at most `max_beams`).
        pub beams: u32,
    }
}

word_record! {
    /// One beam end point in the drone frame, metres.
    pub struct BeamIn {
        /// Forward.
        pub x: f32,
        /// Leftward.
        pub y: f32,
    }
}

word_record! {
    /// One update's output.
    pub struct StepOut {
        /// Pose estimate x, metres (valid if `flags & POSE_VALID`).
        pub x: f32,
        /// Pose estimate y, metres.
        pub y: f32,
        /// Pose estimate yaw, radians.
        pub yaw: f32,
        /// [`StepOut::POSE_VALID`], [`StepOut::DEGENERATE`].
        pub flags: u32,
        /// Total weight before resampling.
        pub total_weight: f32,
        /// The recovery's injection probability of this update (0: none injected; recovery
        /// off: always 0).
        pub p_inject: f32,
    }
}

impl StepIn {
    /// The odometry increment.
    pub fn increment(&self) -> OdomIncrement {
        OdomIncrement {
            forward: self.forward,
            lateral: self.lateral,
            rotation: self.rotation,
        }
    }
    /// The record of an increment with `beams` valid beams.
    pub fn new(inc: &OdomIncrement, beams: u32) -> Self {
        StepIn {
            forward: inc.forward,
            lateral: inc.lateral,
            rotation: inc.rotation,
            beams,
        }
    }
}

impl BeamIn {
    /// The kernel's beam.
    pub fn beam(&self) -> Beam {
        Beam {
            x: self.x,
            y: self.y,
        }
    }
    /// The record of a beam.
    pub fn new(b: &Beam) -> Self {
        BeamIn { x: b.x, y: b.y }
    }
}

impl StepOut {
    /// Flag: the pose estimate is valid (the total weight was positive).
    pub const POSE_VALID: u32 = 1;
    /// Flag: the resampling plan was degenerate (identity copy).
    pub const DEGENERATE: u32 = 2;

    /// The record of an update's results.
    pub fn new(pose: Option<Pose>, total_weight: f32, degenerate: bool, p_inject: f32) -> Self {
        let p = pose.unwrap_or_default();
        StepOut {
            x: p.x,
            y: p.y,
            yaw: p.yaw,
            flags: if pose.is_some() { Self::POSE_VALID } else { 0 }
                | if degenerate { Self::DEGENERATE } else { 0 },
            total_weight,
            p_inject,
        }
    }
    /// The pose estimate, if valid.
    pub fn pose(&self) -> Option<Pose> {
        (self.flags & Self::POSE_VALID != 0).then_some(Pose {
            x: self.x,
            y: self.y,
            yaw: self.yaw,
        })
    }
    /// True if the plan was degenerate.
    pub fn degenerate(&self) -> bool {
        self.flags & Self::DEGENERATE != 0
    }
}
