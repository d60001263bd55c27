//! ROS `map_server` maps: a YAML file (`image`, `resolution`, `origin`, `negate`,
//! `occupied_thresh`, `free_thresh`, optional `mode`) next to a PGM/PNG image.
//!
//! Occupancy follows map_server's *trinary* reading: `p = (255 − grey)/255` (or `grey/255`
//! with `negate: 1`); `p > occupied_thresh` is occupied, `p < free_thresh` free, anything in
//! between unknown. manoa treats **unknown as blocked** (a robot should not plan through space
//! it has not seen). The image's top row is the map's top row.
//!
//! `mode: scale` reads the same way (map_server scales the in-between values to 1–99; manoa,
//! which has only free and blocked, blocks them as it blocks unknown). `mode: raw` takes each
//! grey value `v` as the occupancy itself (map_server's raw mode; `negate` and the thresholds
//! do not apply): `v < 100` is free and `v = 100` occupied — the reading of Nav2's static
//! costmap layer with its defaults (`trinary_costmap`, `lethal_cost_threshold: 100`) — and any
//! other value unknown, so blocked.
//!
//! Keys manoa does not read are ignored, as map_server ignores them (Nav2's own maps carry
//! e.g. `map_type`), except one that looks like a misspelt key manoa reads (the same letters
//! up to case, or at most two edits away): that is an error naming both, since the misspelt
//! key's value would otherwise be silently lost.
//!
//! The YAML `origin` `[x, y, yaw]` is the map frame: `x, y` (the lower-left pixel's corner in
//! the map frame) become [`GridMap::origin_m`], applied wherever a coordinate comes in or goes
//! out (planning, scenarios, traces, plots), and are written back on save. A rotated map frame
//! (`yaw ≠ 0`) is refused, naming `origin`.

use super::image::{self, GreyImage};
use crate::error::{Error, Result};
use crate::grid::GridMap;

/// The keys of a map_server YAML file, as manoa reads them.
#[derive(Debug, Clone, PartialEq)]
pub struct RosMapMeta {
    /// Image path as written (relative to the YAML file's folder unless absolute).
    pub image: String,
    /// Metres per pixel (> 0).
    pub resolution: f64,
    /// `[x, y, yaw]` of the lower-left pixel in the ROS map frame (`x, y` applied as the
    /// map's [`GridMap::origin_m`]; `yaw` must be 0).
    pub origin: [f64; 3],
    /// Whether white means occupied.
    pub negate: bool,
    /// Occupancy probability above which a pixel is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a pixel is free.
    pub free_thresh: f64,
    /// `mode`: how grey values become occupancy (default [`MapMode::Trinary`]).
    pub mode: MapMode,
}

/// map_server's `mode` key: how a pixel's grey value becomes occupancy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapMode {
    /// Occupied above `occupied_thresh`, free below `free_thresh`, unknown between (blocked).
    #[default]
    Trinary,
    /// As trinary for manoa: the in-between values, which map_server scales to 1–99, are
    /// blocked like unknown.
    Scale,
    /// The grey value is the occupancy: below 100 free, 100 occupied, anything else unknown.
    Raw,
}

/// The keys [`parse_yaml`] reads (any other is ignored unless it looks like one of these
/// misspelt).
pub const KEYS: [&str; 7] = [
    "image",
    "resolution",
    "origin",
    "negate",
    "occupied_thresh",
    "free_thresh",
    "mode",
];

/// The key of [`KEYS`] that `key` looks like a misspelling of: the same up to case, or at most
/// two single-character edits away (insertions, deletions, substitutions).
fn misspelt(key: &str) -> Option<&'static str> {
    let k: Vec<char> = key.to_lowercase().chars().collect();
    KEYS.iter().copied().find(|known| {
        let t: Vec<char> = known.chars().collect();
        // Levenshtein distance, one row at a time
        let mut row: Vec<usize> = (0..=t.len()).collect();
        for (i, &a) in k.iter().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, &b) in t.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + usize::from(a != b)).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[t.len()] <= 2
    })
}

impl Default for RosMapMeta {
    fn default() -> Self {
        RosMapMeta {
            image: String::new(),
            resolution: 1.0,
            origin: [0.0; 3],
            negate: false,
            occupied_thresh: 0.65,
            free_thresh: 0.196,
            mode: MapMode::Trinary,
        }
    }
}

fn strip_quotes(s: &str) -> &str {
    let s = s.trim();
    if s.len() >= 2
        && ((s.starts_with('"') && s.ends_with('"')) || (s.starts_with('\'') && s.ends_with('\'')))
    {
        &s[1..s.len() - 1]
    } else {
        s
    }
}

