//! libFuzzer target: the Moving AI `.map` reader (a panic or a timeout is a finding).
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = manoa_core::grid::io::movingai::parse_map(text, "fuzz.map");
    }
});
