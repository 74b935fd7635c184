//! Would a curvature pass pay? Plans the bench's long ost100d and arena2 queries on the lattice
//! (cost-to-go heuristic), smooths them with [`PathSmoother`] (body-checked shortcuts, the
//! inscribed radius as minimum clearance), then rounds each corner of the smoothed polyline
//! with the largest circular arc (tangent to both segments, radius at most `R_MAX` m, halving
//! down to one cell) whose motion stays free: body poses sampled along the arc at most 0.05
//! cells and 0.01 rad apart, each tested exactly ([`CollisionChecker::collides`]), and the
//! reference point keeping the clearance. It prints, per path, the length, the turns in place
//! left, and the largest heading change per metre of driving (the arcs' 1/r; turns in place
//! are infinite).
//!
//! ```text
//! ADFA_BENCH_DATA=/work/shared/benchmarks/movingai \
//!     cargo run --release -p adfa-footprint --example round_corners
//! ```
//! (Sampled, so a measurement, not a checked planner: the sweep between samples is not
//! covered as [`PathSmoother`]'s checks are.)
//!
//! Measured (2026-12-22): every corner of the five smoothed paths takes a free arc (39/39,
//! 36/36, 38/38 on ost100d, 7/7 and 17/17 on arena2), so no turn in place is left; the paths
//! get 0.1–0.7 % shorter (ost100d −0.12 to −0.16 m of ~109 m, arena2 −0.02 and −0.06 m of
//! ~8.6 m); the tightest arc has radius 0.12–0.25 m (4–8 rad/m), the median 1 m on
//! ost100d but 0.12–0.25 m on arena2's tighter corridors.

use adfa_footprint::{
    CellGoal, CollisionChecker, Footprint, HEADINGS, LatticeCostToGo, LatticeCosts, LatticePose,
    LatticeSpace, NoLayer, PathSmoother, PoseChecker, SmoothPose, heading_angle,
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

fn angle_diff(a: f64, b: f64) -> f64 {
    let mut d = (b - a).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d -= std::f64::consts::TAU;
    }
    d
}

/// The rounded path's figures.
#[derive(Debug, Default)]
struct Rounded {
    length: f64,
    corners: usize,
    rounded: usize,
    /// Largest heading change per cell driven (1/r of the tightest arc).
    max_curvature: f64,
    min_radius: f64,
    /// Radii of the rounded corners (cells).
    radii: Vec<f64>,
}

/// Rounds the corners of `poses` (a smoothed polyline, cells).
#[allow(clippy::needless_range_loop)] // corner `k` reads its two segments and `pts[k]`
fn round(
    grid: &GridMap,
    pc: &PoseChecker,
    geo: &CollisionChecker,
    poses: &[SmoothPose],
    r_max: f64,
    clearance: f64,
) -> Rounded {
    let pts: Vec<(f64, f64)> = poses.iter().map(|p| (p.x, p.y)).collect();
    let seg = |k: usize| {
        let (p, q) = (pts[k], pts[k + 1]);
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let len = dx.hypot(dy);
        (len, dy.atan2(dx))
    };
    let free = |x: f64, y: f64, th: f64| {
        let Some(c) = grid.cell(x.round() as i64, y.round() as i64) else {
            return false;
        };
        !geo.collides(x, y, th) && f64::from(pc.field().distance(c)) >= clearance
    };
    let mut out = Rounded {
        min_radius: f64::INFINITY,
        ..Rounded::default()
    };
    let mut length: f64 = (0..pts.len().saturating_sub(1)).map(|k| seg(k).0).sum();
    for k in 1..pts.len().saturating_sub(1) {
        let ((l_in, a), (l_out, b)) = (seg(k - 1), seg(k));
        let phi = angle_diff(a, b);
        if phi.abs() < 1e-9 {
            continue;
        }
        out.corners += 1;
        if phi.abs() > 170f64.to_radians() {
            continue; // a U-turn: stays a turn in place
        }
        let sigma = phi.signum();
        let half = (phi.abs() / 2.0).tan();
        let mut r = r_max;
        while r >= 1.0 {
            let t = r * half;
            if t <= 0.5 * l_in && t <= 0.5 * l_out {
                let p = pts[k];
                let start = (p.0 - a.cos() * t, p.1 - a.sin() * t);
                let c = (
                    start.0 + sigma * r * (-a.sin()),
                    start.1 + sigma * r * a.cos(),
                );
                let n = ((r * phi.abs() / 0.05).max(phi.abs() / 0.01)).ceil() as usize;
                let ok = (0..=n).all(|j| {
                    let th = a + phi * j as f64 / n as f64;
                    let (x, y) = (c.0 + sigma * r * th.sin(), c.1 - sigma * r * th.cos());
                    free(x, y, th)
                });
                if ok {
                    // The two tangent pieces (2t) become the arc (r·|φ|).
                    length += r * phi.abs() - 2.0 * t;
                    out.rounded += 1;
                    out.max_curvature = out.max_curvature.max(1.0 / r);
                    out.min_radius = out.min_radius.min(r);
                    out.radii.push(r);
                    break;
                }
            }
            r /= 2.0;
        }
    }
    out.length = length;
    out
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
        let geo = CollisionChecker::new(&grid, &fp).unwrap();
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
            let sm = match PathSmoother::new(&grid, &pc)
                .with_min_clearance(clearance)
                .smooth(&cells)
            {
                Ok(sm) => sm,
                Err(e) => {
                    println!("{name}: smoothing refused: {e}");
                    continue;
                }
            };
            // The tightest radius the arcs could use and keep clearance: any; the clearance
            // rule is the smoother's (inscribed radius) where the polyline already keeps it.
            let keep = clearance.min(sm.min_clearance);
            let mut rd = round(&grid, &pc, &geo, &sm.poses, R_MAX / res, keep);
            rd.radii.sort_by(f64::total_cmp);
            let median = rd.radii.get(rd.radii.len() / 2).map_or(0.0, |r| r * res);
            let at_max = rd
                .radii
                .iter()
                .filter(|&&r| r * res >= R_MAX - 1e-9)
                .count();
            println!(
                "{name} {:?}->{:?}: smoothed {:.2} m, {} turns in place | rounded {:.2} m ({:+.3} m), \
                 {}/{} corners rounded, {} turns in place left, max heading change {:.2} rad/m \
                 (min radius {:.2} m, median {:.2} m, {} at {R_MAX} m)",
                grid.xy(s),
                grid.xy(g),
                sm.length * res,
                sm.turns,
                rd.length * res,
                (rd.length - sm.length) * res,
                rd.rounded,
                rd.corners,
                rd.corners - rd.rounded,
                rd.max_curvature / res,
                rd.min_radius * res,
                median,
                at_max,
            );
        }
    }
}
