//! `examples/gap9-mcl` (a GAP SDK-style C application over the kernels' C ABI) gives the same
//! bits on the emulated cluster as `kernels::driver` run natively: the test builds it with its
//! Makefile (`make all platform=mclsim`: `sdk/bin/mclsim-cc`, the staticlib of
//! `mclsim-kernels-capi` for riscv32imafc-unknown-none-elf), runs it with `mclsim run --cores 9`
//! (8 workers), for each variant (fp32, fp32qm, fp16qm: `VARIANT=...`), and compares each
//! update's pose estimate and resampling plan and the checksum of the final particle set with
//! `driver::run_step` on the inputs of `examples/gap9-mcl/scenario.h`, rebuilt here, and the
//! robust observation it runs once on the final set (the table and its cost map filled by the 8
//! workers, the weighed set) with `kernels::robust::{fill, cost_map_fill, weigh}`. (Without `make`, it runs the Makefile's two
//! commands itself.) Each variant is also built for GAP9's ABI (`ISA=gap9`: the library for
//! riscv32imc + Zfinx/Zhinx, ilp32, the C code by `mclsim-cc --isa gap9`) and run with
//! `mclsim run --isa gap9`: the same bits.

use std::path::{Path, PathBuf};
use std::process::Command;

use kernels::driver::{run_step, DrawSplit, StepInput, StepScratch};
use kernels::edt::{distance_transform, scratch_len};
use kernels::map::{DistanceCell, GridGeometry, OccupancyGrid, FREE, OCCUPIED};
use kernels::motion::{MotionNoise, OdomIncrement};
use kernels::observation::{to_grid_beams, Beam, GridBeam, ObservationModel};
use kernels::particles::{AosBuffers, AosMut, DoubleBuffer, Pose, Record};
use kernels::partition::block_count;
use kernels::pose::PoseSums;
use kernels::rng::Rng;
use kernels::robust::{cost_map_fill, fill, weigh, CostMap, RobustParams, TableModel, TableSpec};
use kernels::variant::{Fp16Qm, Fp32, Fp32Qm, VariantTypes};

// scenario.h, in Rust.
const MAP_W: usize = 40;
const MAP_H: usize = 40;
const N: usize = 1024;
const UPDATES: u32 = 4;
const SEED: u32 = 42;
const CORES: usize = 8;
const ROBUST_SIGMA: f32 = 0.35;
const BEAMS: [(f32, f32); 16] = [
    (0.62, -0.21),
    (0.65, -0.15),
    (0.67, -0.09),
    (0.68, -0.03),
    (0.68, 0.03),
    (0.67, 0.09),
    (0.65, 0.15),
    (0.62, 0.21),
    (-0.55, 0.19),
    (-0.58, 0.13),
    (-0.60, 0.08),
    (-0.61, 0.03),
    (-0.61, -0.03),
    (-0.60, -0.08),
    (-0.58, -0.13),
    (-0.55, -0.19),
];

fn cell(i: usize, j: usize) -> u8 {
    let wall = i == 0 || j == 0 || i == MAP_W - 1 || j == MAP_H - 1;
    let inner = i == 26 && (5..20).contains(&j);
    let boxed = (10..14).contains(&i) && (24..30).contains(&j);
    if wall || inner || boxed {
        OCCUPIED
    } else {
        FREE
    }
}

fn fnv1a(bytes: &[u8]) -> u32 {
    bytes.iter().fold(2_166_136_261u32, |h, &b| {
        (h ^ b as u32).wrapping_mul(16_777_619)
    })
}

