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

mod common;
use adfa_footprint::{
    CellGoal, LatticeCostToGo, LatticeCosts, LatticeSpace, NoLayer, PathPiece, PathSmoother,
    PoseChecker,
};
use adfa_grid_maps::Cell;
use adfa_search_core::{Engine, SearchParams};
use common::{bench_cases, load_scen, long_queries, start_pose};

/// Largest arc radius tried, metres.
const R_MAX: f64 = 1.0;

fn main() {
    for (name, fp, extra) in bench_cases() {
        let Some((grid, all)) = load_scen(name) else {
            continue;
        };
        let res = fp.resolution();
        let pc = PoseChecker::new(&grid, &fp).unwrap();
        let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
        let ctg = LatticeCostToGo::<f64>::new(&grid);
        for (s, g) in long_queries(&grid, &pc, &fp, &all, extra, 3) {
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
