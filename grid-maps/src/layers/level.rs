//! [`ObstacleLevel`]: the paper's obstacle level F (FA*, section III, eq. 6).
//!
//! # The rule, made precise
//!
//! 1. **Dilation.** Free cells whose centre is closer than `radius` (the footprint's inscribed
//!    radius, in cells) to an obstacle cell are impassable, as are obstacle cells. Together
//!    they are the *barrier* (ring 0).
//! 2. **Rings.** A passable cell at chessboard distance `r ≤ k` from the barrier lies in ring
//!    `r` (ring 1 touches the barrier, sides or corners). Cells beyond ring `k` are free (F = 0).
//! 3. **l.** For a ring-`r` cell, `l` is the number of its four side neighbours that belong to
//!    the barrier *as extended up to its own ring*: impassable cells and ring cells of ring
//!    `1..=r`. Along a straight wall a ring cell has the barrier behind it and its two ring
//!    neighbours beside it, so `l = 3` (edge); at a convex corner only two (`l ≤ 2`, corner).
//! 4. **F (eq. 6).** `l = 4` with all four neighbours impassable → impassable (the paper's
//!    "inside": such a pocket cannot be entered anyway, so marking it changes no route);
//!    `l ≥ 3` → `F0`; `l < 3` → `F1`; each scaled by the ring's [`RingDecay`]
//!    (default linear: ring `r` pays `F·(k − r + 1)/k`).
//!
//! **Why this reading.** The paper wants F to keep paths off walls (edge cells cost `F0 > 14`,
//! more than the detour of one diagonal step) *without* closing narrow channels (section
//! III). Counting ring cells toward `l` gives the paper's edge/corner split; but a cell of a
//! one-cell channel then has `l = 4`, and reading `l = 4` as impassable would close every
//! channel the dilation left open. So `l = 4` closes a cell only when its four neighbours are
//! impassable; a channel cell (barrier on two sides, channel on the others) counts as an edge
//! and stays passable at cost `F0`.
//!
//! Defaults (paper): `F0 = 15`, `F1 = 5` in 10/14 units, `1.5` / `0.5` in unit costs, `k = 2`.

use super::{
    Boundary, CellLayer, CellRect, Codes, DistanceField, LayerError, LayerUpdate, check_param,
};
use crate::{Cell, CellChange, GridMap};
use adfa_search_core::{Cost, NodeCost};

/// How F falls off with the ring index `r = 1..=k`.
#[derive(Copy, Clone, PartialEq, Debug, Default)]
pub enum RingDecay {
    /// `F·(k − r + 1)/k`: full F on ring 1, `F/k` on ring `k` (default).
    #[default]
    Linear,
    /// `F / 2^(r−1)`.
    Halving,
    /// The same F on every ring.
    Constant,
}

impl RingDecay {
    fn factor(self, ring: u32, rings: u32) -> f64 {
        match self {
            RingDecay::Linear => f64::from(rings - ring + 1) / f64::from(rings),
            RingDecay::Halving => 0.5f64.powi(ring as i32 - 1),
            RingDecay::Constant => 1.0,
        }
    }
}

/// Parameters of the [`ObstacleLevel`] layer. Costs are in the layer's cost units.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct LevelParams {
    /// Dilation radius in cells (the footprint's inscribed radius / resolution).
    pub radius: f64,
    /// F0: entry cost of edge cells (`l ≥ 3`) on ring 1.
    pub f0: f64,
    /// F1: entry cost of corner cells (`l < 3`) on ring 1.
    pub f1: f64,
    /// Number of rings `k` beyond the dilation that carry a level (at most 64).
    pub rings: u32,
    /// Fall-off of F with the ring.
    pub decay: RingDecay,
    /// What the outside of the map counts as.
    pub boundary: Boundary,
}

impl LevelParams {
    /// The paper's defaults in 10/14 units: F0 = 15, F1 = 5, two rings, linear decay.
    pub fn paper(radius: f64) -> Self {
        LevelParams {
            radius,
            f0: 15.0,
            f1: 5.0,
            rings: 2,
            decay: RingDecay::Linear,
            boundary: Boundary::Obstacle,
        }
    }

