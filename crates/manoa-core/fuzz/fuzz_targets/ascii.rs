//! libFuzzer target: the ASCII map reader.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = manoa_core::grid::io::ascii::parse_text(text, "fuzz.txt");
    }
});
