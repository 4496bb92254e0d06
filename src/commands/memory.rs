//! `mclsim memory`: the memory planner (the paper's Fig. 8). Without `--check`: for each
//! variant, placement and map area (square maps at `--resolution`), the most particles that fit
//! the firmware's arenas and where the map then goes. With `--check`: whether each configuration
//! of the lists fits, where its buffers go and by how many bytes it fits or misses, for the
//! built-in profile scenario's map or a user's map (`--map`). Every answer is the firmware's own
//! plan (`mclsim::memory`), so it agrees with `mclsim profile`'s refusals.

use super::values::{self, List, Named, Placement};
use anyhow::{bail, Result};
use kernels::map::GridGeometry;
use kernels::params::ObsModel;
use kernels::variant::Variant;
use mailbox::plan::{Capacity, Memory};
use mailbox::{MapPlacement, ParticleLayout, ParticlePlacement};
use mclsim::memory::{fit, max_particles, shortfall, square_map, Query};
use serde_json::json;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Answer for the configurations of the lists (--particles required) instead of the most
    /// particles per map area; exit status 0 if every one fits, 1 if one does not.
    #[arg(long, requires = "particles")]
    check: bool,
    /// Particle counts (with --check): a list, each a multiple of 8 from 8 to 1048576.
    #[arg(long, value_name = "N,...", value_parser = values::particles,
          allow_hyphen_values = true)]
    particles: Option<List<u32>>,
    /// Precision variants: a list of fp32, fp32qm, fp16qm.
    #[arg(long, value_name = "V,...", default_value = "fp32,fp32qm,fp16qm",
          value_parser = values::variants, allow_hyphen_values = true)]
    variant: List<Named<Variant>>,
    /// Where the particles live: a list of l1, l2, dma (not auto or paper, which profile
    /// resolves to one of them).
    #[arg(long, value_name = "P,...", default_value = "l1,l2,dma",
          value_parser = values::placements, allow_hyphen_values = true)]
    placement: List<Placement>,
    /// Particle layouts: a list of aos, soa.
    #[arg(long, value_name = "L,...", default_value = "aos", value_parser = values::layouts,
          allow_hyphen_values = true)]
    layout: List<Named<ParticleLayout>>,
    /// Observation models: a list of gaussian (Eq. 1) and robust (its likelihood table in L1
    /// and its cost map of w h + 1 bytes, in L1 when it fits there, else beside the map in L2).
    #[arg(long, value_name = "MODEL,...", default_value = "gaussian",
          value_parser = values::obs_models, allow_hyphen_values = true)]
    obs_model: List<Named<ObsModel>>,
    /// Worker core counts: a list, each 1 to 8 (each worker has its own beams and DMA buffers).
    #[arg(long, value_name = "N,...", default_value = "8", value_parser = values::workers,
          allow_hyphen_values = true)]
    cores: List<u32>,
    /// Updates whose inputs the host writes into L2 before the run, 1 to 64 (as profile's).
    #[arg(long, value_name = "K", default_value_t = 4,
          value_parser = clap::value_parser!(u32).range(1..=64))]
    steps: u32,
    /// Beams per sensor: a list of 4, 8, 16, 24, ..., 64 (both sensors: twice as many slots).
    #[arg(long, value_name = "B,...", default_value = "8", value_parser = values::beams,
          allow_hyphen_values = true)]
    beams: List<u32>,
    /// Map areas, m^2 (square maps): a list of numbers from 0.01 to 1000000.
    #[arg(long, value_name = "A,...", default_value = "1,4,16,31.2,64,128,256,512,1024",
          value_parser = values::areas, allow_hyphen_values = true, conflicts_with = "check")]
    areas: List<values::Area>,
    /// Metres per map cell of the square maps, 0.001 to 1.
    #[arg(long, value_name = "M", default_value_t = 0.05, value_parser = resolution,
          conflicts_with = "check")]
    resolution: f32,
    /// With --check: a map_server YAML map instead of the profile scenario's (4 m x 4 m, 80 x 80
    /// cells of 5 cm).
    #[arg(long, value_name = "MAP.yaml", requires = "check")]
    map: Option<PathBuf>,
    /// Write the most particles per map area as an SVG plot (the paper's Fig. 8).
    #[arg(long, value_name = "FILE.svg", conflicts_with = "check")]
    plot: Option<PathBuf>,
    /// Print the rows as one pretty-printed JSON array.
    #[arg(long, conflicts_with = "json_lines")]
    json: bool,
    /// Print the rows as JSON lines.
    #[arg(long)]
    json_lines: bool,
}

