//! The `cdts` program's library: the experiments and command-line front ends, shared by the
//! binary, the tests and the benches.
