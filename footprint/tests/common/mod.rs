//! An independent collision oracle: polygon clipping (Sutherland–Hodgman) of the body
//! rectangle against each obstacle square, in f64, sharing no code with the crate.
#![allow(dead_code)]

use adfa_footprint::{LatticePose, LatticeSpace};
use adfa_grid_maps::GridMap;
use adfa_search_core::Cost;

pub const TOL: f64 = 1e-4; // the crate's CONTACT_TOLERANCE

/// Body geometry in cells: half length, half width, centre offset (forward, left).
#[derive(Copy, Clone, Debug)]
pub struct Body {
    pub hl: f64,
    pub hw: f64,
    pub ox: f64,
    pub oy: f64,
}

impl Body {
    pub fn corners(&self, x: f64, y: f64, th: f64, shrink: f64) -> [(f64, f64); 4] {
        let (s, c) = th.sin_cos();
        let (hl, hw) = ((self.hl - shrink).max(1e-9), (self.hw - shrink).max(1e-9));
        let p = |u: f64, v: f64| {
            let (u, v) = (u + self.ox, v + self.oy);
            (x + c * u - s * v, y + s * u + c * v)
        };
        [p(-hl, -hw), p(hl, -hw), p(hl, hw), p(-hl, hw)]
    }
}

fn clip(poly: &[(f64, f64)], inside: impl Fn((f64, f64)) -> f64) -> Vec<(f64, f64)> {
    // Keeps the part where inside(p) >= 0 (inside is affine).
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let a = poly[i];
        let b = poly[(i + 1) % poly.len()];
        let (fa, fb) = (inside(a), inside(b));
        if fa >= 0.0 {
            out.push(a);
        }
        if (fa >= 0.0) != (fb >= 0.0) {
            let t = fa / (fa - fb);
            out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }
    out
}

fn area(poly: &[(f64, f64)]) -> f64 {
    let mut s = 0.0;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        s += a.0 * b.1 - b.0 * a.1;
    }
    (s / 2.0).abs()
}

/// Area of the body polygon inside the unit square centred on (px, py).
pub fn overlap_area(corners: &[(f64, f64); 4], px: f64, py: f64) -> f64 {
    let mut p: Vec<(f64, f64)> = corners.to_vec();
    p = clip(&p, |q| q.0 - (px - 0.5));
    p = clip(&p, |q| (px + 0.5) - q.0);
    p = clip(&p, |q| q.1 - (py - 0.5));
    p = clip(&p, |q| (py + 0.5) - q.1);
    if p.len() < 3 { 0.0 } else { area(&p) }
}

/// Whether the body shrunk by `shrink` overlaps an obstacle square with positive area or
/// leaves the map (any corner strictly outside).
pub fn collides(grid: &GridMap, b: &Body, x: f64, y: f64, th: f64, shrink: f64) -> bool {
    let cs = b.corners(x, y, th, shrink);
    let (w, h) = (f64::from(grid.width()), f64::from(grid.height()));
    for &(cx, cy) in &cs {
        if cx < -0.5 - 1e-12 || cx > w - 0.5 + 1e-12 || cy < -0.5 - 1e-12 || cy > h - 0.5 + 1e-12 {
            return true;
        }
    }
    let x0 = cs.iter().map(|c| c.0).fold(f64::MAX, f64::min).floor() as i64 - 1;
    let x1 = cs.iter().map(|c| c.0).fold(f64::MIN, f64::max).ceil() as i64 + 1;
    let y0 = cs.iter().map(|c| c.1).fold(f64::MAX, f64::min).floor() as i64 - 1;
    let y1 = cs.iter().map(|c| c.1).fold(f64::MIN, f64::max).ceil() as i64 + 1;
    for py in y0..=y1 {
        for px in x0..=x1 {
            let inside =
                px >= 0 && py >= 0 && px < i64::from(grid.width()) && py < i64::from(grid.height());
            if inside
                && !grid.is_free_xy(px as u32, py as u32)
                && overlap_area(&cs, px as f64, py as f64) > 1e-12
            {
                return true;
            }
        }
    }
    false
}

/// The oracle's verdict for the crate's contact rule (body shrunk by TOL, touching counts):
/// `Some(true)` certainly collides, `Some(false)` certainly free, `None` within ~TOL of contact.
pub fn verdict(grid: &GridMap, b: &Body, x: f64, y: f64, th: f64) -> Option<bool> {
    if collides(grid, b, x, y, th, 2.0 * TOL) {
        Some(true)
    } else if !collides(grid, b, x, y, th, 0.5 * TOL) {
        Some(false)
    } else {
        None
    }
}

/// Whether the pose is within `margin` cells of contact (its verdict flips when the body
/// grows or shrinks by `margin`).
pub fn near_contact(grid: &GridMap, b: &Body, x: f64, y: f64, th: f64, margin: f64) -> bool {
    collides(grid, b, x, y, th, -margin) != collides(grid, b, x, y, th, margin)
}

pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

pub fn random_grid(rng: &mut Rng, w: u32, h: u32, percent: u64) -> GridMap {
    let mut g = GridMap::new(w, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            if rng.below(100) < percent {
                g.set_free(x, y, false).unwrap();
            }
        }
    }
    g
}

pub fn parse(rows: &[&str]) -> GridMap {
    let mut g = GridMap::new(rows[0].len() as u32, rows.len() as u32).unwrap();
    for (y, r) in rows.iter().enumerate() {
        for (x, ch) in r.chars().enumerate() {
            if ch == '#' {
                g.set_free(x as u32, y as u32, false).unwrap();
            }
        }
    }
    g
}

/// Every free pose of `space` on `grid`, cell by cell (the tests' pool of random starts and
/// goals; this one helper reads the crate).
pub fn free_poses<C: Cost>(space: &LatticeSpace<'_, C>, grid: &GridMap) -> Vec<LatticePose> {
    grid.cells()
        .flat_map(|c| space.poses_at(c).collect::<Vec<_>>())
        .collect()
}
