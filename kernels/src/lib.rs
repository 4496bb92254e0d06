//! no_std Monte Carlo Localization kernels (motion, observation, resampling, pose).
#![no_std]

#[cfg(test)]
extern crate std;

pub mod f16;
pub mod math;
pub mod rng;
