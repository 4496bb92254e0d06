//! One module per subcommand of the `mclsim` tool.

pub mod diff;
pub mod fit_sensors;
pub mod gate;
pub mod import_recording;
pub mod localize;
pub mod memory;
pub mod observe;
pub mod placement;
pub mod power;
pub mod profile;
pub mod run;
pub mod shard;
pub mod values;

/// Print JSON `rows`: one pretty-printed array (`--json`), or one compact object per line
/// (`--json-lines`, for jq and pandas).
pub fn print_rows(rows: &[serde_json::Value], lines: bool) -> anyhow::Result<()> {
    if lines {
        for r in rows {
            println!("{}", serde_json::to_string(r)?);
        }
    } else {
        println!("{}", serde_json::to_string_pretty(rows)?);
    }
    Ok(())
}
