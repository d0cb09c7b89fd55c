//! `cdts eval`'s request handling on arbitrary bytes: it answers or refuses, never panics, and
//! an answer is JSON holding only finite numbers.
#![no_main]

mod check;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut out = Vec::new();
    if cdts_api::eval::run(data, &mut out, cdts_api::eval::Overrides::default()).is_ok() {
        check::response(&out);
    }
});
