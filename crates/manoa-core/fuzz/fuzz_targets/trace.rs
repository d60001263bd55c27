//! libFuzzer target: the trace reader and the independent verifier.
#![no_main]
use libfuzzer_sys::fuzz_target;
use manoa_core::sim::{trace::Trace, verify::verify};

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data)
        && let Ok(t) = Trace::parse(text)
    {
        let _ = verify(&t);
    }
});
