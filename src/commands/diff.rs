//! `mclsim diff A.json B.json`: compare two runs (the `--json` outputs of `run`, `profile` or
//! `placement`; see `mclsim::diff`): per step and per function the cycles before and after, the
//! change, and the stall causes that changed most; `--flamegraph PATH` draws the differential
//! flame graph of the two runs' collapsed stacks (their `flame` fields: run or profile with
//! `--folded`, `--flamegraph` or `--flame-cores`).

use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// The first (before) JSON output of mclsim run, profile or placement.
    #[arg(value_name = "A.json")]
    first: PathBuf,
    /// The second (after) JSON output, of the same command.
    #[arg(value_name = "B.json")]
    second: PathBuf,
    /// Print the comparison as JSON.
    #[arg(long)]
    json: bool,
    /// Write the differential flame graph (SVG: widths are B's cycles, red grew, blue shrank)
    /// to PATH; both files need the profile by function, of one configuration each.
    #[arg(long, value_name = "PATH")]
    flamegraph: Option<PathBuf>,
}

fn side(path: &Path) -> Result<mclsim::diff::Side> {
    let text = mclsim::input::read_text(path, "a JSON output", mclsim::input::JSON_MAX)?;
    let v: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{}: not JSON: {e}", path.display()))?;
    mclsim::diff::read(&v).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

pub fn main(a: Args) -> Result<i32> {
    let (first, second) = (side(&a.first)?, side(&a.second)?);
    let c = mclsim::diff::compare(&first, &second).map_err(anyhow::Error::msg)?;
    if let Some(path) = &a.flamegraph {
        let pairs = c["pairs"].as_array().map_or(0, Vec::len);
        if pairs != 1 {
            bail!("--flamegraph: {pairs} configurations matched; the differential flame graph is of one");
        }
        let folded = |s: &mclsim::diff::Side, p: &PathBuf| {
            s.configs
                .iter()
                .find_map(|c| c.folded.clone())
                .with_context(|| {
                    format!(
                        "--flamegraph: {} has no profile by function (run it with --folded, \
                         --flamegraph or --flame-cores and --json)",
                        p.display()
                    )
                })
        };
        let (before, after) = (folded(&first, &a.first)?, folded(&second, &a.second)?);
        let title = format!(
            "{} -> {}: cycles by call stack",
            a.first.display(),
            a.second.display()
        );
        let svg = mclsim::flame::render::differential_svg(&before, &after, &title)
            .context("cannot draw the differential flame graph")?;
        std::fs::write(path, svg).with_context(|| format!("cannot write {}", path.display()))?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&c)?);
    } else {
        print!(
            "{}",
            mclsim::diff::render(
                &c,
                &a.first.display().to_string(),
                &a.second.display().to_string()
            )
        );
    }
    Ok(0)
}