/// The lines main.c prints that carry results: `update K pose ... plan ...`, `checksum ...` and
/// `robust table ... costs ... weighed ...`.
fn native<V: VariantTypes>() -> Vec<String> {
    let g = GridGeometry::new(MAP_W as u32, MAP_H as u32, 0.05, 0.0, 0.0).unwrap();
    let cells: Vec<u8> = (0..MAP_H)
        .flat_map(|j| (0..MAP_W).map(move |i| cell(i, j)))
        .collect();
    let grid = OccupancyGrid::new(g, &cells).unwrap();
    let mut dist = vec![V::Cell::encode(0.0, 1.5); g.cells() + 1];
    let mut scratch = vec![0u32; scratch_len(&g)];
    let map = distance_transform::<V::Cell>(&grid, 1.5, &mut dist, &mut scratch).unwrap();
    let model = ObservationModel::new(2.0, &map);
    let beams: Vec<Beam> = BEAMS.iter().map(|&(x, y)| Beam { x, y }).collect();
    let mut grid_beams = vec![GridBeam::default(); beams.len()];
    to_grid_beams(&beams, &map, &mut grid_beams);

    let mut a = vec![Record::<V::State>::default(); N];
    let mut b = a.clone();
    kernels::init::gaussian(
        &mut AosMut(&mut a),
        0,
        &Rng::new(SEED).step(0),
        Pose {
            x: 1.0,
            y: 1.0,
            yaw: 0.0,
        },
        0.2,
        0.2,
    );
    let mut bufs = AosBuffers::new(&mut a, &mut b);
    let nb = block_count(N);
    let mut lines = Vec::new();
    for step in 1..=UPDATES {
        let input = StepInput {
            map: &map,
            model: model.into(),
            beams: &grid_beams,
            increment: OdomIncrement {
                forward: 0.05,
                lateral: 0.0,
                rotation: 0.02,
            },
            noise: MotionNoise {
                sigma_forward: 0.1,
                sigma_lateral: 0.1,
                sigma_rotation: 0.1,
            },
            rng: Rng::new(SEED).step(step),
            recovery: kernels::recovery::Recovery::OFF,
            averages: Default::default(),
        };
        let (mut prefix, mut pose) = (vec![0.0; nb + 1], vec![PoseSums::default(); nb]);
        let mut scratch = StepScratch {
            prefix: &mut prefix,
            pose: &mut pose,
        };
        let r = run_step(
            &mut bufs,
            &input,
            CORES,
            DrawSplit::ByDestination,
            &mut scratch,
        );
        let plan = format!(
            "plan {:08x} {:08x}",
            r.plan.total.to_bits(),
            r.plan.u.to_bits()
        );
        lines.push(match r.pose {
            Some(p) => format!(
                "update {step} pose {:08x} {:08x} {:08x} {plan}",
                p.x.to_bits(),
                p.y.to_bits(),
                p.yaw.to_bits()
            ),
            None => format!("update {step} pose none {plan}"),
        });
    }
    // The records' bytes as the C side hashes them (repr(C) records of f32 or of f16 bits, no
    // padding; the target is little-endian, and so must the host be for the bytes to agree).
    let front = bufs.front().0;
    // SAFETY: a live slice of plain-data records, read as bytes.
    let bytes = unsafe {
        std::slice::from_raw_parts(front.as_ptr().cast::<u8>(), std::mem::size_of_val(front))
    };
    lines.push(format!("checksum {:08x}", fnv1a(bytes)));
    // The robust model once on the final set.
    let spec = TableSpec::new(ROBUST_SIGMA, RobustParams::default().rand_density(), &map);
    let mut table = vec![0u8; <V::Cell as kernels::robust::TableCell>::TABLE_LEN];
    fill::<V::Cell>(&spec, 0, &mut table);
    let mut fin = front.to_vec();
    let model = TableModel::new(&table, &spec);
    let mut costs = vec![0u8; CostMap::storage_len(map.geometry())];
    cost_map_fill(&model, &map, 0, &mut costs);
    let cost_map = CostMap::of(&map, &costs, &spec).unwrap();
    weigh(&mut AosMut(&mut fin), &cost_map, &grid_beams);
    // SAFETY: as above.
    let bytes = unsafe {
        std::slice::from_raw_parts(fin.as_ptr().cast::<u8>(), std::mem::size_of_val(&fin[..]))
    };
    lines.push(format!(
        "robust table {:08x} costs {:08x} weighed {:08x}",
        fnv1a(&table),
        fnv1a(&costs),
        fnv1a(bytes)
    ));
    lines
}

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The Rust target of the library and the `--config` of its cargo build, for `isa` (the
/// Makefile's TARGET and CARGO_CONFIG).
fn capi_target(isa: &str) -> (&'static str, Vec<&'static str>) {
    match isa {
        "gap9" => (
            "riscv32imc-unknown-none-elf",
            vec![
                "--config",
                "target.riscv32imc-unknown-none-elf.rustflags=[\"-C\", \
                 \"target-feature=+zfinx,+zhinx\", \"--cfg\", \"mclsim_zfinx\"]",
            ],
        ),
        _ => ("riscv32imafc-unknown-none-elf", vec![]),
    }
}

/// `make all platform=mclsim ISA=isa` of the example into the test's temporary directory; the
/// ELF. Without `make` on the machine (CI installs the C toolchains, not necessarily make), the
/// same two commands the Makefile runs. `MCLSIM_MAKE` names another make.
fn build(variant: &str, isa: &str) -> PathBuf {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("gap9_mcl")
        .join(isa)
        .join(variant);
    let dir = repo().join("examples/gap9-mcl");
    let elf = tmp.join("build/gap9-mcl.elf");
    let make = std::env::var_os("MCLSIM_MAKE").unwrap_or_else(|| "make".into());
    let made = Command::new(make)
        .arg("-C")
        .arg(&dir)
        .args(["all", "platform=mclsim"])
        .arg(format!("VARIANT={variant}"))
        .arg(format!("ISA={isa}"))
        .arg(format!("BUILDDIR={}", tmp.join("build").display()))
        .env("MCLSIM_SDK_BUILD", tmp.join("runtime"))
        .output();
    let outputs = match made {
        Ok(out) => vec![out],
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let (target, config) = capi_target(isa);
            let lib = Command::new(cargo)
                .current_dir(repo())
                .args(["build", "--release", "-p", "mclsim-kernels-capi"])
                .args(["--target", target])
                .args(config)
                .output()
                .expect("cannot run cargo");
            std::fs::create_dir_all(tmp.join("build")).unwrap();
            let cc = Command::new(repo().join("sdk/bin/mclsim-cc"))
                .current_dir(&dir)
                .env("MCLSIM_SDK_BUILD", tmp.join("runtime"))
                .env("MCLSIM_ISA", isa)
                .args([
                    "-O3",
                    "-g",
                    "-Wall",
                    "-Wextra",
                    "-Werror",
                    "-ffp-contract=off",
                ])
                .arg(format!("-DVARIANT_{variant}"))
                .arg(format!("-I{}", repo().join("capi/include").display()))
                .arg("main.c")
                .arg(
                    repo()
                        .join("target")
                        .join(target)
                        .join("release/libmclsim_kernels_capi.a"),
                )
                .arg("-o")
                .arg(&elf)
                .output()
                .expect("cannot run sdk/bin/mclsim-cc (a bash script)");
            vec![lib, cc]
        }
        Err(e) => panic!("cannot run make: {e}"),
    };
    for out in outputs {
        assert!(
            out.status.success(),
            "building examples/gap9-mcl ({isa}) failed (the C toolchains are Debian's `apt-get \
             install gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf clang-19 lld-19`, the \
             Rust target `rustup target add {}`):\n{}{}",
            capi_target(isa).0,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    elf
}

fn check<V: VariantTypes>(isa: &str) {
    let variant = V::VARIANT.name();
    let elf = build(variant, isa);
    let out = Command::new(env!("CARGO_BIN_EXE_mclsim"))
        .arg("run")
        .arg(&elf)
        .args(["--cores", "9", "--isa", isa])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "mclsim run failed:\n{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.starts_with(&format!(
            "gap9-mcl: variant {variant}, layout aos, 1024 particles, 8 cores,"
        )),
        "{stdout}"
    );
    let emulated: Vec<&str> = stdout
        .lines()
        .filter(|l| {
            ["update ", "checksum ", "robust "]
                .iter()
                .any(|p| l.starts_with(p))
        })
        .collect();
    assert_eq!(
        emulated,
        native::<V>(),
        "{variant} ({isa}): emulated (left) vs native driver (right)"
    );
    // The Table I row is there, with every step timed.
    let row = stdout
        .lines()
        .find(|l| l.starts_with("gap9-mcl     |"))
        .unwrap_or_else(|| panic!("no Table I row in:\n{stdout}"));
    let cells: Vec<f64> = row
        .split('|')
        .skip(1)
        .map(|c| c.trim().parse().unwrap())
        .collect();
    assert_eq!(cells.len(), 5, "{row}");
    assert!(cells.iter().all(|&c| c > 0.0), "{row}");
}

#[cfg(target_endian = "little")]
#[test]
fn fp32_on_mclsim_matches_the_native_driver_bit_for_bit() {
    check::<Fp32>("corev");
}

#[cfg(target_endian = "little")]
#[test]
fn fp32_gap9_build_on_mclsim_gap9_matches_the_native_driver_bit_for_bit() {
    check::<Fp32>("gap9");
}

#[cfg(target_endian = "little")]
#[test]
fn fp32qm_on_mclsim_matches_the_native_driver_bit_for_bit() {
    check::<Fp32Qm>("corev");
}

#[cfg(target_endian = "little")]
#[test]
fn fp32qm_gap9_build_on_mclsim_gap9_matches_the_native_driver_bit_for_bit() {
    check::<Fp32Qm>("gap9");
}

#[cfg(target_endian = "little")]
#[test]
fn fp16qm_on_mclsim_matches_the_native_driver_bit_for_bit() {
    check::<Fp16Qm>("corev");
}

#[cfg(target_endian = "little")]
#[test]
fn fp16qm_gap9_build_on_mclsim_gap9_matches_the_native_driver_bit_for_bit() {
    check::<Fp16Qm>("gap9");
}
