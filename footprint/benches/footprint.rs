//! Footprint benchmarks on a synthetic 1024² map of rooms, doors and pillars, with a
//! 0.6 × 0.3 m body on 5 cm cells (12 × 6 cells; inscribed radius 3, circumscribed 6.7):
//! building the layers; footprint-aware A* against point A* on the same dilated map; and
//! (printed once) the share of expanded cells that needed exact collision tests.

#[path = "../examples/common/mod.rs"]
mod common;
use adfa_footprint::{
    CellGoal, ExactTest, Footprint, FootprintGrid, LatticeCostToGo, LatticeCosts, LatticePose,
    LatticeSpace, NoLayer, PathSmoother, PoseChecker,
};
use adfa_grid_maps::{
    Boundary, Cell, Dilation, DistanceField, GridMap, GridSpace, Inflation, InflationParams,
    MoveCosts, ObstacleLevel, Octile,
};
use adfa_search_core::{Engine, Observer, SearchParams, Target};
use common::{XyQuery, bench_cases, load_scen, long_queries, start_pose};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Instant;

struct Rng(u64);
impl Rng {
    fn below(&mut self, n: u32) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % u64::from(n)) as u32
    }
}

/// 8 × 8 rooms of 128 cells, walls 6 thick with a 28-cell door in every wall, and a few
/// rectangular pillars per room.
fn rooms_map() -> GridMap {
    let n = 1024u32;
    let mut g = GridMap::new(n, n).unwrap();
    let mut rng = Rng(0x5eed);
    let block = |g: &mut GridMap, x0: u32, y0: u32, x1: u32, y1: u32| {
        for y in y0..y1.min(n) {
            for x in x0..x1.min(n) {
                g.set_free(x, y, false).unwrap();
            }
        }
    };
    for k in 1..8 {
        let w = k * 128;
        block(&mut g, w - 3, 0, w + 3, n);
        block(&mut g, 0, w - 3, n, w + 3);
    }
    for r in 0..8 {
        for k in 1..8 {
            // Doors through the vertical wall k (between rooms k-1 and k) in row r, and
            // through the horizontal wall k in column r.
            let w = k * 128;
            let d = r * 128 + 20 + rng.below(128 - 68);
            for y in d..d + 28 {
                for x in w - 3..w + 3 {
                    g.set_free(x, y, true).unwrap();
                    g.set_free(y, x, true).unwrap();
                }
            }
        }
    }
    for ry in 0..8 {
        for rx in 0..8 {
            for _ in 0..4 {
                let (px, py) = (rx * 128 + 16 + rng.below(90), ry * 128 + 16 + rng.below(90));
                let (pw, ph) = (4 + rng.below(12), 4 + rng.below(12));
                block(&mut g, px, py, px + pw, py + ph);
            }
        }
    }
    g
}

fn footprint() -> Footprint {
    Footprint::new(0.6, 0.3, 0.05).unwrap()
}

fn queries(g: &GridMap, valid: impl Fn(Cell) -> bool) -> Vec<(Cell, Cell)> {
    let pick = |x: i64, y: i64| {
        (0..40)
            .flat_map(|r| [(x + r, y), (x, y + r), (x - r, y), (x, y - r)])
            .filter_map(|(a, b)| g.offset((0, 0), a, b))
            .find(|&c| valid(c))
            .unwrap()
    };
    vec![
        (pick(40, 40), pick(980, 990)),
        (pick(990, 60), pick(60, 970)),
        (pick(500, 60), pick(520, 960)),
    ]
}

#[derive(Default)]
struct Band<'a> {
    checker: Option<&'a PoseChecker>,
    expanded: u64,
    in_band: u64,
}
impl Observer<Cell, u32> for Band<'_> {
    fn on_expand(&mut self, node: Cell, _g: u32) {
        self.expanded += 1;
        if self.checker.is_some_and(|c| c.in_band(node)) {
            self.in_band += 1;
        }
    }
}

