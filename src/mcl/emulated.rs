//! A filter run on the emulated cluster: check the footprint, load the firmware ELF of the run's
//! ISA profile (`RunConfig::isa`: the corev or the gap9 build) into a 9-core machine with the
//! timing model, decoding in that profile, write the inputs into the L2 arena and the
//! configuration into the mailbox, run, check the status, and read back the per-update outputs
//! and the final particles, with the emulator's outcome (per-core counters, per-region profile:
//! [`mailbox::regions`]).

use std::sync::OnceLock;

use emulator::isa::profile::Isa;
use emulator::{Config, Exit, Machine, Observer, Outcome, Program};
use kernels::fp16::F16;
use kernels::particles::{Particle, Pose};
use kernels::variant::Variant;
use mailbox::plan::{Capacity, Layout};
use mailbox::records::{BeamIn, StepIn, StepOut};
use mailbox::{
    status, Header, Mailbox, ParticleLayout, MAGIC, STACKS, STACK_BYTES, SYMBOL, VERSION,
};

use super::inputs::{Inputs, RunConfig, StepOutput};
use super::RunError;
use crate::firmware;

/// The top of L1, where the stacks end.
const L1_TOP: u32 = cost_models::memory_map::L1_BASE + cost_models::memory_map::L1_SIZE;

/// How to run.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions {
    /// Check the footprint on the host before running (false: leave it to the firmware, and
    /// write no inputs if the plan does not fit).
    pub host_check: bool,
    /// Cycle budget of the run.
    pub max_cycles: u64,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            host_check: true,
            max_cycles: 4_000_000_000,
        }
    }
}

/// The results of an emulated run.
#[derive(Clone, Debug)]
pub struct EmulatedRun {
    /// Per-update outputs.
    pub steps: Vec<StepOutput>,
    /// The final particles, as f32 values (exact for f16 storage).
    pub particles: Vec<Particle>,
    /// How the run ended, per-core counters and per-region profile.
    pub outcome: Outcome,
    /// The memory plan the run used.
    pub layout: Layout,
    /// Deepest stack use of each core, bytes (from the untouched zeros below each stack).
    pub stack_used: Vec<u32>,
}

/// The parsed corev firmware image.
pub fn program() -> &'static Program {
    program_for(Isa::Corev)
}

/// The parsed firmware image built for `isa`.
pub fn program_for(isa: Isa) -> &'static Program {
    static COREV: OnceLock<Program> = OnceLock::new();
    static GAP9: OnceLock<Program> = OnceLock::new();
    let cell = match isa {
        Isa::Corev => &COREV,
        Isa::Gap9 => &GAP9,
    };
    cell.get_or_init(|| Program::parse(firmware::elf(isa)).expect("the bundled firmware parses"))
}

fn machine(isa: Isa, max_cycles: u64) -> Result<(Machine, u32), RunError> {
    let p = program_for(isa);
    let config = Config {
        cores: 9,
        max_cycles,
        test_ram: 0,
        timing: true,
        isa,
    };
    let m = Machine::new(p, &config).map_err(|e| RunError::Load(e.to_string()))?;
    let at = p
        .symbol(SYMBOL)
        .ok_or_else(|| RunError::Load(format!("the firmware has no symbol {SYMBOL}")))?;
    Ok((m, at))
}

fn read_header(m: &Machine, at: u32) -> Result<Header, RunError> {
    let b = m
        .bus
        .read_bytes(at, Header::BYTES as u32)
        .map_err(|f| RunError::Load(format!("mailbox unreadable at {:#x}", f.addr)))?;
    let h = Header::read_le(&b);
    if h.magic != MAGIC || h.version != VERSION {
        return Err(RunError::Load(format!(
            "mailbox magic {:#x} version {} (expected {MAGIC:#x} version {VERSION})",
            h.magic, h.version
        )));
    }
    Ok(h)
}

/// The arena sizes of the bundled corev firmware (for footprint checks before any run).
pub fn capacity() -> Result<Capacity, RunError> {
    capacity_for(Isa::Corev)
}

