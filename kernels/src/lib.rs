//! no_std Monte Carlo Localization kernels (motion, observation, resampling, pose).
#![no_std]

#[cfg(test)]
extern crate std;

pub mod edt;
pub mod f16;
pub mod map;
pub mod math;
pub mod particles;
pub mod partition;
pub mod rng;
