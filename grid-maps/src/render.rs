//! SVG rendering of grids, cost layers, paths and markers (the paper's Fig. 2 / Fig. 9).
//!
//! [`SvgMap`] is a builder of overlays drawn in order over the map: cell shadings (obstacles
//! first, then layers such as dilated cells and F rings), polylines, polygons (e.g. footprint
//! outlines) and markers. Coordinates are in cells: cell `(x, y)` covers `[x, x+1] × [y, y+1]`
//! and its centre is `(x + ½, y + ½)`; [`SvgMap::path_cells`] and the markers take cell
//! coordinates and draw at centres.
//!
//! ```
//! use adfa_grid_maps::{GridMap, SvgMap, render::Marker};
//! let mut grid = GridMap::new(6, 4).unwrap();
//! grid.set_free(2, 1, false).unwrap();
//! let svg = SvgMap::new(&grid)
//!     .title("demo")
//!     .path_cells(&[(0, 0), (1, 0), (2, 0), (3, 1)], "#d62728", "A*")
//!     .marker(0, 0, Marker::Start, "start")
//!     .marker(3, 1, Marker::Goal, "goal")
//!     .to_string();
//! assert!(svg.starts_with("<svg") && svg.contains("polyline") && svg.contains("demo"));
//! ```

use crate::layers::{LevelKind, ObstacleLevel};
use crate::{Cell, GridMap};
use adfa_search_core::{Cost, NodeCost};
use std::fmt;
use std::path::Path as FsPath;
use svg::Document;
use svg::node::element::{Circle, Group, Line, Path, Polygon, Polyline, Rectangle, Text};

/// Kinds of point markers.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum Marker {
    /// A filled green circle.
    Start,
    /// A filled red circle.
    Goal,
    /// A relay point of a spliced path (orange).
    Relay,
    /// A small neutral dot.
    Point,
}

impl Marker {
    fn colour(self) -> &'static str {
        match self {
            Marker::Start => "#2ca02c",
            Marker::Goal => "#d62728",
            Marker::Relay => "#ff7f0e",
            Marker::Point => "#555555",
        }
    }
}

#[derive(Clone, Debug)]
enum Overlay {
    Cells {
        cells: Vec<(u32, u32)>,
        fill: String,
        opacity: f64,
    },
    Polyline {
        points: Vec<(f64, f64)>,
        stroke: String,
        width: f64,
        dashed: bool,
    },
    Polygon {
        points: Vec<(f64, f64)>,
        stroke: String,
        fill: String,
        opacity: f64,
    },
    Marker {
        at: (f64, f64),
        kind: Marker,
        label: String,
    },
}

/// Cells sharing one colour and opacity.
type ShadeGroup = (String, f64, Vec<(u32, u32)>);

#[derive(Clone, Debug)]
struct LegendEntry {
    label: String,
    colour: String,
    line: bool,
}

/// An SVG picture of a grid with overlays. Build it by chaining, then call
/// [`to_string`](ToString::to_string) or [`SvgMap::save`]. Cloning a base map is the cheap way
/// to draw several figures of one map.
#[derive(Clone, Debug)]
pub struct SvgMap {
    width: u32,
    height: u32,
    cell_px: f64,
    title: Option<String>,
    overlays: Vec<Overlay>,
    legend: Vec<LegendEntry>,
    grid_lines: bool,
}

/// Default colours of the cell kinds.
pub mod colours {
    /// Obstacle cells.
    pub const OBSTACLE: &str = "#222222";
    /// Dilated (impassable) cells.
    pub const DILATED: &str = "#8c8c8c";
    /// Edge cells of the obstacle level (F0).
    pub const EDGE: &str = "#e6a117";
    /// Corner cells of the obstacle level (F1).
    pub const CORNER: &str = "#f5d67b";
    /// Free cells.
    pub const FREE: &str = "#ffffff";
}

impl SvgMap {
    /// A picture of `grid`: free cells white, obstacle cells dark, 8 pixels per cell.
    pub fn new(grid: &GridMap) -> Self {
        let obstacles: Vec<(u32, u32)> = grid
            .cells()
            .filter(|&c| !grid.is_free(c))
            .map(|c| grid.xy(c))
            .collect();
        let mut m = SvgMap {
            width: grid.width(),
            height: grid.height(),
            cell_px: 8.0,
            title: None,
            overlays: Vec::new(),
            legend: Vec::new(),
            grid_lines: false,
        };
        m.overlays.push(Overlay::Cells {
            cells: obstacles,
            fill: colours::OBSTACLE.into(),
            opacity: 1.0,
        });
        m
    }