/// The arena sizes of the firmware built for `isa` (the same statics in both builds).
pub fn capacity_for(isa: Isa) -> Result<Capacity, RunError> {
    let (m, at) = machine(isa, 1)?;
    Ok(Capacity::of(&read_header(&m, at)?))
}

/// Run on the emulator with the default options (host footprint check on).
pub fn run_emulated(config: &RunConfig, inputs: &Inputs) -> Result<EmulatedRun, RunError> {
    run_emulated_with(config, inputs, &RunOptions::default())
}

/// Run on the emulator.
pub fn run_emulated_with(
    config: &RunConfig,
    inputs: &Inputs,
    options: &RunOptions,
) -> Result<EmulatedRun, RunError> {
    run_emulated_observed(config, inputs, options, None)
}

/// Run on the emulator with an observer watching the firmware (`emulator::observe`: timelines,
/// cycle profiles by function); the cycles are those of the same run without it.
pub fn run_emulated_observed(
    config: &RunConfig,
    inputs: &Inputs,
    options: &RunOptions,
    observer: Option<&mut dyn Observer>,
) -> Result<EmulatedRun, RunError> {
    if !inputs.map.suits(config.variant) {
        return Err(RunError::Input(format!(
            "the map's cells are not those of {}",
            config.variant.name()
        )));
    }
    let (mut m, at) = machine(config.isa, options.max_cycles)?;
    let header = read_header(&m, at)?;
    let planned = config.plan(inputs, &Capacity::of(&header));
    let layout = match planned {
        Ok(l) => Some(l),
        Err(e) if options.host_check => return Err(RunError::Plan(e)),
        Err(_) => None,
    };
    if let Some(l) = &layout {
        write_inputs(&mut m, header.l2_arena, l, config, inputs)?;
    }
    let mut cfg = [0u8; mailbox::Config::BYTES];
    config.mailbox_config(inputs).write_le(&mut cfg);
    write(&mut m, at + Mailbox::CONFIG_OFFSET as u32, &cfg)?;

    let outcome = m.run(observer);
    let out = read(
        &m,
        at + Mailbox::OUTPUT_OFFSET as u32,
        mailbox::Output::BYTES,
    )?;
    let out = mailbox::Output::read_le(&out);
    match &outcome.exit {
        Exit::Code(c) if *c == out.status => {}
        e => return Err(RunError::Exit(e.clone(), out.status)),
    }
    if out.status != status::OK {
        return Err(RunError::Firmware {
            status: out.status,
            detail: out.error_detail,
            needed: out.error_needed,
            available: out.error_available,
        });
    }
    let layout = layout.expect("the firmware ran a plan the host refused");
    let steps = read_steps(&m, header.l2_arena, &layout, inputs.steps.len())?;
    let particles = read_particles(
        &m,
        out.final_particles,
        out.final_stride,
        config.layout,
        config.variant,
        inputs.particles.len(),
    )?;
    let stack_used = stack_use(&m)?;
    Ok(EmulatedRun {
        steps,
        particles,
        outcome,
        layout,
        stack_used,
    })
}

fn write(m: &mut Machine, addr: u32, bytes: &[u8]) -> Result<(), RunError> {
    m.bus
        .write_bytes(addr, bytes)
        .map_err(|f| RunError::Load(format!("cannot write at {:#x}", f.addr)))
}

fn read(m: &Machine, addr: u32, len: usize) -> Result<Vec<u8>, RunError> {
    m.bus
        .read_bytes(addr, len as u32)
        .map_err(|f| RunError::Load(format!("cannot read at {:#x}", f.addr)))
}

/// The storage bytes of one value of the variant's state type.
fn state_bytes(variant: Variant, v: f32) -> Vec<u8> {
    match variant {
        Variant::Fp16Qm => F16::from_f32(v).0.to_le_bytes().to_vec(),
        _ => v.to_le_bytes().to_vec(),
    }
}