    /// The paper's defaults in unit costs (scaled by 1/10): F0 = 1.5, F1 = 0.5, two rings.
    pub fn unit(radius: f64) -> Self {
        LevelParams {
            f0: 1.5,
            f1: 0.5,
            ..Self::paper(radius)
        }
    }
}

/// What a cell is to the [`ObstacleLevel`] layer.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum LevelKind {
    /// Beyond the rings: no extra cost.
    Free,
    /// An obstacle of the map (or the border).
    Obstacle,
    /// Free on the map, impassable after dilation.
    Dilated,
    /// A ring cell whose four neighbours are impassable (eq. 6, `l = 4`): impassable.
    Inside,
    /// A ring cell with `l ≥ 3`: pays F0 (decayed).
    Edge {
        /// Ring index, 1-based.
        ring: u8,
    },
    /// A ring cell with `l < 3`: pays F1 (decayed).
    Corner {
        /// Ring index, 1-based.
        ring: u8,
    },
}

const FREE: u8 = 0;
const OBSTACLE: u8 = 1;
const DILATED: u8 = 2;
const INSIDE: u8 = 3;
const RING0: u8 = 4;
const MAX_RINGS: u32 = 64;

/// The paper's obstacle level F as a cost layer (see the [module docs](self) for the rule).
///
/// ```
/// use adfa_grid_maps::GridMap;
/// use adfa_grid_maps::layers::{LevelKind, ObstacleLevel};
/// use adfa_search_core::NodeCost;
/// // A wall along row 0; no dilation (radius 0), two rings.
/// let mut grid = GridMap::new(8, 6).unwrap();
/// for x in 0..8 { grid.set_free(x, 0, false).unwrap(); }
/// let level = ObstacleLevel::<u32>::paper(&grid, 0.0).unwrap();
/// let at = |x, y| grid.cell(x, y).unwrap();
/// assert_eq!(level.kind(at(4, 1)), LevelKind::Edge { ring: 1 });
/// assert_eq!(level.entry_cost(at(4, 1)), Some(15));
/// assert_eq!(level.entry_cost(at(4, 2)), Some(8)); // ring 2: 15/2, rounded
/// assert_eq!(level.entry_cost(at(4, 3)), Some(0));
/// assert_eq!(level.entry_cost(at(4, 0)), None);
/// ```
#[derive(Clone, Debug)]
pub struct ObstacleLevel<C> {
    params: LevelParams,
    field: DistanceField,
    /// Impassable (obstacle, dilated, or border when the boundary is an obstacle).
    imp: Vec<bool>,
    /// Ring index, 0 when impassable or beyond the rings.
    ring: Vec<u8>,
    codes: Codes<C>,
    width: u32,
    height: u32,
    stride: usize,
}

impl ObstacleLevel<u32> {
    /// The paper's layer in 10/14 units (F0 = 15, F1 = 5, two rings) for `radius` cells.
    ///
    /// # Errors
    /// As [`ObstacleLevel::new`].
    pub fn paper(grid: &GridMap, radius: f64) -> Result<Self, LayerError> {
        Self::new(grid, LevelParams::paper(radius))
    }
}

impl ObstacleLevel<f64> {
    /// The paper's layer in unit costs (F0 = 1.5, F1 = 0.5, two rings) for `radius` cells.
    ///
    /// # Errors
    /// As [`ObstacleLevel::new`].
    pub fn unit(grid: &GridMap, radius: f64) -> Result<Self, LayerError> {
        Self::new(grid, LevelParams::unit(radius))
    }
}

