//! One pass over the bench's long ost100d queries (`benches/footprint.rs`, `scen_ost100d`)
//! with one planner, for instruction counts under callgrind (noise-free, unlike wall-clock
//! time on a shared machine):
//!
//! ```text
//! cargo build --release -p adfa-footprint --example lattice_query
//! ADFA_BENCH_DATA=/work/shared/benchmarks/movingai ONCE=1 valgrind --tool=callgrind \
//!     --toggle-collect='lattice_query::measured*' target/release/examples/lattice_query ctg
//! ```
//! The mode is `point` (A* on the dilated map), `euclid`, `ctg` (the cost-to-go) or
//! `heading` (its heading-aware variant); `--toggle-collect` counts the queries only
//! (not loading the map or building the checker). `arena2` as a second argument runs
//! arena2's queries instead. Without `ONCE` it runs five passes and prints the best wall time.

mod common;
use adfa_footprint::{
    CellGoal, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace, NoLayer, PoseChecker,
};
use adfa_grid_maps::{Cell, Dilation, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Engine, SearchParams, Target};
use common::{bench_cases, load_scen, long_queries, start_pose};

/// The measured part (what `--toggle-collect='lattice_query::measured*'` counts).
#[inline(never)]
fn measured(
    mode: &str,
    lattice: &LatticeSpace<'_, f64>,
    point: &GridSpace<'_, f64>,
    ctg: &mut LatticeCostToGo<f64>,
    qs: &[(LatticePose, Cell)],
) -> Vec<(Option<f64>, u64)> {
    run(mode, lattice, point, ctg, qs)
}

/// Every query once with `mode`; (cost, expansions) per query.
#[inline(never)]
fn run(
    mode: &str,
    lattice: &LatticeSpace<'_, f64>,
    point: &GridSpace<'_, f64>,
    ctg: &mut LatticeCostToGo<f64>,
    qs: &[(LatticePose, Cell)],
) -> Vec<(Option<f64>, u64)> {
    let mut le: Engine<LatticePose, f64> = Engine::new();
    let mut pe: Engine<Cell, f64> = Engine::new();
    let (mut lpath, mut cpath) = (Vec::new(), Vec::new());
    let mut out = Vec::new();
    for &(s, g) in qs {
        let (cost, expanded) = match mode {
            "point" => pe
                .search_into(
                    point,
                    s.cell,
                    &Target(g),
                    &Octile::new(point, g),
                    &SearchParams::astar(),
                    &mut cpath,
                    &mut (),
                )
                .map(|o| (o.cost, o.stats.expanded))
                .unwrap(),
            "euclid" => le
                .search_into(
                    lattice,
                    s,
                    &CellGoal(g),
                    &lattice.euclidean(g),
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .map(|o| (o.cost, o.stats.expanded))
                .unwrap(),
            "ctg" | "heading" => {
                ctg.reset();
                let h = ctg.heuristic(lattice, NoLayer, g, s.cell);
                let h = if mode == "heading" {
                    h.heading_aware()
                } else {
                    h
                };
                le.search_into(
                    lattice,
                    s,
                    &CellGoal(g),
                    &h,
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .map(|o| (o.cost, o.stats.expanded))
                .unwrap()
            }
            m => panic!("unknown mode {m} (point, euclid, ctg, heading)"),
        };
        out.push((cost, expanded));
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("ctg", String::as_str);
    let [ost100d, arena2] = bench_cases();
    let (name, fp, extra) = match args.get(2).map(String::as_str) {
        Some("arena2") => arena2,
        _ => ost100d,
    };
    let Some((grid, all)) = load_scen(name) else {
        std::process::exit(2);
    };
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let dil = Dilation::new(&grid, fp.inscribed_cells())
        .unwrap()
        .dilated_map(&grid);
    let point = GridSpace::new(&dil, Default::default(), MoveCosts::<f64>::unit());
    let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
    let qs: Vec<(LatticePose, Cell)> = long_queries(&grid, &pc, &fp, &all, extra, 3)
        .into_iter()
        .filter_map(|(s, g)| Some((start_pose(&grid, &pc, s, g)?, g)))
        .collect();
    let mut ctg = LatticeCostToGo::new(&grid);
    // Warm the checker's cache as the bench's repeated iterations do.
    if mode != "point" {
        run("euclid", &lattice, &point, &mut ctg, &qs);
    }
    let back0 = ctg.expansions();
    // Wall time of the best of 5 passes (the cache stays warm; noisy on a shared machine).
    let mut best = f64::INFINITY;
    let mut r = Vec::new();
    for _ in 0..if std::env::var_os("ONCE").is_some() {
        1
    } else {
        5
    } {
        let t = std::time::Instant::now();
        r = measured(mode, &lattice, &point, &mut ctg, &qs);
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
    }
    for ((s, g), (cost, n)) in qs.iter().zip(&r) {
        println!(
            "{name} {mode} {:?}->{:?}: cost {cost:?}, {n} expanded",
            grid.xy(s.cell),
            grid.xy(*g)
        );
    }
    println!(
        "backward expansions: {} (all passes), best pass {best:.1} ms",
        ctg.expansions() - back0
    );
}
