//! The book's result tables are the program's output, not hand-copied numbers: the tables that do
//! not depend on timing are held equal to what the program prints now (`docs/regenerate`
//! rewrites them all).

use std::process::Command;

fn book_table(name: &str) -> String {
    let path = format!("{}/docs/src/results/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e} (run docs/regenerate)"))
}

#[test]
fn the_expressiveness_table_is_what_cdts_tasks_prints() {
    let out = Command::new(env!("CARGO_BIN_EXE_cdts")).arg("tasks").output().unwrap();
    assert!(out.status.success());
    let printed = String::from_utf8(out.stdout).unwrap();
    assert_eq!(printed, book_table("tasks.md"), "docs/src/results/tasks.md is stale: run docs/regenerate");
}

#[test]
fn the_book_includes_every_result_table() {
    let results = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/src/results.md")).unwrap();
    for table in ["experiments.md", "tasks.md", "bench.md", "compare.md", "compare-pose.md", "mujoco.md"] {
        assert!(results.contains(&format!("{{{{#include results/{table}}}}}")), "{table}");
        assert!(!book_table(table).trim().is_empty(), "{table} is empty");
    }
}
