//! `mclsim run --gdb`: Debian's `gdb-multiarch` in batch mode debugs the 4-core test program of
//! tests/programs/gdb (built with debug info): a breakpoint in `kernel` on core 3 (thread 4), a
//! variable read, a watchpoint on the global core 3 stores, a step, and a continue to the end,
//! which gdb reports as the process exit. The debugged run's `--json` counters must equal the
//! same run's under `--trace-timing`, which is also observed (one instruction at a time); for
//! this small program the plain, unobserved run agrees too, which the test checks as well.
//! Bad `--gdb` addresses get one `error:` line and status 2.

use std::io::{BufRead, BufReader, Read};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const ELF: &str = "tests/programs/gdb/cores.elf";

fn mclsim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mclsim"))
}

/// The per-core counters and the exit of a `--json` run.
fn counters(json: &str) -> (serde_json::Value, serde_json::Value) {
    let v: serde_json::Value = serde_json::from_str(json).expect("run --json output");
    (v["cores"].clone(), v["status"].clone())
}

fn reference(extra: &[&str]) -> (serde_json::Value, serde_json::Value) {
    let out = mclsim()
        .args(["run", ELF, "--cores", "4", "--json"])
        .args(extra)
        .stderr(Stdio::null())
        .output()
        .unwrap();
    assert!(out.status.success());
    counters(&String::from_utf8(out.stdout).unwrap())
}