fn write_inputs(
    m: &mut Machine,
    arena: u32,
    l: &Layout,
    config: &RunConfig,
    inputs: &Inputs,
) -> Result<(), RunError> {
    let variant = config.variant;
    let mut set = vec![0u8; l.set_bytes as usize];
    let eb = variant.state_bytes();
    for (i, p) in inputs.particles.iter().enumerate() {
        for (k, v) in [p.pose.x, p.pose.y, p.pose.yaw, p.w]
            .into_iter()
            .enumerate()
        {
            let at = value_at(config.layout, l.stride as usize, eb, k, i);
            set[at..at + eb].copy_from_slice(&state_bytes(variant, v));
        }
    }
    write(m, arena + l.l2_particles[0].offset, &set)?;
    write(m, arena + l.l2_map.offset, &inputs.map.cell_bytes())?;
    let max_beams = inputs.max_beams() as usize;
    let mut steps = vec![0u8; l.steps_in.len as usize];
    let mut beams = vec![0u8; l.beams.len as usize];
    for (s, step) in inputs.steps.iter().enumerate() {
        let r = StepIn::new(&step.increment, step.beams.len() as u32);
        r.write_le(&mut steps[s * StepIn::BYTES..]);
        for (j, b) in step.beams.iter().enumerate() {
            BeamIn::new(b).write_le(&mut beams[(s * max_beams + j) * BeamIn::BYTES..]);
        }
    }
    write(m, arena + l.steps_in.offset, &steps)?;
    write(m, arena + l.beams.offset, &beams)
}

fn read_steps(
    m: &Machine,
    arena: u32,
    l: &Layout,
    steps: usize,
) -> Result<Vec<StepOutput>, RunError> {
    let b = read(m, arena + l.steps_out.offset, steps * StepOut::BYTES)?;
    Ok(b.chunks_exact(StepOut::BYTES)
        .map(|c| {
            let r = StepOut::read_le(c);
            StepOutput {
                pose: r.pose(),
                total_weight: r.total_weight,
                degenerate: r.degenerate(),
                p_inject: r.p_inject,
            }
        })
        .collect())
}

/// Byte offset of value k (0 x, 1 y, 2 yaw, 3 w) of particle i in a set of `layout` with
/// `stride` (SoA: bytes between arrays; AoS: bytes per record).
fn value_at(layout: ParticleLayout, stride: usize, eb: usize, k: usize, i: usize) -> usize {
    match layout {
        ParticleLayout::Soa => k * stride + i * eb,
        ParticleLayout::Aos => i * stride + k * eb,
    }
}

fn read_particles(
    m: &Machine,
    at: u32,
    stride: u32,
    layout: ParticleLayout,
    variant: Variant,
    n: usize,
) -> Result<Vec<Particle>, RunError> {
    let eb = variant.state_bytes();
    let len = value_at(layout, stride as usize, eb, 3, n.max(1) - 1) + eb;
    let set = read(m, at, len)?;
    let value = |k: usize, i: usize| {
        let o = value_at(layout, stride as usize, eb, k, i);
        let b = &set[o..o + eb];
        match variant {
            Variant::Fp16Qm => F16(u16::from_le_bytes([b[0], b[1]])).to_f32(),
            _ => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        }
    };
    Ok((0..n)
        .map(|i| Particle {
            pose: Pose {
                x: value(0, i),
                y: value(1, i),
                yaw: value(2, i),
            },
            w: value(3, i),
        })
        .collect())
}

/// Bytes of each core's stack that were ever written (L1 starts zeroed and nothing but the
/// stack writes there).
fn stack_use(m: &Machine) -> Result<Vec<u32>, RunError> {
    let bottom = L1_TOP - STACKS * STACK_BYTES;
    let b = read(m, bottom, (STACKS * STACK_BYTES) as usize)?;
    Ok((0..STACKS)
        .map(|c| {
            let top = (STACKS - c) * STACK_BYTES;
            let lo = top - STACK_BYTES;
            let first = (lo..top).find(|&i| b[i as usize] != 0).unwrap_or(top);
            top - first
        })
        .collect())
}
