//! `adfa plan`: one query on a map.

use super::args::{free_cell, parse_eps, parse_xy};
use super::{CliError, CliResult};
use adfa_grid_maps::movingai::read_map;
use adfa_grid_maps::{Cell, Connectivity, GridMap, GridSpace, Manhattan, MoveCosts, Octile};
use adfa_search_core::{Engine, SearchOutcome, SearchParams, SearchStatus, Target, ZeroHeuristic};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

pub use crate::scenarios::Algo;

/// Arguments of `adfa plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// Moving AI `.map` file.
    #[arg(long)]
    map: PathBuf,
    /// Start cell as X,Y (column, row; 0,0 is top-left).
    #[arg(long, value_parser = parse_xy)]
    start: (i64, i64),
    /// Goal cell as X,Y.
    #[arg(long, value_parser = parse_xy)]
    goal: (i64, i64),
    /// 4 or 8 neighbours (8: no corner cutting, diagonals cost √2).
    #[arg(long, default_value_t = 8, value_parser = parse_connectivity)]
    connectivity: u8,
    /// Search algorithm.
    #[arg(long, value_enum, default_value_t = Algo::Astar)]
    algo: Algo,
    /// Heuristic weight ε for `wastar` (≥ 1).
    #[arg(long, value_parser = parse_eps, default_value = "2.0")]
    eps: f64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

/// Parses a connectivity: 4 or 8.
pub fn parse_connectivity(s: &str) -> Result<u8, String> {
    match s.trim() {
        "4" => Ok(4),
        "8" => Ok(8),
        _ => Err(format!("connectivity must be 4 or 8, got '{s}'")),
    }
}

/// The JSON report of `adfa plan`.
#[derive(Serialize, Debug)]
pub struct PlanReport {
    /// Whether a path was found.
    pub found: bool,
    /// Path cost (cells, √2 diagonals), `null` without a path.
    pub cost: Option<f64>,
    /// Number of moves.
    pub steps: usize,
    /// Nodes expanded.
    pub expansions: u64,
    /// Nodes put on the open list.
    pub generated: u64,
    /// Search time in seconds.
    pub seconds: f64,
    /// Proven suboptimality bound of the path (`cost ≤ bound × optimal`).
    pub bound: Option<f64>,
    /// Algorithm name.
    pub algo: String,
    /// The path as `[x, y]` cells, empty without a path.
    pub path: Vec<[u32; 2]>,
}

pub fn run(args: PlanArgs) -> CliResult {
    let grid = read_map(&args.map)?;
    let start = free_cell(&grid, args.start, "start")?;
    let goal = free_cell(&grid, args.goal, "goal")?;
    let connectivity = if args.connectivity == 4 {
        Connectivity::Four
    } else {
        Connectivity::Eight
    };
    let (outcome, path) = search_grid(&grid, connectivity, args.algo, args.eps, start, goal)?;
    let report = PlanReport {
        found: outcome.status.is_found(),
        cost: outcome
            .status
            .is_found()
            .then(|| outcome.cost.unwrap_or(0.0)),
        steps: if outcome.status.is_found() {
            path.len().saturating_sub(1)
        } else {
            0
        },
        expansions: outcome.stats.expanded,
        generated: outcome.stats.generated,
        seconds: outcome.stats.elapsed.as_secs_f64(),
        bound: outcome.status.is_found().then_some(outcome.bound),
        algo: format!("{:?}", args.algo).to_lowercase(),
        path: if outcome.status.is_found() {
            path.iter()
                .map(|&c| {
                    let (x, y) = grid.xy(c);
                    [x, y]
                })
                .collect()
        } else {
            Vec::new()
        },
    };
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        print_text(&report);
    }
    Ok(0)
}

fn print_text(r: &PlanReport) {
    match r.cost {
        Some(cost) => println!(
            "found: cost {cost:.6}, {} steps, bound {:.3}, {} expansions, {:.3} ms ({})",
            r.steps,
            r.bound.unwrap_or(f64::INFINITY),
            r.expansions,
            r.seconds * 1e3,
            r.algo
        ),
        None => println!(
            "no path: {} expansions, {:.3} ms ({})",
            r.expansions,
            r.seconds * 1e3,
            r.algo
        ),
    }
}

/// Runs one grid search with unit costs (1, √2) and returns its outcome and path.
pub fn search_grid(
    grid: &GridMap,
    connectivity: Connectivity,
    algo: Algo,
    eps: f64,
    start: Cell,
    goal: Cell,
) -> Result<(SearchOutcome<Cell, f64>, Vec<Cell>), CliError> {
    let space = GridSpace::new(grid, connectivity, MoveCosts::unit());
    let mut engine = Engine::new();
    let mut path = Vec::new();
    let target = Target(goal);
    let outcome = match (algo, connectivity) {
        (Algo::Dijkstra, _) => engine.search_into(
            &space,
            start,
            &target,
            &ZeroHeuristic,
            &SearchParams::astar(),
            &mut path,
            &mut (),
        )?,
        (_, Connectivity::Eight) => {
            let weight = if algo == Algo::Wastar { eps } else { 1.0 };
            engine.search_into(
                &space,
                start,
                &target,
                &Octile::new(&space, goal),
                &SearchParams::weighted(weight),
                &mut path,
                &mut (),
            )?
        }
        (_, Connectivity::Four) => {
            let weight = if algo == Algo::Wastar { eps } else { 1.0 };
            engine.search_into(
                &space,
                start,
                &target,
                &Manhattan::new(&space, goal),
                &SearchParams::weighted(weight),
                &mut path,
                &mut (),
            )?
        }
    };
    debug_assert!(outcome.status != SearchStatus::Found || !path.is_empty());
    Ok((outcome, path))
}
