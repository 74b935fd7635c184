//! `adfa demo`: plan on the embedded demo map and show the result in the terminal.

use super::CliResult;
use crate::demo_map;
use adfa_grid_maps::{Cell, GridSpace, Octile};
use adfa_search_core::{Engine, SearchParams, Target, ZeroHeuristic};
use clap::Args;
use serde::Serialize;

/// Arguments of `adfa demo`.
#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Print one JSON object instead of the picture and tables.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct DemoRow {
    algo: &'static str,
    cost: Option<f64>,
    steps: usize,
    expansions: u64,
    seconds: f64,
}

pub fn run(args: DemoArgs) -> CliResult {
    let grid = demo_map::grid();
    let space = GridSpace::eight(&grid);
    let (sx, sy) = demo_map::START;
    let (gx, gy) = demo_map::GOAL;
    let start = grid.free_cell(sx, sy)?;
    let goal = grid.free_cell(gx, gy)?;
    let mut engine = Engine::new();
    let mut rows = Vec::new();
    let mut astar_path: Vec<Cell> = Vec::new();
    for (algo, weight, zero_h) in [
        ("dijkstra", 1.0, true),
        ("astar", 1.0, false),
        ("wastar-2.5", 2.5, false),
    ] {
        let mut path = Vec::new();
        let params = SearchParams::weighted(weight);
        let o = if zero_h {
            engine.search_into(
                &space,
                start,
                &Target(goal),
                &ZeroHeuristic,
                &params,
                &mut path,
                &mut (),
            )?
        } else {
            engine.search_into(
                &space,
                start,
                &Target(goal),
                &Octile::new(&space, goal),
                &params,
                &mut path,
                &mut (),
            )?
        };
        rows.push(DemoRow {
            algo,
            cost: o.status.is_found().then(|| o.cost.unwrap_or(0.0)),
            steps: path.len().saturating_sub(1),
            expansions: o.stats.expanded,
            seconds: o.stats.elapsed.as_secs_f64(),
        });
        if algo == "astar" {
            astar_path = path;
        }
    }
    if args.json {
        println!("{}", serde_json::to_string(&rows)?);
        return Ok(0);
    }
    println!(
        "adfa demo: {}x{} map ({} m cells), start ({sx},{sy}) 'S', goal ({gx},{gy}) 'G', A* path '*'\n",
        grid.width(),
        grid.height(),
        demo_map::RESOLUTION
    );
    print_map(&grid, &astar_path, (sx, sy), (gx, gy));
    println!(
        "\n{:<12} {:>10} {:>7} {:>11} {:>10}",
        "algorithm", "cost", "steps", "expansions", "time ms"
    );
    for r in &rows {
        println!(
            "{:<12} {:>10} {:>7} {:>11} {:>10.3}",
            r.algo,
            r.cost.map_or("-".to_string(), |c| format!("{c:.3}")),
            r.steps,
            r.expansions,
            r.seconds * 1e3
        );
    }
    Ok(0)
}

/// Prints `grid` downsampled to one character per 4 × 8 cells.
fn print_map(grid: &adfa_grid_maps::GridMap, path: &[Cell], start: (i64, i64), goal: (i64, i64)) {
    let on_path: std::collections::HashSet<(u32, u32)> = path
        .iter()
        .map(|&c| {
            let (x, y) = grid.xy(c);
            (x / 4, y / 8)
        })
        .collect();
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
                    .filter(|&(x, y)| !grid.is_free_xy(i64::from(x), i64::from(y)))
                    .count();
                if blocked >= 8 { '#' } else { '.' }
            })
            .collect();
        println!("  {line}");
    }
}
