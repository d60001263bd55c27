//! Every size limit of `manoa_core::limits` at the places that read user input: refused quickly
//! with a typed error naming the key and the limit, before anything large is allocated.

use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::grid::io::{ascii, image, movingai, ros};
use manoa_core::limits::{MAX_CELLS, MAX_SIDE_CELLS};
use manoa_core::sim::scenario::Scenario;
use manoa_core::sim::trace::Trace;
use manoa_core::sim::verify::verify;
use manoa_core::{Error, GridMap};
use std::time::{Duration, Instant};

fn quick<T>(f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let out = f();
    assert!(
        t0.elapsed() < Duration::from_secs(5),
        "took {:?}",
        t0.elapsed()
    );
    out
}

fn message(r: Result<impl std::fmt::Debug, Error>) -> String {
    r.expect_err("refused").to_string()
}

#[test]
fn maps_beyond_the_cell_limit() {
    let e = message(quick(|| GridMap::new(20_000, 20_000, 1.0)));
    assert!(
        e.contains("20000×20000") && e.contains(&MAX_CELLS.to_string()),
        "{e}"
    );
    let e = message(quick(|| GridMap::new(MAX_SIDE_CELLS + 1, 1, 1.0)));
    assert!(e.contains(&MAX_SIDE_CELLS.to_string()), "{e}");
    let e = message(quick(|| GridMap::new(10, 10, 1e-300)));
    assert!(
        e.starts_with("resolution = ") && e.contains("0.0001"),
        "{e}"
    );
    let spec = RandomMapSpec::corners(20_000, 20_000, 0.3, ObstacleStyle::Cells, 0);
    assert!(message(quick(|| random_map(&spec))).contains("16777216"));
}

#[test]
fn readers_check_the_header_before_reading_the_cells() {
    let e = message(quick(|| {
        movingai::parse_map("type octile\nheight 20000\nwidth 20000\nmap\n", "big.map")
    }));
    assert!(
        e.starts_with("big.map:4: width × height = 20000×20000 cells"),
        "{e}"
    );
    let e = message(quick(|| {
        image::read(b"P5\n30000 30000\n255\n\x00", "big.pgm")
    }));
    assert!(
        e.starts_with("big.pgm: PGM width × height = 30000×30000"),
        "{e}"
    );
    let e = message(quick(|| ascii::parse_text(&".".repeat(40_000), "wide.txt")));
    assert!(e.starts_with("wide.txt:1: ") && e.contains("32768"), "{e}");
    let e = message(quick(|| {
        ros::parse_yaml("image: m.pgm\nresolution: 1e-300\n", "m.yaml")
    }));
    assert!(e.starts_with("m.yaml:2: resolution = "), "{e}");
}

#[test]
fn files_beyond_the_size_limit_are_not_read() {
    let path = std::env::temp_dir().join(format!("manoa-limits-{}.map", std::process::id()));
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(manoa_core::limits::MAX_FILE_BYTES + 1).unwrap(); // sparse
    let e = message(quick(|| manoa_core::grid::io::load(&path)));
    std::fs::remove_file(&path).unwrap();
    assert!(
        e.contains("larger than the limit of 268435456 bytes"),
        "{e}"
    );
}

fn scenario(map: &str, robots: usize, count: u64, max_time_s: f64) -> Result<Scenario, Error> {
    let robot = r#"{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}"#;
    let robots = vec![robot; robots].join(", ");
    Scenario::from_json(&format!(
        r#"{{"map": {map}, "robots": [{robots}],
        "obstacles": {{"count": {count}, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1}},
        "planner": {{"name": "dwa"}}, "sim": {{"dt_s": 0.1, "max_time_s": {max_time_s}}}}}"#
    ))
}

#[test]
fn scenarios_beyond_the_limits() {
    let map = r#"{"width": 12, "height": 10, "coverage": 0.2, "seed": 3, "resolution_m": 1e-300}"#;
    let e = message(quick(|| scenario(map, 1, 2, 30.0)));
    assert!(e.starts_with("map.resolution_m = "), "{e}");
    let map = r#"{"width": 20000, "height": 20000, "coverage": 0.2, "seed": 3}"#;
    let e = message(quick(|| scenario(map, 1, 2, 30.0)));
    assert!(
        e.starts_with("map.width × map.height = 20000×20000 cells"),
        "{e}"
    );
    let e = message(quick(|| scenario("\"a.map\"", 300, 2, 30.0)));
    assert!(
        e.starts_with("robots = 300: more than the limit of 256"),
        "{e}"
    );
    let e = message(quick(|| scenario("\"a.map\"", 1, 1_000_000_000, 30.0)));
    assert!(
        e.starts_with("obstacles.count = 1000000000: more than the limit of 10000"),
        "{e}"
    );
    let e = message(quick(|| scenario("\"a.map\"", 1, 2, 1e5)));
    assert!(
        e.starts_with("sim.max_time_s = 100000: ") && e.contains("limit of 100000"),
        "{e}"
    );
    let e = message(quick(|| scenario("\"a.map\"", 201, 2, 5e3)));
    assert!(
        e.contains("robot-steps, more than the limit of 1000000"),
        "{e}"
    );
    assert!(scenario("\"a.map\"", 8, 20, 300.0).is_ok());
}

