//! GPPC dynamic (version 2) scenario parser and the `adfa scen` runner over it. Input: a
//! version-2 scenario, a NUL byte, then its `.patch` file.
#![no_main]

use adfa::planner::Algorithm;
use adfa_cli::scenarios::{Runner, ScenarioFile, run_file};
use adfa_grid_maps::Limits;
use adfa_grid_maps::movingai::{parse_dynamic_scen_with, parse_patches_with};
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let (scen_bytes, patch_bytes) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &b""[..]),
    };
    let Ok(text) = std::str::from_utf8(scen_bytes) else {
        return;
    };
    let Ok(mut scen) = parse_dynamic_scen_with(text, &LIMITS) else {
        return;
    };
    scen.initial_grid_with(&LIMITS)
        .expect("a parsed scenario's map is within the limits it was parsed with");
    assert_eq!(scen.query_count() + scen.paste_count(), scen.commands.len());
    let patches = std::str::from_utf8(patch_bytes)
        .ok()
        .and_then(|t| parse_patches_with(t, &LIMITS).ok())
        .unwrap_or_default();
    let _ = patches.check_scenario(&scen);
    scen.commands.truncate(256);
    let file = ScenarioFile::Dynamic { scen, patches };
    let mut runner = Runner::new(Algorithm::Astar, 1.0).unwrap();
    let _ = run_file(Path::new("fuzz.scen"), file, 1, &mut runner, &mut || {});
});
