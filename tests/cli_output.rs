//! The command line's output channel: writing to a pipe whose reader has gone (`mclsim ... |
//! head`) ends the process quietly, without a panic message.

#[cfg(unix)]
#[test]
fn output_to_a_closed_pipe_ends_quietly() {
    use std::os::unix::process::ExitStatusExt;
    use std::process::{Command, Stdio};
    let (reader, writer) = std::io::pipe().expect("pipe");
    // The reader is gone before the process writes anything.
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_mclsim"))
        .args([
            "profile",
            "--particles",
            "64",
            "--cores",
            "1",
            "--steps",
            "1",
        ])
        .stdout(Stdio::from(writer))
        .stderr(Stdio::piped())
        .output()
        .expect("run mclsim");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(
        out.status.signal(),
        Some(libc::SIGPIPE),
        "{:?} {stderr}",
        out.status
    );
}
