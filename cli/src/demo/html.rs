//! `index.html`: the tables and the pictures on one page.

use super::{DemoError, DemoReport};
use std::path::Path;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Writes `index.html` into `dir`, showing the report's tables and every file of
/// [`DemoReport::files`].
pub(crate) fn write(report: &DemoReport, dir: &Path) -> Result<(), DemoError> {
    let mut body = String::new();
    body.push_str("<h1>adfa demo</h1>\n");
    body.push_str(&format!(
        "<p>Map {}×{} cells at {} m, body {} m × {} m (inscribed radius {:.1} cells), start {:?}, goal {:?}.</p>\n",
        report.map.width,
        report.map.height,
        report.map.resolution,
        report.map.body.0,
        report.map.body.1,
        report.map.inscribed_cells,
        report.map.start,
        report.map.goal
    ));
    body.push_str("<h2>Static plans</h2>\n<pre>");
    body.push_str(&escape(&report.static_table()));
    body.push_str("</pre>\n<h2>ADFA* improvements</h2>\n<pre>");
    body.push_str(&escape(&report.improvements_table()));
    body.push_str(&format!(
        "</pre>\n<h2>Dynamic experiment</h2>\n<p>{} runs from seed {}, {} cells per tick, splice target {}, ARA*/ADFA* limited to {} ms per search.</p>\n<pre>",
        report.dynamic.runs,
        report.dynamic.seed,
        report.dynamic.step,
        report.dynamic.splice,
        report.dynamic.time_limit_ms
    ));
    body.push_str(&escape(&report.dynamic_table()));
    body.push_str("</pre>\n<p>");
    body.push_str(&escape(&report.walk_line()));
    body.push_str("</p>\n<h2>Pictures</h2>\n");
    for f in &report.files {
        body.push_str(&format!(
            "<figure><img src=\"{f}\" alt=\"{f}\" style=\"max-width:100%\"/><figcaption>{f}</figcaption></figure>\n"
        ));
    }
    let html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"/><title>adfa demo</title></head>\n<body style=\"font-family:sans-serif\">\n{body}</body>\n</html>\n"
    );
    let file = dir.join("index.html");
    adfa_grid_maps::files::write_whole(&file, |w| {
        use std::io::Write as _;
        w.write_all(html.as_bytes())
    })
    .map_err(|source| DemoError::Io { path: file, source })
}
