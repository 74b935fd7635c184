//! Moving AI `.scen` (version 1) parser and the `adfa scen` checker. Input: a `.map`, a NUL
//! byte, then a `.scen` whose queries all use that map (as `adfa scen --map` does).
#![no_main]

use adfa::planner::Algorithm;
use adfa_cli::scenarios::{Runner, ScenarioFile, run_file};
use adfa_grid_maps::Limits;
use adfa_grid_maps::movingai::{detect_scen_kind, parse_map_with, parse_scen, printed_tolerance};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let (map_bytes, scen_bytes) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (&b""[..], data),
    };
    let Ok(text) = std::str::from_utf8(scen_bytes) else {
        return;
    };
    let _ = detect_scen_kind(text);
    for token in text.split_ascii_whitespace().take(64) {
        if let Some(t) = printed_tolerance(token) {
            assert!(!t.is_nan() && t >= 0.0, "{token:?} -> {t}");
        }
    }
    let Ok(scen) = parse_scen(text) else {
        return;
    };
    for q in &scen.queries {
        assert!(q.optimal.is_finite() && q.tolerance >= 0.0);
        assert!(!q.map_base_name().contains('/'));
        let _ = q.expects_no_path();
    }
    let Some(grid) = std::str::from_utf8(map_bytes)
        .ok()
        .and_then(|t| parse_map_with(t, &LIMITS).ok())
    else {
        return;
    };
    // As `scenarios::load` does: every query must be for a map of this size.
    let size = (grid.width(), grid.height());
    if scen
        .queries
        .iter()
        .any(|q| (q.map_width, q.map_height) != size)
    {
        return;
    }
    let file = ScenarioFile::v1_on(scen.queries.into_iter().take(64).collect(), grid);
    let mut runner = Runner::new(Algorithm::Astar, 1.0).unwrap();
    let _ = run_file(Path::new("fuzz.scen"), file, 1, &mut runner, &mut || {});
});
