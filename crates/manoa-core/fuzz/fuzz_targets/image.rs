//! libFuzzer target: the PGM/PNG reader and the map built from the image.
#![no_main]
use libfuzzer_sys::fuzz_target;
use manoa_core::grid::io::{image, ros};

fuzz_target!(|data: &[u8]| {
    if let Ok(img) = image::read(data, "fuzz.img") {
        assert_eq!(img.pixels.len(), img.width * img.height);
        let _ = ros::image_to_map(&img, &ros::RosMapMeta::default());
    }
});
