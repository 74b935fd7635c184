//! `adfa demo`: the paper's experiment on the embedded demo map, with tables and pictures.

use super::output::{out, outln};
use super::{CliError, CliResult};
use crate::demo::{self, DemoConfig, DemoReport, DemoScene};
use crate::demo_map;
use adfa_grid_maps::GridMap;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `adfa demo`.
#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Directory for the SVG pictures and index.html.
    #[arg(long, default_value = "adfa-demo")]
    out: PathBuf,
    /// Seed of the dynamic experiment (where obstacles appear).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Runs of the dynamic experiment (different event streams).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=100))]
    runs: u64,
    /// Print one JSON object (the report) instead of the map and tables.
    #[arg(long)]
    json: bool,
    /// Run on this map instead of the embedded one: ROS map_server `.yaml` or Moving AI `.map`
    /// (needs a start and a goal).
    #[arg(long, requires_all = ["goal_any", "start_any"])]
    map: Option<PathBuf>,
    /// Start cell X,Y (with --map).
    #[arg(long, allow_hyphen_values = true, value_parser = super::args::parse_xy, requires = "map", group = "start_any")]
    start: Option<(i64, i64)>,
    /// Goal cell X,Y (with --map).
    #[arg(long, allow_hyphen_values = true, value_parser = super::args::parse_xy, requires = "map", group = "goal_any")]
    goal: Option<(i64, i64)>,
    /// Start X,Y in metres in the map frame (ROS maps).
    #[arg(long, allow_hyphen_values = true, value_parser = super::map::parse_world, requires = "map", group = "start_any")]
    start_m: Option<super::map::WorldPoint>,
    /// Goal X,Y in metres in the map frame (ROS maps).
    #[arg(long, allow_hyphen_values = true, value_parser = super::map::parse_world, requires = "map", group = "goal_any")]
    goal_m: Option<super::map::WorldPoint>,
    /// Cell size in metres of a Moving AI map (ROS maps: from the YAML).
    #[arg(long, allow_hyphen_values = true, value_parser = super::plan::parse_positive, requires = "map")]
    resolution: Option<f64>,
    /// What unknown cells of a ROS map are.
    #[arg(long, value_enum, default_value_t = super::map::UnknownArg::Obstacle)]
    unknown: super::map::UnknownArg,
}

impl DemoArgs {
    /// Refuses flags that would do nothing (before the demo writes anything).
    pub fn validate(&self, given: &super::Given) -> Result<(), CliError> {
        if given.has("max_cells") && self.map.is_none() {
            return Err(super::inert(
                "--max-cells",
                "the demo plans on its embedded 320x200 map, which is never refused",
            ));
        }
        Ok(())
    }
}

/// The demo's scene for `--map` (the embedded map's 0.7 × 0.3 m body).
fn scene(args: &DemoArgs, limits: &adfa_grid_maps::Limits) -> Result<Option<DemoScene>, CliError> {
    let Some(path) = &args.map else {
        return Ok(None);
    };
    let loaded = super::map::load_map(path, limits, args.unknown)?;
    let start = super::map::endpoint(&loaded, args.start, args.start_m, "start")?;
    let goal = super::map::endpoint(&loaded, args.goal, args.goal_m, "goal")?;
    let resolution = super::map::resolution(args.resolution, &loaded)?.ok_or_else(|| {
        CliError::new("--resolution is needed with a Moving AI map (ROS maps carry theirs)")
    })?;
    Ok(Some(DemoScene {
        grid: loaded.grid,
        resolution,
        start: start.xy,
        goal: goal.xy,
        body: crate::demo_map::BODY,
    }))
}

pub fn run(args: DemoArgs, limits: &adfa_grid_maps::Limits) -> CliResult {
    let scene = scene(&args, limits)?;
    let grid = scene
        .as_ref()
        .map_or_else(demo_map::grid, |s| s.grid.clone());
    let config = DemoConfig {
        seed: args.seed,
        runs: args.runs as usize,
        scene,
        ..DemoConfig::default()
    };
    let report = demo::run(&config, &args.out).map_err(|e| CliError::new(e.to_string()))?;
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        out!("{}", text(&report, &grid, &args.out))?;
    }
    Ok(0)
}

/// The terminal output: map view, tables, walk summary and the files written.
pub fn text(report: &DemoReport, grid: &GridMap, out: &std::path::Path) -> String {
    let mut s = format!(
        "adfa demo: {}x{} map ({} m cells), body {} m x {} m, start {:?} 'S', goal {:?} 'G', walked trajectory '*'\n\n",
        report.map.width,
        report.map.height,
        report.map.resolution,
        report.map.body.0,
        report.map.body.1,
        report.map.start,
        report.map.goal
    );
    s.push_str(&map_view(
        grid,
        &report.walk.trajectory,
        report.map.start,
        report.map.goal,
    ));
    s.push_str("\nStatic plans (one query, no changes):\n");
    s.push_str(&report.static_table());
    s.push_str("\nADFA* improvements (anytime, no time limit):\n");
    s.push_str(&report.improvements_table());
    s.push_str(&format!(
        "\nDynamic experiment: {} runs from seed {}, {} cells per tick, splice {} (the paper splices to the goal), ARA*/ADFA* limited to {} ms per search, all on the map dilated for the body:\n",
        report.dynamic.runs,
        report.dynamic.seed,
        report.dynamic.step,
        report.dynamic.splice,
        report.dynamic.time_limit_ms
    ));
    s.push_str(&report.dynamic_table());
    s.push('\n');
    s.push_str(&report.walk_line());
    s.push_str(&format!(
        "\n\nwrote {} pictures and index.html to {}\n",
        report.files.len(),
        adfa_grid_maps::quote::path(out)
    ));
    s
}

/// `grid` downsampled to one character per 4 × 8 cells.
fn map_view(grid: &GridMap, path: &[(u32, u32)], start: (i64, i64), goal: (i64, i64)) -> String {
    let on_path: std::collections::HashSet<(u32, u32)> =
        path.iter().map(|&(x, y)| (x / 4, y / 8)).collect();
    let mut out = String::new();
    for by in 0..grid.height().div_ceil(8) {
        let line: String = (0..grid.width().div_ceil(4))
            .map(|bx| {
                let inside = |(x, y): (i64, i64)| x / 4 == i64::from(bx) && y / 8 == i64::from(by);
                if inside(start) {
                    return 'S';
                }
                if inside(goal) {
                    return 'G';
                }
                if on_path.contains(&(bx, by)) {
                    return '*';
                }
                let blocked = (0..8)
                    .flat_map(|dy| (0..4).map(move |dx| (bx * 4 + dx, by * 8 + dy)))
                    .filter(|&(x, y)| !grid.is_free_xy(x, y))
                    .count();
                if blocked >= 8 { '#' } else { '.' }
            })
            .collect();
        out.push_str("  ");
        out.push_str(&line);
        out.push('\n');
    }
    out
}