#[test]
fn local_planner_windows_beyond_the_limits() {
    let with_window = |window: &str, max_time_s: f64| {
        let robot = r#"{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}"#;
        Scenario::from_json(&format!(
            r#"{{"map": "a.map", "robots": [{robot}],
            "obstacles": {{"count": 2, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1}},
            "planner": {{"name": "dwa", "window": {window}}}, "sim": {{"dt_s": 0.1, "max_time_s": {max_time_s}}}}}"#
        ))
    };
    for w in [
        r#"{"v_resolution_mps": 1e-12}"#,
        r#"{"yaw_rate_resolution_rps": 1e-9}"#,
        r#"{"predict_time_s": 1e6}"#,
    ] {
        let e = message(quick(|| with_window(w, 30.0)));
        assert!(
            e.starts_with("planner.window = ") && e.contains("limit of 1e6"),
            "{e}"
        );
    }
    let robot = r#"{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}"#;
    let e = message(quick(|| {
        Scenario::from_json(&format!(
            r#"{{"map": "a.map", "robots": [{robot}],
            "obstacles": {{"count": 2, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1}},
            "planner": {{"name": "idwa", "gate": {{"extension_s": 1e9}}}}}}"#
        ))
    }));
    assert!(e.starts_with("planner.gate.extension_s = "), "{e}");
    let e = message(quick(|| {
        with_window(r#"{"v_resolution_mps": 0.0005}"#, 9000.0)
    }));
    assert!(
        e.starts_with("sim.max_time_s = 90000 steps") && e.contains("2e10"),
        "{e}"
    );
    assert!(with_window("{}", 300.0).is_ok());
}

#[test]
fn a_tiny_resolution_keep_free_box_is_bounded() {
    // Built directly (no validation): the keep-free loop is clamped to the map, the map refused.
    let mut s = scenario(
        r#"{"width": 12, "height": 10, "coverage": 0.2, "seed": 3}"#,
        1,
        2,
        30.0,
    )
    .unwrap();
    if let manoa_core::sim::scenario::MapSpec::Generated(g) = &mut s.map {
        g.resolution_m = 1e-300;
    }
    assert!(message(quick(|| s.generated_map())).starts_with("map.resolution_m = "));
}

#[test]
fn traces_with_ragged_steps_or_bad_headers_do_not_panic() {
    let header = r#"{"map":{"width":4,"height":1,"resolution":1.0,"rows":["...."]},"robot_radius_m":0.3,"obstacle_radius_m":0.2,"dt_s":0.1}"#;
    let ragged = format!(
        "{header}\n{}\n{}\n{}",
        r#"{"t":0,"robots":[[0.5,0.5,0,0,0],[3.5,0.5,0,0,0]],"obstacles":[]}"#,
        r#"{"t":0.1,"robots":[[0.6,0.5,0,0,0]],"obstacles":[]}"#,
        r#"{"t":0.2,"robots":[[0.7,0.5,0,0,0],[3.4,0.5,0,0,0]],"obstacles":[]}"#
    );
    let v = verify(&Trace::parse(&ragged).unwrap()).unwrap();
    assert_eq!(v.steps, 3);
    // a long dt_s makes the deadlock window one step: the ragged step is inside it
    let long_dt = ragged.replace(
        r#""dt_s":0.1"#,
        r#""dt_s":10.0,"goals":[[3,0.5],[3,0.5]],"goal_tolerance_m":0.1"#,
    );
    let v = verify(&Trace::parse(&long_dt).unwrap()).unwrap();
    assert!(!v.robots[1].deadlocked);
    let radii = ragged.replace(r#""robot_radius_m":0.3"#, r#""robot_radius_m":[0.3]"#);
    let e = message(verify(&Trace::parse(&radii).unwrap()));
    assert!(e.contains("`robot_radius_m` lists 1 radii"), "{e}");
    let big = ragged.replace(
        r#""width":4,"height":1"#,
        r#""width":100000,"height":100000"#,
    );
    let e = message(quick(|| verify(&Trace::parse(&big).unwrap())));
    assert!(e.starts_with("trace:1: map.width × map.height"), "{e}");
    // a robot disc covering a large map at every step: too much work, refused at once
    let rows = vec![format!("\"{}\"", ".".repeat(4000)); 4000].join(",");
    let huge = format!(
        r#"{{"map":{{"width":4000,"height":4000,"resolution":1.0,"rows":[{rows}]}},"robot_radius_m":1900,"obstacle_radius_m":0.2,"dt_s":0.1}}"#
    ) + &"\n{\"t\":0,\"robots\":[[2000,2000,0,0,0]],\"obstacles\":[]}".repeat(300);
    let e = message(quick(|| verify(&Trace::parse(&huge).unwrap())));
    assert!(e.contains("more than the limit of 4e9"), "{e}");
}
