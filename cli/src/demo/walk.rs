//! The drawn walk: a robot follows a splicing replanner (DA* on the map dilated by the body's
//! inscribed radius, splicing back onto the old path, as a
//! [`GridPlanner`](adfa::planner::GridPlanner)) while blobs appear on its path ahead; every
//! replan and relay point is recorded for the trajectory and splice pictures.

use super::statics::{FaSetup, endpoints, length_m, save};
use super::{DemoConfig, DemoError};
use crate::replay::rng::SplitMix64;
use adfa::planner::{Algorithm, Body, GridPlanner, LayerChoice, MapFrame, PlannerOptions};
use adfa_grid_maps::render::Marker;
use adfa_grid_maps::{Cell, ChangeSet, GridMap, SvgMap};
use adfa_search_core::{ReplanAction, SpliceTarget};
use serde::Serialize;
use std::path::Path;

/// Radius in cells of an appearing obstacle (on the real map).
const BLOB_RADIUS: i64 = 2;
/// A blob appears every this many ticks.
const BLOB_EVERY: u32 = 6;

/// One replanning call of the drawn walk.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ReplanPoint {
    /// Tick.
    pub tick: u32,
    /// Robot cell.
    pub robot: (u32, u32),
    /// `kept`, `spliced`, `full` or `repaired`.
    pub action: String,
    /// The relay point of a splice.
    pub relay: Option<(u32, u32)>,
    /// Expansions of the call.
    pub expansions: u64,
}

/// The drawn walk.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct WalkReport {
    /// Ticks walked.
    pub ticks: u32,
    /// Obstacles that appeared (and stayed).
    pub blobs: u32,
    /// Whether the robot reached the goal.
    pub reached: bool,
    /// Length walked in metres.
    pub walked_m: f64,
    /// Expansions of the first plan.
    pub plan_expansions: u64,
    /// Expansions over every replan.
    pub expansions: u64,
    /// Replans that spliced.
    pub spliced: u32,
    /// Replans that kept the path.
    pub kept: u32,
    /// Replans that searched from the robot.
    pub full: u32,
    /// Every replan after a blob appeared.
    pub replans: Vec<ReplanPoint>,
    /// The cells the robot walked through.
    pub trajectory: Vec<(u32, u32)>,
}

/// The walk with what the pictures need.
pub(crate) struct Walk {
    pub report: WalkReport,
    /// Blob cells on the real map.
    pub blob_cells: Vec<(u32, u32)>,
    /// The first splice with a relay ahead of the robot: old path, new path, relay, blob.
    pub splice: Option<SpliceShot>,
}

pub(crate) struct SpliceShot {
    pub before: Vec<(u32, u32)>,
    pub after: Vec<(u32, u32)>,
    pub relay: (u32, u32),
    pub robot: (u32, u32),
    pub blob: Vec<(u32, u32)>,
}

fn disc(grid: &GridMap, c: (u32, u32), r: i64, out: &mut Vec<Cell>) {
    let (cx, cy) = (i64::from(c.0), i64::from(c.1));
    for y in cy - r..=cy + r {
        for x in cx - r..=cx + r {
            if (x - cx).pow(2) + (y - cy).pow(2) <= r * r + r {
                if let Some(cell) = grid.offset((0, 0), x, y) {
                    if grid.is_free(cell) {
                        out.push(cell);
                    }
                }
            }
        }
    }
}

/// Where the robot is on the planner's path (its start after an update).
fn robot_index(da: &GridPlanner, robot: Cell) -> usize {
    da.path().iter().position(|&c| c == robot).unwrap_or(0)
}

/// The blob's cells as blocked (`block`) or freed.
fn blob_changes(grid: &GridMap, cells: &[Cell], block: bool) -> ChangeSet {
    let mut set = ChangeSet::default();
    for &c in cells {
        let (x, y) = grid.xy(c);
        if block {
            set.block(x, y);
        } else {
            set.free(x, y);
        }
    }
    set
}

