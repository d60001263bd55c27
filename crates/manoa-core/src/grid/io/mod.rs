//! Map and scenario file formats: Moving AI `.map`/`.scen`, ROS `map_server` YAML + PGM/PNG,
//! ASCII text. Every loader reports bad input as [`crate::Error::Parse`] naming file and line.

pub mod ascii;
