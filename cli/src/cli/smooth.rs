//! Footprint paths after the search: the whole-body motion check of paths whose model does
//! not check the body (`--body dilated`), turn counts, and `--smooth`.

use super::CliError;
use adfa_footprint::{Footprint, PathSmoother, PoseChecker, SmoothError};
use adfa_grid_maps::ros::RobotMap;
use adfa_grid_maps::{Boundary, Cell, DistanceField, GridMap};
use serde::Serialize;

/// Where the body collides when it drives `path` (each straight run with the body along it,
/// turning in place the shorter way where the direction changes), as one sentence; `None`
/// when the whole motion is free.
pub(super) fn motion_fault(
    grid: &GridMap,
    checker: &PoseChecker,
    path: &[Cell],
) -> Result<Option<String>, CliError> {
    let fp: &Footprint = checker.footprint();
    Ok(match PathSmoother::new(grid, checker).check(path) {
        Ok(()) => None,
        Err(SmoothError::RawPathCollides { what, at, .. }) => Some(format!(
            "the dilated model's path is not collision-free for the {} x {} m body: it collides {} at cell ({},{}); --body exact and --lattice check the whole body",
            fp.length(),
            fp.width(),
            if what == "turn" {
                "turning in place"
            } else {
                "on the straight run ending"
            },
            at.0,
            at.1
        )),
        Err(e) => return Err(CliError::new(e.to_string())),
    })
}

/// The `smoothed` object of a footprint plan's JSON report (`--smooth`).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SmoothedReport {
    /// Length of the smoothed path, metres.
    pub length_m: f64,
    /// Direction changes of the smoothed path.
    pub turns: usize,
    /// Smallest distance in metres from the reference point to an obstacle cell along the
    /// smoothed path (sampled every tenth of a cell; the raw path's `min_clearance` measures
    /// the same at its cell centres).
    pub min_clearance: f64,
    /// The smoothed path's vertices in the coordinates of `path` (cells); with --lattice and
    /// --body exact `[x, y, θ]`, θ (radians, grid frame like the lattice headings) the heading
    /// the body keeps on the straight run leaving the vertex.
    pub path: Vec<Vec<f64>>,
    /// The vertices in the map frame (ROS maps), as `path_m`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path_m: Option<Vec<Vec<f64>>>,
}