fn report_shares(grid: &GridMap) {
    let fp = footprint();
    let pc = PoseChecker::new(grid, &fp).unwrap();
    let level = ObstacleLevel::<u32>::paper(grid, fp.inscribed_cells()).unwrap();
    let dilated = level.dilated_map(grid);
    let space = FootprintGrid::new(grid, &pc, MoveCosts::paper()).unwrap();
    let point = GridSpace::new(&dilated, Default::default(), MoveCosts::paper());
    let mut engine = Engine::new();
    let mut path = Vec::new();
    for (s, g) in queries(grid, |c| space.is_valid_node(c) && point.is_valid_node(c)) {
        pc.clear_cache();
        pc.reset_stats();
        let mut band = Band {
            checker: Some(&pc),
            ..Band::default()
        };
        let t = Instant::now();
        let o = engine
            .search_into(
                &space,
                s,
                &Target(g),
                &space.octile(g),
                &SearchParams::astar(),
                &mut path,
                &mut band,
            )
            .unwrap();
        let ft = t.elapsed();
        let mut pband = Band::default();
        let t = Instant::now();
        let po = engine
            .search_into(
                &point,
                s,
                &Target(g),
                &Octile::new(&point, g),
                &SearchParams::astar(),
                &mut path,
                &mut pband,
            )
            .unwrap();
        let pt = t.elapsed();
        eprintln!(
            "query {:?} -> {:?}: footprint A* cost {:?}, {} expanded, {:.1}% of them needed exact tests \
             ({} exact tests), {:.2} ms cold | point A* on dilated map cost {:?}, {} expanded, {:.2} ms",
            grid.xy(s),
            grid.xy(g),
            o.cost,
            band.expanded,
            100.0 * band.in_band as f64 / band.expanded.max(1) as f64,
            pc.exact_tests(),
            ft.as_secs_f64() * 1e3,
            po.cost,
            pband.expanded,
            pt.as_secs_f64() * 1e3,
        );
    }
}

use adfa_search_core::SearchSpace;

fn benches(c: &mut Criterion) {
    let grid = rooms_map();
    eprintln!(
        "map: 1024 x 1024, {:.1}% obstacles",
        100.0 * (1.0 - grid.free_count() as f64 / (1024.0 * 1024.0))
    );
    report_shares(&grid);
    let fp = footprint();
    let r = fp.inscribed_cells();

    let mut g = c.benchmark_group("build_layers_1024");
    g.sample_size(10);
    g.bench_function("distance_field", |b| {
        b.iter(|| black_box(DistanceField::new(&grid, Boundary::Obstacle)))
    });
    g.bench_function("paper_level_u32", |b| {
        b.iter(|| black_box(ObstacleLevel::<u32>::paper(&grid, r).unwrap()))
    });
    g.bench_function("inflation_f64", |b| {
        b.iter(|| {
            black_box(Inflation::<f64>::new(&grid, InflationParams::new(r, r + 8.0, 1.5)).unwrap())
        })
    });
    g.bench_function("pose_checker", |b| {
        b.iter(|| black_box(PoseChecker::new(&grid, &fp).unwrap()))
    });
    g.finish();

    let level = ObstacleLevel::<u32>::paper(&grid, r).unwrap();
    let dilated = level.dilated_map(&grid);
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let pc_geo = PoseChecker::new(&grid, &fp)
        .unwrap()
        .with_exact_test(ExactTest::Geometric);
    let point = GridSpace::new(&dilated, Default::default(), MoveCosts::paper());
    let space = FootprintGrid::new(&grid, &pc, MoveCosts::paper()).unwrap();
    let space_geo = FootprintGrid::new(&grid, &pc_geo, MoveCosts::paper()).unwrap();
    let qs = queries(&grid, |c| space.is_valid_node(c) && point.is_valid_node(c));

    let mut g = c.benchmark_group("astar_1024");
    g.sample_size(10);
    let mut engine = Engine::new();
    let mut path = Vec::new();
    g.bench_function("point_on_dilated_map", |b| {
        b.iter(|| {
            for &(s, t) in &qs {
                let o = engine
                    .search_into(
                        &point,
                        s,
                        &Target(t),
                        &Octile::new(&point, t),
                        &SearchParams::astar(),
                        &mut path,
                        &mut (),
                    )
                    .unwrap();
                black_box(o.cost);
            }
        })
    });
    for (name, sp, chk) in [
        ("footprint_cold_stencil", &space, &pc),
        ("footprint_cold_geometric", &space_geo, &pc_geo),
    ] {
        g.bench_function(name, |b| {
            b.iter_batched(
                || chk.clear_cache(),
                |()| {
                    for &(s, t) in &qs {
                        let o = engine
                            .search_into(
                                sp,
                                s,
                                &Target(t),
                                &sp.octile(t),
                                &SearchParams::astar(),
                                &mut path,
                                &mut (),
                            )
                            .unwrap();
                        black_box(o.cost);
                    }
                },
                BatchSize::PerIteration,
            )
        });
    }
    g.bench_function("footprint_warm_cache", |b| {
        b.iter(|| {
            for &(s, t) in &qs {
                let o = engine
                    .search_into(
                        &space,
                        s,
                        &Target(t),
                        &space.octile(t),
                        &SearchParams::astar(),
                        &mut path,
                        &mut (),
                    )
                    .unwrap();
                black_box(o.cost);
            }
        })
    });
    let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::paper(3)).unwrap();
    let mut lengine: Engine<LatticePose, u32> = Engine::new();
    let mut lpath = Vec::new();
    g.bench_function("lattice_16_headings_warm", |b| {
        b.iter(|| {
            for &(s, t) in &qs {
                let start = lattice.poses_at(s).next().unwrap();
                let o = lengine
                    .search_into(
                        &lattice,
                        start,
                        &CellGoal(t),
                        &lattice.euclidean(t),
                        &SearchParams::astar(),
                        &mut lpath,
                        &mut (),
                    )
                    .unwrap();
                black_box(o.cost);
            }
        })
    });
    g.finish();
}

