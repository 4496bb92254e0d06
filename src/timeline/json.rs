//! The timeline as Trace Event Format JSON: the object form, `{"traceEvents": [...],
//! "displayTimeUnit": "ns", "otherData": {...}}`, with metadata events naming the process and
//! its threads, complete events ("X") for slices, instant events ("i", thread scope) and counter
//! events ("C"). Written one event at a time, so the output needs no second copy in memory.

use super::{Event, Timeline, Wait, What, CAUSES, DMA_TID, EU_TID, MAX_EVENTS};
use emulator::devices::event_unit::EuRecord;
use serde_json::{json, Map, Value};
use std::io::Write;

/// The process id of the cluster.
const PID: u32 = 1;

/// Cycles to the format's microseconds.
fn us(cycles: u64, hz: f64) -> f64 {
    cycles as f64 * 1e6 / hz
}

fn hex(v: u32) -> String {
    format!("0x{v:08x}")
}

/// The metadata events: the process, each core's thread, the event unit's and the DMA lanes'.
fn metadata(t: &Timeline) -> Vec<Value> {
    let mut out = vec![
        json!({"ph": "M", "pid": PID, "tid": 0, "name": "process_name",
                              "args": {"name": "GAP9 cluster (mclsim)"}}),
    ];
    let mut thread = |tid: u32, name: String| {
        out.push(
            json!({"ph": "M", "pid": PID, "tid": tid, "name": "thread_name",
                        "args": {"name": name}}),
        );
        out.push(
            json!({"ph": "M", "pid": PID, "tid": tid, "name": "thread_sort_index",
                        "args": {"sort_index": tid}}),
        );
    };
    let n = t.cores.len();
    for c in 0..n {
        let name = if c == 8 {
            "core 8 (cluster controller)".to_string()
        } else {
            format!("core {c}")
        };
        thread(c as u32, name);
    }
    thread(EU_TID, "event unit".into());
    for l in 0..t.lanes.len().max(1) {
        let name = match l {
            0 => "DMA".to_string(),
            l => format!("DMA lane {l}"),
        };
        thread(DMA_TID + l as u32, name);
    }
    out
}

/// A region's name.
fn region(t: &Timeline, id: u32) -> String {
    match t.opts.firmware_regions.then(|| mailbox::regions::name(id)) {
        Some(Some(n)) => n.to_string(),
        _ => format!("region {id}"),
    }
}

