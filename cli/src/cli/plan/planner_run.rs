//! The plans `adfa plan` hands to the library's [`GridPlanner`]: a point robot, and a body
//! on the map dilated by its inscribed radius (`--body dilated`), with the look around a
//! start or goal that refuses one the body cannot hold before any whole-map layer is built.

use super::{
    ImprovementReport, LayerChoice, PlanArgs, PlanReport, cells_xy, status_name, write_svg,
};
use crate::cli::CliError;
use adfa::planner::{
    Algorithm, GridPlanner, LayerChoice as PlannerLayer, MapFrame, PlannerError, PlannerOptions,
};
use adfa_grid_maps::ros::RobotMap;
use adfa_grid_maps::{Cell, Connectivity, GridMap, InflationParams, LevelParams, min_clearance};
use adfa_search_core::{ReplanOutcome, SearchStatus};
use std::time::Instant;

/// A point robot (`adfa plan` without --footprint): the plain map, or the paper's F0/F1
/// rings (no dilation) for fa/adfa; one planner plan.
pub(super) fn plan_point(
    args: &PlanArgs,
    grid: GridMap,
    robot: Option<&RobotMap>,
    resolution: Option<f64>,
    (start_xy, goal_xy): ((i64, i64), (i64, i64)),
    started: Instant,
) -> Result<PlanReport, CliError> {
    let options = PlannerOptions {
        connectivity: if args.connectivity == 4 {
            Connectivity::Four
        } else {
            Connectivity::Eight
        },
        frame: frame_of(robot, resolution),
        layer: PlannerLayer::Level(level_params(args, 0.0)),
        ..planner_options(args)
    };
    let (planner, out, setup) = run_planner(grid, args, options, (start_xy, goal_xy), started)?;
    let mut report = planner_report(&planner, &out, args.algo, setup);
    let path = if report.found { planner.path() } else { &[] };
    if report.found {
        report.path = cells_xy(planner.grid(), path);
        report.path_m = robot.map(|_| metres(&planner));
        if let Some(res) = resolution {
            report.length_m = Some(planner.path_length_m());
            report.min_clearance = Some(min_clearance(planner.grid(), path, res));
        }
    }
    write_svg(args, planner.grid(), robot, None, path, start_xy, goal_xy)?;
    Ok(report)
}

/// The paper's level from --f0, --f1 (paper units: a straight move costs 10) and --rings,
/// around a body of inscribed radius `r` cells.
fn level_params(args: &PlanArgs, r: f64) -> LevelParams {
    LevelParams {
        f0: args.f0 / 10.0,
        f1: args.f1 / 10.0,
        rings: args.rings,
        ..LevelParams::unit(r)
    }
}

/// The --layer of a footprint plan, around a body of inscribed radius `r` cells.
pub(super) fn footprint_layer(args: &PlanArgs, r: f64) -> PlannerLayer {
    match args.layer {
        LayerChoice::None => PlannerLayer::None,
        LayerChoice::Paper => PlannerLayer::Level(level_params(args, r)),
        LayerChoice::Inflation => PlannerLayer::Inflation(InflationParams::new(
            r,
            r + f64::from(args.rings.max(1)),
            args.f0 / 10.0,
        )),
    }
}

/// What every planner-run plan shares: the search settings of the command line.
pub(super) fn planner_options(args: &PlanArgs) -> PlannerOptions {
    PlannerOptions {
        weight: args.eps,
        schedule: args.eps_schedule.clone(),
        time_limit: args.time_limit,
        at_least_one: args.at_least_one,
        ..PlannerOptions::default()
    }
}

/// The frame of `robot`'s ROS map, or cells of `resolution` metres (1 without one).
pub(super) fn frame_of(
    robot: Option<&adfa_grid_maps::ros::RobotMap>,
    resolution: Option<f64>,
) -> MapFrame {
    match (robot, resolution) {
        (Some(r), _) => MapFrame::of_robot_map(r),
        (None, Some(res)) => MapFrame::with_resolution(res),
        (None, None) => MapFrame::default(),
    }
}

/// Builds the planner and plans once (AD* down its whole schedule): the planner, the
/// outcome and the seconds of setup before the search started.
pub(super) fn run_planner(
    grid: GridMap,
    args: &PlanArgs,
    options: PlannerOptions,
    (start, goal): ((i64, i64), (i64, i64)),
    started: Instant,
) -> Result<(GridPlanner, ReplanOutcome<Cell, f64>, f64), CliError> {
    let err = |e: PlannerError| CliError::new(e.to_string());
    let mut planner = GridPlanner::new(grid, args.algo, options).map_err(err)?;
    let xy = |(x, y): (i64, i64)| (x as u32, y as u32);
    let footprint = planner.radius_cells() > 0.0;
    for (p, what) in [(start, "start"), (goal, "goal")] {
        let cell = planner.grid().offset((0, 0), p.0, p.1);
        if footprint && !cell.is_some_and(|c| planner.is_free_for_body(c)) {
            return Err(too_close(what, p));
        }
    }
    let setup = started.elapsed().as_secs_f64();
    let out = planner.plan_anytime(xy(start), xy(goal)).map_err(err)?;
    Ok((planner, out, setup))
}