    /// Pixels per cell (default 8; clamped to 0.1..=200).
    pub fn cell_size(mut self, px: f64) -> Self {
        self.cell_px = if px.is_finite() {
            px.clamp(0.1, 200.0)
        } else {
            8.0
        };
        self
    }

    /// A title drawn above the map.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// Thin lines between cells (for small hand-drawn maps).
    pub fn grid_lines(mut self, on: bool) -> Self {
        self.grid_lines = on;
        self
    }

    fn add_legend(&mut self, label: &str, colour: &str, line: bool) {
        if !label.is_empty() && !self.legend.iter().any(|e| e.label == label) {
            self.legend.push(LegendEntry {
                label: label.into(),
                colour: colour.into(),
                line,
            });
        }
    }

    /// Shades `cells` (column, row) with `fill` at `opacity`; a non-empty `label` adds a
    /// legend entry.
    pub fn cells(
        mut self,
        cells: impl IntoIterator<Item = (u32, u32)>,
        fill: &str,
        opacity: f64,
        label: &str,
    ) -> Self {
        self.add_legend(label, fill, false);
        self.overlays.push(Overlay::Cells {
            cells: cells.into_iter().collect(),
            fill: fill.into(),
            opacity: opacity.clamp(0.0, 1.0),
        });
        self
    }

    /// Shades every cell for which `shade` returns a colour and opacity.
    pub fn shade(mut self, grid: &GridMap, shade: impl Fn(Cell) -> Option<(String, f64)>) -> Self {
        let mut groups: Vec<ShadeGroup> = Vec::new();
        for c in grid.cells() {
            if let Some((colour, op)) = shade(c) {
                match groups.iter_mut().find(|g| g.0 == colour && g.1 == op) {
                    Some(g) => g.2.push(grid.xy(c)),
                    None => groups.push((colour, op, vec![grid.xy(c)])),
                }
            }
        }
        for (fill, opacity, cells) in groups {
            self.overlays.push(Overlay::Cells {
                cells,
                fill,
                opacity: opacity.clamp(0.0, 1.0),
            });
        }
        self
    }

    /// Draws the paper's obstacle level: dilated cells grey, edge (F0) and corner (F1) ring
    /// cells in two shades of amber, fading with the ring; adds legend entries.
    pub fn level<C: Cost>(mut self, grid: &GridMap, level: &ObstacleLevel<C>) -> Self {
        let k = f64::from(level.params().rings.max(1));
        let fade = |ring: u8| 1.0 - 0.6 * (f64::from(ring) - 1.0) / k;
        self = self.shade(grid, |c| match level.kind(c) {
            LevelKind::Dilated | LevelKind::Inside => Some((colours::DILATED.into(), 1.0)),
            LevelKind::Edge { ring } => Some((colours::EDGE.into(), fade(ring))),
            LevelKind::Corner { ring } => Some((colours::CORNER.into(), fade(ring))),
            _ => None,
        });
        self.add_legend("obstacle", colours::OBSTACLE, false);
        self.add_legend("dilated", colours::DILATED, false);
        self.add_legend("edge (F0)", colours::EDGE, false);
        self.add_legend("corner (F1)", colours::CORNER, false);
        self
    }

    /// Draws any cost layer: impassable free cells grey, costs as an amber shading whose
    /// opacity is the cost over `max_cost` (e.g. the inflation layer).
    pub fn costs<C: Cost, L: NodeCost<Cell, C>>(
        mut self,
        grid: &GridMap,
        layer: &L,
        max_cost: f64,
    ) -> Self {
        let max = if max_cost > 0.0 { max_cost } else { 1.0 };
        self = self.shade(grid, |c| {
            if !grid.is_free(c) {
                return None;
            }
            match layer.entry_cost(c) {
                None => Some((colours::DILATED.into(), 1.0)),
                Some(v) if v.to_f64() > 0.0 => {
                    // Quantise the opacity so cells group into few SVG elements.
                    let op = ((v.to_f64() / max).clamp(0.0, 1.0) * 20.0).round() / 20.0;
                    Some((colours::EDGE.into(), op.max(0.05)))
                }
                Some(_) => None,
            }
        });
        self.add_legend("impassable", colours::DILATED, false);
        self.add_legend("cost", colours::EDGE, false);
        self
    }

