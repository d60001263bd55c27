//! libFuzzer target: the ROS `map_server` YAML reader (the image it names is a fixed small PGM).
#![no_main]
use libfuzzer_sys::fuzz_target;

const IMAGE: &[u8] = b"P5\n3 2\n255\n\x00\xff\xcd\xfe\x0a\x80";

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = manoa_core::grid::io::ros::load(text, "fuzz.yaml", |name| {
            Ok((IMAGE.to_vec(), name.to_string()))
        });
    }
});
