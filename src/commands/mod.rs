//! One module per subcommand of the `mclsim` tool.

pub mod profile;
pub mod run;
