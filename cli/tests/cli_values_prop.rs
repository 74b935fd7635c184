//! Property tests of what the command line reads and writes (issue 15, item 11), so that
//! `cargo test` covers on every machine what the `cli_values`, `scen_map` and `report_json`
//! fuzz targets (fuzz/) cover where `cargo fuzz` is installed:
//!
//! - the value parsers of `adfa_cli::cli` (durations, ε and ε schedules, coordinates,
//!   connectivity, positive and level numbers) and the footprint parser never panic, accept
//!   only values in their documented range, and read back their canonical form;
//! - the scen loader's map lookup ([`adfa_cli::scenarios::resolve_map`]) never panics on any map
//!   column and only ever returns an existing file;
//! - the JSON reports (`plan`, `scen`, `replay`) serialise any `f64`, NaN and ±∞ included,
//!   without panicking, to valid JSON in which every number is finite: a finite value is
//!   written as itself, a non-finite one as `null` (the README's rule).

use adfa::footprint::Footprint;
use adfa_cli::cli::args::{MAX_EPS, parse_duration, parse_eps, parse_schedule, parse_xy};
use adfa_cli::cli::{
    ImprovementReport, MAX_LEVEL, PlanReport, parse_connectivity, parse_non_negative,
    parse_positive,
};
use adfa_cli::replay::{AlgoTotals, ReplayReport};
use adfa_cli::scenarios::{FileReport, Mismatch, ScenReport, resolve_map};
use proptest::prelude::*;
use std::time::Duration;

const YEAR: Duration = Duration::from_secs(86_400 * 365);

/// Strings that look like the values these parsers read, plus anything at all.
fn value_text() -> impl Strategy<Value = String> {
    prop_oneof![
        ".*",
        "[ 0-9.eE+-]{0,12}(s|ms|us|x|,)?[ 0-9.eE+-]{0,12}",
        "(-?[0-9]{1,25}|NaN|inf|-inf|1e[0-9]{1,4}) ?[,x×X]? ?(-?[0-9]{1,25}|NaN|inf|1e[0-9]{1,4})",
        "([0-9.]{1,6},){0,5}[0-9.]{0,6}",
    ]
}

