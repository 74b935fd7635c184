//! A tiny 8-connected grid (no corner cutting, costs 1 and √2) for the replanning tests:
//! search-core cannot depend on grid-maps, so the tests bring their own.
#![allow(dead_code)]

use adfa_search_core::rng::SplitMix64;
use adfa_search_core::{DenseSpace, Predecessors, SearchSpace};

pub const SQRT2: f64 = std::f64::consts::SQRT_2;

/// Cells `y * w + x`; `free[i]` false is a wall. `extra[i]` is an entry cost added when
/// entering cell `i` (0 on plain grids).
#[derive(Clone, Debug)]
pub struct Grid {
    pub w: usize,
    pub h: usize,
    pub free: Vec<bool>,
    pub extra: Vec<f64>,
}

impl Grid {
    pub fn open(w: usize, h: usize) -> Self {
        Grid {
            w,
            h,
            free: vec![true; w * h],
            extra: vec![0.0; w * h],
        }
    }

    pub fn at(&self, x: usize, y: usize) -> usize {
        y * self.w + x
    }

    pub fn xy(&self, i: usize) -> (usize, usize) {
        (i % self.w, i / self.w)
    }

    fn ok(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && (x as usize) < self.w
            && (y as usize) < self.h
            && self.free[y as usize * self.w + x as usize]
    }

    /// The octile distance between two cells (admissible and consistent).
    pub fn octile(&self, a: usize, b: usize) -> f64 {
        let (ax, ay) = self.xy(a);
        let (bx, by) = self.xy(b);
        let (dx, dy) = (ax.abs_diff(bx) as f64, ay.abs_diff(by) as f64);
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        (hi - lo) + SQRT2 * lo
    }
}

impl SearchSpace for Grid {
    type Node = usize;
    type Cost = f64;
    fn successors(&self, n: usize, out: &mut Vec<(usize, f64)>) {
        let (x, y) = self.xy(n);
        let (x, y) = (x as i64, y as i64);
        for (dx, dy) in [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
        ] {
            let (nx, ny) = (x + dx, y + dy);
            if !self.ok(nx, ny) {
                continue;
            }
            let diagonal = dx != 0 && dy != 0;
            if diagonal && !(self.ok(x + dx, y) && self.ok(x, y + dy)) {
                continue;
            }
            let m = ny as usize * self.w + nx as usize;
            let base = if diagonal { SQRT2 } else { 1.0 };
            out.push((m, base + self.extra[m]));
        }
    }
    fn is_valid_node(&self, n: usize) -> bool {
        n < self.free.len() && self.free[n]
    }
}

impl DenseSpace for Grid {
    fn node_bound(&self) -> usize {
        self.w * self.h
    }
    fn index(&self, n: usize) -> usize {
        n
    }
    fn node(&self, i: usize) -> usize {
        i
    }
}

impl Predecessors for Grid {
    fn predecessors(&self, n: usize, out: &mut Vec<(usize, f64)>) {
        // Entering n costs its extra; entering a neighbour from n costs the neighbour's.
        let first = out.len();
        self.successors(n, out);
        for e in &mut out[first..] {
            let diagonal = {
                let (ax, ay) = self.xy(e.0);
                let (bx, by) = self.xy(n);
                ax != bx && ay != by
            };
            e.1 = if diagonal { SQRT2 } else { 1.0 } + self.extra[n];
        }
    }
}

/// The heuristic factory for [`Grid`]: octile distance toward a cell.
pub fn octile_to(grid: &Grid, target: usize) -> impl Fn(usize) -> f64 + use<> {
    let (w, tx, ty) = (grid.w, target % grid.w, target / grid.w);
    move |n: usize| {
        let (dx, dy) = ((n % w).abs_diff(tx) as f64, (n / w).abs_diff(ty) as f64);
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        (hi - lo) + SQRT2 * lo
    }
}

/// The tests' generator for scenarios (proptest supplies the seed): the workspace's
/// SplitMix64, drawing indices by modulo as the scenarios were first written.
#[derive(Clone, Debug)]
pub struct Rng(SplitMix64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(SplitMix64::new(seed))
    }

    pub fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    pub fn below(&mut self, n: usize) -> usize {
        self.0.next_mod(n as u64) as usize
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.0.chance(p)
    }
}

/// A random grid with about `density` walls; `start` and `goal` kept free.
pub fn random_grid(rng: &mut Rng, w: usize, h: usize, density: f64) -> (Grid, usize, usize) {
    let mut g = Grid::open(w, h);
    for i in 0..w * h {
        g.free[i] = !rng.chance(density);
    }
    let start = rng.below(w * h);
    let mut goal = rng.below(w * h);
    if goal == start {
        goal = (start + 1 + rng.below(w * h - 1)) % (w * h);
    }
    g.free[start] = true;
    g.free[goal] = true;
    (g, start, goal)
}

/// One to four random entry-cost changes of `layer` (`None`: blocked), mostly on `path`
/// ahead of the robot, never on the robot's node; returns the changed nodes.
pub fn random_layer_changes(
    rng: &mut Rng,
    layer: &mut [Option<f64>],
    path: &[usize],
    robot: usize,
) -> Vec<usize> {
    let mut changed = Vec::new();
    for _ in 0..1 + rng.below(4) {
        let cell = if path.len() > 2 && rng.chance(0.6) {
            path[1 + rng.below(path.len() - 1)]
        } else {
            rng.below(layer.len())
        };
        if cell == robot {
            continue;
        }
        layer[cell] = match rng.below(4) {
            0 => None,
            k => Some(0.75 * (k - 1) as f64),
        };
        changed.push(cell);
    }
    changed
}

/// A random entry-cost layer over `n` nodes: about 30 % of them cost 0, 0.5, 1 or 1.5 extra.
pub fn random_layer(rng: &mut Rng, n: usize) -> Vec<Option<f64>> {
    (0..n)
        .map(|_| {
            Some(if rng.chance(0.3) {
                0.5 * rng.below(4) as f64
            } else {
                0.0
            })
        })
        .collect()
}
