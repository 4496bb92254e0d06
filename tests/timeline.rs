//! The timeline (`mclsim::timeline`, `--timeline`): the Trace Event Format JSON it writes adds up
//! to the run's own figures. Per core and region the slices sum to the region profile, the sleep
//! slices to the `sleep` counter, the counter samples of each stall cause to its counter; every
//! DMA transfer appears once with its bytes; slices nest on every track; a window keeps exactly
//! its share; bad windows are refused. Runs are observed runs, compared with their own outcome.

mod common;

use emulator::devices::dma::DmaRecord;
use emulator::devices::event_unit::EuRecord;
use emulator::observe::{Fanout, Observer};
use emulator::Outcome;
use mclsim::mcl::{run_emulated_observed, RunOptions};
use mclsim::timeline::{Options, Timeline, Window, CAUSES};
use serde_json::Value;
use std::collections::BTreeMap;

/// The DMA's and the event unit's records, as the machine reports them.
#[derive(Default)]
struct Log {
    dma: Vec<DmaRecord>,
    eu: Vec<EuRecord>,
}

impl Observer for Log {
    fn dma(&mut self, r: &DmaRecord) {
        self.dma.push(*r);
    }
    fn event_unit(&mut self, r: &EuRecord) {
        self.eu.push(*r);
    }
}

const CLOCK: f64 = cost_models::CLOCK_HZ;

/// The firmware on 8 workers and the controller, particles streamed by DMA, 2 updates: its
/// outcome, the timeline JSON (window `w`, samples of `sample` cycles) and the device records.
fn firmware(w: Window, sample: u64) -> (Outcome, Value, Log) {
    let (inp, cfg) = common::streamed_firmware_case();
    let mut t = Timeline::new(Options {
        clock_hz: CLOCK,
        sample,
        window: w,
        firmware_regions: true,
    });
    let mut log = Log::default();
    let run = {
        let mut fan = Fanout::default();
        fan.observers.push(&mut t);
        fan.observers.push(&mut log);
        run_emulated_observed(&cfg, &inp, &RunOptions::default(), Some(&mut fan)).unwrap()
    };
    let mut bytes = Vec::new();
    t.write(&mut bytes).unwrap();
    (run.outcome, serde_json::from_slice(&bytes).unwrap(), log)
}

fn events(v: &Value) -> &[Value] {
    v["traceEvents"].as_array().unwrap()
}

fn u(v: &Value) -> u64 {
    v.as_u64().unwrap_or_else(|| panic!("not a count: {v}"))
}

/// The complete slices of category `cat`: (tid, begin cycle, end cycle, event).
fn slices<'a>(v: &'a Value, cat: &str) -> Vec<(u64, u64, u64, &'a Value)> {
    events(v)
        .iter()
        .filter(|e| e["ph"] == "X" && e["cat"] == cat)
        .map(|e| {
            let a = &e["args"];
            (u(&e["tid"]), u(&a["begin_cycle"]), u(&a["end_cycle"]), e)
        })
        .collect()
}

/// Per (core, region id): cycles and slices.
fn regions(v: &Value) -> BTreeMap<(u64, u64), (u64, u64)> {
    let mut m = BTreeMap::new();
    for (tid, b, e, ev) in slices(v, "region") {
        let r = m.entry((tid, u(&ev["args"]["region"]))).or_insert((0, 0));
        r.0 += e - b;
        r.1 += 1;
    }
    m
}

/// Per core: sleep cycles.
fn sleeps(v: &Value) -> BTreeMap<u64, u64> {
    let mut m = BTreeMap::new();
    for (tid, b, e, _) in slices(v, "sleep") {
        *m.entry(tid).or_insert(0) += e - b;
    }
    m
}

/// Per core and cause: the counter samples' sum, of the samples starting in `[from, to)`.
fn samples(v: &Value, from: u64, to: u64) -> BTreeMap<(u64, String), u64> {
    let mut m = BTreeMap::new();
    for e in events(v).iter().filter(|e| e["ph"] == "C") {
        let at = (e["ts"].as_f64().unwrap() * CLOCK / 1e6).round() as u64;
        if !(from..to).contains(&at) {
            continue;
        }
        for (k, x) in e["args"].as_object().unwrap() {
            *m.entry((u(&e["tid"]), k.clone())).or_insert(0) += u(x);
        }
    }
    m
}

