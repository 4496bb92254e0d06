//! A profile by function as collapsed stacks: the format of Brendan Gregg's FlameGraph
//! `stackcollapse-*` scripts, which `flamegraph.pl`, inferno and speedscope read. One line per
//! distinct stack, `frame;frame;frame COUNT`, the root first, the count in cycles; lines sorted
//! (byte order) so the same run writes the same bytes. Stacks start with `core N` per core, or
//! with the first function when the cores are merged; a stall cause is a last pseudo-frame
//! (`[l2 wait]`) under the function that stalled.
//!
//! From the stacks, per function: its self cycles (its own instructions, their stalls
//! included), its total cycles (every stack it is on, counted once per stack however deep it
//! recurses) and its stall cycles by cause.

use super::stack::{Frame, Tree};
use super::symbols::Symbols;
use super::STALLS;
use emulator::counters::STALL_CAUSES;
use serde_json::{json, Value};
use std::collections::{BTreeMap, BTreeSet};

/// One core's stacks or all cores merged into one set.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Cores {
    #[default]
    Each,
    Merged,
}

impl Cores {
    pub fn name(self) -> &'static str {
        match self {
            Cores::Each => "each",
            Cores::Merged => "merged",
        }
    }
}

/// The counts of a run: per core, per stack (frames root first), cycles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Profile {
    /// (core, frames below `core N`) -> cycles; the last frame may be a stall pseudo-frame.
    pub stacks: BTreeMap<(u32, Vec<String>), u64>,
}

/// One function's row.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FunctionRow {
    pub name: String,
    pub self_cycles: u64,
    pub total_cycles: u64,
    /// Stall cycles by cause (counter name), only causes with cycles.
    pub stalls: BTreeMap<&'static str, u64>,
}

/// The stall cause whose pseudo-frame is `frame`.
pub fn stall_of(frame: &str) -> Option<usize> {
    STALLS.iter().position(|&s| s == frame)
}

impl Profile {
    /// The counts in `tree`, frames named by `symbols`.
    pub fn from_tree(tree: &Tree, symbols: &Symbols) -> Profile {
        let name = |f: Frame| match f {
            Frame::Core(n) => format!("core {n}"),
            Frame::Function(k) => symbols.name(k).to_string(),
            Frame::Unknown => "[unknown]".to_string(),
            Frame::Deep => "[deep]".to_string(),
        };
        let mut stacks = BTreeMap::new();
        for (n, node) in tree.nodes.iter().enumerate().skip(1) {
            if node.cycles == 0 && node.stalls.iter().all(|&s| s == 0) {
                continue;
            }
            let path = tree.path(n);
            let Some(Frame::Core(core)) = path.first().copied() else {
                continue;
            };
            let frames: Vec<String> = path[1..].iter().map(|&f| name(f)).collect();
            if node.cycles > 0 {
                *stacks.entry((core, frames.clone())).or_insert(0) += node.cycles;
            }
            for (k, &s) in node.stalls.iter().enumerate() {
                if s > 0 {
                    let mut f = frames.clone();
                    f.push(STALLS[k].to_string());
                    *stacks.entry((core, f)).or_insert(0) += s;
                }
            }
        }
        Profile { stacks }
    }

    /// The collapsed stacks: stack -> cycles, sorted.
    pub fn folded(&self, cores: Cores) -> BTreeMap<String, u64> {
        let mut out = BTreeMap::new();
        for ((core, frames), &n) in &self.stacks {
            let line = match cores {
                Cores::Each if frames.is_empty() => format!("core {core}"),
                Cores::Each => format!("core {core};{}", frames.join(";")),
                Cores::Merged => frames.join(";"),
            };
            *out.entry(line).or_insert(0) += n;
        }
        out
    }

    /// Cycles per core (what the folded counts of each core sum to).
    pub fn core_cycles(&self) -> BTreeMap<u32, u64> {
        let mut out = BTreeMap::new();
        for ((core, _), &n) in &self.stacks {
            *out.entry(*core).or_insert(0) += n;
        }
        out
    }

    /// Per function, all cores together: sorted by self cycles (most first), then name.
    pub fn functions(&self) -> Vec<FunctionRow> {
        let mut rows: BTreeMap<&str, FunctionRow> = BTreeMap::new();
        for ((_, frames), &n) in &self.stacks {
            let (funcs, stall) = match frames.last().and_then(|f| stall_of(f)) {
                Some(k) => (&frames[..frames.len() - 1], Some(k)),
                None => (&frames[..], None),
            };
            let Some(leaf) = funcs.last() else { continue };
            let row = rows.entry(leaf).or_default();
            row.self_cycles += n;
            if let Some(k) = stall {
                *row.stalls.entry(STALL_CAUSES[k]).or_insert(0) += n;
            }
            let distinct: BTreeSet<&str> = funcs.iter().map(String::as_str).collect();
            for f in distinct {
                rows.entry(f).or_default().total_cycles += n;
            }
        }
        let mut out: Vec<FunctionRow> = rows
            .into_iter()
            .map(|(name, mut r)| {
                r.name = name.to_string();
                r
            })
            .collect();
        out.sort_by(|a, b| {
            b.self_cycles
                .cmp(&a.self_cycles)
                .then_with(|| a.name.cmp(&b.name))
        });
        out
    }

    /// The collapsed stack text (one `stack COUNT` line each).
    pub fn text(&self, cores: Cores) -> String {
        lines(&self.folded(cores))
    }

    /// The profile as JSON (the `flame` field of `run --json` and of `profile --json`'s rows):
    /// the cores option, cycles per core, the function rows and the collapsed stacks.
    pub fn json(&self, cores: Cores) -> Value {
        json!({
            "cores": cores.name(),
            "core_cycles": self.core_cycles().iter()
                .map(|(c, n)| json!({"core": c, "cycles": n})).collect::<Vec<_>>(),
            "functions": self.functions().iter().map(|r| json!({
                "function": r.name,
                "self_cycles": r.self_cycles,
                "total_cycles": r.total_cycles,
                "stall_cycles": r.stalls,
            })).collect::<Vec<_>>(),
            "folded": self.folded(cores).iter()
                .map(|(s, n)| json!({"stack": s, "cycles": n})).collect::<Vec<_>>(),
        })
    }
}

/// Collapsed stack lines of `stacks`.
pub fn lines(stacks: &BTreeMap<String, u64>) -> String {
    let mut out = String::new();
    for (s, n) in stacks {
        out.push_str(&format!("{s} {n}\n"));
    }
    out
}
