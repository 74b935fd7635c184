//! [`PoseChecker`]: per-(cell, heading) collision states with a distance pre-check, exact
//! tests in between, a flat cache, and local invalidation.

use crate::body::{Body, CONTACT_TOLERANCE};
use crate::checker::CollisionChecker;
use crate::headings::{HEADINGS, PRIMITIVES, heading_angle, primitive_length, turn_span};
use crate::stencil::{Rect, Stencil};
use crate::{Footprint, FootprintError};
use adfa_grid_maps::{Boundary, Cell, CellChange, CellRect, DistanceField, GridMap};
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU8, AtomicU64, Ordering::Relaxed};

const UNKNOWN: u8 = 0;
const FREE: u8 = 1;
const BLOCKED: u8 = 2;

/// Largest gap (cells) left between consecutive sampled bodies of a turn in place; the sampled
/// bodies are grown by it, so the check covers the whole sweep (conservative by at most this).
pub const TURN_SAMPLE_GAP: f64 = 0.05;

/// How the exact test (between the inscribed and circumscribed radii) is carried out. Both
/// are exact and give the same answers; the default is the faster.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default, Hash)]
pub enum ExactTest {
    /// Precomputed per-heading stencils: the cell offsets whose square the body overlaps,
    /// each decided once by parry2d's cuboid–cuboid test at construction; a query scans the
    /// stencil's cells not closer than the nearest obstacle.
    #[default]
    Stencil,
    /// Per query: obstacle cells near the body from the rstar R-tree, each tested with
    /// parry2d's cuboid–cuboid test.
    Geometric,
}

/// Collision states of a footprint at every cell and lattice heading, and of every turn in
/// place between neighbouring headings.
///
/// A query first reads the distance field (from the cell centre to the nearest obstacle
/// cell, the map edge counting as one): closer than the inscribed radius → collides at every
/// heading; farther than the body reaches → free at every heading. Only in between does it
/// run the exact test ([`ExactTest`]), once per (cell, heading class): results are cached in
/// a flat byte array (unknown/free/blocked) and invalidated locally by
/// [`PoseChecker::update`]. A centred body has 8 heading classes (θ and θ + π coincide),
/// an offset one 16.
///
/// Turns in place (lattice) are checked on bodies sampled along the rotation, grown so that
/// no gap between samples exceeds [`TURN_SAMPLE_GAP`]. Forward moves translate the body along
/// its own axis, so both end poses cover the sweep when the body is at least as long as the
/// move; for shorter bodies intermediate poses are checked too (at most one body length
/// apart, which covers the sweep exactly).
///
/// The checker keeps its own copy of the grid's obstacles: after changing the grid, call
/// [`PoseChecker::update`] with the applied changes.
#[derive(Debug)]
pub struct PoseChecker {
    footprint: Footprint,
    body: Body,
    width: u32,
    height: u32,
    stride: usize,
    free: Vec<bool>,
    field: DistanceField,
    r_in: f32,
    pose_out: f32,
    turn_out: f32,
    pose_class: [u8; HEADINGS],
    turn_class: [u8; HEADINGS],
    n_pose: usize,
    n_classes: usize,
    pose_stencils: Vec<Stencil>,
    turn_stencils: Vec<Stencil>,
    turn_samples: Vec<Vec<f64>>,
    turn_margin: f64,
    sweeps: Vec<Option<(Stencil, Vec<f64>)>>,
    states: Vec<AtomicU8>,
    /// Built on first use (the R-tree bulk load is most of a 1024² map's setup otherwise).
    geo: OnceLock<CollisionChecker>,
    mode: ExactTest,
    exact_tests: AtomicU64,
    inval_reach: u32,
}

