//! What the footprint examples and `benches/footprint.rs` share: the Moving AI map and
//! scenario loader, the bench's query selection (the longest scenario queries whose ends suit
//! every model) and the CLI's start heading. Included with `#[path]`, so it is not an example
//! of its own.

use adfa_footprint::{Footprint, HEADINGS, LatticePose, PoseChecker, heading_angle};
use adfa_grid_maps::{Cell, Dilation, GridMap, GridSpace, Octile};
use adfa_search_core::{Engine, SearchParams, Target};

/// A query as ((start x, y), (goal x, y)).
pub type XyQuery = ((u32, u32), (u32, u32));

/// The two bench cases: the map's name, the body, and queries tried before the scenario's.
/// ost100d with a 0.4 × 0.2 m body at 0.1 m; arena2 with 0.7 × 0.3 m at 0.05 m, starting with
/// the query the exact model once refused.
pub fn bench_cases() -> [(&'static str, Footprint, &'static [XyQuery]); 2] {
    [
        ("ost100d", Footprint::new(0.4, 0.2, 0.1).unwrap(), &[]),
        (
            "arena2",
            Footprint::new(0.7, 0.3, 0.05).unwrap(),
            &[((259, 43), (268, 198))],
        ),
    ]
}

/// The map `name.map` and the queries of `name.map.scen` from `ADFA_BENCH_DATA` (default
/// `../shared/benchmarks/movingai`); `None`, with a note on stderr, when either is missing.
pub fn load_scen(name: &str) -> Option<(GridMap, Vec<XyQuery>)> {
    let dir = std::env::var("ADFA_BENCH_DATA")
        .unwrap_or_else(|_| "../shared/benchmarks/movingai".to_string());
    let dir = std::path::Path::new(&dir);
    let grid = match adfa_grid_maps::movingai::read_map(&dir.join(format!("{name}.map"))) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("skipping {name}: {e} (set ADFA_BENCH_DATA)");
            return None;
        }
    };
    let text = match std::fs::read_to_string(dir.join(format!("{name}.map.scen"))) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("skipping {name}: its scenario: {e} (set ADFA_BENCH_DATA)");
            return None;
        }
    };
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

/// The bench's selection: `extra`, then the scenario's queries from the last (longest) on,
/// keeping those whose ends are free for the point robot on the dilated map and for some
/// heading of the body, and that point A* on the dilated map connects; `n` beyond `extra`.
pub fn long_queries(
    grid: &GridMap,
    pc: &PoseChecker,
    fp: &Footprint,
    all: &[XyQuery],
    extra: &[XyQuery],
    n: usize,
) -> Vec<(Cell, Cell)> {
    let dil = Dilation::new(grid, fp.inscribed_cells())
        .unwrap()
        .dilated_map(grid);
    let point = GridSpace::eight(&dil);
    let ok = |c: Cell| dil.is_free(c) && grid.is_free(c) && (0..8).any(|d| pc.pose_free(c, 2 * d));
    let mut out = Vec::new();
    for &((sx, sy), (gx, gy)) in extra.iter().chain(all.iter().rev()) {
        if out.len() >= n + extra.len() {
            break;
        }
        let (Some(s), Some(g)) = (grid.cell(sx, sy), grid.cell(gx, gy)) else {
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

/// The CLI's start heading: the free heading at `s` pointing most directly at `g`.
pub fn start_pose(grid: &GridMap, pc: &PoseChecker, s: Cell, g: Cell) -> Option<LatticePose> {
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