/// Wait for `child` at most `secs` seconds (killed after), its exit status.
fn wait(child: &mut std::process::Child, secs: u64) -> std::process::ExitStatus {
    let deadline = Instant::now() + Duration::from_secs(secs);
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        if Instant::now() > deadline {
            child.kill().ok();
            panic!("timed out after {secs} s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Debug the program with gdb running `commands` (one a line); (gdb's output, mclsim's exit
/// status, mclsim's stdout).
fn session(name: &str, commands: &str) -> (String, Option<i32>, String) {
    let gdb = "gdb-multiarch";
    assert!(
        Command::new(gdb).arg("--version").output().is_ok(),
        "{gdb} not found: apt-get install gdb-multiarch (.ci/run does)"
    );
    let mut server = mclsim()
        .args(["run", ELF, "--cores", "4", "--json", "--gdb", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(server.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    // gdb: listening on 127.0.0.1:PORT (target remote 127.0.0.1:PORT)
    let addr = line
        .strip_prefix("gdb: listening on ")
        .and_then(|r| r.split(' ').next())
        .unwrap_or_else(|| panic!("no listening line: {line:?}"))
        .to_string();
    assert!(addr.starts_with("127.0.0.1:"), "{line}");
    let script = std::env::temp_dir().join(format!("mclsim-gdb-{}-{name}.gdb", std::process::id()));
    std::fs::write(
        &script,
        format!(
            "set pagination off\nset confirm off\ndirectory tests/programs/gdb\n\
             target remote {addr}\n{commands}"
        ),
    )
    .unwrap();
    let mut gdb = Command::new(gdb)
        .args(["-batch", "-nx", "-x"])
        .arg(&script)
        .arg(ELF)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (mut gout, mut gerr) = (gdb.stdout.take().unwrap(), gdb.stderr.take().unwrap());
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        gout.read_to_string(&mut s).unwrap();
        let mut e = String::new();
        gerr.read_to_string(&mut e).unwrap();
        s + &e
    });
    let gs = wait(&mut gdb, 120);
    let text = reader.join().unwrap();
    std::fs::remove_file(&script).ok();
    assert!(gs.success(), "gdb failed:\n{text}");
    let status = wait(&mut server, 60);
    let mut stdout = String::new();
    server
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut stdout)
        .unwrap();
    (text, status.code(), stdout)
}

#[test]
fn break_on_core_3_watch_step_and_continue_to_the_end() {
    let (text, status, stdout) = session(
        "watch",
        "break kernel if core == 3
continue
info threads
print core
watch watched
continue
print results[3][15]
stepi
next
info registers pc
delete
continue
",
    );
    // The breakpoint stops thread 4 (core 3) in kernel with core = 3.
    assert!(
        text.contains("Thread 4 hit Breakpoint 1, kernel (core=3)"),
        "{text}"
    );
    assert!(text.contains("$1 = 3"), "{text}");
    // info threads lists the 4 cores as threads, with the server's extra info.
    for t in 1..=4 {
        assert!(
            text.contains(&format!("Thread {t} (core {}, cycle ", t - 1)),
            "thread {t}:\n{text}"
        );
    }
    // The watchpoint catches core 3's store of its sum, 4 * (0 + ... + 15).
    assert!(text.contains("Hardware watchpoint 2: watched"), "{text}");
    assert!(
        text.contains("Old value = 0") && text.contains("New value = 480"),
        "{text}"
    );
    assert!(text.contains("$2 = 60"), "{text}");
    // stepi leaves kernel for cstart's next line, next goes one line on.
    assert!(text.contains("cstart (core=3) at ./cores.c:28"), "{text}");
    assert!(text.contains("29\t    if (core == 0) {"), "{text}");
    assert!(text.contains("pc             0x"), "{text}");
    assert!(
        text.contains("[Inferior 1 (Remote target) exited normally]"),
        "{text}"
    );
    assert_eq!(status, Some(0));
    let debugged = counters(&stdout);
    assert_eq!(debugged, reference(&["--trace-timing"]));
    assert_eq!(debugged, reference(&[]));
}

#[test]
fn kill_ends_the_run_stopped() {
    let (text, status, stdout) = session("kill", "break kernel thread 2\ncontinue\nkill\n");
    assert!(
        text.contains("Thread 2 hit Breakpoint 1, kernel (core=1)"),
        "{text}"
    );
    assert_eq!(status, Some(1));
    assert_eq!(counters(&stdout).1, "stopped");
}

#[test]
fn bad_addresses_are_refused() {
    for bad in ["", "abc", "70000", "host:", "1.2.3.4:99999"] {
        let out = mclsim().args(["run", ELF, "--gdb", bad]).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{bad}: {err}");
        assert!(
            err.starts_with("error:") && err.lines().count() == 1,
            "{bad}: {err}"
        );
    }
}

#[test]
fn a_port_in_use_and_a_lost_connection_are_errors() {
    let taken = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let out = mclsim()
        .args(["run", ELF, "--gdb", &port])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.starts_with("error: --gdb: cannot listen on 127.0.0.1:"),
        "{err}"
    );
    // A client that connects and goes away mid-session: the run ends with one error line.
    let mut server = mclsim()
        .args(["run", ELF, "--cores", "4", "--gdb", "0"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(server.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr = line.split(' ').nth(3).unwrap().to_string();
    {
        use std::io::Write;
        let mut s = std::net::TcpStream::connect(&addr).unwrap();
        s.write_all(b"+$?#3f").unwrap();
    }
    let status = wait(&mut server, 60);
    let mut rest = String::new();
    err.read_to_string(&mut rest).unwrap();
    assert_eq!(status.code(), Some(2), "{rest}");
    assert!(
        rest.starts_with("error: --gdb: the connection to gdb failed") && rest.lines().count() == 1,
        "{rest}"
    );
}

/// Send one packet (no-ack mode) and read one reply packet's data.
fn exchange(s: &mut std::net::TcpStream, data: &[u8]) -> String {
    use std::io::Write;
    if !data.is_empty() {
        let sum = data.iter().fold(0u8, |a, &b| a.wrapping_add(b));
        s.write_all(&[b"$", data, format!("#{sum:02x}").as_bytes()].concat())
            .unwrap();
    }
    let mut got = Vec::new();
    let mut b = [0u8];
    while !got.ends_with(b"#") || got.iter().filter(|&&c| c == b'$').count() == 0 {
        s.read_exact(&mut b).unwrap();
        got.push(b[0]);
    }
    let mut sum = [0u8; 2];
    s.read_exact(&mut sum).unwrap();
    let text = String::from_utf8(got).unwrap();
    let start = text.find('$').unwrap();
    text[start + 1..text.len() - 1].to_string()
}

#[test]
fn an_interrupt_stops_a_running_program() {
    use std::io::Write;
    // With 5 cores core 0 waits for a fifth kernel that never comes: it runs until interrupted.
    let mut server = mclsim()
        .args(["run", ELF, "--cores", "5", "--gdb", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(server.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    let addr = line.split(' ').nth(3).unwrap().to_string();
    let mut s = std::net::TcpStream::connect(&addr).unwrap();
    s.write_all(b"+").unwrap();
    assert_eq!(exchange(&mut s, b"QStartNoAckMode"), "OK");
    s.write_all(b"+").unwrap();
    s.write_all(b"$vCont;c#a8").unwrap();
    std::thread::sleep(Duration::from_millis(300));
    s.write_all(b"\x03").unwrap();
    let stop = exchange(&mut s, b"");
    assert!(stop.starts_with("T02thread:"), "{stop}");
    let info = exchange(&mut s, b"qThreadExtraInfo,1");
    let info: Vec<u8> = (0..info.len() / 2)
        .map(|k| u8::from_str_radix(&info[2 * k..2 * k + 2], 16).unwrap())
        .collect();
    let info = String::from_utf8(info).unwrap();
    assert!(
        info.starts_with("core 0, cycle ") && info.ends_with("running"),
        "{info}"
    );
    s.write_all(b"$k#6b").unwrap();
    let status = wait(&mut server, 60);
    assert_eq!(status.code(), Some(1));
}
