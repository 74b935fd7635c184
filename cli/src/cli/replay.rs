//! `adfa replay`: the paper's dynamic experiment (a robot walking while obstacles appear),
//! side by side for several replanners, on the queries of a Moving AI scenario file.

use super::args::{parse_duration, parse_schedule};
use super::output::outln;
use super::{CliError, CliResult};
use crate::replay::{self, Algorithm, Query, ReplayConfig};
use crate::scenarios::{LoadOptions, MapCache, ScenarioFile, load_in};
use adfa_grid_maps::{Connectivity, LevelParams, Limits, quote};
use adfa_search_core::SpliceTarget;
use adfa_search_core::replan::RelayRule;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// Where a spliced search ends.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum SpliceChoice {
    /// At the goal (the paper).
    Goal,
    /// At the old path's valid suffix.
    Rejoin,
    /// At the goal, with the old suffix as shortcuts.
    RejoinCheapest,
}

/// How the relay point is chosen.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum RelayChoice {
    /// Minimum f among the turning points before the blockage (the paper, eq. 4).
    MinF,
    /// The last turning point at least 3 nodes before the blockage.
    LastBefore,
    /// The robot's cell (replan the whole remaining path).
    Robot,
}

/// Arguments of `adfa replay`.
#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// A Moving AI version-1 scenario file; its queries are the robot's missions.
    scen: PathBuf,
    /// The map (default: the scen's map name next to it).
    #[arg(long)]
    map: Option<PathBuf>,
    /// A further folder where the scen's map column is looked up (besides the scen's folder
    /// and its parent).
    #[arg(long)]
    map_dir: Option<PathBuf>,
    /// Number of queries, spread evenly over the longer half of the file (default 10).
    #[arg(long, allow_hyphen_values = true, default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=100_000))]
    queries: u64,
    /// Cells walked per tick.
    #[arg(long, allow_hyphen_values = true, default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    step: u32,
    /// New obstacles appear within this many cells ahead of the robot.
    #[arg(long, allow_hyphen_values = true, default_value_t = 12, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    sensor: u32,
    /// Seed of the obstacle events (same seed, same run).
    #[arg(long, allow_hyphen_values = true, default_value_t = 1)]
    seed: u64,
    /// Comma-separated algorithms of the registry: astar, dijkstra, wastar, fa, da, dfa, ara,
    /// adfa, dstar-lite, adstar, adstar-fa (on the lattice: astar, da, dfa, dstar-lite, ara,
    /// adfa).
    #[arg(long, default_value = "astar,da,dfa,dstar-lite")]
    algo: String,
    /// New obstacle blobs per tick.
    #[arg(long, allow_hyphen_values = true, default_value_t = 1, value_parser = clap::value_parser!(u32).range(0..=1000))]
    blobs: u32,
    /// Largest blob radius in cells.
    #[arg(long, allow_hyphen_values = true, default_value_t = 2, value_parser = clap::value_parser!(u32).range(0..=64))]
    blob_radius: u32,
    /// Share of earlier blobs that vanish each tick (0..1).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.2)]
    vanish: f64,
    /// Progress each mission is guaranteed, as a share of its initial plan's pace: a tick's
    /// new blobs are taken back when they would leave the optimum above the initial one less
    /// this share of the pace per tick (0: only reachability is kept).
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.5)]
    min_progress: f64,
    /// Stop each query after this many ticks.
    #[arg(long, allow_hyphen_values = true)]
    max_ticks: Option<u32>,
    /// Relay-point rule of the splicing replanners.
    #[arg(long, value_enum, default_value_t = RelayChoice::MinF)]
    relay: RelayChoice,
    /// Splice target of the splicing replanners.
    #[arg(long, value_enum, default_value_t = SpliceChoice::Goal)]
    splice: SpliceChoice,
    /// Wall-clock limit of each ARA*/ADFA* search (e.g. 20ms).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_duration)]
    time_limit: Option<std::time::Duration>,
    /// ε schedule of ARA*/ADFA*.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_schedule, default_value = "2.5,1.5,1")]
    eps_schedule: adfa_search_core::EpsList,
    /// AD* plans afresh at the first ε once repairing a broken path outgrows a fresh plan's
    /// first iteration (by default it repairs however much the repair costs).
    #[arg(long)]
    fresh_fallback: bool,
    /// Dilation radius (cells) of DFA*/ADFA*'s obstacle level.
    #[arg(long, allow_hyphen_values = true, default_value_t = 0.0)]
    radius: f64,
    /// Print the paper's tables (first algorithm vs this one), e.g. --tables da.
    #[arg(long)]
    tables: Option<String>,
    /// Worker threads (default: all cores); the report is the same as with `--jobs 1` but
    /// for the timings.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=256))]
    jobs: Option<u64>,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// Rectangular body LENGTHxWIDTH in metres (e.g. 0.7x0.3): replay on the footprint
    /// lattice (needs --resolution and --lattice).
    #[arg(long, allow_hyphen_values = true, requires = "resolution")]
    footprint: Option<String>,
    /// Cell size in metres (with --footprint).
    #[arg(long, allow_hyphen_values = true, value_parser = super::plan::parse_positive, requires = "footprint")]
    resolution: Option<f64>,
    /// Run every algorithm over (x, y, θ) with 16 headings (with --footprint); --step is
    /// then lattice moves per tick.
    #[arg(long, requires = "footprint")]
    lattice: bool,
}

