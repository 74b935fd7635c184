//! The cost-against-time plot of the anytime search, built with the `svg` crate's nodes.

use super::DemoError;
use super::statics::StepReport;
use std::path::Path;
use svg::Document;
use svg::node::element::{Circle, Group, Line, Polyline, Rectangle, Text};

const W: f64 = 640.0;
const H: f64 = 400.0;
const LEFT: f64 = 70.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 50.0;

/// Writes `cost_time.svg`: cost of each ADFA* improvement against the time it appeared (a
/// step line: the robot holds the best path so far), with ε and the bound at each point.
pub(crate) fn cost_time(steps: &[StepReport], dir: &Path) -> Result<String, DemoError> {
    let name = "cost_time.svg";
    let doc = document(steps);
    let file = dir.join(name);
    adfa_grid_maps::files::write_whole(&file, |w| svg::write(w, &doc))
        .map_err(|source| DemoError::Io { path: file, source })?;
    Ok(name.into())
}

fn document(steps: &[StepReport]) -> Document {
    let t_max = steps
        .iter()
        .map(|s| s.seconds * 1e3)
        .fold(0.0, f64::max)
        .max(1e-3)
        * 1.1;
    let c_max = steps.iter().map(|s| s.cost).fold(0.0, f64::max).max(1e-9);
    let c_min = steps.iter().map(|s| s.cost).fold(c_max, f64::min);
    let (lo, hi) = (
        c_min - 0.1 * (c_max - c_min + 1.0),
        c_max + 0.1 * (c_max - c_min + 1.0),
    );
    let x = |ms: f64| LEFT + ms / t_max * (W - LEFT - RIGHT);
    let y = |c: f64| TOP + (hi - c) / (hi - lo) * (H - TOP - BOTTOM);
    let mut doc = Document::new()
        .set("width", W)
        .set("height", H)
        .set("viewBox", (0.0, 0.0, W, H))
        .set("font-family", "sans-serif")
        .add(
            Rectangle::new()
                .set("width", W)
                .set("height", H)
                .set("fill", "#fafafa"),
        )
        .add(
            Text::new("ADFA* on the demo query: path cost against time (ε = 2.5, 1.5, 1)")
                .set("x", 10)
                .set("y", 22)
                .set("font-size", 14),
        );
    let axis = Group::new()
        .set("stroke", "#333")
        .set("stroke-width", 1)
        .add(line(LEFT, H - BOTTOM, W - RIGHT, H - BOTTOM))
        .add(line(LEFT, TOP, LEFT, H - BOTTOM));
    doc = doc.add(axis);
    let mut labels = Group::new().set("font-size", 11).set("fill", "#333");
    for i in 0..=4 {
        let ms = t_max * f64::from(i) / 4.0;
        let c = lo + (hi - lo) * f64::from(i) / 4.0;
        labels = labels
            .add(
                Text::new(format!("{ms:.2}"))
                    .set("x", x(ms))
                    .set("y", H - BOTTOM + 16.0)
                    .set("text-anchor", "middle"),
            )
            .add(
                Text::new(format!("{c:.1}"))
                    .set("x", LEFT - 6.0)
                    .set("y", y(c) + 4.0)
                    .set("text-anchor", "end"),
            );
    }
    labels = labels
        .add(
            Text::new("time since the search started (ms)")
                .set("x", (LEFT + W - RIGHT) / 2.0)
                .set("y", H - 12.0)
                .set("text-anchor", "middle"),
        )
        .add(
            Text::new("path cost")
                .set("x", 14)
                .set("y", (TOP + H - BOTTOM) / 2.0)
                .set(
                    "transform",
                    format!("rotate(-90 14 {})", (TOP + H - BOTTOM) / 2.0),
                )
                .set("text-anchor", "middle"),
        );
    doc = doc.add(labels);
    let mut pts = Vec::new();
    for (i, s) in steps.iter().enumerate() {
        let ms = s.seconds * 1e3;
        if i > 0 {
            pts.push((x(ms), y(steps[i - 1].cost)));
        }
        pts.push((x(ms), y(s.cost)));
    }
    if let Some(last) = steps.last() {
        pts.push((x(t_max), y(last.cost)));
    }
    let points: String = pts
        .iter()
        .map(|(a, b)| format!("{a:.2},{b:.2}"))
        .collect::<Vec<_>>()
        .join(" ");
    doc = doc.add(
        Polyline::new()
            .set("points", points)
            .set("fill", "none")
            .set("stroke", "#1f77b4")
            .set("stroke-width", 2),
    );
    for s in steps {
        let (px, py) = (x(s.seconds * 1e3), y(s.cost));
        // Labels right of the middle end at their point so they stay inside the plot.
        let (tx, anchor) = if px > W * 0.55 {
            (px - 6.0, "end")
        } else {
            (px + 6.0, "start")
        };
        doc = doc
            .add(
                Circle::new()
                    .set("cx", px)
                    .set("cy", py)
                    .set("r", 4)
                    .set("fill", "#d62728"),
            )
            .add(
                Text::new(format!(
                    "ε={} cost {:.2} bound {:.3} ({} exp.)",
                    s.eps, s.cost, s.bound, s.expansions
                ))
                .set("x", tx)
                .set("y", py - 6.0)
                .set("text-anchor", anchor)
                .set("font-size", 11),
            );
    }
    doc
}

fn line(x1: f64, y1: f64, x2: f64, y2: f64) -> Line {
    Line::new()
        .set("x1", x1)
        .set("y1", y1)
        .set("x2", x2)
        .set("y2", y2)
}