fn resolution(s: &str) -> Result<f32, String> {
    match s.parse::<f32>() {
        Ok(v) if (0.001..=1.0).contains(&v) => Ok(v),
        _ => Err(format!(
            "{s} is not a resolution: expected 0.001 to 1 m per cell"
        )),
    }
}

fn particle_placement(p: Placement) -> Result<ParticlePlacement> {
    Ok(match p {
        Placement::L1 => ParticlePlacement::L1,
        Placement::L2 => ParticlePlacement::L2,
        Placement::Dma => ParticlePlacement::L2Streamed,
        Placement::Auto | Placement::Paper => bail!(
            "--placement {p}: the planner answers for l1, l2 and dma (profile resolves auto and paper to one of them)"
        ),
    })
}

fn memory_name(m: Memory) -> &'static str {
    match m {
        Memory::L1 => "L1",
        Memory::L2 => "L2",
    }
}

fn map_name(m: MapPlacement) -> &'static str {
    match m {
        MapPlacement::L1 => "L1",
        MapPlacement::L2 => "L2",
    }
}

pub fn main(a: Args) -> Result<i32> {
    let placements: Vec<ParticlePlacement> = a
        .placement
        .iter()
        .map(|&p| particle_placement(p))
        .collect::<Result<_>>()?;
    let (geometry, r_max, map_label) = match &a.map {
        Some(p) => {
            let m = mclsim::scenario::map_io::read_map(p)?;
            (m.geometry, mclsim::profile::R_MAX, p.display().to_string())
        }
        None => (
            mclsim::profile::geometry(),
            mclsim::profile::R_MAX,
            "the profile scenario's map".into(),
        ),
    };
    let cap = mclsim::mcl::capacity().map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut queries = vec![];
    for &Named(variant) in a.variant.iter() {
        for &placement in &placements {
            for &Named(layout) in a.layout.iter() {
                for &cores in a.cores.iter() {
                    for &b in a.beams.iter() {
                        for &Named(obs_model) in a.obs_model.iter() {
                            queries.push(Query {
                                variant,
                                particles: 0,
                                cores,
                                placement,
                                layout,
                                steps: a.steps,
                                max_beams: 2 * b,
                                geometry,
                                r_max,
                                obs_model,
                            });
                        }
                    }
                }
            }
        }
    }
    if a.check {
        return check(&a, &queries, &cap, &map_label);
    }
    planner(&a, &queries, &cap)
}

/// ", robust" after a configuration's name for the robust model (Eq. 1, the default, unnamed).
fn model_suffix(q: &Query) -> String {
    match q.obs_model {
        ObsModel::Gaussian => String::new(),
        m => format!(", {}", m.name()),
    }
}

/// The common keys of a row.
fn keys(q: &Query) -> serde_json::Value {
    json!({"variant": q.variant.name(), "placement": mclsim::profile::placement_name(q.placement),
           "layout": q.layout.name(), "cores": q.cores, "beams_per_sensor": q.max_beams / 2,
           "steps": q.steps, "obs_model": q.obs_model.name()})
}