struct ScenCase {
    name: &'static str,
    grid: GridMap,
    fp: Footprint,
    queries: Vec<(Cell, Cell)>,
}

fn scen_case(name: &'static str, fp: Footprint, extra: &[XyQuery], n: usize) -> Option<ScenCase> {
    let (grid, all) = load_scen(name)?;
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let queries = long_queries(&grid, &pc, &fp, &all, extra, n);
    Some(ScenCase {
        name,
        grid,
        fp,
        queries,
    })
}

/// Lattice A* with the Euclidean and the cost-to-go heuristic, point A* on the dilated map and
/// the exact-grid model on the same long ost100d and arena2 queries (unit costs in cells,
/// turn step 0.25, as `adfa plan`), with a printed table of costs, expansions and one-shot
/// times, then criterion timings.
/// One lattice A* query to any pose on `goal`'s cell; its cost.
fn lattice_cost<H: adfa_search_core::Heuristic<LatticePose, f64>>(
    engine: &mut Engine<LatticePose, f64>,
    lattice: &LatticeSpace<'_, f64>,
    start: LatticePose,
    goal: Cell,
    heuristic: &H,
    path: &mut Vec<LatticePose>,
) -> Option<f64> {
    engine
        .search_into(
            lattice,
            start,
            &CellGoal(goal),
            heuristic,
            &SearchParams::astar(),
            path,
            &mut (),
        )
        .unwrap()
        .cost
}

