//! `adfa demo`'s library entry: it writes well-formed SVGs and an index.html that shows them,
//! and its text tables print the numbers of its JSON report.

use adfa_cli::demo::{self, DemoConfig};
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    std::env::temp_dir().join(format!(
        "adfa-demo-test-{tag}-{}-{nanos}",
        std::process::id()
    ))
}

/// XML well-formedness (every tag closed in order, attributes quoted, `&` only in entities,
/// exactly one root element), checked by `roxmltree` (a `<!DOCTYPE>` allowed, for the HTML
/// page). Returns the root element's name.
fn check_xml(text: &str) -> Result<String, String> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    roxmltree::Document::parse_with_options(text, options)
        .map(|doc| doc.root_element().tag_name().name().to_string())
        .map_err(|e| e.to_string())
}

#[test]
fn xml_check_rejects_broken_documents() {
    assert_eq!(check_xml("<svg a=\"1\"><g/></svg>").as_deref(), Ok("svg"));
    assert!(check_xml("<svg><g></svg>").is_err());
    assert!(check_xml("<svg a=1></svg>").is_err());
    assert!(check_xml("<svg>a & b</svg>").is_err());
    assert!(check_xml("<svg></svg><svg></svg>").is_err());
    assert!(check_xml("<svg>").is_err());
}

#[test]
fn demo_writes_parsable_pictures_and_tables_match_json() {
    let dir = temp_dir("full");
    // A reduced dynamic part (one run, longer steps), the same code path as `adfa demo`.
    let config = DemoConfig {
        runs: 1,
        step: 4,
        ..DemoConfig::default()
    };
    let report = demo::run(&config, &dir).expect("demo runs");
    for name in [
        "levels.svg",
        "anytime_paths.svg",
        "splice.svg",
        "trajectory.svg",
        "cost_time.svg",
    ] {
        assert!(
            report.files.iter().any(|f| f == name),
            "{name} not reported"
        );
    }
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
    assert_eq!(
        check_xml(&html).as_deref(),
        Ok("html"),
        "index.html is not well-formed"
    );
    for f in &report.files {
        let text = std::fs::read_to_string(dir.join(f)).expect("svg written");
        assert_eq!(
            check_xml(&text).as_deref(),
            Ok("svg"),
            "{f} is not well-formed"
        );
        assert!(
            html.contains(&format!("<img src=\"{f}\"")),
            "index.html does not show {f}"
        );
    }
    // The JSON and the text tables carry the same numbers.
    let json: serde_json::Value =
        serde_json::from_str(&serde_json::to_string(&report).expect("json")).expect("parses");
    let statics = report.static_table();
    let rows = json["static_plans"].as_array().expect("static rows");
    assert!(rows.len() >= 5);
    for r in rows {
        let algo = r["algo"].as_str().expect("algo");
        let line = statics
            .lines()
            .find(|l| l.starts_with(algo))
            .unwrap_or_else(|| panic!("{algo} missing from the text table"));
        let len = r["length_m"].as_f64().expect("found a path");
        assert!(line.contains(&format!("{len:.3}")), "{line} lacks {len:.3}");
        let exp = r["expansions"].as_u64().expect("expansions");
        assert!(line.contains(&format!(" {exp} ")), "{line} lacks {exp}");
        assert!(html.contains(line.trim_end()), "index.html lacks {line}");
    }
    // FA* keeps the body off the walls: more clearance than the point robot's A*.
    let clearance = |i: usize| rows[i]["min_clearance_m"].as_f64().expect("clearance");
    assert!(clearance(1) > clearance(0));
    let dynamic = report.dynamic_table();
    let drows = json["dynamic"]["rows"].as_array().expect("dynamic rows");
    assert_eq!(drows.len(), 6);
    for r in drows {
        let algo = r["algo"].as_str().expect("algo");
        let line = dynamic
            .lines()
            .find(|l| l.split_whitespace().next() == Some(algo))
            .unwrap_or_else(|| panic!("{algo} missing from the dynamic table"));
        let exp = r["expansions"].as_u64().expect("expansions");
        assert!(line.contains(&format!(" {exp} ")), "{line} lacks {exp}");
        assert_eq!(
            r["invalid_paths"].as_u64(),
            Some(0),
            "{algo} returned a broken path"
        );
        assert_eq!(
            r["reached"].as_u64(),
            Some(1),
            "{algo} did not reach the goal"
        );
    }
    // The improvements end at the optimum of the FA* space: FA*'s own cost.
    let imps = json["improvements"].as_array().expect("improvements");
    let last = imps.last().expect("one improvement at least")["cost"]
        .as_f64()
        .expect("cost");
    let fa_cost = rows[1]["cost"].as_f64().expect("FA* cost");
    assert!((last - fa_cost).abs() < 1e-6, "{last} vs {fa_cost}");
    assert!(json["walk"]["reached"].as_bool().expect("reached"));
    assert!(
        json["walk"]["trajectory"]
            .as_array()
            .expect("trajectory")
            .len()
            > 100
    );
    let _ = std::fs::remove_dir_all(&dir);
}