/// Every `f64`: normal, subnormal, zero, ±∞ and NaN.
fn any_f64() -> impl Strategy<Value = f64> {
    proptest::num::f64::ANY
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn value_parsers_never_panic_and_respect_their_ranges(s in value_text()) {
        if let Ok(d) = parse_duration(&s) {
            prop_assert!(d <= YEAR, "{s:?} -> {d:?}");
        }
        if let Ok(e) = parse_eps(&s) {
            prop_assert!((1.0..=MAX_EPS).contains(&e), "{s:?} -> {e}");
        }
        if let Ok(list) = parse_schedule(&s) {
            let steps = list.steps();
            prop_assert!(!steps.is_empty());
            prop_assert!(steps.iter().all(|e| (1.0..=MAX_EPS).contains(e)), "{s:?} -> {steps:?}");
            prop_assert!(steps.windows(2).all(|w| w[0] > w[1]), "{s:?} -> {steps:?}");
        }
        if let Ok((x, y)) = parse_xy(&s) {
            prop_assert!(x >= 0 && y >= 0, "{s:?} -> ({x}, {y})");
        }
        if let Ok(c) = parse_connectivity(&s) {
            prop_assert!(c == 4 || c == 8);
        }
        if let Ok(v) = parse_positive(&s) {
            prop_assert!(v.is_finite() && v > 0.0, "{s:?} -> {v}");
        }
        if let Ok(v) = parse_non_negative(&s) {
            prop_assert!((0.0..=MAX_LEVEL).contains(&v), "{s:?} -> {v}");
        }
        for res in [0.05, 1.0, 1e-300, 1e300] {
            if let Ok(f) = Footprint::parse(&s, res) {
                prop_assert!(f.length().is_finite() && f.length() > 0.0, "{s:?}");
                prop_assert!(f.width().is_finite() && f.width() > 0.0, "{s:?}");
                prop_assert!(f.inscribed_cells().is_finite(), "{s:?}");
            }
        }
    }

    #[test]
    fn durations_read_back(nanos in 0u64..=YEAR.as_nanos() as u64, unit in 0usize..3) {
        let d = Duration::from_nanos(nanos);
        let text = match unit {
            0 => format!("{}s", d.as_secs_f64()),
            1 => format!("{}ms", d.as_secs_f64() * 1e3),
            _ => format!("{}us", d.as_secs_f64() * 1e6),
        };
        let back = parse_duration(&text).unwrap();
        let gap = back.abs_diff(d);
        // An f64 of seconds up to a year is exact to a few nanoseconds.
        let slack = Duration::from_nanos(16);
        prop_assert!(gap <= slack, "{}: {:?} vs {:?}", text, back, d);
        let whole_ms = format!("{}ms", d.as_millis());
        prop_assert_eq!(parse_duration(&whole_ms), Ok(Duration::from_millis(d.as_millis() as u64)));
    }

    #[test]
    fn eps_and_schedules_read_back(mut steps in proptest::collection::vec(1.0f64..=MAX_EPS, 0..6)) {
        for &e in &steps {
            prop_assert_eq!(parse_eps(&e.to_string()).unwrap(), e);
        }
        steps.sort_by(|a, b| b.total_cmp(a));
        steps.dedup();
        steps.retain(|&e| e > 1.0);
        steps.push(1.0);
        let text = steps.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
        let list = parse_schedule(&text).unwrap();
        prop_assert_eq!(list.steps(), &steps[..]);
    }

    #[test]
    fn coordinates_read_back(x in 0i64..=i64::MAX, y in 0i64..=i64::MAX, pad in " {0,2}") {
        prop_assert_eq!(parse_xy(&format!("{x},{y}")), Ok((x, y)));
        prop_assert_eq!(parse_xy(&format!("{pad}{x}{pad},{pad}{y}{pad}")), Ok((x, y)));
        let negative = format!("-{},{}", x.max(1), y);
        prop_assert!(parse_xy(&negative).is_err());
    }

    #[test]
    fn footprints_read_back(l in 0.01f64..10.0, w in 0.01f64..10.0, sep in "[xX×]") {
        let f = Footprint::parse(&format!("{l}{sep}{w}"), 0.05).unwrap();
        prop_assert_eq!((f.length(), f.width()), (l, w));
    }

    #[test]
    fn map_lookup_never_panics_and_returns_existing_files(column in prop_oneof![
        ".*",
        "(\\.\\./|\\./|/|[a-z]{1,3}/|\\\\){0,4}(room\\.map|sub/deep\\.map|[a-z.]{0,8})",
    ]) {
        let dir = fixture_dir();
        match resolve_map(&dir, &column) {
            Ok(p) => prop_assert!(p.is_file(), "{column:?} -> {}", p.display()),
            Err(e) => prop_assert!(!e.to_string().contains('\n')),
        }
    }

    #[test]
    fn plan_reports_are_valid_json_with_finite_numbers(v in proptest::collection::vec(any_f64(), 10)) {
        let report = PlanReport {
            found: true,
            cost: Some(v[0]),
            seconds: v[1],
            bound: Some(v[2]),
            length_m: Some(v[3]),
            min_clearance: Some(v[4]),
            improvements: Some(vec![ImprovementReport {
                eps: v[5],
                cost: v[6],
                bound: v[7],
                seconds: v[8],
                expansions: 3,
            }]),
            status: "found".into(),
            ..PlanReport::default()
        };
        let json = check_json(&report)?;
        expect_number(&json["cost"], v[0])?;
        expect_number(&json["seconds"], v[1])?;
        expect_number(&json["bound"], v[2])?;
        expect_number(&json["length_m"], v[3])?;
        expect_number(&json["min_clearance"], v[4])?;
        for (key, x) in ["eps", "cost", "bound", "seconds"].iter().zip(&v[5..9]) {
            expect_number(&json["improvements"][0][key], *x)?;
        }
    }

    #[test]
    fn scen_reports_are_valid_json_with_finite_numbers(v in proptest::collection::vec(any_f64(), 6)) {
        let file = FileReport {
            search_seconds: v[0],
            max_abs_error: v[1],
            mismatch_examples: vec![Mismatch {
                line: 3,
                start: [0, 0],
                goal: [1, 1],
                expected: Some(v[2]),
                found: Some(v[3]),
            }],
            ..FileReport::default()
        };
        let report = ScenReport {
            search_seconds: v[4],
            max_abs_error: v[5],
            per_file: vec![file],
            ..ScenReport::default()
        };
        let json = check_json(&report)?;
        expect_number(&json["search_seconds"], v[4])?;
        expect_number(&json["max_abs_error"], v[5])?;
        expect_number(&json["per_file"][0]["search_seconds"], v[0])?;
        expect_number(&json["per_file"][0]["mismatch_examples"][0]["found"], v[3])?;
    }

    #[test]
    fn replay_reports_are_valid_json_with_finite_numbers(
        v in proptest::collection::vec(any_f64(), 4),
        counts in proptest::collection::vec(0u64..4, 4),
    ) {
        let totals = AlgoTotals {
            replans: counts[0],
            expansions: counts[1],
            fresh_expansions: counts[2],
            ratio_count: counts[3],
            ratio_sum: v[0],
            ratio_max: v[1],
            seconds: v[2],
            travelled: v[3],
            ..AlgoTotals::default()
        };
        let report = ReplayReport::new(vec![("da".into(), totals.clone())], Vec::new());
        let json = check_json(&report)?;
        expect_number(&json["seconds"]["da"], v[2])?;
        // `null`: no data, or not finite (documented per key in the README).
        let ratio = &json["expansion_ratio_vs_astar"]["da"];
        prop_assert_eq!(ratio.is_null(), counts[0] == 0 || counts[1] == 0, "{}", ratio);
        let mean = &json["cost_ratio_mean"]["da"];
        prop_assert_eq!(
            mean.is_null(),
            totals.cost_ratio_mean().is_none_or(|m| !m.is_finite()),
            "{}", mean
        );
    }
}