fn scen_benches(c: &mut Criterion) {
    let cases = bench_cases().map(|(name, fp, extra)| scen_case(name, fp, extra, 3));
    for case in cases.into_iter().flatten() {
        let grid = &case.grid;
        let t = Instant::now();
        let pc = PoseChecker::new(grid, &case.fp).unwrap();
        let setup = t.elapsed();
        let t = Instant::now();
        let dil = Dilation::new(grid, case.fp.inscribed_cells())
            .unwrap()
            .dilated_map(grid);
        let dil_t = t.elapsed();
        let point = GridSpace::new(&dil, Default::default(), MoveCosts::<f64>::unit());
        let lattice = LatticeSpace::new(grid, &pc, LatticeCosts::unit(0.25)).unwrap();
        let fgrid = FootprintGrid::new(grid, &pc, MoveCosts::<f64>::unit()).unwrap();
        let mut ctg = LatticeCostToGo::<f64>::new(grid);
        // The CLI's exact model: the 8 grid headings with checked turns, any start heading.
        let exact8 = LatticeSpace::eight_headings(grid, &pc, LatticeCosts::unit(0.25))
            .unwrap()
            .with_unheaded_starts();
        let mut ctg8 = LatticeCostToGo::<f64>::new(grid);
        eprintln!(
            "{}: {}x{}, body {}x{} m at {} m; PoseChecker::new {:.1} ms, dilated map {:.1} ms",
            case.name,
            grid.width(),
            grid.height(),
            case.fp.length(),
            case.fp.width(),
            case.fp.resolution(),
            setup.as_secs_f64() * 1e3,
            dil_t.as_secs_f64() * 1e3,
        );
        let mut pe: Engine<Cell, f64> = Engine::new();
        let mut le: Engine<LatticePose, f64> = Engine::new();
        let (mut cpath, mut lpath) = (Vec::new(), Vec::new());
        let ms = |t: Instant| t.elapsed().as_secs_f64() * 1e3;
        for &(s, g) in &case.queries {
            let Some(start) = start_pose(grid, &pc, s, g) else {
                continue;
            };
            let t = Instant::now();
            let o = pe
                .search_into(
                    &point,
                    s,
                    &Target(g),
                    &Octile::new(&point, g),
                    &SearchParams::astar(),
                    &mut cpath,
                    &mut (),
                )
                .unwrap();
            let (p_cost, p_exp, p_ms) = (o.cost, o.stats.expanded, ms(t));
            let t = Instant::now();
            let o = le
                .search_into(
                    &lattice,
                    start,
                    &CellGoal(g),
                    &lattice.euclidean(g),
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .unwrap();
            let (e_cost, e_exp, e_ms) = (o.cost, o.stats.expanded, ms(t));
            ctg.reset();
            let back0 = ctg.expansions();
            let t = Instant::now();
            let h = ctg.heuristic(&lattice, NoLayer, g, s);
            let o = le
                .search_into(
                    &lattice,
                    start,
                    &CellGoal(g),
                    &h,
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .unwrap();
            let (c_cost, c_exp, c_ms) = (o.cost, o.stats.expanded, ms(t));
            let back = ctg.expansions() - back0;
            // Smoothing the lattice path (footprint-checked shortcuts).
            let cells: Vec<Cell> = lpath.iter().map(|q| q.cell).collect();
            let t = Instant::now();
            let smooth = PathSmoother::new(grid, &pc)
                .with_min_clearance(case.fp.inscribed_cells())
                .smooth(&cells);
            let s_ms = ms(t);
            ctg.reset();
            let t = Instant::now();
            let h = ctg.heuristic(&lattice, NoLayer, g, s).heading_aware();
            let o = le
                .search_into(
                    &lattice,
                    start,
                    &CellGoal(g),
                    &h,
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .unwrap();
            let (k_cost, k_exp, k_ms) = (o.cost, o.stats.expanded, ms(t));
            let t = Instant::now();
            let o = pe
                .search_into(
                    &fgrid,
                    s,
                    &Target(g),
                    &fgrid.octile(g),
                    &SearchParams::astar(),
                    &mut cpath,
                    &mut (),
                )
                .unwrap();
            let (f_cost, f_exp, f_ms) = (o.cost, o.stats.expanded, ms(t));
            ctg8.reset();
            let t = Instant::now();
            let h = ctg8.heuristic(&exact8, NoLayer, g, s);
            let o = le
                .search_into(
                    &exact8,
                    LatticePose::unheaded(s),
                    &CellGoal(g),
                    &h,
                    &SearchParams::astar(),
                    &mut lpath,
                    &mut (),
                )
                .unwrap();
            let (x_cost, x_exp, x_ms) = (o.cost, o.stats.expanded, ms(t));
            let fsmooth = f_cost.map(|_| PathSmoother::new(grid, &pc).smooth(&cpath));
            eprintln!(
                "  {:?} -> {:?}: point/dilated {p_cost:?} {p_exp} exp {p_ms:.1} ms | lattice euclid {e_cost:?} {e_exp} exp {e_ms:.1} ms | \
                 lattice cost-to-go {c_cost:?} {c_exp} exp (+{back} backward) {c_ms:.1} ms | heading-aware {k_cost:?} {k_exp} exp {k_ms:.1} ms | exact grid {f_cost:?} {f_exp} exp {f_ms:.1} ms | exact grid, checked turns {x_cost:?} {x_exp} exp {x_ms:.1} ms",
                grid.xy(s),
                grid.xy(g),
            );
            if let (Some(_), Ok(r)) = (c_cost, &smooth) {
                eprintln!(
                    "    smoothed lattice path: length {:.2} -> {:.2} cells, turns {} -> {}, min clearance {:.2} cells (inscribed {:.2}), {s_ms:.1} ms",
                    r.raw_length,
                    r.length,
                    r.raw_turns,
                    r.turns,
                    r.min_clearance,
                    case.fp.inscribed_cells(),
                );
            } else if let (Some(_), Err(e)) = (c_cost, &smooth) {
                eprintln!("    smoothing refused: {e}");
            }
            match &fsmooth {
                Some(Ok(r)) => eprintln!(
                    "    smoothed exact-grid path: length {:.2} -> {:.2} cells, turns {} -> {}, min clearance {:.2} cells",
                    r.raw_length, r.length, r.raw_turns, r.turns, r.min_clearance
                ),
                Some(Err(e)) => eprintln!("    exact-grid path not executable: {e}"),
                None => {}
            }
        }
        let qs: Vec<(LatticePose, Cell)> = case
            .queries
            .iter()
            .filter_map(|&(s, g)| Some((start_pose(grid, &pc, s, g)?, g)))
            .collect();
        let mut gr = c.benchmark_group(format!("scen_{}", case.name));
        gr.sample_size(10);
        gr.bench_function("point_on_dilated_map", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    let o = pe
                        .search_into(
                            &point,
                            s.cell,
                            &Target(g),
                            &Octile::new(&point, g),
                            &SearchParams::astar(),
                            &mut cpath,
                            &mut (),
                        )
                        .unwrap();
                    black_box(o.cost);
                }
            })
        });
        gr.bench_function("lattice_euclidean", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    black_box(lattice_cost(
                        &mut le,
                        &lattice,
                        s,
                        g,
                        &lattice.euclidean(g),
                        &mut lpath,
                    ));
                }
            })
        });
        gr.bench_function("lattice_cost_to_go", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    // A new goal every query: the backward search is paid in full.
                    ctg.reset();
                    let h = ctg.heuristic(&lattice, NoLayer, g, s.cell);
                    black_box(lattice_cost(&mut le, &lattice, s, g, &h, &mut lpath));
                }
            })
        });
        gr.bench_function("lattice_cost_to_go_heading_aware", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    ctg.reset();
                    let h = ctg.heuristic(&lattice, NoLayer, g, s.cell).heading_aware();
                    black_box(lattice_cost(&mut le, &lattice, s, g, &h, &mut lpath));
                }
            })
        });
        // Replanning to the same goal: the backward search is reused, so this is the forward
        // lattice search alone (`lattice_cost_to_go` minus this is the backward search's
        // share). One kept cost-to-go per query, each warmed by one run of its query.
        let kept: Vec<LatticeCostToGo<f64>> = qs
            .iter()
            .map(|&(s, g)| {
                let k = LatticeCostToGo::<f64>::new(grid);
                let h = k.heuristic(&lattice, NoLayer, g, s.cell);
                lattice_cost(&mut le, &lattice, s, g, &h, &mut lpath);
                k
            })
            .collect();
        gr.bench_function("lattice_cost_to_go_kept_goal", |b| {
            b.iter(|| {
                for (&(s, g), k) in qs.iter().zip(&kept) {
                    let h = k.heuristic(&lattice, NoLayer, g, s.cell);
                    black_box(lattice_cost(&mut le, &lattice, s, g, &h, &mut lpath));
                }
            })
        });
        drop(kept);
        gr.bench_function("exact_grid", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    let o = pe
                        .search_into(
                            &fgrid,
                            s.cell,
                            &Target(g),
                            &fgrid.octile(g),
                            &SearchParams::astar(),
                            &mut cpath,
                            &mut (),
                        )
                        .unwrap();
                    black_box(o.cost);
                }
            })
        });
        gr.bench_function("exact_grid_checked_turns", |b| {
            b.iter(|| {
                for &(s, g) in &qs {
                    ctg8.reset();
                    let h = ctg8.heuristic(&exact8, NoLayer, g, s.cell);
                    black_box(lattice_cost(
                        &mut le,
                        &exact8,
                        LatticePose::unheaded(s.cell),
                        g,
                        &h,
                        &mut lpath,
                    ));
                }
            })
        });
        gr.bench_function("setup_pose_checker", |b| {
            b.iter(|| black_box(PoseChecker::new(grid, &case.fp).unwrap()))
        });
        gr.finish();
    }
}

criterion_group!(footprint_benches, benches, scen_benches);
criterion_main!(footprint_benches);
