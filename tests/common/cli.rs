//! Running the `cdts` binary as a user does: arguments, a request on stdin, the exit code and both
//! streams back.

use std::io::{ErrorKind, Write};
use std::process::{Command, Stdio};

/// What one run of the program gave.
pub struct Output {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `cdts ARGS` with `stdin` as its standard input.
///
/// The request is written from its own thread, so a response larger than a pipe buffer cannot
/// deadlock the two processes. A broken pipe while writing means the program stopped reading (it
/// refused the request, or a flag, before reading all of it); that is not a test failure: the exit
/// code and the two streams say what happened.
pub fn run(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cdts"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn cdts");
    let mut pipe = child.stdin.take().expect("stdin");
    let request = stdin.as_bytes().to_vec();
    let writer = std::thread::spawn(move || match pipe.write_all(&request) {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => panic!("write stdin: {e}"),
        _ => {}
    });
    let out = child.wait_with_output().expect("wait for cdts");
    writer.join().expect("stdin writer");
    Output {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
    }
}
