//! libFuzzer target: the scenario reader and, for a small generated map, the map and the
//! checks of the robots on it.
#![no_main]
use libfuzzer_sys::fuzz_target;
use manoa_core::sim::scenario::{MapSpec, Scenario};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(s) = Scenario::from_json(text) else {
        return;
    };
    if let MapSpec::Generated(g) = &s.map
        && g.width.saturating_mul(g.height) <= 100_000
        && let Ok(Some(m)) = s.generated_map()
    {
        let _ = s.validate_on_map(&m);
    }
});