impl PoseChecker {
    /// Builds the checker for `footprint` on `grid`: stencils and the capped distance field
    /// (one linear-time pass); the per-(cell, heading) states start unknown and are decided on
    /// first query, and the R-tree behind [`PoseChecker::geometric`] is built only when first
    /// asked for (or when [`ExactTest::Geometric`] runs its first exact test).
    ///
    /// Memory per padded cell: 5 bytes (free flags, distance field) plus one byte per heading
    /// class (16 for a centred body, 32 otherwise); plus, once built, the R-tree, roughly 20
    /// bytes per obstacle cell.
    ///
    /// # Errors
    /// [`FootprintError::LargerThanMap`] when the body cannot fit the map.
    pub fn new(grid: &GridMap, footprint: &Footprint) -> Result<Self, FootprintError> {
        footprint.check_fits(grid)?;
        let body = Body::new(footprint);
        let stride = grid.stride();
        let centred = footprint.is_centred();
        let n_pose = if centred { HEADINGS / 2 } else { HEADINGS };
        let mut pose_class = [0u8; HEADINGS];
        let mut turn_class = [0u8; HEADINGS];
        for h in 0..HEADINGS {
            pose_class[h] = (h % n_pose) as u8;
            turn_class[h] = (n_pose + h % n_pose) as u8;
        }
        let pose_stencils: Vec<Stencil> = (0..n_pose)
            .map(|h| Stencil::build(&[body.tested(0.0, 0.0, heading_angle(h))], stride))
            .collect();
        // Turns: samples δ apart, grown by 2·r·sin(δ/4) ≤ TURN_SAMPLE_GAP.
        let r = body.r_circ.max(1e-9);
        let max_step = 4.0 * (TURN_SAMPLE_GAP / (2.0 * r)).min(1.0).asin();
        let mut turn_samples = Vec::with_capacity(n_pose);
        let mut turn_stencils = Vec::with_capacity(n_pose);
        let mut turn_margin: f64 = 0.0;
        for t in 0..n_pose {
            let span = turn_span(t);
            let n = (span / max_step).ceil().max(1.0) as usize;
            let step = span / n as f64;
            let grow = 2.0 * r * (step / 4.0).sin();
            turn_margin = turn_margin.max(grow);
            let a0 = heading_angle(t);
            let angles: Vec<f64> = (0..=n).map(|j| a0 + step * j as f64).collect();
            let rects: Vec<Rect> = angles
                .iter()
                .map(|&a| body.rect(0.0, 0.0, a, grow - CONTACT_TOLERANCE))
                .collect();
            turn_stencils.push(Stencil::build(&rects, stride));
            turn_samples.push(angles);
        }
        // Forward sweeps of bodies shorter than the move.
        let length = 2.0 * (body.hl - CONTACT_TOLERANCE);
        let sweeps: Vec<Option<(Stencil, Vec<f64>)>> = (0..HEADINGS)
            .map(|h| {
                let s = primitive_length(h);
                if length >= s {
                    return None;
                }
                let n = (s / length.max(1e-3)).ceil() as usize;
                let (dx, dy) = PRIMITIVES[h];
                let ts: Vec<f64> = (1..n).map(|j| j as f64 / n as f64).collect();
                let rects: Vec<Rect> = ts
                    .iter()
                    .map(|&t| body.tested(t * f64::from(dx), t * f64::from(dy), heading_angle(h)))
                    .collect();
                Some((Stencil::build(&rects, stride), ts))
            })
            .collect();
        let pose_out = pose_stencils.iter().map(|s| s.outer).fold(0.0, f32::max);
        let turn_out = turn_stencils.iter().map(|s| s.outer).fold(0.0, f32::max);
        let sweep_out = sweeps
            .iter()
            .flatten()
            .map(|s| s.0.outer)
            .fold(0.0, f32::max);
        let cap = f64::from(pose_out.max(turn_out).max(sweep_out)) + 1.0;
        let field = DistanceField::capped(grid, Boundary::Obstacle, cap)?;
        let reach = pose_stencils
            .iter()
            .chain(turn_stencils.iter())
            .chain(sweeps.iter().flatten().map(|s| &s.0))
            .map(|s| s.reach)
            .max()
            .unwrap_or(0);
        let n_classes = 2 * n_pose;
        let states = (0..grid.padded_len() * n_classes)
            .map(|_| AtomicU8::new(UNKNOWN))
            .collect();
        Ok(PoseChecker {
            footprint: *footprint,
            body,
            width: grid.width(),
            height: grid.height(),
            stride,
            free: grid.raw().to_vec(),
            field,
            r_in: (body.r_ins - CONTACT_TOLERANCE) as f32,
            pose_out,
            turn_out,
            pose_class,
            turn_class,
            n_pose,
            n_classes,
            pose_stencils,
            turn_stencils,
            turn_samples,
            turn_margin,
            sweeps,
            states,
            geo: OnceLock::new(),
            mode: ExactTest::Stencil,
            exact_tests: AtomicU64::new(0),
            inval_reach: reach as u32 + 1,
        })
    }

