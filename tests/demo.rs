//! `adfa demo`'s library entry: it writes well-formed SVGs and an index.html that shows them,
//! and its text tables print the numbers of its JSON report.

use adfa::demo::{self, DemoConfig};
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

/// A small XML well-formedness check: every tag closed in order, attributes quoted, `&` only
/// in entities, exactly one root element. Returns the root element's name.
fn check_xml(text: &str) -> Result<String, String> {
    let b = text.as_bytes();
    let mut i = 0;
    let mut stack: Vec<String> = Vec::new();
    let mut root: Option<String> = None;
    let entity_ok = |rest: &str| {
        let end = rest.find(';').unwrap_or(usize::MAX);
        end < 10 && {
            let name = &rest[1..end];
            matches!(name, "amp" | "lt" | "gt" | "quot" | "apos")
                || name.starts_with("#x") && name.len() > 2
                || name.starts_with('#') && name[1..].chars().all(|c| c.is_ascii_digit())
        }
    };
    while i < b.len() {
        if b[i] == b'<' {
            let rest = &text[i..];
            if rest.starts_with("<?") {
                i += rest.find("?>").ok_or("unclosed <?")? + 2;
                continue;
            }
            if rest.starts_with("<!--") {
                i += rest.find("-->").ok_or("unclosed comment")? + 3;
                continue;
            }
            if rest.starts_with("<!") {
                i += rest.find('>').ok_or("unclosed <!")? + 1;
                continue;
            }
            // Find the end of the tag, skipping quoted attribute values.
            let mut j = i + 1;
            let mut quote = None;
            while j < b.len() {
                match (quote, b[j]) {
                    (None, b'"' | b'\'') => quote = Some(b[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    (None, b'<') => return Err(format!("'<' inside a tag at {j}")),
                    _ => {}
                }
                j += 1;
            }
            if j >= b.len() {
                return Err("unclosed tag".into());
            }
            let inner = &text[i + 1..j];
            if let Some(name) = inner.strip_prefix('/') {
                let open = stack.pop().ok_or_else(|| format!("stray </{name}>"))?;
                if open != name.trim() {
                    return Err(format!("<{open}> closed by </{name}>"));
                }
            } else {
                let self_closing = inner.ends_with('/');
                let body = inner.trim_end_matches('/');
                let name: String = body.chars().take_while(|c| !c.is_whitespace()).collect();
                if name.is_empty() {
                    return Err(format!("empty tag name at {i}"));
                }
                // Attributes: name="value" pairs.
                let mut attrs = body[name.len()..].trim();
                while !attrs.is_empty() {
                    let eq = attrs
                        .find('=')
                        .ok_or_else(|| format!("attribute without value in <{name}>"))?;
                    let q = attrs[eq + 1..].chars().next().ok_or("no value")?;
                    if q != '"' && q != '\'' {
                        return Err(format!("unquoted attribute in <{name}>"));
                    }
                    let end = attrs[eq + 2..].find(q).ok_or("unclosed attribute")? + eq + 2;
                    attrs = attrs[end + 1..].trim_start();
                }
                if stack.is_empty() {
                    if root.is_some() {
                        return Err("two root elements".into());
                    }
                    root = Some(name.clone());
                }
                if !self_closing {
                    stack.push(name);
                }
            }
            i = j + 1;
        } else {
            if b[i] == b'&' && !entity_ok(&text[i..]) {
                return Err(format!("bare '&' at {i}"));
            }
            if stack.is_empty() && !b[i].is_ascii_whitespace() {
                return Err(format!("text outside the root at {i}"));
            }
            i += 1;
        }
    }
    if let Some(open) = stack.pop() {
        return Err(format!("<{open}> never closed"));
    }
    root.ok_or_else(|| "no root element".into())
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