    /// A polyline through the centres of `cells` (column, row).
    pub fn path_cells(self, cells: &[(u32, u32)], colour: &str, label: &str) -> Self {
        let pts: Vec<(f64, f64)> = cells
            .iter()
            .map(|&(x, y)| (f64::from(x) + 0.5, f64::from(y) + 0.5))
            .collect();
        self.polyline(&pts, colour, 0.3, false, label)
    }

    /// A polyline through the centres of `path`'s cells.
    pub fn path(self, grid: &GridMap, path: &[Cell], colour: &str, label: &str) -> Self {
        let cells: Vec<(u32, u32)> = path.iter().map(|&c| grid.xy(c)).collect();
        self.path_cells(&cells, colour, label)
    }

    /// A polyline through `points` (cell coordinates, not centres), `width` cells wide.
    pub fn polyline(
        mut self,
        points: &[(f64, f64)],
        colour: &str,
        width: f64,
        dashed: bool,
        label: &str,
    ) -> Self {
        self.add_legend(label, colour, true);
        self.overlays.push(Overlay::Polyline {
            points: points.to_vec(),
            stroke: colour.into(),
            width,
            dashed,
        });
        self
    }

    /// A closed polygon (cell coordinates, not centres), e.g. a footprint outline.
    pub fn polygon(
        mut self,
        points: &[(f64, f64)],
        stroke: &str,
        fill: &str,
        opacity: f64,
    ) -> Self {
        self.overlays.push(Overlay::Polygon {
            points: points.to_vec(),
            stroke: stroke.into(),
            fill: fill.into(),
            opacity: opacity.clamp(0.0, 1.0),
        });
        self
    }

    /// A marker on the centre of cell `(x, y)`, with an optional text label beside it.
    pub fn marker(mut self, x: u32, y: u32, kind: Marker, label: &str) -> Self {
        self.overlays.push(Overlay::Marker {
            at: (f64::from(x) + 0.5, f64::from(y) + 0.5),
            kind,
            label: label.into(),
        });
        self
    }

    fn document(&self) -> Document {
        let px = self.cell_px;
        let top = if self.title.is_some() { 24.0 } else { 0.0 };
        let legend_h = if self.legend.is_empty() {
            0.0
        } else {
            8.0 + 16.0 * self.legend.len() as f64
        };
        let (w, h) = (f64::from(self.width) * px, f64::from(self.height) * px);
        let total_w = w.max(160.0);
        let total_h = top + h + legend_h;
        let mut doc = Document::new()
            .set("width", total_w)
            .set("height", total_h)
            .set("viewBox", (0.0, 0.0, total_w, total_h))
            .set("font-family", "sans-serif");
        doc = doc.add(
            Rectangle::new()
                .set("width", total_w)
                .set("height", total_h)
                .set("fill", "#fafafa"),
        );
        if let Some(t) = &self.title {
            doc = doc.add(
                Text::new(t.as_str())
                    .set("x", 4)
                    .set("y", 17)
                    .set("font-size", 14),
            );
        }
        let mut map = Group::new().set("transform", format!("translate(0,{top}) scale({px})"));
        map = map.add(
            Rectangle::new()
                .set("width", self.width)
                .set("height", self.height)
                .set("fill", colours::FREE)
                .set("stroke", "#999")
                .set("stroke-width", 1.0 / px),
        );
        for o in &self.overlays {
            map = match o {
                Overlay::Cells {
                    cells,
                    fill,
                    opacity,
                } => map.add(cell_group(cells, fill, *opacity)),
                Overlay::Polyline {
                    points,
                    stroke,
                    width,
                    dashed,
                } => {
                    let mut p = Polyline::new()
                        .set("points", points_attr(points))
                        .set("fill", "none")
                        .set("stroke", stroke.as_str())
                        .set("stroke-width", *width)
                        .set("stroke-linejoin", "round")
                        .set("stroke-linecap", "round");
                    if *dashed {
                        p = p.set(
                            "stroke-dasharray",
                            format!("{} {}", width * 3.0, width * 2.0),
                        );
                    }
                    map.add(p)
                }
                Overlay::Polygon {
                    points,
                    stroke,
                    fill,
                    opacity,
                } => map.add(
                    Polygon::new()
                        .set("points", points_attr(points))
                        .set("fill", fill.as_str())
                        .set("fill-opacity", *opacity)
                        .set("stroke", stroke.as_str())
                        .set("stroke-width", 0.08),
                ),
                Overlay::Marker { at, kind, label } => {
                    let r = 0.45;
                    let mut g = Group::new().add(
                        Circle::new()
                            .set("cx", at.0)
                            .set("cy", at.1)
                            .set("r", r)
                            .set("fill", kind.colour())
                            .set("stroke", "#000")
                            .set("stroke-width", 0.08),
                    );
                    if !label.is_empty() {
                        g = g.add(
                            Text::new(label.as_str())
                                .set("x", at.0 + 0.7)
                                .set("y", at.1 + 0.35)
                                .set("font-size", 1.1),
                        );
                    }
                    map.add(g)
                }
            };
        }
        if self.grid_lines {
            let mut g = Group::new()
                .set("stroke", "#cccccc")
                .set("stroke-width", 0.03);
            for x in 0..=self.width {
                g = g.add(line(
                    f64::from(x),
                    0.0,
                    f64::from(x),
                    f64::from(self.height),
                ));
            }
            for y in 0..=self.height {
                g = g.add(line(0.0, f64::from(y), f64::from(self.width), f64::from(y)));
            }
            map = map.add(g);
        }
        doc = doc.add(map);
        for (i, e) in self.legend.iter().enumerate() {
            let y = top + h + 8.0 + 16.0 * i as f64;
            doc = if e.line {
                doc.add(
                    line(4.0, y + 6.0, 22.0, y + 6.0)
                        .set("stroke", e.colour.as_str())
                        .set("stroke-width", 3),
                )
            } else {
                doc.add(
                    Rectangle::new()
                        .set("x", 4)
                        .set("y", y)
                        .set("width", 18)
                        .set("height", 12)
                        .set("fill", e.colour.as_str())
                        .set("stroke", "#666")
                        .set("stroke-width", 0.5),
                )
            };
            doc = doc.add(
                Text::new(e.label.as_str())
                    .set("x", 28)
                    .set("y", y + 10.0)
                    .set("font-size", 11),
            );
        }
        doc
    }

