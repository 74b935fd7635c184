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

use adfa_footprint::{
    CellGoal, Footprint, HEADINGS, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace,
    NoLayer, PoseChecker, heading_angle,
};
use adfa_grid_maps::{Cell, Dilation, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Engine, Observer, SearchParams, Target};

type XyQuery = ((u32, u32), (u32, u32));

fn load_scen(name: &str) -> (GridMap, Vec<XyQuery>) {
    let dir = std::env::var("ADFA_BENCH_DATA")
        .unwrap_or_else(|_| "../shared/benchmarks/movingai".to_string());
    let dir = std::path::Path::new(&dir);
    let grid = adfa_grid_maps::movingai::read_map(&dir.join(format!("{name}.map")))
        .expect("map (set ADFA_BENCH_DATA)");
    let text = std::fs::read_to_string(dir.join(format!("{name}.map.scen"))).expect("scenario");
    let qs = text
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            if f.len() < 9 {
                return None;
            }
            let n = |i: usize| f[i].parse::<u32>().ok();
            Some(((n(4)?, n(5)?), (n(6)?, n(7)?)))
        })
        .collect();
    (grid, qs)
}

/// The bench's selection: the `n` longest scenario queries whose ends suit every model.
fn queries(
    grid: &GridMap,
    pc: &PoseChecker,
    dil: &GridMap,
    all: &[XyQuery],
    extra: &[XyQuery],
    n: usize,
) -> Vec<(Cell, Cell)> {
    let point = GridSpace::eight(dil);
    let ok = |c: Cell| dil.is_free(c) && grid.is_free(c) && (0..8).any(|d| pc.pose_free(c, 2 * d));
    let mut out = Vec::new();
    for &((sx, sy), (gx, gy)) in extra.iter().chain(all.iter().rev()) {
        if out.len() >= n + extra.len() {
            break;
        }
        let (Some(s), Some(g)) = (
            grid.cell(sx.into(), sy.into()),
            grid.cell(gx.into(), gy.into()),
        ) else {
            continue;
        };
        if ok(s)
            && ok(g)
            && Engine::<Cell, f64>::new()
                .search(
                    &point,
                    s,
                    &Target(g),
                    &Octile::new(&point, g),
                    &SearchParams::astar(),
                )
                .is_ok_and(|r| r.path.is_some())
        {
            out.push((s, g));
        }
    }
    out
}

fn start_pose(grid: &GridMap, pc: &PoseChecker, s: Cell, g: Cell) -> Option<LatticePose> {
    let ((sx, sy), (gx, gy)) = (grid.xy(s), grid.xy(g));
    let want = (f64::from(gy) - f64::from(sy)).atan2(f64::from(gx) - f64::from(sx));
    let gap = |a: f64| {
        let d = (a - want).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d)
    };
    (0..HEADINGS)
        .filter(|&h| pc.pose_free(s, h))
        .min_by(|&a, &b| gap(heading_angle(a)).total_cmp(&gap(heading_angle(b))))
        .map(|h| LatticePose {
            cell: s,
            heading: h as u8,
        })
}

#[derive(Default)]
struct Count(u64);
impl<N, C> Observer<N, C> for Count {
    fn on_expand(&mut self, _n: N, _g: C) {
        self.0 += 1;
    }
}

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
        let mut n = Count::default();
        let cost = match mode {
            "point" => {
                pe.search_into(
                    point,
                    s.cell,
                    &Target(g),
                    &Octile::new(point, g),
                    &SearchParams::astar(),
                    &mut cpath,
                    &mut n,
                )
                .unwrap()
                .cost
            }
            "euclid" => {
                le.search_into(
                    lattice,
                    s,
                    &CellGoal(g),
                    &lattice.euclidean(g),
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut n,
                )
                .unwrap()
                .cost
            }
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
                    &mut n,
                )
                .unwrap()
                .cost
            }
            m => panic!("unknown mode {m} (point, euclid, ctg, heading)"),
        };
        out.push((cost, n.0));
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("ctg", String::as_str);
    let (name, fp, extra): (&str, Footprint, &[XyQuery]) = match args.get(2).map(String::as_str) {
        Some("arena2") => (
            "arena2",
            Footprint::new(0.7, 0.3, 0.05).unwrap(),
            &[((259, 43), (268, 198))],
        ),
        _ => ("ost100d", Footprint::new(0.4, 0.2, 0.1).unwrap(), &[]),
    };
    let (grid, all) = load_scen(name);
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let dil = Dilation::new(&grid, fp.inscribed_cells())
        .unwrap()
        .dilated_map(&grid);
    let point = GridSpace::new(&dil, Default::default(), MoveCosts::<f64>::unit());
    let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
    let qs: Vec<(LatticePose, Cell)> = queries(&grid, &pc, &dil, &all, extra, 3)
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
