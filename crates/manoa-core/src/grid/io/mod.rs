//! Map and scenario file formats: Moving AI `.map`/`.scen`, ROS `map_server` YAML + PGM/PNG,
//! ASCII text. Every loader reports bad input as [`crate::Error::Parse`] naming file and line.

pub mod ascii;
pub mod image;
pub mod movingai;
pub mod ros;

use crate::error::{Error, Result};
use crate::grid::GridMap;
use std::path::{Path, PathBuf};

/// The map file formats manoa reads and writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MapFormat {
    /// Moving AI `.map`.
    MovingAi,
    /// ROS map_server `.yaml` (+ an image beside it).
    RosYaml,
    /// A PGM or PNG image (dark = blocked, map_server thresholds, 1 m per pixel).
    Image,
    /// ASCII text, top row first (`.` free, `#`/`@` blocked).
    Ascii,
}

impl MapFormat {
    /// The format implied by a file name's extension (ASCII for anything unknown).
    pub fn from_path(path: &Path) -> MapFormat {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("map") => MapFormat::MovingAi,
            Some("yaml") | Some("yml") => MapFormat::RosYaml,
            Some("pgm") | Some("png") => MapFormat::Image,
            _ => MapFormat::Ascii,
        }
    }
}

fn read_bytes(path: &Path) -> Result<Vec<u8>> {
    let io = |e: std::io::Error| Error::Io {
        path: path.display().to_string(),
        message: io_message(&e),
    };
    let len = std::fs::metadata(path).map_err(io)?.len();
    let limit = crate::limits::max_file_bytes();
    if len > limit {
        return Err(Error::Io {
            path: path.display().to_string(),
            message: format!(
                "file of {len} bytes is larger than the limit of {} bytes for a map or scenario file",
                limit
            ),
        });
    }
    std::fs::read(path).map_err(io)
}

fn io_message(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".to_string(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
        _ => e.to_string(),
    }
}

fn text_of(bytes: Vec<u8>, source: &str) -> Result<String> {
    String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        Error::parse(source, Some(line), "not a text file (invalid UTF-8)")
    })
}

/// Loads a map, choosing the format by extension (see [`MapFormat::from_path`]).
pub fn load(path: &Path) -> Result<GridMap> {
    load_as(path, MapFormat::from_path(path))
}

/// Loads a map in the given format.
pub fn load_as(path: &Path, format: MapFormat) -> Result<GridMap> {
    let source = path.display().to_string();
    let bytes = read_bytes(path)?;
    match format {
        MapFormat::MovingAi => movingai::parse_map(&text_of(bytes, &source)?, &source),
        MapFormat::Ascii => ascii::parse_text(&text_of(bytes, &source)?, &source),
        MapFormat::Image => {
            let img = image::read(&bytes, &source)?;
            ros::image_to_map(&img, &ros::RosMapMeta::default())
        }
        MapFormat::RosYaml => {
            let text = text_of(bytes, &source)?;
            let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
            ros::load(&text, &source, |image| {
                let p: PathBuf = if Path::new(image).is_absolute() {
                    PathBuf::from(image)
                } else {
                    dir.join(image)
                };
                Ok((read_bytes(&p)?, p.display().to_string()))
            })
        }
    }
}

fn write(path: &Path, bytes: &[u8]) -> Result<()> {
    std::fs::write(path, bytes).map_err(|e| Error::Io {
        path: path.display().to_string(),
        message: io_message(&e),
    })
}

/// Saves a map, choosing the format by extension. A ROS `.yaml` is written with a `.pgm`
/// image of the same stem beside it.
pub fn save(map: &GridMap, path: &Path) -> Result<()> {
    match MapFormat::from_path(path) {
        MapFormat::MovingAi => write(path, movingai::to_map_text(map).as_bytes()),
        MapFormat::Ascii => write(path, ascii::to_text(map).as_bytes()),
        MapFormat::Image => {
            let img = ros::map_to_image(map);
            let is_png = path
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("png"));
            let bytes = if is_png {
                image::to_png(&img)?
            } else {
                image::to_pgm(&img)
            };
            write(path, &bytes)
        }
        MapFormat::RosYaml => {
            let img_path = path.with_extension("pgm");
            let name = img_path
                .file_name()
                .and_then(|n| n.to_str())
                .unwrap_or("map.pgm")
                .to_string();
            write(&img_path, &image::to_pgm(&ros::map_to_image(map)))?;
            write(path, ros::to_yaml(map, &name).as_bytes())
        }
    }
}

/// Reads a Moving AI `.scen` file.
pub fn load_scen(path: &Path) -> Result<Vec<movingai::ScenRow>> {
    let source = path.display().to_string();
    movingai::parse_scen(&text_of(read_bytes(path)?, &source)?, &source)
}