fn counter(o: &Outcome, core: usize, cause: &str) -> u64 {
    let k = &o.cores[core].counters;
    match cause {
        "load_stall" => k.load_stall,
        "jump_stall" => k.jump_stall,
        "icache_stall" => k.icache_stall,
        "tcdm_contention" => k.tcdm_contention,
        "fpu_contention" => k.fpu_contention,
        "fpu_stall" => k.fpu_stall,
        "l2_wait" => k.l2_wait,
        "muldiv_stall" => k.muldiv_stall,
        "periph_stall" => k.periph_stall,
        c => panic!("unknown cause {c}"),
    }
}

/// The timeline adds up to `o`: regions, sleeps, stall samples per core; ts and dur are the
/// cycles at the clock; slices nest on every track.
fn adds_up(o: &Outcome, v: &Value) {
    assert_eq!(v["displayTimeUnit"], "ns");
    let r = regions(v);
    assert!(!o.regions.is_empty());
    for row in &o.regions {
        let got = r.get(&(row.core as u64, row.id as u64)).copied();
        assert_eq!(
            got,
            Some((row.counters.cycles, row.count)),
            "core {} region {}: slice cycles and count",
            row.core,
            row.id
        );
    }
    assert_eq!(r.len(), o.regions.len(), "no region without a profile row");
    let s = sleeps(v);
    let all = samples(v, 0, u64::MAX);
    for (c, core) in o.cores.iter().enumerate() {
        let k = &core.counters;
        assert_eq!(
            s.get(&(c as u64)).copied().unwrap_or(0),
            k.sleep,
            "core {c} sleep"
        );
        for cause in CAUSES {
            let got = all.get(&(c as u64, cause.to_string())).copied();
            assert_eq!(got.unwrap_or(0), counter(o, c, cause), "core {c} {cause}");
        }
    }
    for e in events(v).iter().filter(|e| e["ph"] == "X") {
        let a = &e["args"];
        let (b, c) = (u(&a["begin_cycle"]), u(&a["cycles"]));
        assert_eq!(u(&a["end_cycle"]) - b, c);
        let ts = e["ts"].as_f64().unwrap();
        let dur = e["dur"].as_f64().unwrap();
        assert!((ts - b as f64 * 1e6 / CLOCK).abs() < 1e-6, "{e}");
        assert!((dur - c as f64 * 1e6 / CLOCK).abs() < 1e-6, "{e}");
    }
    nests(v);
}

/// On every thread, slices either nest or follow each other (the format's rule for "X").
fn nests(v: &Value) {
    let mut by: BTreeMap<u64, Vec<(u64, u64)>> = BTreeMap::new();
    for e in events(v).iter().filter(|e| e["ph"] == "X") {
        let a = &e["args"];
        by.entry(u(&e["tid"]))
            .or_default()
            .push((u(&a["begin_cycle"]), u(&a["end_cycle"])));
    }
    for (tid, mut s) in by {
        s.sort_by_key(|&(b, e)| (b, std::cmp::Reverse(e)));
        let mut stack: Vec<u64> = Vec::new();
        for (b, e) in s {
            while stack.last().is_some_and(|&end| end <= b) {
                stack.pop();
            }
            if let Some(&end) = stack.last() {
                assert!(
                    e <= end,
                    "tid {tid}: {b}..{e} overlaps a slice ending at {end}"
                );
            }
            stack.push(e);
        }
    }
}

