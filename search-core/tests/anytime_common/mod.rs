//! Private helpers of the anytime tests and benchmark: a minimal Moving AI loader, random
//! grids and the checks every reported solution must pass. (The real parser lives in
//! adfa-grid-maps; this one exists so these tests do not depend on it.)
#![allow(dead_code)]

use adfa_grid_maps::{Cell, GridMap};
use adfa_search_core::{AnytimeOutcome, Cost, Improvement, SearchSpace, path_cost};
use std::path::{Path, PathBuf};

/// One `.scen` query: start, goal, optimal length.
#[derive(Copy, Clone, Debug)]
pub struct Query {
    pub bucket: u32,
    pub start: (u32, u32),
    pub goal: (u32, u32),
    pub optimal: f64,
}

/// The benchmark directory, or `None` (with a note) when it is absent.
pub fn data_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_BENCH_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/benchmarks/movingai")
        });
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "note: benchmark data not found at {} (set ADFA_BENCH_DATA); skipping",
            dir.display()
        );
        None
    }
}

/// Loads `<dir>/<name>.map` (octile format; `.`, `G`, `S` passable).
pub fn load_map(dir: &Path, name: &str) -> Option<GridMap> {
    let text = std::fs::read_to_string(dir.join(format!("{name}.map"))).ok()?;
    let mut lines = text.lines().map(|l| l.trim_end_matches('\r'));
    let mut height = None;
    let mut width = None;
    for line in lines.by_ref() {
        let mut it = line.split_whitespace();
        match (it.next(), it.next()) {
            (Some("height"), Some(v)) => height = v.parse::<u32>().ok(),
            (Some("width"), Some(v)) => width = v.parse::<u32>().ok(),
            (Some("map"), None) => break,
            _ => {}
        }
    }
    let (w, h) = (width?, height?);
    let mut grid = GridMap::filled(w, h, false).ok()?;
    for (y, row) in lines.take(h as usize).enumerate() {
        for (x, ch) in row.bytes().take(w as usize).enumerate() {
            if matches!(ch, b'.' | b'G' | b'S') {
                grid.set_free(x as u32, y as u32, true).ok()?;
            }
        }
    }
    Some(grid)
}

/// Loads `<dir>/<name>.map.scen` (version 1).
pub fn load_scen(dir: &Path, name: &str) -> Vec<Query> {
    let Ok(text) = std::fs::read_to_string(dir.join(format!("{name}.map.scen"))) else {
        return Vec::new();
    };
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            if f.len() < 9 {
                return None;
            }
            let n = |i: usize| f[i].parse::<u32>().ok();
            Some(Query {
                bucket: f[0].parse().ok()?,
                start: (n(4)?, n(5)?),
                goal: (n(6)?, n(7)?),
                optimal: f[8].parse().ok()?,
            })
        })
        .collect()
}

/// The `count` longest queries of a map (highest buckets), deterministic.
pub fn longest(queries: &[Query], count: usize) -> Vec<Query> {
    let mut q = queries.to_vec();
    q.sort_by(|a, b| b.optimal.total_cmp(&a.optimal));
    q.truncate(count);
    q
}

/// A grid from a row-major free mask.
pub fn grid_from_mask(w: u32, h: u32, free: &[bool]) -> GridMap {
    let mut g = GridMap::filled(w, h, false).unwrap();
    for y in 0..h {
        for x in 0..w {
            if free[(y * w + x) as usize] {
                g.set_free(x, y, true).unwrap();
            }
        }
    }
    g
}

/// Cell of `(x, y)` made free (so starts and goals are always valid).
pub fn free_cell(g: &mut GridMap, (x, y): (u32, u32)) -> Cell {
    g.set_free(x, y, true).unwrap();
    g.cell(x, y).unwrap()
}

/// Relative tolerance for float comparisons of path costs.
pub const TOL: f64 = 1e-9;

/// Checks the improvements against the optimal cost `opt`; returns a description of the
/// first violation.
pub fn check_improvements<C: Cost>(
    imps: &[Improvement<C>],
    opt: f64,
    tol: f64,
) -> Result<(), String> {
    let slack = |x: f64| x * (1.0 + tol) + tol;
    let mut prev: Option<&Improvement<C>> = None;
    for i in imps {
        let c = i.cost.to_f64();
        if c > slack(i.eps * opt) {
            return Err(format!("cost {c} > eps {} x optimal {opt}", i.eps));
        }
        if slack(i.bound * opt) < c {
            return Err(format!("bound {} below true ratio {}", i.bound, c / opt));
        }
        if !(i.bound >= 1.0 && i.bound <= i.eps) {
            return Err(format!("bound {} outside [1, eps {}]", i.bound, i.eps));
        }
        if let Some(p) = prev {
            if c > p.cost.to_f64() || i.bound > p.bound || i.eps > p.eps {
                return Err(format!("not monotone: {p:?} then {i:?}"));
            }
            if !(c < p.cost.to_f64() || i.bound < p.bound) {
                return Err(format!("not an improvement: {p:?} then {i:?}"));
            }
            if i.seconds < p.seconds || i.expansions < p.expansions {
                return Err(format!("clock or counter went back: {p:?} then {i:?}"));
            }
        }
        prev = Some(i);
    }
    Ok(())
}

/// Checks a found outcome's path: connected, from `start` to `goal`, costing what it says,
/// within its bound of `opt`.
pub fn check_path<S: SearchSpace>(
    space: &S,
    o: &AnytimeOutcome<S::Node, S::Cost>,
    path: &[S::Node],
    start: S::Node,
    goal: S::Node,
    opt: f64,
    tol: f64,
) -> Result<(), String> {
    let cost = o.cost.ok_or("found without cost")?.to_f64();
    if path.first() != Some(&start) || path.last() != Some(&goal) {
        return Err(format!("path does not join start and goal: {path:?}"));
    }
    let walked = path_cost(space, path)
        .ok_or("path is not connected")?
        .to_f64();
    if (walked - cost).abs() > tol * cost.max(1.0) {
        return Err(format!("path costs {walked}, reported {cost}"));
    }
    if cost > (o.bound * opt) * (1.0 + tol) + tol {
        return Err(format!("cost {cost} > bound {} x optimal {opt}", o.bound));
    }
    Ok(())
}