/// The error of a start or goal within the body's inscribed radius of an obstacle.
pub(super) fn too_close(what: &str, (x, y): (i64, i64)) -> CliError {
    CliError::new(format!(
        "{what} ({x},{y}) is within the body's inscribed radius of an obstacle"
    ))
}

/// Whether the body (inscribed radius `r` cells) may stand at `xy` as far as a look at the
/// cells around it tells: [`holds_disc`], and with the paper's level (`paper`) not walled in
/// on four sides by cells that cannot hold it (the level blocks such pockets). When it says
/// no, the planner's layer refuses the cell too.
pub(super) fn holds_body(grid: &GridMap, (x, y): (i64, i64), r: f64, paper: bool) -> bool {
    let blocked = |p: (i64, i64)| !grid.is_free_offset((0, 0), p.0, p.1) || !holds_disc(grid, p, r);
    if blocked((x, y)) {
        return false;
    }
    !(paper
        && [(x - 1, y), (x + 1, y), (x, y - 1), (x, y + 1)]
            .into_iter()
            .all(blocked))
}

/// Whether a disc of radius `r` cells centred on cell `xy` stays clear of every obstacle
/// cell and of the map's edge: the planner's dilation test (a cell is blocked when its
/// centre is closer than `r` to the nearest point of an obstacle cell, computed in `f32` as
/// its distance field is), made on the cells within reach instead of the whole map. When it
/// says no, every layer of the planner blocks the cell too.
pub(super) fn holds_disc(grid: &GridMap, (x, y): (i64, i64), r: f64) -> bool {
    let reach = r.ceil() as i64 + 1;
    let radius = r as f32;
    for oy in y - reach..=y + reach {
        for ox in x - reach..=x + reach {
            if grid.is_free_offset((0, 0), ox, oy) {
                continue;
            }
            let hx = ((x - ox).abs() as f64 - 0.5).max(0.0);
            let hy = ((y - oy).abs() as f64 - 0.5).max(0.0);
            // Blocked by both the f32 test of the level and dilation and the f64 test of
            // inflation: a refusal here is one every layer makes.
            let d = hx.hypot(hy) as f32;
            if d < radius && f64::from(d) < r {
                return false;
            }
        }
    }
    true
}

/// The report of one planner plan (the path fields are the caller's).
pub(super) fn planner_report(
    planner: &GridPlanner,
    out: &ReplanOutcome<Cell, f64>,
    algo: Algorithm,
    setup_seconds: f64,
) -> PlanReport {
    let cost = out.solution();
    let found = cost.is_some();
    PlanReport {
        found,
        cost,
        steps: if found {
            planner.path().len().saturating_sub(1)
        } else {
            0
        },
        expansions: out.stats.expanded,
        generated: out.stats.generated,
        seconds: out.stats.elapsed.as_secs_f64(),
        setup_seconds,
        bound: found.then_some(out.bound),
        algo: algo.as_str().to_string(),
        improvements: algo.is_anytime().then(|| {
            planner
                .improvements()
                .iter()
                .map(ImprovementReport::from)
                .collect()
        }),
        status: status_name(if found {
            SearchStatus::Found
        } else {
            out.status
        })
        .to_string(),
        ..PlanReport::default()
    }
}

/// The path's cell centres in the planner's frame, as JSON rows `[x, y]`.
fn metres(planner: &GridPlanner) -> Vec<Vec<f64>> {
    planner
        .path_m()
        .into_iter()
        .map(|(x, y)| vec![x, y])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use adfa_grid_maps::{Dilation, Inflation, ObstacleLevel};
    use adfa_search_core::NodeCost;

    /// The local test agrees with the whole-map layers the planner builds (the dilation and
    /// inflation; the paper's level refuses whatever it refuses), on random maps and radii,
    /// map edges included.
    #[test]
    fn holds_disc_agrees_with_the_whole_map_layers() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let mut pockets = 0;
        for round in 0..40 {
            let (w, h) = (5 + (next() % 30) as u32, 5 + (next() % 30) as u32);
            let mut grid = GridMap::new(w, h).unwrap();
            for y in 0..h {
                for x in 0..w {
                    if next() % 100 < 8 {
                        grid.set_free(x, y, false).unwrap();
                    }
                }
            }
            let r = [0.0, 0.5, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 1.0 / 0.3, 4.0][round % 10];
            let dilation = Dilation::new(&grid, r).unwrap();
            let level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(r)).unwrap();
            let inflation =
                Inflation::<f64>::new(&grid, InflationParams::new(r, r + 2.0, 1.5)).unwrap();
            for c in grid.cells() {
                if !grid.is_free(c) {
                    continue;
                }
                let (x, y) = grid.xy(c);
                let local = holds_disc(&grid, (i64::from(x), i64::from(y)), r);
                // The dilation and inflation block by distance alone: the same answer. The
                // level also blocks free pockets walled in on four sides (never a cell the
                // local test refuses and it accepts).
                assert_eq!(local, !dilation.is_blocked(c), "({x},{y}) r {r}, {w}x{h}");
                assert_eq!(local, inflation.entry_cost(c).is_some(), "({x},{y}) r {r}");
                if !holds_body(&grid, (i64::from(x), i64::from(y)), r, true) {
                    assert!(level.entry_cost(c).is_none(), "({x},{y}) r {r}");
                    pockets += usize::from(local);
                }
            }
        }
        assert!(pockets > 0, "no walled-in pocket was tested");
    }
}