    /// The headings (0..16) at which the body stands free at `cell`, decided without building
    /// a checker (no distance field, no R-tree: each heading tests the obstacle squares under
    /// the body's bounding box with the same exact test, O(body area)). Lets a caller refuse
    /// a start or goal before paying for [`PoseChecker::new`]; agrees with
    /// [`PoseChecker::pose_free`]. Empty for a cell off the map.
    pub fn free_headings(grid: &GridMap, footprint: &Footprint, cell: Cell) -> Vec<usize> {
        if !grid.contains(cell) {
            return Vec::new();
        }
        let body = Body::new(footprint);
        let (cx, cy) = grid.xy(cell);
        let (x, y) = (f64::from(cx), f64::from(cy));
        let (w, h) = (f64::from(grid.width()), f64::from(grid.height()));
        (0..HEADINGS)
            .filter(|&hd| {
                let r = body.tested(x, y, heading_angle(hd));
                let cs = r.corners();
                let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
                for (px, py) in cs {
                    x0 = x0.min(px);
                    x1 = x1.max(px);
                    y0 = y0.min(py);
                    y1 = y1.max(py);
                }
                if !(x0 >= -0.5 && x1 <= w - 0.5 && y0 >= -0.5 && y1 <= h - 0.5) {
                    return false;
                }
                let (ix0, ix1) = ((x0 - 0.5).ceil() as i64, (x1 + 0.5).floor() as i64);
                let (iy0, iy1) = ((y0 - 0.5).ceil() as i64, (y1 + 0.5).floor() as i64);
                !(iy0..=iy1).any(|py| {
                    (ix0..=ix1).any(|px| {
                        !grid.is_free_offset((0, 0), px, py)
                            && r.hits_square(0.0, 0.0, px as f64, py as f64)
                    })
                })
            })
            .collect()
    }

    /// Chooses how exact tests run (clears the cache).
    pub fn with_exact_test(mut self, mode: ExactTest) -> Self {
        self.mode = mode;
        self.clear_cache();
        self
    }

    /// The exact-test mode.
    pub fn exact_test(&self) -> ExactTest {
        self.mode
    }

    /// The footprint.
    pub fn footprint(&self) -> &Footprint {
        &self.footprint
    }

    /// The distance field (cells, capped just beyond the body's reach).
    pub fn field(&self) -> &DistanceField {
        &self.field
    }

    pub(crate) fn body(&self) -> &Body {
        &self.body
    }

    /// The exact pose checker (R-tree + parry2d), for arbitrary poses; built from the
    /// checker's current obstacles on the first call (on ost100d that bulk load costs about
    /// ten times the rest of [`PoseChecker::new`]), then kept up to date by
    /// [`PoseChecker::update`].
    pub fn geometric(&self) -> &CollisionChecker {
        self.geo.get_or_init(|| {
            CollisionChecker::from_free(&self.body, &self.free, self.width, self.height)
        })
    }

