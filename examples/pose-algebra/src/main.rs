//! `cargo run --release -- compare [--json]`: the library's comparison with the pose beside
//! DQ, CGA and PGA, through the same code as `cdts compare`.

fn main() -> std::process::ExitCode {
    let mut algebras = cdts::compare::builtin();
    algebras.push(cdts::compare::measurer::<pose_algebra::compared::PoseCompared>());
    cdts::compare::command::main_with(&algebras)
}