/// One event as JSON.
fn event(t: &Timeline, e: &Event) -> Value {
    let hz = t.opts.clock_hz;
    match *e {
        Event::Slice {
            tid,
            begin,
            end,
            what,
        } => {
            let mut args = Map::new();
            args.insert("begin_cycle".into(), json!(begin));
            args.insert("end_cycle".into(), json!(end));
            args.insert("cycles".into(), json!(end - begin));
            let (name, cat) = match what {
                What::Region(id) => {
                    args.insert("region".into(), json!(id));
                    (region(t, id), "region")
                }
                What::Sleep(w, events) => {
                    match w {
                        Wait::Barrier(n) => {
                            args.insert("barrier".into(), json!(n));
                        }
                        Wait::Mutex(n) => {
                            args.insert("mutex".into(), json!(n));
                        }
                        _ => {}
                    }
                    if let Some(ev) = events {
                        args.insert("events".into(), json!(hex(ev)));
                    }
                    (w.name(events).to_string(), "sleep")
                }
                What::Dma {
                    transfer: x,
                    queued,
                    done,
                } => {
                    let dir = if x.to_l1 { "L2 to L1" } else { "L1 to L2" };
                    args.insert("bytes".into(), json!(x.len));
                    args.insert("direction".into(), json!(dir));
                    args.insert("core".into(), json!(x.core));
                    args.insert("id".into(), json!(x.id));
                    args.insert("tcdm".into(), json!(hex(x.tcdm)));
                    args.insert("external".into(), json!(hex(x.ext)));
                    if let Some((row, stride)) = x.rows {
                        args.insert("row_bytes".into(), json!(row));
                        args.insert("stride".into(), json!(stride));
                    }
                    args.insert("queued_cycle".into(), json!(queued));
                    args.insert("first_beat_cycle".into(), json!(x.start));
                    args.insert("done_cycle".into(), json!(done));
                    args.insert("completed".into(), json!(done.is_some()));
                    (format!("{dir} {} B", x.len), "dma")
                }
                What::Eu(_) => unreachable!("event-unit records are instants"),
            };
            json!({"ph": "X", "pid": PID, "tid": tid, "name": name, "cat": cat,
                   "ts": us(begin, hz), "dur": us(end - begin, hz), "args": args})
        }
        Event::Instant { tid, at, what } => {
            let (name, args) = match what {
                What::Eu(EuRecord::DispatchPush {
                    core, value, team, ..
                }) => (
                    "dispatch push".to_string(),
                    json!({"cycle": at, "core": core, "value": hex(value), "team": hex(team)}),
                ),
                What::Eu(EuRecord::DispatchPop { core, value, .. }) => (
                    format!("dispatch pop (core {core})"),
                    json!({"cycle": at, "core": core, "value": hex(value)}),
                ),
                What::Eu(EuRecord::BarrierRelease {
                    core,
                    barrier,
                    target,
                    ..
                }) => (
                    format!("barrier {barrier} release"),
                    json!({"cycle": at, "barrier": barrier, "last_core": core,
                           "target": hex(target),
                           "resume_cycle": at + cost_models::cluster::BARRIER}),
                ),
                _ => unreachable!("only event-unit records are instants"),
            };
            json!({"ph": "i", "s": "t", "pid": PID, "tid": tid, "name": name,
                   "cat": "event_unit", "ts": us(at, hz), "args": args})
        }
        Event::Counter { core, at, values } => {
            let args: Map<String, Value> = CAUSES
                .iter()
                .zip(values)
                .map(|(k, v)| (k.to_string(), json!(v)))
                .collect();
            json!({"ph": "C", "pid": PID, "tid": core, "name": format!("core {core} stalls"),
                   "ts": us(at, hz), "args": args})
        }
    }
}

/// The `otherData` object: what the trace is, and what it left out.
fn other(t: &Timeline) -> Value {
    let w = t.opts.window;
    json!({
        "generator": "mclsim",
        "clock_hz": t.opts.clock_hz,
        "cycles": t.cycles,
        "sample_cycles": t.opts.sample,
        "window": (w != super::Window::ALL).then(|| json!([w.start, w.end])),
        "max_events": MAX_EVENTS,
        "dropped_events": t.dropped,
        "stall_causes": CAUSES,
    })
}

/// Bytes the trace will take, about (the first events serialized, the rest at their average).
pub fn estimate(t: &Timeline) -> u64 {
    let probe = 2048.min(t.events.len());
    let sized: usize = t.events[..probe]
        .iter()
        .map(|e| event(t, e).to_string().len() + 2)
        .sum();
    let rest = (t.events.len() - probe) as u64 * sized as u64 / probe.max(1) as u64;
    let meta: usize = metadata(t).iter().map(|m| m.to_string().len() + 2).sum();
    sized as u64 + rest + meta as u64 + other(t).to_string().len() as u64 + 64
}

/// Write the trace (events sorted by the caller).
pub(super) fn write(t: &Timeline, out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(
        out,
        "{{\"displayTimeUnit\":\"ns\",\"otherData\":{},\"traceEvents\":[",
        other(t)
    )?;
    let mut first = true;
    let mut line = |out: &mut dyn Write, v: &Value| -> std::io::Result<()> {
        if !first {
            out.write_all(b",\n")?;
        }
        first = false;
        serde_json::to_writer(&mut *out, v).map_err(std::io::Error::other)
    };
    for m in metadata(t) {
        line(out, &m)?;
    }
    for e in &t.events {
        line(out, &event(t, e))?;
    }
    out.write_all(b"\n]}\n")
}
