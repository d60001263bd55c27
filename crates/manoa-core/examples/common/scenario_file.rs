//! Shared by the diagnostics examples: a scenario JSON file and its map (a file next to it,
//! or in `maps/` beside it).

use manoa_core::GridMap;
use manoa_core::grid::io::load;
use manoa_core::sim::Scenario;
use std::path::Path;

/// The scenario in `path` and its map.
pub fn load_scenario(path: &str) -> (Scenario, GridMap) {
    let text = std::fs::read_to_string(path).expect("readable");
    let s = Scenario::from_json(&text).expect("a scenario");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let map_name = v["map"].as_str().expect("a map file");
    let dir = Path::new(path).parent().unwrap();
    let map = load(&dir.join("maps").join(map_name))
        .or_else(|_| load(&dir.join(map_name)))
        .expect("the map");
    (s, map)
}