    /// Whether the (tested) rectangle `r` leaves the map or overlaps an obstacle cell's
    /// square: the test of [`CollisionChecker`] with the R-tree's broad phase replaced by a
    /// scan of the obstacle flags under the rectangle's bounding box (same answers, no index).
    pub(crate) fn rect_collides(&self, r: &Rect) -> bool {
        let (w, h) = (f64::from(self.width), f64::from(self.height));
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (x, y) in r.corners() {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !(x0 >= -0.5 && x1 <= w - 0.5 && y0 >= -0.5 && y1 <= h - 0.5) {
            return true; // leaves the map (or NaN)
        }
        let (ix0, ix1) = ((x0 - 0.5).ceil() as i64, (x1 + 0.5).floor() as i64);
        let (iy0, iy1) = ((y0 - 0.5).ceil() as i64, (y1 + 0.5).floor() as i64);
        let (ix0, iy0) = (ix0.max(0), iy0.max(0));
        let (ix1, iy1) = (ix1.min(w as i64 - 1), iy1.min(h as i64 - 1));
        (iy0..=iy1).any(|py| {
            let row = (py as usize + 1) * self.stride + 1;
            (ix0..=ix1).any(|px| {
                !self.free[row + px as usize] && r.hits_square(0.0, 0.0, px as f64, py as f64)
            })
        })
    }

    /// Map width and height in cells.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// How much turn-in-place checks grow the sampled bodies (cells, ≤ [`TURN_SAMPLE_GAP`]).
    pub fn turn_margin(&self) -> f64 {
        self.turn_margin
    }

    /// Number of exact tests run since construction or [`PoseChecker::reset_stats`].
    pub fn exact_tests(&self) -> u64 {
        self.exact_tests.load(Relaxed)
    }

    /// Resets the exact-test counter.
    pub fn reset_stats(&self) {
        self.exact_tests.store(0, Relaxed);
    }

    /// Forgets every cached state (not needed after [`PoseChecker::update`], which
    /// invalidates locally).
    pub fn clear_cache(&self) {
        for s in &self.states {
            s.store(UNKNOWN, Relaxed);
        }
    }

    /// Whether the distance pre-check is inconclusive at `cell` for some pose, i.e. whether
    /// checking its headings needs exact tests.
    #[inline]
    pub fn in_band(&self, cell: Cell) -> bool {
        let d = self.field.distance(cell);
        d >= self.r_in && d <= self.pose_out
    }

    /// Whether the reference point at `cell` keeps the inscribed radius from every obstacle
    /// (the distance-field test [`PoseChecker::pose_free`] and [`PoseChecker::turn_free`]
    /// run first): necessary for the body to be free there at any heading, so a cell where it
    /// fails carries no free pose. `cell` must belong to the grid.
    #[inline(always)]
    pub fn may_stand(&self, cell: Cell) -> bool {
        self.field.raw()[cell.index()] >= self.r_in
    }

    #[inline(always)]
    fn xy(&self, i: usize) -> (f64, f64) {
        (
            (i % self.stride) as f64 - 1.0,
            (i / self.stride) as f64 - 1.0,
        )
    }

    /// Whether the body at `cell` with heading `heading` (0..16, see
    /// [`PRIMITIVES`](crate::PRIMITIVES)) is free. `cell` must belong to the grid.
    #[inline(always)]
    pub fn pose_free(&self, cell: Cell, heading: usize) -> bool {
        let i = cell.index();
        let d = self.field.raw()[i];
        if d < self.r_in {
            return false;
        }
        if d > self.pose_out {
            return true;
        }
        self.cached(i, self.pose_class[heading % HEADINGS] as usize, d)
    }

    /// Whether turning in place at `cell` from heading `turn` to `turn + 1` (mod 16) sweeps
    /// only free space (both end poses included).
    #[inline]
    pub fn turn_free(&self, cell: Cell, turn: usize) -> bool {
        let i = cell.index();
        let d = self.field.raw()[i];
        if d < self.r_in {
            return false;
        }
        if d > self.turn_out {
            return true;
        }
        self.cached(i, self.turn_class[turn % HEADINGS] as usize, d)
    }

    /// Whether the body can drive from `from` to `to` along `heading`'s primitive: free at
    /// both ends and along the sweep in between (callers check the target cell on the grid).
    #[inline]
    pub fn move_free(&self, from: Cell, to: Cell, heading: usize) -> bool {
        self.pose_free(from, heading)
            && self.pose_free(to, heading)
            && self.sweep_free(from, heading)
    }

    /// Whether the intermediate poses of the forward move of `heading` from `cell` are free
    /// (always true when the body is at least as long as the move: the end poses cover it).
    #[inline]
    pub fn sweep_free(&self, cell: Cell, heading: usize) -> bool {
        match &self.sweeps[heading % HEADINGS] {
            None => true,
            Some((st, ts)) => {
                let i = cell.index();
                let d = self.field.raw()[i];
                if d > st.outer {
                    return true;
                }
                self.exact_tests.fetch_add(1, Relaxed);
                let (x, y) = self.xy(i);
                match self.mode {
                    ExactTest::Stencil => {
                        let (w, h) = (f64::from(self.width), f64::from(self.height));
                        !st.collides(&self.free, i, (x, y), (w, h), d)
                    }
                    ExactTest::Geometric => {
                        let (dx, dy) = PRIMITIVES[heading % HEADINGS];
                        let a = heading_angle(heading);
                        let geo = self.geometric();
                        !ts.iter()
                            .any(|&t| geo.collides(x + t * f64::from(dx), y + t * f64::from(dy), a))
                    }
                }
            }
        }
    }

    /// Whether every move (forward and turn) needs only the end poses: true when the body is
    /// at least √5 cells long.
    pub fn ends_cover_moves(&self) -> bool {
        self.sweeps.iter().all(Option::is_none)
    }

    #[inline]
    fn cached(&self, i: usize, class: usize, d: f32) -> bool {
        let slot = &self.states[i * self.n_classes + class];
        match slot.load(Relaxed) {
            FREE => true,
            BLOCKED => false,
            _ => {
                let free = !self.exact(i, class, d);
                slot.store(if free { FREE } else { BLOCKED }, Relaxed);
                free
            }
        }
    }

    #[cold]
    fn exact(&self, i: usize, class: usize, d: f32) -> bool {
        self.exact_tests.fetch_add(1, Relaxed);
        let (x, y) = self.xy(i);
        match self.mode {
            ExactTest::Stencil => {
                let st = if class < self.n_pose {
                    &self.pose_stencils[class]
                } else {
                    &self.turn_stencils[class - self.n_pose]
                };
                let (w, h) = (f64::from(self.width), f64::from(self.height));
                st.collides(&self.free, i, (x, y), (w, h), d)
            }
            ExactTest::Geometric => {
                let geo = self.geometric();
                if class < self.n_pose {
                    geo.collides(x, y, heading_angle(class))
                } else {
                    let t = class - self.n_pose;
                    let grow = self.turn_grow(t);
                    self.turn_samples[t].iter().any(|&a| {
                        geo.rect_collides(&self.body.rect(x, y, a, grow - CONTACT_TOLERANCE))
                    })
                }
            }
        }
    }

    fn turn_grow(&self, t: usize) -> f64 {
        let n = self.turn_samples[t].len() - 1;
        let step = turn_span(t) / n as f64;
        2.0 * self.body.r_circ.max(1e-9) * (step / 4.0).sin()
    }

    /// The body's rectangles checked for turn `t` (reference at the origin), for tests and
    /// drawings: corners of each sampled (grown) body.
    pub fn turn_bodies(&self, turn: usize) -> Vec<[(f64, f64); 4]> {
        let t = turn % self.n_pose;
        let g = self.turn_grow(t);
        self.turn_samples[t]
            .iter()
            .map(|&a| {
                let a = a + if turn % HEADINGS >= self.n_pose {
                    std::f64::consts::PI
                } else {
                    0.0
                };
                self.body.rect(0.0, 0.0, a, g - CONTACT_TOLERANCE).corners()
            })
            .collect()
    }

    /// Brings the checker up to date after `changes` (as returned by `ChangeSet::apply`) were
    /// applied to `grid`: distance field and R-tree locally, and the cached states of the
    /// cells within the body's reach of a changed cell. Returns the invalidated rectangles.
    ///
    /// # Errors
    /// [`FootprintError::SizeMismatch`] when `grid` is not the grid the checker was built for.
    pub fn update(
        &mut self,
        grid: &GridMap,
        changes: &[CellChange],
    ) -> Result<Vec<CellRect>, FootprintError> {
        if grid.width() != self.width || grid.height() != self.height {
            return Err(FootprintError::SizeMismatch {
                expected: (self.width, self.height),
                found: (grid.width(), grid.height()),
            });
        }
        self.field.update(grid, changes)?;
        if let Some(geo) = self.geo.get_mut() {
            geo.update(changes);
        }
        let mut rects: Vec<CellRect> = Vec::new();
        for c in changes {
            if let Some(cell) = grid.cell(c.x, c.y) {
                self.free[cell.index()] = grid.is_free(cell);
                rects.push(CellRect::new(c.x, c.y, c.x, c.y).grown(
                    self.inval_reach,
                    self.width,
                    self.height,
                ));
            }
        }
        CellRect::merge_touching(&mut rects);
        for r in &rects {
            for cell in r.cells(grid) {
                let base = cell.index() * self.n_classes;
                for s in &self.states[base..base + self.n_classes] {
                    s.store(UNKNOWN, Relaxed);
                }
            }
        }
        Ok(rects)
    }
}
