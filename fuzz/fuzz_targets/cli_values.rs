//! The value parsers of the `adfa` command line (`adfa_cli::cli`): durations (`--time-limit`), ε
//! (`--eps`), ε schedules (`--eps-schedule`), coordinates (`--start`/`--goal`),
//! `--connectivity`, `--resolution`, layer levels (`--f0`/`--f1`) and footprints
//! (`--footprint` at a few resolutions). Input: the value text. Checks: no panic, accepted
//! values within their documented range, and the canonical form of an accepted value reads
//! back to it. `tests/cli_values_prop.rs` checks the same with proptest.
#![no_main]

use adfa_cli::cli::args::{MAX_EPS, parse_duration, parse_eps, parse_schedule, parse_xy};
use adfa_cli::cli::{MAX_LEVEL, parse_connectivity, parse_non_negative, parse_positive};
use adfa_footprint::Footprint;
use libfuzzer_sys::fuzz_target;
use std::time::Duration;

fuzz_target!(|data: &[u8]| {
    let Ok(s) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(d) = parse_duration(s) {
        assert!(d <= Duration::from_secs(86_400 * 365), "{s:?} -> {d:?}");
        let back = parse_duration(&format!("{}s", d.as_secs_f64())).unwrap();
        assert!(
            back.abs_diff(d) <= Duration::from_nanos(16),
            "{s:?}: {d:?} -> {back:?}"
        );
    }
    if let Ok(e) = parse_eps(s) {
        assert!((1.0..=MAX_EPS).contains(&e), "{s:?} -> {e}");
        assert_eq!(parse_eps(&e.to_string()), Ok(e));
    }
    if let Ok(list) = parse_schedule(s) {
        let steps = list.steps();
        assert!(!steps.is_empty());
        assert!(
            steps.iter().all(|e| (1.0..=MAX_EPS).contains(e)),
            "{s:?} -> {steps:?}"
        );
        assert!(steps.windows(2).all(|w| w[0] > w[1]), "{s:?} -> {steps:?}");
        let text = steps
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",");
        assert_eq!(parse_schedule(&text).unwrap().steps(), steps);
    }
    if let Ok((x, y)) = parse_xy(s) {
        assert!(x >= 0 && y >= 0, "{s:?} -> ({x}, {y})");
        assert_eq!(parse_xy(&format!("{x},{y}")), Ok((x, y)));
    }
    if let Ok(c) = parse_connectivity(s) {
        assert!(c == 4 || c == 8);
    }
    if let Ok(v) = parse_positive(s) {
        assert!(v.is_finite() && v > 0.0, "{s:?} -> {v}");
    }
    if let Ok(v) = parse_non_negative(s) {
        assert!((0.0..=MAX_LEVEL).contains(&v), "{s:?} -> {v}");
    }
    for res in [0.05, 1.0, 1e-300, 1e300] {
        if let Ok(f) = Footprint::parse(s, res) {
            let (l, w) = (f.length(), f.width());
            assert!(
                l.is_finite() && l > 0.0 && w.is_finite() && w > 0.0,
                "{s:?}"
            );
            assert!(f.inscribed_cells().is_finite(), "{s:?}");
            let back = Footprint::parse(&format!("{l}x{w}"), res).unwrap();
            assert_eq!((back.length(), back.width()), (l, w));
        }
    }
});
