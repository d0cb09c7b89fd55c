//! Product tables and sparse product kernels generated from the metric of G(4,1) by `build.rs`,
//! checked in beside this file (`generated/products.rs`) so that they can be read without a
//! build. The test below regenerates them (the build script's output) and fails on any
//! difference; `CDTS_REGENERATE=1 cargo test -p cdts-cga` rewrites the file.
#![allow(missing_docs, dead_code, unused_imports, clippy::neg_multiply, clippy::double_parens)]

use cdts_algebra::{lit, Scalar};

include!("generated/products.rs");

#[cfg(test)]
mod tests {
    #[test]
    fn the_checked_in_kernels_are_the_generated_ones() {
        let generated = include_str!(concat!(env!("OUT_DIR"), "/products.rs"));
        let checked_in = include_str!("generated/products.rs");
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/generated/products.rs");
        cdts_gagen::check_checked_in(generated, checked_in, path).unwrap();
    }
}
