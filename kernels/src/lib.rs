//! no_std Monte Carlo Localization kernels (motion, observation, resampling, pose).
#![no_std]

#[cfg(test)]
extern crate std;

pub mod driver;
pub mod edt;
pub mod f16;
pub mod gate;
pub mod init;
pub mod map;
pub mod math;
pub mod motion;
pub mod observation;
pub mod params;
pub mod particles;
pub mod partition;
pub mod pose;
pub mod resampling;
pub mod rng;
pub mod tof;
pub mod variant;