    /// Writes the SVG file whole ([`files::write_whole`](crate::files::write_whole)): a
    /// failed write (a full disk) leaves the old file, or none, never a truncated one.
    ///
    /// # Errors
    /// The I/O error of writing the file.
    pub fn save(&self, path: impl AsRef<FsPath>) -> std::io::Result<()> {
        let doc = self.document();
        crate::files::write_whole(path.as_ref(), |w| svg::write(w, &doc))
    }
}

impl fmt::Display for SvgMap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.document())
    }
}

fn line(x1: f64, y1: f64, x2: f64, y2: f64) -> Line {
    Line::new()
        .set("x1", x1)
        .set("y1", y1)
        .set("x2", x2)
        .set("y2", y2)
}

fn points_attr(points: &[(f64, f64)]) -> String {
    let mut s = String::with_capacity(points.len() * 12);
    for (i, (x, y)) in points.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        s.push_str(&format!("{},{}", fmt_num(*x), fmt_num(*y)));
    }
    s
}

fn fmt_num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    format!("{r}")
}

/// Cells as one `<path>` of rectangles: horizontal runs of cells, and equal runs in
/// consecutive rows merged into one taller rectangle (one element per group, a few bytes per
/// rectangle, so large maps render in little memory).
fn cell_group(cells: &[(u32, u32)], fill: &str, opacity: f64) -> Path {
    use fmt::Write as _;
    let mut sorted = cells.to_vec();
    sorted.sort_unstable_by_key(|&(x, y)| (y, x));
    sorted.dedup();
    // Open rectangles (x0, x1, y0, y1) ending on the previous row, sorted by x0.
    let mut open: Vec<(u32, u32, u32, u32)> = Vec::new();
    let mut next: Vec<(u32, u32, u32, u32)> = Vec::new();
    let mut d = String::new();
    let emit = |d: &mut String, (x0, x1, y0, y1): (u32, u32, u32, u32)| {
        let _ = write!(
            d,
            "M{x0} {y0}h{}v{}h-{}z",
            x1 - x0 + 1,
            y1 - y0 + 1,
            x1 - x0 + 1
        );
    };
    let mut i = 0;
    while i < sorted.len() {
        let y = sorted[i].1;
        let mut k = 0; // walk over `open`
        next.clear();
        while i < sorted.len() && sorted[i].1 == y {
            let x0 = sorted[i].0;
            let mut x1 = x0;
            while i + 1 < sorted.len() && sorted[i + 1] == (x1 + 1, y) {
                x1 += 1;
                i += 1;
            }
            i += 1;
            // Close the open rectangles left of this run; extend one that matches it.
            while k < open.len() && open[k].0 < x0 {
                emit(&mut d, open[k]);
                k += 1;
            }
            match open.get(k) {
                Some(&(ox0, ox1, oy0, oy1)) if ox0 == x0 && ox1 == x1 && oy1 + 1 == y => {
                    next.push((x0, x1, oy0, y));
                    k += 1;
                }
                _ => next.push((x0, x1, y, y)),
            }
        }
        for &r in &open[k..] {
            emit(&mut d, r);
        }
        // Rectangles that did not reach this row cannot continue.
        std::mem::swap(&mut open, &mut next);
    }
    for &r in &open {
        emit(&mut d, r);
    }
    let mut p = Path::new().set("fill", fill).set("d", d);
    if opacity < 1.0 {
        p = p.set("fill-opacity", opacity);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layers::ObstacleLevel;

    #[test]
    fn renders_layers_paths_and_legend() {
        let mut grid = GridMap::new(10, 8).unwrap();
        for x in 3..7 {
            grid.set_free(x, 4, false).unwrap();
        }
        let level = ObstacleLevel::<u32>::paper(&grid, 1.0).unwrap();
        let base = SvgMap::new(&grid).cell_size(10.0).grid_lines(true);
        let svg = base
            .clone()
            .level(&grid, &level)
            .path_cells(&[(0, 0), (5, 1)], "#1f77b4", "FA*")
            .polygon(&[(1.0, 1.0), (2.0, 1.0), (2.0, 2.0)], "#000", "none", 0.0)
            .marker(0, 0, Marker::Start, "S")
            .marker(5, 1, Marker::Relay, "")
            .title("Fig. 2")
            .to_string();
        assert!(svg.contains("Fig. 2"));
        assert!(svg.contains(colours::DILATED) && svg.contains(colours::EDGE));
        assert!(svg.contains("edge (F0)") && svg.contains("FA*"));
        assert!(svg.contains("0.5,0.5 5.5,1.5"));
        // Obstacle run of 4 cells merged into one rectangle.
        assert!(svg.contains("M3 4h4v1h-4z"), "{svg}");
        // Well-formed enough for the svg parser.
        let mut n = 0;
        for ev in svg::read(&svg).unwrap() {
            if let svg::parser::Event::Error(_) = ev {
                panic!("parse error");
            }
            n += 1;
        }
        assert!(n > 10);
        let plain = base.to_string();
        assert!(!plain.contains("edge (F0)"));
    }

    #[test]
    fn equal_runs_in_consecutive_rows_are_one_rectangle() {
        // A 3x2 block, a lone cell below it, and a run that differs.
        let cells = [
            (1, 1),
            (2, 1),
            (3, 1),
            (1, 2),
            (2, 2),
            (3, 2),
            (1, 3),
            (5, 3),
            (6, 3),
        ];
        let d = cell_group(&cells, "#000", 1.0).to_string();
        assert!(d.contains("M1 1h3v2h-3z"), "{d}");
        assert!(
            d.contains("M1 3h1v1h-1z") && d.contains("M5 3h2v1h-2z"),
            "{d}"
        );
        assert_eq!(d.matches('M').count(), 3, "{d}");
        // Every cell is covered exactly once: the area is the cell count.
        let mut grid = GridMap::new(40, 30).unwrap();
        let mut rng = 12345u64;
        let mut blocked = 0;
        for y in 0..30 {
            for x in 0..40 {
                rng = rng
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                if rng >> 62 == 0 || (10..20).contains(&x) && (5..15).contains(&y) {
                    grid.set_free(x, y, false).unwrap();
                    blocked += 1;
                }
            }
        }
        let cells: Vec<(u32, u32)> = grid
            .cells()
            .filter(|&c| !grid.is_free(c))
            .map(|c| grid.xy(c))
            .collect();
        let d = cell_group(&cells, "#000", 1.0).to_string();
        let mut area = 0u64;
        for part in d.split('M').skip(1) {
            let nums: Vec<u64> = part
                .split(|c: char| !c.is_ascii_digit())
                .filter(|t| !t.is_empty())
                .map(|t| t.parse().unwrap())
                .collect();
            area += nums[2] * nums[3];
        }
        assert_eq!(area, blocked);
    }

    #[test]
    fn saves_to_a_file() {
        let grid = GridMap::new(3, 3).unwrap();
        let dir = std::env::temp_dir().join(format!("adfa-svg-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("m.svg");
        SvgMap::new(&grid).save(&p).unwrap();
        assert!(std::fs::read_to_string(&p).unwrap().contains("<svg"));
        std::fs::remove_dir_all(&dir).ok();
    }
}
