//! The main job's result files are the same bytes on every run: what depends on the machine (wall
//! times) goes to `<name>.timing.json` and `<name>.timing.svg`, which the repository ignores, so
//! that running `cdts experiments` on a clean checkout leaves it clean.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

/// Every file of `dir` by name.
fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .map(|p| (p.file_name().unwrap().to_string_lossy().into_owned(), std::fs::read(&p).unwrap()))
        .collect()
}

#[test]
fn two_runs_write_the_same_result_files() {
    let root = std::env::temp_dir().join(format!("cdts-reproducible-{}", std::process::id()));
    let runs: Vec<BTreeMap<String, Vec<u8>>> = (0..2)
        .map(|k| {
            let dir = root.join(k.to_string());
            std::fs::create_dir_all(&dir).unwrap();
            let out =
                common::cli::run(&["experiments", "--out", dir.to_str().unwrap(), "reach-point", "three-arm-mean"], "");
            assert_eq!(out.code, 0, "{}", out.stderr);
            files(&dir)
        })
        .collect();
    let names: Vec<&String> = runs[0].keys().collect();
    for expected in
        ["reach-point.json", "reach-point.svg", "reach-point.html", "three-arm-mean.json", "reach-point.timing.json"]
    {
        assert!(runs[0].contains_key(expected), "{expected} not written: {names:?}");
    }
    assert_eq!(runs[0].keys().collect::<Vec<_>>(), runs[1].keys().collect::<Vec<_>>());
    for (name, bytes) in &runs[0] {
        if name.contains(".timing.") {
            continue;
        }
        assert!(bytes == &runs[1][name], "{name} differs between two runs");
    }
    // The timings are apart, and they are timings.
    let timing: serde_json::Value = serde_json::from_slice(&runs[0]["reach-point.timing.json"]).unwrap();
    assert!(timing["solves"][0]["solve_time_us"].as_f64().unwrap() > 0.0, "{timing}");
    let result = String::from_utf8(runs[0]["reach-point.json"].clone()).unwrap();
    assert!(!result.contains("time_us"), "a wall time in reach-point.json");
    std::fs::remove_dir_all(&root).unwrap();
}

#[test]
fn the_repository_ignores_the_timing_files() {
    let ignore = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/.gitignore")).unwrap();
    for pattern in ["results/*.timing.json", "results/*.timing.svg"] {
        assert!(ignore.lines().any(|l| l == pattern), "{pattern} not in .gitignore");
    }
}

#[test]
fn png_writes_each_chart_for_papers() {
    let dir = std::env::temp_dir().join(format!("cdts-png-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out =
        common::cli::run(&["experiments", "--png", "--out", dir.to_str().unwrap(), "cross-arms", "reach-point"], "");
    assert_eq!(out.code, 0, "{}", out.stderr);
    for name in ["cross-arms", "reach-point"] {
        let png = std::fs::read(dir.join(format!("{name}.chart.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{name}");
    }
    // The page's screenshot keeps its name.
    assert!(!dir.join("cross-arms.png").exists() && !dir.join("reach-point.png").exists());
    let svg = std::fs::read_to_string(dir.join("reach-point.svg")).unwrap();
    for text in ["oblique view", "top view", "x (m)", "y (m)", "z (m)", "initial"] {
        assert!(svg.contains(text), "no '{text}' in reach-point.svg");
    }
    let svg = std::fs::read_to_string(dir.join("cross-arms.svg")).unwrap();
    for text in ["time (s)", "minimum link distance (mm)", "d_safe = 30 mm", "PGA with VFIs", "DQ without VFIs"] {
        assert!(svg.contains(text), "no '{text}' in cross-arms.svg");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