impl ReplayArgs {
    /// Refuses flags that would do nothing for the algorithms of `--algo`, and a `--tables`
    /// that names none of them, before the scen file is read.
    pub fn validate(&self, given: &super::Given) -> Result<(), CliError> {
        use super::inert;
        let algos =
            replay::parse_algos(&self.algo).map_err(|e| CliError::new(format!("--algo: {e}")))?;
        let any = |what: fn(Algorithm) -> bool| algos.iter().any(|&a| what(a));
        let anytime = any(Algorithm::is_anytime);
        let checks: [(&str, &str, bool, &str); 10] = [
            (
                "fresh_fallback",
                "--fresh-fallback",
                any(|a| matches!(a, Algorithm::Adstar | Algorithm::AdstarFa)),
                "it changes AD* only (adstar, adstar-fa): add one of them to --algo",
            ),
            (
                "time_limit",
                "--time-limit",
                anytime,
                "it limits the anytime algorithms only (ara, adfa, adstar, adstar-fa): add one of them to --algo",
            ),
            (
                "eps_schedule",
                "--eps-schedule",
                anytime,
                "it is the schedule of the anytime algorithms only (ara, adfa, adstar, adstar-fa): add one of them to --algo",
            ),
            (
                "radius",
                "--radius",
                any(Algorithm::uses_layer),
                "it dilates the obstacle level of the layer algorithms only (fa, dfa, adfa, adstar-fa): add one of them to --algo",
            ),
            (
                "relay",
                "--relay",
                any(Algorithm::is_splicing),
                "it applies to the splicing replanners da, dfa and adfa: add one of them to --algo",
            ),
            (
                "splice",
                "--splice",
                any(Algorithm::is_splicing),
                "it applies to the splicing replanners da, dfa and adfa: add one of them to --algo",
            ),
            (
                "vanish",
                "--vanish",
                self.blobs > 0,
                "with --blobs 0 no obstacle ever appears, so none vanishes",
            ),
            (
                "blob_radius",
                "--blob-radius",
                self.blobs > 0,
                "with --blobs 0 no obstacle ever appears",
            ),
            (
                "seed",
                "--seed",
                self.blobs > 0,
                "with --blobs 0 no obstacle ever appears, and the seed only places obstacles",
            ),
            (
                "sensor",
                "--sensor",
                self.blobs > 0,
                "with --blobs 0 no obstacle ever appears, and --sensor only says where they do",
            ),
        ];
        if let Some((_, flag, _, hint)) = checks
            .iter()
            .find(|(id, _, applies, _)| !applies && given.has(id))
        {
            return Err(inert(flag, hint));
        }
        if self.footprint.is_some() {
            if !self.lattice {
                return Err(CliError::new(
                    "--footprint needs --lattice: the footprint replay runs on the (x, y, θ) lattice only (for a dilated point robot, use dfa with --radius)",
                ));
            }
            if given.has("jobs") {
                return Err(inert("--jobs", "the lattice replay runs sequentially"));
            }
        }
        if let Some(other) = &self.tables {
            if self.json {
                return Err(inert(
                    "--tables",
                    "the tables are printed with the text output, not with --json",
                ));
            }
            let name: Algorithm = other
                .parse()
                .map_err(|e| CliError::new(format!("--tables: {e}")))?;
            if !algos.contains(&name) {
                return Err(CliError::new(format!(
                    "--tables {other}: not among --algo {} (the tables compare the first algorithm of --algo with another one of them)",
                    self.algo
                )));
            }
        }
        Ok(())
    }
}

