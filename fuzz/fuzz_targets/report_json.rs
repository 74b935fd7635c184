//! Output writing: the `--json` reports of `plan`, `scen` and `replay` built from arbitrary
//! `f64` values (every bit pattern: NaN, ±∞, subnormals) and counts. Input: bytes read as
//! little-endian `f64`s and `u64`s. Checks: serialising never fails or panics, the text
//! parses back as JSON, and every number in it is finite (non-finite values become `null`,
//! the README's rule). `tests/cli_values_prop.rs` checks the same with proptest.
#![no_main]

use adfa_cli::cli::{ImprovementReport, PlanReport};
use adfa_cli::replay::{AlgoTotals, ReplayReport};
use adfa_cli::scenarios::{FileReport, Mismatch, ScenReport};
use libfuzzer_sys::fuzz_target;

fn all_finite(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        serde_json::Value::Array(a) => a.iter().all(all_finite),
        serde_json::Value::Object(o) => o.values().all(all_finite),
        _ => true,
    }
}

fn check<T: serde::Serialize>(value: &T) {
    let text = serde_json::to_string(value).expect("serialise");
    let json: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    assert!(all_finite(&json), "{text}");
}

fuzz_target!(|data: &[u8]| {
    let mut words = data
        .chunks(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b[..c.len()].copy_from_slice(c);
            u64::from_le_bytes(b)
        })
        .chain(std::iter::repeat(0));
    let mut f = || f64::from_bits(words.next().unwrap());
    let v: Vec<f64> = (0..16).map(|_| f()).collect();
    let n: Vec<u64> = v.iter().map(|x| x.to_bits() % 5).collect();
    check(&PlanReport {
        found: n[0] > 0,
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
            expansions: n[1],
        }]),
        ..PlanReport::default()
    });
    check(&ScenReport {
        search_seconds: v[9],
        max_abs_error: v[10],
        per_file: vec![FileReport {
            search_seconds: v[11],
            max_abs_error: v[12],
            mismatch_examples: vec![Mismatch {
                line: 1,
                start: [0, 0],
                goal: [1, 1],
                expected: Some(v[13]),
                found: Some(v[14]),
            }],
            ..FileReport::default()
        }],
        ..ScenReport::default()
    });
    let totals = AlgoTotals {
        replans: n[2],
        expansions: n[3],
        fresh_expansions: n[4],
        ratio_count: n[5],
        ratio_sum: v[15],
        ratio_max: v[0],
        seconds: v[1],
        travelled: v[2],
        ..AlgoTotals::default()
    };
    check(&ReplayReport::new(vec![("da".into(), totals)], Vec::new()));
});