fn action_name(a: ReplanAction) -> &'static str {
    match a {
        ReplanAction::Kept => "kept",
        ReplanAction::Spliced { .. } => "spliced",
        ReplanAction::Full => "full",
        ReplanAction::Repaired => "repaired",
        ReplanAction::KeptPrefix { .. } => "kept prefix",
    }
}

pub(crate) fn run(grid: &GridMap, fa: &FaSetup, cfg: &DemoConfig) -> Result<Walk, DemoError> {
    let err = |e: adfa::PlannerError| DemoError::Setup(e.to_string());
    let options = PlannerOptions {
        frame: MapFrame::with_resolution(fa.resolution),
        body: Body::Footprint(fa.footprint),
        layer: LayerChoice::None,
        splice: SpliceTarget::Rejoin,
        ..PlannerOptions::default()
    };
    let mut da = GridPlanner::new(grid.clone(), Algorithm::Da, options).map_err(err)?;
    let first = da.plan(grid.xy(fa.start), grid.xy(fa.goal)).map_err(err)?;
    if first.cost.is_none() {
        return Err(DemoError::Setup("no path on the demo map".into()));
    }
    let mut robot = fa.start;
    let mut report = WalkReport {
        ticks: 0,
        blobs: 0,
        reached: false,
        walked_m: 0.0,
        plan_expansions: first.stats.expanded,
        expansions: 0,
        spliced: 0,
        kept: 0,
        full: 0,
        replans: Vec::new(),
        trajectory: vec![grid.xy(robot)],
    };
    let mut blob_cells = Vec::new();
    let mut splice = None;
    let (gx, gy) = grid.xy(fa.goal);
    // Index of the robot on the current path.
    let mut pos = 0;
    for tick in 0..cfg.max_walk_ticks {
        if robot == fa.goal {
            break;
        }
        report.ticks = tick + 1;
        let path = da.path();
        if path.len() <= pos + 1 {
            break;
        }
        let k = (cfg.step as usize).min(path.len() - 1 - pos);
        report.walked_m += length_m(grid, fa.resolution, &path[pos..=pos + k]);
        report
            .trajectory
            .extend(path[pos + 1..=pos + k].iter().map(|&c| grid.xy(c)));
        pos += k;
        robot = path[pos];
        let rest: Vec<Cell> = path[pos..].to_vec();
        if robot == fa.goal || tick % BLOB_EVERY != 0 {
            continue;
        }
        let mut rng = SplitMix64::for_tick(cfg.seed, 0, tick);
        let ahead = 10 + rng.below(15) as usize;
        let Some(&centre) = rest.get(ahead) else {
            continue;
        };
        let (cx, cy) = grid.xy(centre);
        let margin = (BLOB_RADIUS as f64 + fa.inscribed + 3.0).powi(2);
        let near = |(x, y): (u32, u32)| {
            (f64::from(x) - f64::from(cx)).powi(2) + (f64::from(y) - f64::from(cy)).powi(2)
                <= margin
        };
        if near(grid.xy(robot)) || near((gx, gy)) {
            continue;
        }
        let mut on_raw = Vec::new();
        disc(da.grid(), (cx, cy), BLOB_RADIUS, &mut on_raw);
        let before: Vec<(u32, u32)> = rest.iter().map(|&c| grid.xy(c)).collect();
        da.apply(&blob_changes(grid, &on_raw, true)).map_err(err)?;
        let mut out = da.update_at(robot).map_err(err)?;
        if out.cost.is_none() {
            // The blob would cut the goal off: take it back (the paper keeps it reachable).
            da.apply(&blob_changes(grid, &on_raw, false)).map_err(err)?;
            out = da.update_at(robot).map_err(err)?;
            report.expansions += out.stats.expanded;
            pos = robot_index(&da, robot);
            continue;
        }
        pos = robot_index(&da, robot);
        report.blobs += 1;
        blob_cells.extend(on_raw.iter().map(|&c| grid.xy(c)));
        report.expansions += out.stats.expanded;
        match out.action {
            ReplanAction::Kept => report.kept += 1,
            ReplanAction::Spliced { .. } => report.spliced += 1,
            _ => report.full += 1,
        }
        let relay = out.relay.map(|c| grid.xy(c));
        if let (None, Some(r), ReplanAction::Spliced { .. }) = (&splice, relay, out.action) {
            if out.relay != Some(robot) {
                splice = Some(SpliceShot {
                    before,
                    after: da.path_xy(),
                    relay: r,
                    robot: grid.xy(robot),
                    blob: on_raw.iter().map(|&c| grid.xy(c)).collect(),
                });
            }
        }
        report.replans.push(ReplanPoint {
            tick,
            robot: grid.xy(robot),
            action: action_name(out.action).into(),
            relay,
            expansions: out.stats.expanded,
        });
        if da.path().is_empty() {
            break;
        }
    }
    report.reached = robot == fa.goal;
    Ok(Walk {
        report,
        blob_cells,
        splice,
    })
}