/// Parses the flat YAML of a map_server map (one `key: value` per line; `#` comments).
pub fn parse_yaml(text: &str, source: &str) -> Result<RosMapMeta> {
    let mut meta = RosMapMeta::default();
    let mut seen_image = false;
    let mut seen_res = false;
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        let l = raw.split(" #").next().unwrap_or("").trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let Some((key, value)) = l.split_once(':') else {
            return Err(Error::parse(
                source,
                Some(line),
                format!("expected `key: value`, got {l:?}"),
            ));
        };
        let key = key.trim();
        let value = strip_quotes(value);
        let num = |what: &str| -> Result<f64> {
            value
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    Error::parse(
                        source,
                        Some(line),
                        format!("`{what}` must be a finite number, got {value:?}"),
                    )
                })
        };
        match key {
            "image" => {
                if value.is_empty() {
                    return Err(Error::parse(source, Some(line), "`image` is empty"));
                }
                meta.image = value.to_string();
                seen_image = true;
            }
            "resolution" => {
                meta.resolution = num("resolution")?;
                if meta.resolution <= 0.0 {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!("`resolution` must be > 0, got {value}"),
                    ));
                }
                crate::limits::check_resolution("resolution", meta.resolution)
                    .map_err(|e| Error::parse(source, Some(line), e.to_string()))?;
                seen_res = true;
            }
            "origin" => {
                let inner = value.trim_start_matches('[').trim_end_matches(']');
                let parts: Vec<f64> = inner
                    .split(',')
                    .filter_map(|p| p.trim().parse::<f64>().ok())
                    .collect();
                if parts.len() != 3 || parts.iter().any(|v| !v.is_finite()) {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!("`origin` must be [x, y, yaw], got {value:?}"),
                    ));
                }
                if parts[2] != 0.0 {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!(
                            "`origin` yaw {} is not supported (a rotated map frame): only [x, y, 0]",
                            parts[2]
                        ),
                    ));
                }
                meta.origin = [parts[0], parts[1], 0.0];
            }
            "negate" => {
                meta.negate = match value {
                    "0" | "false" | "False" => false,
                    "1" | "true" | "True" => true,
                    _ => {
                        return Err(Error::parse(
                            source,
                            Some(line),
                            format!("`negate` must be 0 or 1, got {value:?}"),
                        ));
                    }
                }
            }
            "occupied_thresh" | "free_thresh" => {
                let v = num(key)?;
                if !(0.0..=1.0).contains(&v) {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!("`{key}` must be in [0, 1], got {value}"),
                    ));
                }
                if key == "occupied_thresh" {
                    meta.occupied_thresh = v;
                } else {
                    meta.free_thresh = v;
                }
            }
            "mode" => {
                meta.mode = match value {
                    "trinary" => MapMode::Trinary,
                    "scale" => MapMode::Scale,
                    "raw" => MapMode::Raw,
                    _ => {
                        return Err(Error::parse(
                            source,
                            Some(line),
                            format!(
                                "`mode: {value}` is not a map_server mode (trinary, scale or raw)"
                            ),
                        ));
                    }
                };
            }
            _ => {
                if let Some(known) = misspelt(key) {
                    return Err(Error::parse(
                        source,
                        Some(line),
                        format!(
                            "unknown key `{key}` in a map_server YAML: did you mean `{known}`?"
                        ),
                    ));
                }
                // not a key manoa reads (map_server ignores it too)
            }
        }
    }
    if !seen_image {
        return Err(Error::parse(source, None, "missing key `image`"));
    }
    if !seen_res {
        return Err(Error::parse(source, None, "missing key `resolution`"));
    }
    if meta.free_thresh > meta.occupied_thresh {
        return Err(Error::parse(
            source,
            None,
            "`free_thresh` must not exceed `occupied_thresh`",
        ));
    }
    Ok(meta)
}

/// Occupancy of a grey image under the mode and thresholds of `meta` (unknown counts as
/// blocked; see the module docs).
pub fn image_to_map(img: &GreyImage, meta: &RosMapMeta) -> Result<GridMap> {
    let flags: Vec<bool> = img
        .pixels
        .iter()
        .map(|&g| {
            if meta.mode == MapMode::Raw {
                return g >= 100; // occupied (100) or unknown (anything above): blocked
            }
            let p = if meta.negate {
                g as f64 / 255.0
            } else {
                (255.0 - g as f64) / 255.0
            };
            p >= meta.free_thresh // occupied (> occupied_thresh) or unknown: blocked
        })
        .collect();
    let mut map = GridMap::from_top_first_flags(img.width, img.height, meta.resolution, &flags)?;
    map.set_origin_m([meta.origin[0], meta.origin[1]])?;
    Ok(map)
}

