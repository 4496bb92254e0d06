//! The session's state machine on a real run, without gdb: scripted packets in, the replies and
//! the run's outcome checked (the test program of tests/programs/gdb, 4 cores).

use super::packet::tests::Pipe;
use super::packet::{frame, Incoming, Packets};
use super::Server;
use crate::observe::Fanout;
use crate::{Config, Exit, Machine, Outcome, Program};

const ELF: &[u8] = include_bytes!("../../../tests/programs/gdb/cores.elf");

fn machine() -> (Program, Machine) {
    let p = Program::parse(ELF).unwrap();
    let m = Machine::new(
        &p,
        &Config {
            cores: 4,
            ..Config::default()
        },
    )
    .unwrap();
    (p, m)
}

fn status(e: &Exit) -> i32 {
    match e {
        Exit::Pass => 0,
        _ => 1,
    }
}

/// gdb's side: the connection ack, no-ack mode (acknowledging its OK), then `packets`.
fn script(packets: &[String]) -> Pipe {
    let mut input = b"+".to_vec();
    input.extend_from_slice(&frame(b"QStartNoAckMode"));
    input.push(b'+');
    for p in packets {
        input.extend_from_slice(&frame(p.as_bytes()));
    }
    Pipe::with(&input)
}

/// The packets in what the server sent, in order (its acks skipped).
fn packets(output: &[u8]) -> Vec<String> {
    let mut out = Packets::new(Pipe::with(output));
    out.ack = false;
    let mut v = Vec::new();
    while let Ok(Incoming::Packet(d)) = out.read() {
        v.push(String::from_utf8(d).unwrap());
    }
    v
}

/// Run under `packets`: the replies, the outcome and the session's error.
fn debug(script_packets: &[String]) -> (Vec<String>, Outcome, Option<String>) {
    let (_, mut m) = machine();
    let pipe = script(script_packets);
    let output = pipe.output.clone();
    let mut server = Server::new(pipe, status);
    let o = m.run(Some(&mut server));
    let sent = packets(&output.borrow());
    (sent, o, server.error().map(str::to_string))
}

fn observed() -> Outcome {
    let (_, mut m) = machine();
    m.run(Some(&mut Fanout::default()))
}

fn counters(o: &Outcome) -> Vec<(u64, u64, [u64; 15])> {
    o.cores
        .iter()
        .map(|c| {
            let e = c.counters.events();
            let mut a = [0; 15];
            for (d, s) in a.iter_mut().zip(e) {
                *d = s;
            }
            (c.instructions, c.cycles, a)
        })
        .collect()
}

#[test]
fn break_step_continue_ends_with_the_observed_runs_counters() {
    let (p, _) = machine();
    let kernel = p.symbol("kernel").unwrap();
    let (sent, o, err) = debug(&[
        "?".into(),
        "qfThreadInfo".into(),
        format!("Z0,{kernel:x},2"),
        "vCont;c".into(),
        "z0,0,2".into(), // not a breakpoint: removing it is fine
        format!("z0,{kernel:x},2"),
        "Hc4".into(),
        "s".into(),
        "qThreadExtraInfo,4".into(),
        "vCont;c".into(),
    ]);
    assert_eq!(err, None);
    assert_eq!(sent[0], "OK", "{sent:?}"); // QStartNoAckMode
    assert!(sent[1].starts_with("T05thread:"), "{sent:?}");
    assert_eq!(sent[2], "m1,2,3,4");
    assert_eq!(sent[3], "OK");
    // The first core to reach kernel stops there, its pc reported.
    let pc = crate::gdb::target::hex_reg(kernel);
    assert!(sent[4].contains(&format!("20:{pc};swbreak:;")), "{sent:?}");
    assert_eq!(sent[5], "OK");
    assert_eq!(sent[6], "OK");
    assert_eq!(sent[7], "OK");
    // The step of core 3 ends when core 3 retires: thread 4 reported.
    assert!(sent[8].starts_with("T05thread:4;"), "{sent:?}");
    let info = String::from_utf8(
        (0..sent[9].len() / 2)
            .map(|k| u8::from_str_radix(&sent[9][2 * k..2 * k + 2], 16).unwrap())
            .collect(),
    )
    .unwrap();
    assert!(info.starts_with("core 3, cycle "), "{info}");
    assert_eq!(sent.last().map(String::as_str), Some("W00"));
    assert_eq!(o.exit, Exit::Pass);
    assert_eq!(counters(&o), counters(&observed()));
}

#[test]
fn a_write_watchpoint_stops_core_3_at_its_store() {
    let (p, _) = machine();
    let watched = p.symbol("watched").unwrap();
    let (sent, o, _) = debug(&[
        format!("Z2,{watched:x},4"),
        "c".into(),
        format!("m{watched:x},4"),
        format!("z2,{watched:x},4"),
        "c".into(),
    ]);
    assert_eq!(sent[1], "OK");
    assert!(
        sent[2].starts_with(&format!("T05watch:{watched:x};thread:4;")),
        "{sent:?}"
    );
    // Core 3's sum, 4 * (0 + 1 + ... + 15), is in memory after the store.
    assert_eq!(sent[3], crate::gdb::target::hex_reg(480));
    assert_eq!(sent.last().map(String::as_str), Some("W00"));
    assert_eq!(counters(&o), counters(&observed()));
}

#[test]
fn kill_ends_the_run_stopped_and_a_lost_connection_too() {
    let (sent, o, err) = debug(&["k".into()]);
    assert_eq!(o.exit, Exit::Stopped);
    assert_eq!(err, None);
    assert_eq!(sent, vec!["OK".to_string()]);
    let (sent, o, _) = debug(&["vKill;1".into()]);
    assert_eq!(o.exit, Exit::Stopped);
    assert_eq!(sent, vec!["OK".to_string(), "OK".to_string()]);
    // The script ends without a resume: the connection closes under the stopped run.
    let (_, o, err) = debug(&["g".into()]);
    assert_eq!(o.exit, Exit::Stopped);
    assert!(err.is_some_and(|e| e.contains("gdb closed the connection")));
}

#[test]
fn detach_lets_the_run_finish_alone() {
    let (sent, o, err) = debug(&["D".into()]);
    assert_eq!(err, None);
    assert_eq!(o.exit, Exit::Pass);
    assert_eq!(sent, vec!["OK".to_string(), "OK".to_string()]);
}

#[test]
fn memory_and_registers_through_the_packets() {
    let (p, _) = machine();
    let results = p.symbol("results").unwrap();
    let (sent, o, _) = debug(&[
        format!("M{results:x},4:01020304"),
        format!("m{results:x},4"),
        "m10200000,4".into(), // the peripheral window: never read
        "p20".into(),
        "Hg2".into(),
        "P5=78563412".into(),
        "p5".into(),
        "p341".into(), // mstatus (65 + 0x300)
        "p9999".into(),
        "X0,0:".into(),
        "k".into(),
    ]);
    assert_eq!(sent[1], "OK");
    assert_eq!(sent[2], "01020304");
    assert_eq!(sent[3], "E14");
    assert_eq!(sent[4], crate::gdb::target::hex_reg(p.entry));
    assert_eq!(sent[6], "OK");
    assert_eq!(sent[7], "78563412");
    assert_eq!(sent[8].len(), 8);
    assert_eq!(sent[9], "E01");
    assert_eq!(sent[10], "E14"); // address 0 is not mapped
    assert_eq!(o.exit, Exit::Stopped);
}