/// Writes `trajectory.svg` and `splice.svg` (Fig. 1/5).
pub(crate) fn pictures(
    grid: &GridMap,
    fa: &FaSetup,
    w: &Walk,
    dir: &Path,
) -> Result<Vec<String>, DemoError> {
    let mut t = SvgMap::new(grid)
        .cell_size(3.0)
        .title(format!(
            "Robot trajectory: {} obstacles appeared, {} replans ({} spliced), {:.2} m walked",
            w.report.blobs,
            w.report.replans.len(),
            w.report.spliced,
            w.report.walked_m
        ))
        .level(grid, &fa.level)
        .cells(
            w.blob_cells.iter().copied(),
            "#d62728",
            0.9,
            "appeared obstacle",
        )
        .path_cells(&w.report.trajectory, "#1f77b4", "walked trajectory");
    for r in &w.report.replans {
        t = t.marker(r.robot.0, r.robot.1, Marker::Point, "");
        if let Some((x, y)) = r.relay {
            t = t.marker(x, y, Marker::Relay, "");
        }
    }
    let mut files = vec![save(endpoints(t, fa), dir, "trajectory.svg")?];
    let mut s = SvgMap::new(grid).cell_size(3.0).level(grid, &fa.level);
    s = match &w.splice {
        Some(sp) => s
            .title("A splice: old path (dashed), obstacle, relay point and the new path")
            .cells(sp.blob.iter().copied(), "#d62728", 0.9, "new obstacle")
            .polyline(&centres(&sp.before), "#7f7f7f", 0.6, true, "old path")
            .path_cells(&sp.after, "#1f77b4", "spliced path")
            .polygon(&ring(sp.relay, 3.0), "#000", "#ff7f0e", 0.9)
            .polygon(&ring(sp.robot, 2.0), "#000", "#555555", 0.9)
            .marker(sp.robot.0, sp.robot.1, Marker::Point, "")
            .marker(sp.relay.0, sp.relay.1, Marker::Relay, "")
            .cells(std::iter::empty(), "#ff7f0e", 1.0, "relay point")
            .cells(std::iter::empty(), "#555555", 1.0, "robot"),
        None => s.title("No splice with a relay ahead of the robot happened in this walk"),
    };
    files.push(save(endpoints(s, fa), dir, "splice.svg")?);
    Ok(files)
}

/// A 16-gon of radius `r` cells around the centre of cell `c` (a visible marker).
fn ring(c: (u32, u32), r: f64) -> Vec<(f64, f64)> {
    let (x, y) = (f64::from(c.0) + 0.5, f64::from(c.1) + 0.5);
    (0..16)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::TAU / 16.0;
            (x + r * a.cos(), y + r * a.sin())
        })
        .collect()
}

fn centres(cells: &[(u32, u32)]) -> Vec<(f64, f64)> {
    cells
        .iter()
        .map(|&(x, y)| (f64::from(x) + 0.5, f64::from(y) + 0.5))
        .collect()
}