impl<C: Cost> ObstacleLevel<C> {
    /// Builds the layer for `grid`.
    ///
    /// Memory: 7 bytes per padded cell (distance field, flags, ring and cost code).
    ///
    /// # Errors
    /// [`LayerError::InvalidParameter`] for a NaN, negative or infinite radius or F, or more
    /// than 64 rings; [`LayerError::UnrepresentableCost`] when F does not fit `C`.
    pub fn new(grid: &GridMap, params: LevelParams) -> Result<Self, LayerError> {
        check_param("dilation radius", params.radius)?;
        check_param("F0", params.f0)?;
        check_param("F1", params.f1)?;
        if params.rings > MAX_RINGS {
            return Err(LayerError::InvalidParameter {
                name: "rings",
                value: f64::from(params.rings),
            });
        }
        let mut table: Box<[Option<C>; 256]> = Box::new([None; 256]);
        table[FREE as usize] = Some(C::zero());
        for r in 1..=params.rings {
            let f = params.decay.factor(r, params.rings);
            let code = RING0 + 2 * (r - 1) as u8;
            for (off, name, base) in [(0, "F0", params.f0), (1, "F1", params.f1)] {
                let v = base * f;
                table[(code + off) as usize] =
                    Some(C::from_f64(v).ok_or(LayerError::UnrepresentableCost { name, value: v })?);
            }
        }
        let field = DistanceField::capped(grid, params.boundary, params.radius)?;
        let n = grid.padded_len();
        let border_imp = params.boundary == Boundary::Obstacle;
        let mut layer = ObstacleLevel {
            params,
            field,
            imp: vec![border_imp; n],
            ring: vec![0; n],
            codes: Codes {
                codes: vec![OBSTACLE; n],
                table,
            },
            width: grid.width(),
            height: grid.height(),
            stride: grid.stride(),
        };
        let full = CellRect::new(0, 0, grid.width() - 1, grid.height() - 1);
        layer.recompute(grid, &[full], &mut Vec::new());
        Ok(layer)
    }

    /// The parameters.
    pub fn params(&self) -> &LevelParams {
        &self.params
    }

    /// The distance field (capped at the dilation radius).
    pub fn field(&self) -> &DistanceField {
        &self.field
    }

    /// What `cell` is to the layer.
    pub fn kind(&self, cell: Cell) -> LevelKind {
        match self.codes.codes[cell.index()] {
            FREE => LevelKind::Free,
            OBSTACLE => LevelKind::Obstacle,
            DILATED => LevelKind::Dilated,
            INSIDE => LevelKind::Inside,
            c => {
                let ring = (c - RING0) / 2 + 1;
                if (c - RING0) % 2 == 0 {
                    LevelKind::Edge { ring }
                } else {
                    LevelKind::Corner { ring }
                }
            }
        }
    }

    /// Whether `cell` is free on the map but impassable after dilation.
    pub fn is_dilated(&self, cell: Cell) -> bool {
        self.codes.codes[cell.index()] == DILATED
    }

    /// Whether `cell` may not be entered (obstacle, dilated or inside).
    pub fn is_blocked(&self, cell: Cell) -> bool {
        self.codes.cost(cell).is_none()
    }

    /// A copy of `grid` with every impassable cell (dilated or inside) blocked; see the
    /// [layers docs](super) on corner cutting.
    pub fn dilated_map(&self, grid: &GridMap) -> GridMap {
        let mut out = grid.clone();
        for c in grid.cells() {
            if self.codes.cost(c).is_none() {
                out.set(c, false);
            }
        }
        out
    }

    /// Recomputes impassability on `field_rects` (where distances may have changed), then
    /// rings and codes around them.
    fn recompute(&mut self, grid: &GridMap, field_rects: &[CellRect], changed: &mut Vec<Cell>) {
        let k = self.params.rings;
        let radius = self.params.radius as f32;
        let (free, dist) = (grid.raw(), self.field.raw());
        for r in field_rects {
            for i in self.padded_indices(*r) {
                self.imp[i] = !free[i] || dist[i] < radius;
            }
        }
        let (w, h) = (self.width, self.height);
        let mut ring_rects: Vec<CellRect> = field_rects.iter().map(|r| r.grown(k, w, h)).collect();
        CellRect::merge_touching(&mut ring_rects);
        for r in &ring_rects {
            self.rings_in(*r);
        }
        let mut code_rects: Vec<CellRect> =
            field_rects.iter().map(|r| r.grown(k + 1, w, h)).collect();
        CellRect::merge_touching(&mut code_rects);
        for r in &code_rects {
            for i in self.padded_indices(*r) {
                let c = Cell::from_index(i);
                let code = self.code_of(grid, c);
                let old = &mut self.codes.codes[c.index()];
                if *old != code {
                    if self.codes.table[*old as usize] != self.codes.table[code as usize] {
                        changed.push(c);
                    }
                    *old = code;
                }
            }
        }
    }

