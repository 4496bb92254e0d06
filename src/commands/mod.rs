//! One module per subcommand of the `mclsim` tool.

pub mod fit_sensors;
pub mod import_recording;
pub mod localize;
pub mod profile;
pub mod run;