fn check(a: &Args, queries: &[Query], cap: &Capacity, map_label: &str) -> Result<i32> {
    let particles = a.particles.as_ref().expect("clap requires --particles");
    let mut rows = vec![];
    let mut all_fit = true;
    for q in queries {
        for &n in particles.iter() {
            let q = Query { particles: n, ..*q };
            let mut row = keys(&q);
            row["particles"] = json!(n);
            row["l1_arena"] = json!(cap.l1);
            row["l2_arena"] = json!(cap.l2);
            let name = format!(
                "{} {n} particles, {} cores, {}, {}, {} beams/sensor{}",
                q.variant.name(),
                q.cores,
                mclsim::profile::placement_name(q.placement),
                q.layout.name(),
                q.max_beams / 2,
                model_suffix(&q)
            );
            match fit(&q, cap) {
                Ok(f) => {
                    let (s1, s2) = f.spare();
                    row["fits"] = json!(true);
                    row["map"] = json!(map_name(f.map_at));
                    row["l1_used"] = json!(f.layout.l1_total);
                    row["l2_used"] = json!(f.layout.l2_total);
                    row["l1_spare"] = json!(s1);
                    row["l2_spare"] = json!(s2);
                    if !(a.json || a.json_lines) {
                        println!(
                            "{name}: fits, map in {}; L1 arena {} of {} bytes ({s1} spare), L2 arena {} of {} ({s2} spare)",
                            map_name(f.map_at),
                            f.layout.l1_total,
                            cap.l1,
                            f.layout.l2_total,
                            cap.l2
                        );
                    }
                }
                Err(e) => {
                    all_fit = false;
                    row["fits"] = json!(false);
                    row["reason"] = json!(e.to_string());
                    if let Some((m, short)) = shortfall(&e) {
                        row["short_of"] = json!(memory_name(m));
                        row["short_bytes"] = json!(short);
                    }
                    if !(a.json || a.json_lines) {
                        let by = shortfall(&e)
                            .map(|(m, b)| format!(" ({b} bytes short in {})", memory_name(m)))
                            .unwrap_or_default();
                        println!("{name}: does not fit: {e}{by}");
                    }
                }
            }
            rows.push(row);
        }
    }
    if a.json || a.json_lines {
        super::print_rows(&rows, a.json_lines)?;
    } else {
        println!(
            "(map: {map_label}; arenas: L1 {} of the 128 KiB TCDM and L2 {} of the 1.5 MiB, the rest holds the firmware's stacks, code, data and mailbox)",
            cap.l1, cap.l2
        );
    }
    Ok(if all_fit { 0 } else { 1 })
}

fn planner(a: &Args, queries: &[Query], cap: &Capacity) -> Result<i32> {
    let mut rows = vec![];
    let mut series: Vec<(String, Vec<(f64, f64)>)> = vec![];
    for q in queries {
        let mut points = vec![];
        for &values::Area(area) in a.areas.iter() {
            let Some(g): Option<GridGeometry> = square_map(area, a.resolution) else {
                bail!(
                    "--areas {area}: a square map of {area} m^2 at {} m per cell has a side of 1 to {} cells",
                    a.resolution,
                    kernels::map::MAX_SIDE
                );
            };
            let best = max_particles(&Query { geometry: g, ..*q }, cap);
            let mut row = keys(q);
            row["area_m2"] = json!(area);
            row["map_cells"] = json!(g.cells());
            row["max_particles"] = json!(best.map_or(0, |b| b.0));
            row["map"] = json!(best.map(|b| map_name(b.1)));
            rows.push(row);
            if let Some((n, _)) = best {
                points.push((area, n as f64));
            }
        }
        series.push((
            format!(
                "{} {} {}{}",
                q.variant.name(),
                mclsim::profile::placement_name(q.placement),
                q.layout.name(),
                model_suffix(q)
            ),
            points,
        ));
    }
    if let Some(path) = &a.plot {
        mclsim::eval::plots::memory_figure(path, &series)?;
        eprintln!("wrote {}", path.display());
    }
    if a.json || a.json_lines {
        return super::print_rows(&rows, a.json_lines).map(|_| 0);
    }
    println!(
        "most particles that fit (multiple of 8; the map in L1 when it fits there too, else in L2), square maps at {} m per cell; arenas L1 {} and L2 {} bytes",
        a.resolution, cap.l1, cap.l2
    );
    print!("{:<28}", "configuration \\ area (m^2)");
    for &values::Area(x) in a.areas.iter() {
        print!(" {:>11}", x);
    }
    println!();
    for (q, chunk) in queries.iter().zip(rows.chunks(a.areas.len())) {
        print!(
            "{:<28}",
            format!(
                "{} {} {} {}c{}",
                q.variant.name(),
                mclsim::profile::placement_name(q.placement),
                q.layout.name(),
                q.cores,
                model_suffix(q)
            )
        );
        for r in chunk {
            let n = r["max_particles"].as_u64().unwrap_or(0);
            let cell = if n == 0 {
                "-".to_string()
            } else {
                format!("{n}{}", if r["map"] == "L2" { "*" } else { "" })
            };
            print!(" {cell:>11}");
        }
        println!();
    }
    println!("*: the map in L2; -: not even 8 particles fit");
    Ok(0)
}
