//! no_std Monte Carlo Localization kernels (motion, observation, resampling, pose).
//! The kernels arrive with the kernel issue; this crate is the placeholder of the workspace layout.
#![no_std]