/// Serialises `value`, parses the text back and checks that every number in it is finite.
fn check_json<T: serde::Serialize>(value: &T) -> Result<serde_json::Value, TestCaseError> {
    let text = serde_json::to_string(value).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let json: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| TestCaseError::fail(format!("{e}: {text}")))?;
    fn walk(v: &serde_json::Value) -> bool {
        match v {
            serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
            serde_json::Value::Array(a) => a.iter().all(walk),
            serde_json::Value::Object(o) => o.values().all(walk),
            _ => true,
        }
    }
    prop_assert!(walk(&json), "{}", text);
    Ok(json)
}

/// A finite `x` is written as itself (shortest round-trip form), any other as `null`.
fn expect_number(v: &serde_json::Value, x: f64) -> Result<(), TestCaseError> {
    if x.is_finite() {
        // serde_json reads numbers back to within an ulp or two (no `float_roundtrip`).
        let back = v.as_f64();
        prop_assert!(
            back.is_some_and(|b| {
                let gap = (b - x).abs();
                gap <= x.abs() * 4.0 * f64::EPSILON || gap < 1e-300
            }),
            "{} for {}",
            v,
            x
        );
    } else {
        prop_assert!(v.is_null(), "{} for {}", v, x);
    }
    Ok(())
}

/// A scen folder with `room.map`, `sub/deep.map` and `../up.map` (for `alt_scen/` layouts).
fn fixture_dir() -> std::path::PathBuf {
    use std::sync::OnceLock;
    static DIR: OnceLock<std::path::PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_values_prop");
        let dir = root.join("scen");
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        for p in [
            dir.join("room.map"),
            dir.join("sub/deep.map"),
            root.join("up.map"),
        ] {
            std::fs::write(p, b"type octile\nheight 1\nwidth 1\nmap\n.\n").unwrap();
        }
        dir
    })
    .clone()
}

#[test]
fn map_lookup_finds_the_fixtures() {
    let dir = fixture_dir();
    for column in ["room.map", "x/room.map", "sub/deep.map", "up.map"] {
        assert!(resolve_map(&dir, column).is_ok(), "{column}");
    }
    for column in ["", "missing.map", "sub", "."] {
        assert!(resolve_map(&dir, column).is_err(), "{column}");
    }
}