/// The thread names the metadata gives, by tid.
fn threads(v: &Value) -> BTreeMap<u64, String> {
    events(v)
        .iter()
        .filter(|e| e["ph"] == "M" && e["name"] == "thread_name")
        .map(|e| {
            (
                u(&e["tid"]),
                e["args"]["name"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn a_firmware_timeline_adds_up_to_the_run() {
    let (o, v, log) = firmware(Window::ALL, 1000);
    assert!(o.exit.success(), "{}", o.exit);
    adds_up(&o, &v);
    // The tracks: nine cores, the event unit, the DMA.
    let t = threads(&v);
    assert_eq!(t[&0], "core 0");
    assert_eq!(t[&8], "core 8 (cluster controller)");
    assert!(t.values().any(|n| n == "event unit"));
    assert!(t.values().any(|n| n == "DMA"));
    // The firmware's regions by name; workers wait at barriers and for the DMA.
    let names: Vec<&str> = events(&v)
        .iter()
        .filter_map(|e| e["name"].as_str())
        .collect();
    for n in [
        "observation",
        "motion",
        "resampling",
        "pose",
        "step",
        "barrier wait",
        "DMA wait",
    ] {
        assert!(names.contains(&n), "no {n} slice");
    }
    assert!(o.cores[..8].iter().all(|c| c.counters.sleep > 0));
    assert!(o.cores.iter().any(|c| c.counters.l2_wait > 0));
    // Every transfer once, with its bytes, from queue to completion.
    let queued: Vec<_> = log
        .dma
        .iter()
        .filter_map(|r| match r {
            DmaRecord::Queued { at, transfer } => Some((*at, transfer.id, transfer.len)),
            _ => None,
        })
        .collect();
    let done = log
        .dma
        .iter()
        .filter(|r| matches!(r, DmaRecord::Done { .. }))
        .count();
    assert!(queued.len() > 8, "the firmware streams: {}", queued.len());
    assert_eq!(done, queued.len(), "every transfer completes");
    let mut seen: Vec<_> = slices(&v, "dma")
        .iter()
        .map(|&(_, b, _, e)| {
            let a = &e["args"];
            assert_eq!(a["completed"], true);
            assert_eq!(u(&a["queued_cycle"]), b);
            assert_eq!(u(&a["done_cycle"]), u(&a["end_cycle"]));
            (b, u(&a["id"]) as u32, u(&a["bytes"]) as u32)
        })
        .collect();
    let mut want = queued.clone();
    seen.sort();
    want.sort();
    assert_eq!(
        seen, want,
        "each transfer once, at its queue cycle, with its bytes"
    );
    let bytes: u64 = queued.iter().map(|q| q.2 as u64).sum();
    let moved: u64 = slices(&v, "dma")
        .iter()
        .map(|s| u(&s.3["args"]["bytes"]))
        .sum();
    assert_eq!(moved, bytes);
    // The event unit's track: a pop per worker per push, every barrier release.
    let instants = |name: &str| {
        events(&v)
            .iter()
            .filter(|e| e["ph"] == "i" && e["name"].as_str().unwrap().starts_with(name))
            .count()
    };
    let pushes = log
        .eu
        .iter()
        .filter(|r| matches!(r, EuRecord::DispatchPush { .. }))
        .count();
    let releases = log
        .eu
        .iter()
        .filter(|r| matches!(r, EuRecord::BarrierRelease { .. }))
        .count();
    assert!(pushes > 0 && releases > 0);
    assert_eq!(instants("dispatch push"), pushes);
    assert_eq!(
        instants("dispatch pop"),
        8 * pushes,
        "8 workers pop each value"
    );
    assert_eq!(instants("barrier"), releases);
    assert_eq!(v["otherData"]["dropped_events"], 0);
    assert_eq!(u(&v["otherData"]["cycles"]), o.cycles());
}

#[test]
fn a_window_keeps_its_share() {
    let (o, full, _) = firmware(Window::ALL, 500);
    let w = Window {
        start: 30_000,
        end: 90_000,
    };
    assert!(o.cycles() > w.end);
    let (o2, part, _) = firmware(w, 500);
    assert_eq!(o.cycles(), o2.cycles(), "the same run");
    // Every event lies in the window.
    for e in events(&part).iter().filter(|e| e["ph"] != "M") {
        let ts = (e["ts"].as_f64().unwrap() * CLOCK / 1e6).round() as u64;
        let dur = (e["dur"].as_f64().unwrap_or(0.0) * CLOCK / 1e6).round() as u64;
        assert!(ts >= w.start && ts + dur <= w.end, "{e}");
    }
    // Clipped slices: per track and name, the full run's overlap with the window.
    let overlap = |v: &Value, clip: bool| {
        let mut m: BTreeMap<(u64, String), u64> = BTreeMap::new();
        for e in events(v)
            .iter()
            .filter(|e| e["ph"] == "X" && e["cat"] != "dma")
        {
            let a = &e["args"];
            let (mut b, mut x) = (u(&a["begin_cycle"]), u(&a["end_cycle"]));
            if clip {
                b = b.max(w.start);
                x = x.min(w.end);
            }
            if b < x {
                let k = (u(&e["tid"]), e["name"].as_str().unwrap().to_string());
                *m.entry(k).or_insert(0) += x - b;
            }
        }
        m
    };
    let want = overlap(&full, true);
    assert!(want.len() > 20);
    assert_eq!(overlap(&part, false), want);
    // The samples (aligned: the window starts on a sample boundary) are the full run's.
    let inside = samples(&full, w.start, w.end);
    assert!(inside.values().any(|&x| x > 0));
    assert_eq!(samples(&part, 0, u64::MAX), inside);
    // The transfers that overlap the window, clipped.
    let dma = |v: &Value, clip: bool| {
        let mut s: Vec<(u64, u64)> = slices(v, "dma")
            .iter()
            .filter(|&&(_, b, e, _)| !clip || b < w.end && e > w.start)
            .map(|&(_, b, e, _)| {
                if clip {
                    (b.max(w.start), e.min(w.end))
                } else {
                    (b, e)
                }
            })
            .collect();
        s.sort();
        s
    };
    assert!(!dma(&part, false).is_empty());
    assert_eq!(dma(&part, false), dma(&full, true));
}

/// A small program on 4 cores: region 1 around the body, region 2 around a barrier; core 0
/// copies 1 KiB by DMA and waits for its event, the others load.
const TEAM: &str = "RVTEST_CODE_BEGIN
    csrr s1, mhartid
    andi s1, s1, 0x1f
    li s0, 0x10204000
    li t1, 15
    sw t1, 0x200(s0)
    sw t1, 0x20c(s0)
    li s3, 0x102000f8
    li s4, 0x102000fc
    li s5, 1
    li s6, 2
    sw s5, 0(s3)
    bnez s1, 5f
    li t0, 0x10204400
    li t1, 0x100
    sw t1, 0x08(s0)
    lw t2, 0(t0)
    li t3, 0x160400
    sw t3, 0(t0)
    li t3, 0x10001000
    sw t3, 0(t0)
    li t3, 0x1c020000
    sw t3, 0(t0)
    lw a0, 0x3c(s0)
    li t1, 1
    sll t1, t1, t2
    sw t1, 4(t0)
    j 6f
5:  li t3, 0x10002000
    lw a1, 0(t3)
    lw a1, 4(t3)
    lw a1, 8(t3)
6:  sw s6, 0(s3)
    lw a0, 0x21c(s0)
    sw s6, 0(s4)
    sw s5, 0(s4)
    bnez s1, 3f
    li t6, 0x10200000
    sw zero, 0(t6)
3:  wfi
    j 3b
RVTEST_CODE_END
RVTEST_DATA_BEGIN
";

/// `mclsim run --timeline` on a program: the file adds up to the run's own JSON report.
#[test]
fn run_writes_a_timeline_that_adds_up() {
    let elf = common::assemble("timeline_team", TEAM, "+m,+a,+f,+zicsr,+zifencei");
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("timeline");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("team.json");
    let out = common::mclsim(&[
        "run",
        elf.to_str().unwrap(),
        "--cores",
        "4",
        "--json",
        "--timeline",
        path.to_str().unwrap(),
        "--timeline-sample",
        "10",
    ]);
    let text = common::text(&out);
    assert!(out.status.success(), "{text}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("timeline: ") && err.contains(" MB -> ") && err.contains("team.json"),
        "{err}"
    );
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    let v: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let n: usize = err
        .trim_start_matches("timeline: ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let meta = events(&v).iter().filter(|e| e["ph"] == "M").count();
    assert_eq!(events(&v).len() - meta, n, "the count the stderr line gave");
    // Not the firmware: regions by number; nested region 2 inside region 1 on every core.
    let r = regions(&v);
    for c in 0..4u64 {
        assert!(r.contains_key(&(c, 1)) && r.contains_key(&(c, 2)), "{r:?}");
    }
    assert!(events(&v).iter().any(|e| e["name"] == "region 2"));
    for row in report["regions"].as_array().unwrap() {
        let (c, id) = (u(&row["core"]), u(&row["region"]));
        assert_eq!(
            r[&(c, id)].0,
            u(&row["cycles"]),
            "core {c} region {id}: {row}"
        );
    }
    nests(&v);
    let s = sleeps(&v);
    let all = samples(&v, 0, u64::MAX);
    for core in report["cores"].as_array().unwrap() {
        let c = u(&core["core"]);
        assert_eq!(
            s.get(&c).copied().unwrap_or(0),
            u(&core["sleep"]),
            "core {c}: {core}"
        );
        for cause in CAUSES {
            let got = all.get(&(c, cause.to_string())).copied().unwrap_or(0);
            assert_eq!(got, u(&core[cause]), "core {c} {cause}");
        }
    }
    // Core 0's transfer: 1024 bytes L2 to L1, and its wait named for the DMA.
    let dma = slices(&v, "dma");
    assert_eq!(dma.len(), 1);
    assert_eq!(u(&dma[0].3["args"]["bytes"]), 1024);
    assert_eq!(dma[0].3["args"]["direction"], "L2 to L1");
    let waits: Vec<_> = slices(&v, "sleep")
        .into_iter()
        .filter(|s| s.0 == 0)
        .collect();
    assert!(waits.iter().any(|s| s.3["name"] == "DMA wait"), "{waits:?}");
    assert!(slices(&v, "sleep")
        .iter()
        .any(|s| s.3["name"] == "barrier wait"));
}

/// `mclsim profile --timeline`: one configuration writes the file, several a directory of them.
#[test]
fn profile_writes_one_timeline_per_configuration() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("timeline-profile");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let one = dir.join("one.json");
    let base = [
        "profile",
        "--particles",
        "256",
        "--placement",
        "dma",
        "--steps",
        "2",
    ];
    let mut args = base.to_vec();
    args.extend(["--cores", "8", "--timeline", one.to_str().unwrap()]);
    let out = common::mclsim(&args);
    assert!(out.status.success(), "{}", common::text(&out));
    let v: Value = serde_json::from_slice(&std::fs::read(&one).unwrap()).unwrap();
    assert!(slices(&v, "region").len() >= 8 * 4 * 2);
    assert_eq!(threads(&v)[&8], "core 8 (cluster controller)");
    let many = dir.join("many");
    let mut args = base.to_vec();
    args.extend(["--cores", "2,4", "--timeline", many.to_str().unwrap()]);
    let out = common::mclsim(&args);
    assert!(out.status.success(), "{}", common::text(&out));
    let mut files: Vec<String> = std::fs::read_dir(&many)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files.len(), 2, "{files:?}");
    assert!(files.iter().all(|f| f.ends_with(".json")));
    assert!(
        files[0].contains("-2c-") && files[1].contains("-4c-"),
        "{files:?}"
    );
    // A file where a directory is needed: refused before any run.
    let out = common::mclsim(&[
        "profile",
        "--cores",
        "2,4",
        "--timeline",
        one.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", common::text(&out));
}

/// Bad windows, samples and paths: one `error:` line, exit status 2, no run.
#[test]
fn bad_timeline_options_are_refused() {
    let elf = common::assemble("timeline_team", TEAM, "+m,+a,+f,+zicsr,+zifencei");
    let elf = elf.to_str().unwrap();
    let missing = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no/such/dir/t.json");
    let cases: Vec<Vec<&str>> = vec![
        vec!["--timeline", "t.json", "--timeline-window", "5:5"],
        vec!["--timeline", "t.json", "--timeline-window", "9:3"],
        vec!["--timeline", "t.json", "--timeline-window", "abc"],
        vec!["--timeline", "t.json", "--timeline-window", "1:"],
        vec!["--timeline", "t.json", "--timeline-window", "-1:5"],
        vec!["--timeline-window", "0:100"],
        vec!["--timeline", "t.json", "--timeline-sample", "0"],
        vec!["--timeline", missing.to_str().unwrap()],
    ];
    for extra in cases {
        let mut args = vec!["run", elf, "--cores", "4"];
        args.extend(&extra);
        let out = common::mclsim(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{extra:?}: {err}");
        assert_eq!(err.matches("error:").count(), 1, "{extra:?}: {err}");
        assert!(out.stdout.is_empty(), "{extra:?}: nothing ran");
    }
    assert_eq!(Window::parse("10:20"), Ok(Window { start: 10, end: 20 }));
}