pub fn run(args: ReplayArgs, limits: &Limits) -> CliResult {
    if !(0.0..=1.0).contains(&args.vanish) {
        return Err(CliError::new(format!(
            "--vanish must be in 0..1, got {}",
            args.vanish
        )));
    }
    if !(0.0..=1.0).contains(&args.min_progress) {
        return Err(CliError::new(format!(
            "--min-progress must be in 0..1, got {}",
            args.min_progress
        )));
    }
    if !(0.0..=4096.0).contains(&args.radius) {
        return Err(CliError::new(format!(
            "--radius must be a number from 0 to 4096 cells, got {}",
            args.radius
        )));
    }
    let opts = LoadOptions {
        map: args.map.as_deref(),
        map_dir: args.map_dir.as_deref(),
    };
    let loaded =
        load_in(&args.scen, &opts, limits, &mut MapCache::new()).map_err(|e| CliError::new(e.0))?;
    let ScenarioFile::V1 {
        queries,
        maps,
        map_of,
    } = loaded
    else {
        return Err(CliError::new(format!(
            "{}: replay needs a version-1 scenario file",
            quote::path(&args.scen)
        )));
    };
    if queries.is_empty() {
        return Err(CliError::new(format!(
            "{}: no queries",
            quote::path(&args.scen)
        )));
    }
    // The missions are the queries on the first query's map (file, not base name).
    let first_map = map_of[0];
    let grid = &*maps[first_map];
    let mut pool: Vec<_> = queries
        .iter()
        .zip(&map_of)
        .filter(|&(_, &m)| m == first_map)
        .map(|(q, _)| q)
        .collect();
    pool.sort_by(|a, b| a.optimal.total_cmp(&b.optimal));
    let longer = &pool[pool.len() / 2..];
    let n = (args.queries as usize).min(longer.len());
    let picked: Vec<Query> = (0..n)
        .map(|i| longer[i * longer.len() / n])
        .map(|q| Query {
            start: q.start,
            goal: q.goal,
        })
        .collect();
    let algos = replay::parse_algos(&args.algo).map_err(|e| CliError::new(e.to_string()))?;
    let config = ReplayConfig {
        queries: None,
        step: args.step,
        sensor: args.sensor,
        seed: args.seed,
        algos: algos.clone(),
        blobs_per_tick: args.blobs,
        blob_radius: args.blob_radius,
        vanish: args.vanish,
        max_ticks: args.max_ticks,
        connectivity: Connectivity::Eight,
        relay: match args.relay {
            RelayChoice::MinF => RelayRule::MinF,
            RelayChoice::LastBefore => RelayRule::LastBefore(3),
            RelayChoice::Robot => RelayRule::Robot,
        },
        splice: match args.splice {
            SpliceChoice::Goal => SpliceTarget::Goal,
            SpliceChoice::Rejoin => SpliceTarget::Rejoin,
            SpliceChoice::RejoinCheapest => SpliceTarget::RejoinCheapest,
        },
        keep_goal_reachable: true,
        min_progress: args.min_progress,
        level: LevelParams::unit(args.radius),
        time_limit: args.time_limit,
        schedule: args.eps_schedule.clone(),
        fresh_fallback: args.fresh_fallback,
        jobs: args
            .jobs
            .map(|j| j as usize)
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
    };
    if let Some(fp) = &args.footprint {
        let out = super::replay_lattice::Output {
            json: args.json,
            tables: args.tables.as_deref(),
            scen: &args.scen,
        };
        let res = args.resolution.unwrap_or(1.0);
        return super::replay_lattice::run(fp, res, grid, &picked, &config, &out);
    }
    let report = replay::run(grid, &picked, &config).map_err(|e| CliError::new(e.to_string()))?;
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        outln!(
            "replay: {} queries of {}, step {}, sensor {}, seed {}",
            picked.len(),
            quote::path(&args.scen),
            args.step,
            args.sensor,
            args.seed
        )?;
        outln!("{report}")?;
        if let Some(other) = &args.tables {
            let base = algos[0].as_str();
            match report.paper_tables(base, other) {
                Some(t) => outln!("{t}")?,
                None => {
                    return Err(CliError::new(format!("--tables {other}: not among --algo")));
                }
            }
        }
    }
    Ok(if report.invalid_paths.values().all(|&n| n == 0) {
        0
    } else {
        1
    })
}
