//! Does the curvature pass pay? Plans the bench's long ost100d and arena2 queries on the
//! lattice (cost-to-go heuristic), smooths them with [`PathSmoother`] (body-checked shortcuts,
//! the inscribed radius as minimum clearance), then rounds the corners with
//! [`PathSmoother::round_corners`] (body-checked arcs of radius up to `R_MAX` m). It prints,
//! per path, the length, the turns in place left, the largest heading change per metre of
//! driving (the tightest arc's 1/r; a turn in place is infinite) and the clearance.
//!
//! ```text
//! ADFA_BENCH_DATA=/work/shared/benchmarks/movingai \
//!     cargo run --release -p adfa-footprint --example round_corners
//! ```
//!
//! Measured (2026-12-22): every corner of the five smoothed paths takes a free arc (39/39,
//! 36/36, 38/38 on ost100d, 7/7 and 17/17 on arena2), so no turn in place is left; the paths
//! get 0.1–0.7 % shorter (ost100d −0.12 to −0.15 m of ~109 m, arena2 −0.02 and −0.06 m of
//! ~8.6 m); the tightest arc has radius 0.12–0.25 m (4–8 rad/m), the median 1 m (the
//! largest tried) on ost100d but 0.12–0.25 m in arena2's tighter corridors; the clearance
//! stays the smoothed path's.

use adfa_footprint::{
    CellGoal, Footprint, HEADINGS, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace,
    NoLayer, PathPiece, PathSmoother, PoseChecker, heading_angle,
};
use adfa_grid_maps::{Cell, Dilation, GridMap, GridSpace, Octile};
use adfa_search_core::{Engine, SearchParams, Target};

type XyQuery = ((u32, u32), (u32, u32));

/// Largest arc radius tried, metres.
const R_MAX: f64 = 1.0;

fn load_scen(name: &str) -> Option<(GridMap, Vec<XyQuery>)> {
    let dir = std::env::var("ADFA_BENCH_DATA")
        .unwrap_or_else(|_| "../shared/benchmarks/movingai".to_string());
    let dir = std::path::Path::new(&dir);
    let grid = adfa_grid_maps::movingai::read_map(&dir.join(format!("{name}.map"))).ok()?;
    let text = std::fs::read_to_string(dir.join(format!("{name}.map.scen"))).ok()?;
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
    Some((grid, qs))
}

/// The bench's selection (`scen_case` in `benches/footprint.rs`).
fn queries(
    grid: &GridMap,
    pc: &PoseChecker,
    fp: &Footprint,
    all: &[XyQuery],
    extra: &[XyQuery],
) -> Vec<(Cell, Cell)> {
    let dil = Dilation::new(grid, fp.inscribed_cells())
        .unwrap()
        .dilated_map(grid);
    let point = GridSpace::eight(&dil);
    let ok = |c: Cell| dil.is_free(c) && grid.is_free(c) && (0..8).any(|d| pc.pose_free(c, 2 * d));
    let mut out = Vec::new();
    for &((sx, sy), (gx, gy)) in extra.iter().chain(all.iter().rev()) {
        if out.len() >= 3 + extra.len() {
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

fn main() {
    let cases: [(&str, Footprint, &[XyQuery]); 2] = [
        ("ost100d", Footprint::new(0.4, 0.2, 0.1).unwrap(), &[]),
        (
            "arena2",
            Footprint::new(0.7, 0.3, 0.05).unwrap(),
            &[((259, 43), (268, 198))],
        ),
    ];
    for (name, fp, extra) in cases {
        let Some((grid, all)) = load_scen(name) else {
            eprintln!("skipping {name} (set ADFA_BENCH_DATA)");
            continue;
        };
        let res = fp.resolution();
        let pc = PoseChecker::new(&grid, &fp).unwrap();
        let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
        let ctg = LatticeCostToGo::<f64>::new(&grid);
        for (s, g) in queries(&grid, &pc, &fp, &all, extra) {
            let Some(start) = start_pose(&grid, &pc, s, g) else {
                continue;
            };
            let h = ctg.heuristic(&lattice, NoLayer, g, s);
            let r = Engine::new()
                .search(&lattice, start, &CellGoal(g), &h, &SearchParams::astar())
                .unwrap();
            let Some(path) = r.path else {
                println!("{name} {:?}->{:?}: no lattice path", grid.xy(s), grid.xy(g));
                continue;
            };
            let cells: Vec<Cell> = path.nodes.iter().map(|p| p.cell).collect();
            let clearance = fp.inscribed_cells();
            let smoother = PathSmoother::new(&grid, &pc).with_min_clearance(clearance);
            let sm = match smoother.smooth(&cells) {
                Ok(sm) => sm,
                Err(e) => {
                    println!("{name}: smoothing refused: {e}");
                    continue;
                }
            };
            let rd = smoother.round_corners(&sm, R_MAX / res);
            let mut radii: Vec<f64> = rd
                .pieces
                .iter()
                .filter_map(|p| match p {
                    PathPiece::Arc { radius, .. } => Some(radius * res),
                    _ => None,
                })
                .collect();
            radii.sort_by(f64::total_cmp);
            let median = radii.get(radii.len() / 2).copied().unwrap_or(0.0);
            let at_max = radii.iter().filter(|&&r| r >= R_MAX - 1e-9).count();
            println!(
                "{name} {:?}->{:?}: smoothed {:.2} m, {} turns in place, clearance {:.2} m | \
                 rounded {:.2} m ({:+.3} m), {}/{} corners rounded, {} turns in place left, \
                 max heading change {:.2} rad/m (min radius {:.2} m, median {:.2} m, {} at \
                 {R_MAX} m), clearance {:.2} m",
                grid.xy(s),
                grid.xy(g),
                sm.length * res,
                sm.turns,
                sm.min_clearance * res,
                rd.length * res,
                (rd.length - sm.length) * res,
                rd.arcs,
                sm.turns,
                rd.turns_in_place,
                rd.max_curvature / res,
                radii.first().copied().unwrap_or(0.0),
                median,
                at_max,
                rd.min_clearance * res,
            );
        }
    }
}