/// Direction changes along `path` (repeated cells, turns in place of a lattice path, do not
/// count: only a change of the direction of travel between cells).
pub(super) fn turns(grid: &GridMap, path: &[Cell]) -> usize {
    let mut cells = path.to_vec();
    cells.dedup();
    let step = |a: Cell, b: Cell| {
        let ((ax, ay), (bx, by)) = (grid.xy(a), grid.xy(b));
        let (dx, dy) = (i64::from(bx) - i64::from(ax), i64::from(by) - i64::from(ay));
        // The direction, independent of the step's length.
        let g = gcd(dx.unsigned_abs(), dy.unsigned_abs()).max(1) as i64;
        (dx / g, dy / g)
    };
    cells
        .windows(3)
        .filter(|w| step(w[0], w[1]) != step(w[1], w[2]))
        .count()
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// Smooths a footprint plan's path (`--smooth`): shortcuts where the body's whole motion stays
/// free and the reference point keeps `clearance_m` (at least the body's inscribed radius).
/// `Err(reason)` when the raw motion itself is not executable the way the smoother drives it
/// (a dilated path that collides; a lattice path that turns the long way round).
pub(super) fn smooth(
    grid: &GridMap,
    checker: &PoseChecker,
    path: &[Cell],
    clearance_m: Option<f64>,
    with_theta: bool,
    robot: Option<&RobotMap>,
) -> Result<Result<SmoothedReport, String>, CliError> {
    let fp = checker.footprint();
    let res = fp.resolution();
    let clearance = clearance_m.map_or(fp.inscribed_cells(), |m| m / res);
    let s = match PathSmoother::new(grid, checker)
        .with_min_clearance(clearance)
        .smooth(path)
    {
        Ok(s) => s,
        Err(SmoothError::RawPathCollides { what, at, .. }) => {
            return Ok(Err(format!(
                "not smoothed: the smoother drives the path's cells straight and turns the shorter way, and the body collides {} at cell ({},{})",
                if what == "turn" {
                    "turning in place"
                } else {
                    "on the straight run ending"
                },
                at.0,
                at.1
            )));
        }
        Err(e) => return Err(CliError::new(e.to_string())),
    };
    let clear = PointClearance::new(grid);
    let mut min_clear = f64::INFINITY;
    for w in s.poses.windows(2) {
        let (p, q) = (w[0], w[1]);
        let n = ((q.x - p.x).hypot(q.y - p.y) * 10.0).ceil().max(1.0) as usize;
        for j in 0..=n {
            let t = j as f64 / n as f64;
            min_clear = min_clear.min(clear.at(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)));
        }
    }
    if s.poses.len() < 2 {
        min_clear = s
            .poses
            .first()
            .map_or(f64::INFINITY, |p| clear.at(p.x, p.y));
    }
    let xy: Vec<[u32; 2]> = s
        .poses
        .iter()
        .map(|p| [p.x.round() as u32, p.y.round() as u32])
        .collect();
    let thetas: Vec<f64> = s.poses.iter().map(|p| p.theta).collect();
    Ok(Ok(SmoothedReport {
        length_m: s.length * res,
        turns: s.turns,
        min_clearance: min_clear * res,
        path: s
            .poses
            .iter()
            .map(|p| {
                if with_theta {
                    vec![p.x, p.y, p.theta]
                } else {
                    vec![p.x, p.y]
                }
            })
            .collect(),
        path_m: robot.map(|r| super::map::path_m(r, &xy, with_theta.then_some(&thetas[..]))),
    }))
}

/// The text line of `--smooth`.
pub(super) fn text_line(s: &SmoothedReport, raw_length_m: f64, raw_turns: usize) -> String {
    format!(
        "smoothed: length {:.3} m (raw {raw_length_m:.3} m), {} turns (raw {raw_turns}), min clearance {:.3} m, {} vertices",
        s.length_m,
        s.turns,
        s.min_clearance,
        s.path.len()
    )
}

/// Exact distance from a point (cells) to the nearest obstacle square, the map edge not
/// counting (as the raw path's `min_clearance`): the distance field at the nearest cell
/// bounds the search, then the obstacle squares around are measured.
struct PointClearance<'a> {
    grid: &'a GridMap,
    field: DistanceField,
}

impl<'a> PointClearance<'a> {
    fn new(grid: &'a GridMap) -> Self {
        PointClearance {
            grid,
            field: DistanceField::new(grid, Boundary::Free),
        }
    }

    fn at(&self, x: f64, y: f64) -> f64 {
        let (cx, cy) = (x.round() as i64, y.round() as i64);
        let Some(d) = self.field.distance_xy(cx, cy) else {
            return 0.0;
        };
        let d = f64::from(d);
        if !d.is_finite() {
            return f64::INFINITY; // no obstacle at all
        }
        // The nearest obstacle is within d + √½ of the point.
        let r = (d + 1.5).ceil() as i64;
        let mut best = f64::INFINITY;
        for oy in (cy - r).max(0)..=(cy + r).min(i64::from(self.grid.height()) - 1) {
            for ox in (cx - r).max(0)..=(cx + r).min(i64::from(self.grid.width()) - 1) {
                if self.grid.is_free_offset((0, 0), ox, oy) {
                    continue;
                }
                let gap = |p: f64, o: i64| ((p - o as f64).abs() - 0.5).max(0.0);
                best = best.min(gap(x, ox).hypot(gap(y, oy)));
            }
        }
        best
    }
}