/// The map as a grey image: free 254, blocked 0 (map_server's own saver's levels).
pub fn map_to_image(map: &GridMap) -> GreyImage {
    let pixels = map
        .to_top_first_flags()
        .iter()
        .map(|&b| if b { 0 } else { 254 })
        .collect();
    GreyImage {
        width: map.width(),
        height: map.height(),
        pixels,
    }
}

/// The YAML text of a map_server map whose image is `image_name` (origin: the map's
/// [`GridMap::origin_m`], yaw 0).
pub fn to_yaml(map: &GridMap, image_name: &str) -> String {
    let origin = map.origin_m();
    format!(
        "image: {image_name}\nresolution: {}\norigin: [{}, {}, {}]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        map.resolution_m(),
        origin[0],
        origin[1],
        0.0
    )
}

/// Loads a map_server map from its YAML text; `read_image(path)` reads the image bytes given the
/// image path resolved against the YAML file's folder.
pub fn load(
    yaml_text: &str,
    source: &str,
    read_image: impl FnOnce(&str) -> Result<(Vec<u8>, String)>,
) -> Result<GridMap> {
    let meta = parse_yaml(yaml_text, source)?;
    let (bytes, image_source) = read_image(&meta.image)?;
    let img = image::read(&bytes, &image_source)?;
    image_to_map(&img, &meta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaml_and_thresholds() {
        let y = "image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
        let meta = parse_yaml(y, "m.yaml").unwrap();
        assert_eq!(meta.resolution, 0.05);
        // top row: black (occupied), white (free); bottom row: grey 205 (unknown), 254 (free)
        let img = GreyImage {
            width: 2,
            height: 2,
            pixels: vec![0, 255, 205, 254],
        };
        let m = image_to_map(&img, &meta).unwrap();
        assert!(
            m.is_blocked(0, 1) && !m.is_blocked(1, 1) && m.is_blocked(0, 0) && !m.is_blocked(1, 0)
        );
        assert_eq!(m.resolution_m(), 0.05);
    }

    #[test]
    fn yaml_errors_name_line_and_key() {
        assert_eq!(
            parse_yaml("image: a.pgm\nresolution: -1\n", "m.yaml")
                .unwrap_err()
                .to_string(),
            "m.yaml:2: `resolution` must be > 0, got -1"
        );
        assert!(
            parse_yaml("resolution: 1\n", "m.yaml")
                .unwrap_err()
                .to_string()
                .contains("missing key `image`")
        );
        assert_eq!(
            parse_yaml("image: a\nresolution: 1\noccupied_tresh: 0.5\n", "m.yaml")
                .unwrap_err()
                .to_string(),
            "m.yaml:3: unknown key `occupied_tresh` in a map_server YAML: did you mean `occupied_thresh`?"
        );
        assert!(
            parse_yaml("image: a\nResolution: 1\n", "m.yaml")
                .unwrap_err()
                .to_string()
                .contains("did you mean `resolution`?")
        );
        assert!(
            parse_yaml("image: a\nresolution: 1\nmode: trinery\n", "m.yaml")
                .unwrap_err()
                .to_string()
                .contains("m.yaml:3: `mode: trinery` is not a map_server mode")
        );
    }

    #[test]
    fn keys_map_server_ignores_are_ignored() {
        // Nav2's own `nav2_system_tests/maps/map_circular.yaml` carries `map_type: occupancy`
        let meta = parse_yaml(
            "image: m.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmap_type: occupancy\nfoo: 2\n",
            "m.yaml",
        )
        .unwrap();
        assert_eq!(meta.resolution, 0.05);
        assert_eq!(meta.mode, MapMode::Trinary);
    }

    #[test]
    fn scale_blocks_the_in_between_values_and_raw_reads_occupancy() {
        // free, occupied, unknown grey (205), an in-between grey
        let img = GreyImage {
            width: 4,
            height: 1,
            pixels: vec![254, 0, 205, 180],
        };
        let scale = RosMapMeta {
            mode: MapMode::Scale,
            ..RosMapMeta::default()
        };
        let m = image_to_map(&img, &scale).unwrap();
        let blocked: Vec<bool> = (0..4).map(|i| m.is_blocked(i, 0)).collect();
        assert_eq!(blocked, [false, true, true, true]);
        // raw: 0 and 99 free, 100 occupied, 254 unknown
        let img = GreyImage {
            width: 4,
            height: 1,
            pixels: vec![0, 99, 100, 254],
        };
        let raw = RosMapMeta {
            mode: MapMode::Raw,
            negate: true, // ignored in raw mode, as by map_server
            ..RosMapMeta::default()
        };
        let m = image_to_map(&img, &raw).unwrap();
        let blocked: Vec<bool> = (0..4).map(|i| m.is_blocked(i, 0)).collect();
        assert_eq!(blocked, [false, false, true, true]);
    }
}