    /// The padded indices of the map cells of `r` (clipped to the map), row by row.
    fn padded_indices(&self, r: CellRect) -> impl Iterator<Item = usize> + use<C> {
        let stride = self.stride;
        let x1 = r.x1.min(self.width.saturating_sub(1)) as usize;
        let y1 = r.y1.min(self.height.saturating_sub(1)) as usize;
        let (x0, y0) = (r.x0 as usize, r.y0 as usize);
        (y0..=y1).flat_map(move |y| {
            let row = (y + 1) * stride + 1;
            row + x0..=row + x1
        })
    }

    /// The ring of every cell of `r`: the Chebyshev distance (1..=k) to the nearest
    /// impassable cell (padded coordinates, the border included), 0 on impassable cells and
    /// beyond `k`. Separable, as a Chebyshev distance is the larger of the two axis distances:
    /// each row of the window (`r` grown by `k` rows) gets its distance along the row to the
    /// nearest impassable cell (two sweeps, saturating at `k + 1`), then each cell takes the
    /// least `max(|dy|, row distance)` over the rows within `k`. O(k) per cell, against
    /// O(k²) for scanning the rings ([`ring_by_scan`] in the tests).
    fn rings_in(&mut self, r: CellRect) {
        let k = self.params.rings as usize;
        let stride = self.stride;
        let rows = self.height as usize + 2;
        let (px0, px1) = (r.x0 as usize + 1, r.x1 as usize + 1);
        let (py0, py1) = (r.y0 as usize + 1, r.y1 as usize + 1);
        if k == 0 {
            for py in py0..=py1 {
                self.ring[py * stride + px0..=py * stride + px1].fill(0);
            }
            return;
        }
        let none = (k + 1).min(usize::from(u8::MAX)) as u8;
        // The columns read: `k` either side of the rectangle, clipped to the padded map.
        let (wx0, wx1) = (px0.saturating_sub(k), (px1 + k).min(stride - 1));
        let (wy0, wy1) = (py0.saturating_sub(k), (py1 + k).min(rows - 1));
        let (ww, wh) = (wx1 - wx0 + 1, wy1 - wy0 + 1);
        let mut along = vec![none; ww * wh];
        for (wy, row) in along.chunks_exact_mut(ww).enumerate() {
            let imp = &self.imp[(wy0 + wy) * stride + wx0..=(wy0 + wy) * stride + wx1];
            let mut d = none;
            for (a, &i) in row.iter_mut().zip(imp) {
                d = if i { 0 } else { d.saturating_add(1).min(none) };
                *a = d;
            }
            let mut d = none;
            for (a, &i) in row.iter_mut().zip(imp).rev() {
                d = if i { 0 } else { d.saturating_add(1).min(none) };
                *a = (*a).min(d);
            }
        }
        // Row by row (whole rows of bytes: the compiler vectorises both loops).
        let (ax0, ax1) = (px0 - wx0, px1 - wx0);
        let mut best = vec![none; ax1 - ax0 + 1];
        for py in py0..=py1 {
            best.fill(none);
            for y in py.saturating_sub(k).max(wy0)..=(py + k).min(wy1) {
                let dy = py.abs_diff(y) as u8; // ≤ k ≤ MAX_RINGS
                let row = &along[(y - wy0) * ww + ax0..=(y - wy0) * ww + ax1];
                for (b, &a) in best.iter_mut().zip(row) {
                    *b = (*b).min(dy.max(a));
                }
            }
            let out = &mut self.ring[py * stride + px0..=py * stride + px1];
            for (o, &b) in out.iter_mut().zip(&best) {
                *o = if b > k as u8 { 0 } else { b };
            }
        }
    }

    fn code_of(&self, grid: &GridMap, c: Cell) -> u8 {
        let i = c.index();
        if !grid.is_free(c) {
            return OBSTACLE;
        }
        if self.imp[i] {
            return DILATED;
        }
        let r = self.ring[i];
        if r == 0 {
            return FREE;
        }
        let mut l = 0;
        let mut all_imp = true;
        for n in [i - 1, i + 1, i - self.stride, i + self.stride] {
            let imp = self.imp[n];
            all_imp &= imp;
            if imp || (self.ring[n] != 0 && self.ring[n] <= r) {
                l += 1;
            }
        }
        if all_imp {
            INSIDE
        } else if l >= 3 {
            RING0 + 2 * (r - 1)
        } else {
            RING0 + 2 * (r - 1) + 1
        }
    }
}

