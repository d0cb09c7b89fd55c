//! `cdts bench --backend all`: both backends in one process, interleaved, with their ratios.

mod common;

use serde_json::Value;

#[test]
fn both_backends_are_measured_in_one_run_with_their_ratios() {
    let out = common::cli::run(&["bench", "--backend", "all", "--millis", "1", "--rounds", "2", "--json"], "");
    assert_eq!(out.code, 0, "{}", out.stderr);
    let v: Value = serde_json::from_str(&out.stdout).unwrap();
    for kernel in ["fk", "jacobian", "cdts", "mpc_step"] {
        for algebra in ["cga", "dq", "pga"] {
            let n = v["native"][kernel][algebra].as_f64().unwrap();
            let c = v["canonical"][kernel][algebra].as_f64().unwrap();
            let r = v["native_over_canonical"][kernel][algebra].as_f64().unwrap();
            assert!(n > 0.0 && c > 0.0 && (r - n / c).abs() <= 1e-12 * r, "{kernel} {algebra}");
        }
    }
    // Kernels an algebra lacks stay null in every part.
    assert!(v["native"]["pointpair"]["dq"].is_null() && v["native_over_canonical"]["pointpair"]["dq"].is_null());
    let table = common::cli::run(&["bench", "--backend", "all", "--millis", "1", "--rounds", "1"], "");
    assert!(table.stdout.contains("| fk |") && table.stdout.contains("native / canonical"), "{}", table.stdout);
    let refused = common::cli::run(&["bench", "--backend", "all", "--rounds", "0"], "");
    assert_ne!(refused.code, 0);
}
