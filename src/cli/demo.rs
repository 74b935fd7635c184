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
        "adfa demo: {}x{} map, start ({sx},{sy}) 'S', goal ({gx},{gy}) 'G', A* path '*'\n",
        grid.width(),
        grid.height()
    );
    let on_path: std::collections::HashSet<Cell> = astar_path.iter().copied().collect();
    for y in 0..grid.height() {
        let line: String = (0..grid.width())
            .map(|x| {
                let c = grid
                    .cell(i64::from(x), i64::from(y))
                    .expect("inside the map");
                if c == start {
                    'S'
                } else if c == goal {
                    'G'
                } else if on_path.contains(&c) {
                    '*'
                } else if grid.is_free(c) {
                    '.'
                } else {
                    '#'
                }
            })
            .collect();
        println!("  {line}");
    }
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