impl<C: Cost> NodeCost<Cell, C> for ObstacleLevel<C> {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        self.codes.cost(node)
    }
}

impl<C: Cost> NodeCost<Cell, C> for &ObstacleLevel<C> {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        self.codes.cost(node)
    }
}

impl<C: Cost> CellLayer for ObstacleLevel<C> {
    fn reach(&self) -> u32 {
        self.field.reach() as u32 + self.params.rings + 1
    }

    fn update(
        &mut self,
        grid: &GridMap,
        changes: &[CellChange],
    ) -> Result<LayerUpdate, LayerError> {
        let field_rects = self.field.update(grid, changes)?;
        let mut changed = Vec::new();
        self.recompute(grid, &field_rects, &mut changed);
        let k = self.params.rings + 1;
        let mut regions: Vec<CellRect> = field_rects
            .iter()
            .map(|r| r.grown(k, self.width, self.height))
            .collect();
        CellRect::merge_touching(&mut regions);
        Ok(LayerUpdate { regions, changed })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ring of padded index `i` by scanning the rings outwards (the first version).
    fn ring_by_scan(imp: &[bool], stride: usize, rows: usize, k: u32, i: usize) -> u8 {
        let (k, stride, rows) = (i64::from(k), stride as i64, rows as i64);
        let imp_at = |px: i64, py: i64| -> bool {
            px >= 0 && py >= 0 && px < stride && py < rows && imp[(py * stride + px) as usize]
        };
        if imp[i] || k == 0 {
            return 0;
        }
        let (px, py) = (i as i64 % stride, i as i64 / stride);
        for d in 1..=k {
            for dy in -d..=d {
                for dx in -d..=d {
                    if (dx.abs() == d || dy.abs() == d) && imp_at(px + dx, py + dy) {
                        return d as u8;
                    }
                }
            }
        }
        0
    }

    /// The separable ring pass equals the ring scan on random maps, for the whole map and
    /// for random rectangles, with every ring count up to 5 and both boundaries.
    #[test]
    fn rings_equal_the_ring_scan() {
        let mut rng = adfa_search_core::rng::SplitMix64::new(0x2545_f491_4f6c_dd1du64);
        let mut next = move |n: u64| rng.below(n.max(1));
        for case in 0..40 {
            let (w, h) = (1 + next(30) as u32, 1 + next(20) as u32);
            let mut grid = GridMap::new(w, h).unwrap();
            let density = next(40);
            for y in 0..h {
                for x in 0..w {
                    if next(100) < density {
                        grid.set_free(x, y, false).unwrap();
                    }
                }
            }
            let boundary = if case % 2 == 0 {
                Boundary::Obstacle
            } else {
                Boundary::Free
            };
            let rings = (case % 6) as u32;
            let params = LevelParams {
                rings,
                boundary,
                ..LevelParams::paper(next(3) as f64 * 0.7)
            };
            let mut level = ObstacleLevel::<u32>::new(&grid, params).unwrap();
            let rows = h as usize + 2;
            for c in grid.cells() {
                let want = ring_by_scan(&level.imp, level.stride, rows, rings, c.index());
                assert_eq!(
                    level.ring[c.index()],
                    want,
                    "case {case} at {:?}",
                    grid.xy(c)
                );
            }
            // A random rectangle recomputed on its own gives the same rings.
            let (x0, y0) = (next(u64::from(w)) as u32, next(u64::from(h)) as u32);
            let (x1, y1) = (
                x0 + next(u64::from(w - x0)) as u32,
                y0 + next(u64::from(h - y0)) as u32,
            );
            let before = level.ring.clone();
            level.rings_in(CellRect::new(x0, y0, x1, y1));
            assert_eq!(
                level.ring, before,
                "case {case}, rectangle ({x0},{y0})-({x1},{y1})"
            );
        }
    }
}
