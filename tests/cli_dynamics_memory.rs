//! `cdts dynamics` holds one sample at a time: its peak memory does not grow with the batch.
//! (Its own test binary: the peak is read from the process's waited-for children, and this file
//! runs no other child.)

use std::io::Write;
use std::process::{Command, Stdio};

/// A request of `n` samples with q, v and τ each.
fn request(n: usize) -> Vec<u8> {
    let mut text = String::from(r#"{"samples": ["#);
    for k in 0..n {
        let x: Vec<String> = (0..7).map(|i| format!("{:.6}", ((k * 7 + i) as f64 * 0.37).sin())).collect();
        let x = x.join(",");
        text += &format!(r#"{}{{"q": [{x}], "v": [{x}], "tau": [{x}]}}"#, if k == 0 { "" } else { "," });
    }
    text += "]}";
    text.into_bytes()
}

/// The largest resident set (KiB) of the children waited for so far.
fn children_peak_kib() -> i64 {
    // SAFETY: getrusage writes the usage into the zeroed struct it is given.
    unsafe {
        let mut usage = std::mem::zeroed::<libc::rusage>();
        libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage);
        usage.ru_maxrss
    }
}

fn peak_of_run(n: usize) -> i64 {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cdts"))
        .arg("dynamics")
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let input = request(n);
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(&input));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    children_peak_kib()
}

#[test]
fn peak_memory_does_not_grow_with_the_samples() {
    // The small run first: the peak over children is then the large run's, if larger.
    let small = peak_of_run(1_000);
    let large = peak_of_run(100_000);
    // 100 000 samples held in memory take about 30 MB (three vectors of seven each, and the
    // parse); read one at a time, the difference is the allocator's noise.
    assert!(large - small < 4 * 1024, "peak {small} KiB at 1e3 samples, {large} KiB at 1e5");
}
