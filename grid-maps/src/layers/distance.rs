//! Euclidean distance transform: the distance from every cell centre to the nearest obstacle
//! cell, in O(cells), with local incremental updates.
//!
//! **Metric.** An obstacle cell is the closed unit square around its centre, so the value of
//! a cell is the distance from its centre to the nearest *point* of an obstacle cell (not to
//! its centre): 0 on obstacles, 0.5 beside one, √0.5 diagonally, `k − 0.5` straight `k` cells
//! away. This is the clearance a body centred on the cell has, which is what dilation and the
//! footprint pre-checks need (a disc of radius `r` around the centre overlaps an obstacle iff
//! the value is below `r`).
//!
//! **Algorithm.** Felzenszwalb–Huttenlocher's separable lower envelope of parabolas. The
//! distance to a square is `hypot(h(dx), h(dy))` with `h(t) = max(|t| − ½, 0)`, which is still
//! separable: a column pass gives `h(dy)²` to the nearest obstacle of each column, and the row
//! pass takes, for each `x`, the minimum of its own column value and of the standard parabola
//! envelope evaluated at the half-integers `x ± ½` (for a site `p < x`, `(x − p − ½)²` is the
//! parabola of `p` read at `x − ½`; for `p > x` symmetrically). Two linear passes. With a
//! small cap (≤ 16.5 cells) the row pass instead scans the columns within `⌈cap − ½⌉` of
//! each cell, a vectorised minimum that gives the same values bit for bit (measured: the
//! footprint checker's setup on ost100d, 1024 × 1025 cells, went from 20.6 to 13.1 ms).
//!
//! **Cap and locality.** A field built with a cap stores `min(distance, cap)`. Changing one cell
//! can then only alter values within `cap + ½` of it, so [`DistanceField::update`] recomputes
//! just those windows (each from obstacles within a further `cap + ½`).

use super::{CellRect, LayerError};
use crate::{Cell, CellChange, GridMap};

/// What the area outside the map counts as.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default, Hash)]
pub enum Boundary {
    /// The outside is an obstacle: the map edge is a wall (the default; right for robots,
    /// whose body may not leave the map).
    #[default]
    Obstacle,
    /// The outside is free: only obstacle cells of the map count.
    Free,
}

/// Distances (in cells) from each cell centre to the nearest obstacle cell, optionally capped.
///
/// ```
/// use adfa_grid_maps::GridMap;
/// use adfa_grid_maps::layers::{Boundary, DistanceField};
/// let mut grid = GridMap::new(7, 5).unwrap();
/// grid.set_free(0, 2, false).unwrap();
/// let field = DistanceField::new(&grid, Boundary::Free);
/// let at = |x, y| field.distance(grid.cell(x, y).unwrap());
/// assert_eq!(at(0, 2), 0.0);
/// assert_eq!(at(3, 2), 2.5); // three cells right: 2.5 to the obstacle's edge
/// assert!((at(1, 3) - 0.5f32.hypot(0.5)).abs() < 1e-6); // diagonal neighbour: to its corner
/// ```
#[derive(Clone, Debug)]
pub struct DistanceField {
    width: u32,
    height: u32,
    stride: usize,
    boundary: Boundary,
    cap: f32,
    dist: Vec<f32>,
}

const INF: f64 = f64::INFINITY;

impl DistanceField {
    /// The exact (uncapped) distance field of `grid`. Updates of an uncapped field recompute
    /// the whole map; use [`DistanceField::capped`] for local updates.
    ///
    /// Memory: 4 bytes per padded cell (plus `O(width + height)` scratch while building).
    pub fn new(grid: &GridMap, boundary: Boundary) -> Self {
        Self::build(grid, boundary, f32::INFINITY)
    }

    /// A field storing `min(distance, cap)`: enough for every layer whose reach is `cap`, and
    /// updated locally (within `cap + ½` of each changed cell).
    ///
    /// # Errors
    /// [`LayerError::InvalidParameter`] when `cap` is NaN or negative.
    pub fn capped(grid: &GridMap, boundary: Boundary, cap: f64) -> Result<Self, LayerError> {
        if cap.is_nan() || cap < 0.0 {
            return Err(LayerError::InvalidParameter {
                name: "distance cap",
                value: cap,
            });
        }
        Ok(Self::build(grid, boundary, cap as f32))
    }

    fn build(grid: &GridMap, boundary: Boundary, cap: f32) -> Self {
        let mut field = DistanceField {
            width: grid.width(),
            height: grid.height(),
            stride: grid.stride(),
            boundary,
            cap,
            dist: vec![0.0; grid.padded_len()],
        };
        let rows = grid.height() as usize + 2;
        field.compute(
            grid,
            0,
            0,
            field.stride - 1,
            rows - 1,
            (0, 0, field.stride, rows),
        );
        field
    }

    /// The cap (`f32::INFINITY` when uncapped).
    pub fn cap(&self) -> f32 {
        self.cap
    }

    /// What the outside of the map counts as.
    pub fn boundary(&self) -> Boundary {
        self.boundary
    }

    /// Distance (in cells, capped) from the cell's centre to the nearest obstacle cell.
    #[inline(always)]
    pub fn distance(&self, cell: Cell) -> f32 {
        self.dist[cell.index()]
    }

    /// Distance at `(x, y)`, or `None` outside the map.
    pub fn distance_xy(&self, x: i64, y: i64) -> Option<f32> {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return None;
        }
        Some(self.dist[(y as usize + 1) * self.stride + x as usize + 1])
    }

    /// The padded distance array, indexed by [`Cell::index`] (border cells hold 0 when the
    /// boundary is an obstacle).
    #[inline]
    pub fn raw(&self) -> &[f32] {
        &self.dist
    }

    /// The smallest distance over `cells` (`f32::INFINITY` for no cells).
    pub fn min_over(&self, cells: &[Cell]) -> f32 {
        cells
            .iter()
            .map(|&c| self.distance(c))
            .fold(f32::INFINITY, f32::min)
    }

    /// Whether this field was built for a grid of `grid`'s size.
    pub fn matches(&self, grid: &GridMap) -> bool {
        self.width == grid.width() && self.height == grid.height()
    }

    /// Cells (in padded coordinates, per axis) whose capped value can change when one cell
    /// changes: `⌈cap + ½⌉`.
    pub fn reach(&self) -> usize {
        if self.cap.is_finite() {
            (f64::from(self.cap) + 0.5).ceil() as usize
        } else {
            usize::MAX
        }
    }

    /// Brings the field up to date after `changes` were applied to `grid`, recomputing only
    /// the windows within [`DistanceField::reach`] of a changed cell. Returns the rectangles
    /// (map coordinates, clipped to the map) whose values were recomputed.
    ///
    /// # Errors
    /// [`LayerError::SizeMismatch`] when `grid` is not the grid the field was built for.
    pub fn update(
        &mut self,
        grid: &GridMap,
        changes: &[CellChange],
    ) -> Result<Vec<CellRect>, LayerError> {
        if !self.matches(grid) {
            return Err(LayerError::SizeMismatch {
                expected: (self.width, self.height),
                found: (grid.width(), grid.height()),
            });
        }
        if changes.is_empty() {
            return Ok(Vec::new());
        }
        let reach = self.reach();
        let full = CellRect::new(0, 0, self.width - 1, self.height - 1);
        let rects = changed_regions(changes, reach, full);
        let area: u64 = rects.iter().map(|r| r.area()).sum();
        if reach == usize::MAX || area * 2 >= full.area() {
            let rows = self.height as usize + 2;
            self.compute(
                grid,
                0,
                0,
                self.stride - 1,
                rows - 1,
                (0, 0, self.stride, rows),
            );
            return Ok(vec![full]);
        }
        for r in &rects {
            let (px0, py0, px1, py1) = (
                r.x0 as usize + 1,
                r.y0 as usize + 1,
                r.x1 as usize + 1,
                r.y1 as usize + 1,
            );
            let rows = self.height as usize + 2;
            let wx0 = px0.saturating_sub(reach);
            let wy0 = py0.saturating_sub(reach);
            let wx1 = (px1 + reach).min(self.stride - 1);
            let wy1 = (py1 + reach).min(rows - 1);
            self.compute(grid, wx0, wy0, wx1, wy1, (px0, py0, px1 + 1, py1 + 1));
        }
        Ok(rects)
    }

    /// Computes distances from the obstacles inside the padded window `[wx0, wx1] × [wy0, wy1]`
    /// and stores them for the padded cells in `write = (x0, y0, x1, y1)` (exclusive ends),
    /// which must lie inside the window.
    fn compute(
        &mut self,
        grid: &GridMap,
        wx0: usize,
        wy0: usize,
        wx1: usize,
        wy1: usize,
        write: (usize, usize, usize, usize),
    ) {
        let (ww, wh) = (wx1 - wx0 + 1, wy1 - wy0 + 1);
        let stride = self.stride;
        let rows = self.height as usize + 2;
        let free = grid.raw();
        let border_blocks = self.boundary == Boundary::Obstacle;
        // The obstacle flags of window row `wy`: the grid's, the border's by the boundary.
        let obstacle_row = |wy: usize, out: &mut [bool]| {
            let py = wy0 + wy;
            if py == 0 || py == rows - 1 {
                out.fill(border_blocks);
                return;
            }
            let base = py * stride + wx0;
            for (o, &f) in out.iter_mut().zip(&free[base..base + ww]) {
                *o = !f;
            }
            if wx0 == 0 {
                out[0] = border_blocks;
            }
            if wx1 == stride - 1 {
                out[ww - 1] = border_blocks;
            }
        };
        // Column pass: h(dy)² to the nearest obstacle of the column (inside the window), row
        // by row so that memory is read and written in order (a column at a time strides
        // through the whole map, and was most of the build).
        let mut col = vec![INF; ww * wh];
        column_pass(&mut col, ww, wh, obstacle_row);
        // Row pass: the parabola envelope, or for a small cap the sites within reach.
        let (x0, y0, x1, y1) = write;
        let window = self.window_radius();
        let mut env = Envelope::with_capacity(if window.is_some() { 0 } else { ww });
        let mut half = vec![INF; ww + 1];
        let mut padded = Vec::new();
        let mut near = vec![INF; if window.is_some() { ww } else { 0 }];
        for y in y0..y1 {
            let wy = y - wy0;
            let f = &col[wy * ww..(wy + 1) * ww];
            if let Some(r) = window {
                nearest_in_window(f, r, &mut padded, &mut near);
            } else {
                env.build(f);
                // half[j] = E(j − ½) for j = 0..=ww.
                env.evaluate_half(f, &mut half);
            }
            for x in x0..x1 {
                let wx = x - wx0;
                let d2 = if window.is_some() {
                    near[wx]
                } else {
                    f[wx].min(half[wx]).min(half[wx + 1])
                };
                let d = d2.sqrt() as f32;
                self.dist[y * stride + x] = d.min(self.cap);
            }
        }
    }

    /// The row pass's site radius for a small cap: `⌈cap − ½⌉` cells (a site `k` columns
    /// away is at least `k − ½` away, so beyond that radius it cannot lower a capped value),
    /// or `None` when the envelope is cheaper (no cap, or a radius above [`WINDOW_LIMIT`]).
    fn window_radius(&self) -> Option<usize> {
        let r = (f64::from(self.cap) - 0.5).ceil().max(0.0);
        (r <= WINDOW_LIMIT as f64).then_some(r as usize)
    }
}

/// The largest site radius the row pass scans directly (2r + 1 sites per cell, vectorised)
/// instead of building the parabola envelope (a few divisions and branches per cell).
const WINDOW_LIMIT: usize = 16;

/// The row pass over the sites within `r` cells: `out[x] = min(f[x], min over 0 < |k| ≤ r of
/// (|k| − ½)² + f[x + k])`, the squared distance from `x` to the nearest obstacle square whose
/// column is within `r` (`f` is the column pass's `h(dy)²` row). The same value as the
/// envelope's `min(f[x], E(x − ½), E(x + ½))` whenever that is below `(r + ½)²`: every term is
/// a multiple of ¼ computed exactly, so both take the same minimum.
fn nearest_in_window(f: &[f64], r: usize, padded: &mut Vec<f64>, out: &mut [f64]) {
    padded.clear();
    padded.resize(r, INF);
    padded.extend_from_slice(f);
    padded.resize(f.len() + 2 * r, INF);
    out.copy_from_slice(f);
    for k in 1..=r {
        let w = (k as f64 - 0.5) * (k as f64 - 0.5);
        let (left, right) = (
            &padded[r - k..r - k + f.len()],
            &padded[r + k..r + k + f.len()],
        );
        for ((o, &a), &b) in out.iter_mut().zip(left).zip(right) {
            *o = o.min(w + a.min(b));
        }
    }
}

/// The column pass of [`DistanceField::compute`] over a `ww × wh` window: `col[y·ww + x]`
/// becomes `h(t)²` for `t` the distance (cells) from `(x, y)` to the nearest obstacle of
/// column `x`, `INF` when the column has none. Row by row: a downward sweep keeps the last
/// obstacle row of every column, an upward sweep the next one.
fn column_pass(
    col: &mut [f64],
    ww: usize,
    wh: usize,
    mut obstacle_row: impl FnMut(usize, &mut [bool]),
) {
    const NONE: usize = usize::MAX;
    // `obstacle_row(y, mask)` fills the window row's obstacle flags.
    let mut mask = vec![false; ww];
    // Downward: rows since the last obstacle above (or at) each cell.
    let mut last = vec![NONE; ww];
    for y in 0..wh {
        obstacle_row(y, &mut mask);
        let row = &mut col[y * ww..(y + 1) * ww];
        for ((v, l), &o) in row.iter_mut().zip(last.iter_mut()).zip(&mask) {
            if o {
                *l = y;
            }
            if *l != NONE {
                *v = (y - *l) as f64;
            }
        }
    }
    // Upward: the next obstacle below, then h(t)² = (t − ½)² (0 on obstacles).
    let next = &mut last;
    next.fill(NONE);
    for y in (0..wh).rev() {
        obstacle_row(y, &mut mask);
        let row = &mut col[y * ww..(y + 1) * ww];
        for ((v, n), &o) in row.iter_mut().zip(next.iter_mut()).zip(&mask) {
            if o {
                *n = y;
            }
            if *n != NONE {
                let t = (*n - y) as f64;
                if t < *v {
                    *v = t;
                }
            }
            if v.is_finite() {
                let h = if *v == 0.0 { 0.0 } else { *v - 0.5 };
                *v = h * h;
            }
        }
    }
}

/// The lower envelope of the parabolas `(t − p)² + f(p)` over the sites `p` with finite `f`.
struct Envelope {
    v: Vec<usize>,
    z: Vec<f64>,
}

impl Envelope {
    fn with_capacity(n: usize) -> Self {
        Envelope {
            v: Vec::with_capacity(n),
            z: Vec::with_capacity(n + 1),
        }
    }

    fn build(&mut self, f: &[f64]) {
        self.v.clear();
        self.z.clear();
        for (q, &fq) in f.iter().enumerate() {
            if !fq.is_finite() {
                continue;
            }
            let qf = q as f64;
            loop {
                let Some(&p) = self.v.last() else {
                    self.v.push(q);
                    self.z.push(-INF);
                    break;
                };
                let pf = p as f64;
                let s = ((fq + qf * qf) - (f[p] + pf * pf)) / (2.0 * (qf - pf));
                if s <= *self.z.last().expect("z has one entry per site") {
                    self.v.pop();
                    self.z.pop();
                } else {
                    self.v.push(q);
                    self.z.push(s);
                    break;
                }
            }
        }
    }

    /// `out[j] = E(j − ½)`, `INF` when there is no site.
    fn evaluate_half(&self, f: &[f64], out: &mut [f64]) {
        if self.v.is_empty() {
            out.fill(INF);
            return;
        }
        let mut k = 0;
        for (j, o) in out.iter_mut().enumerate() {
            let t = j as f64 - 0.5;
            while k + 1 < self.v.len() && self.z[k + 1] < t {
                k += 1;
            }
            let p = self.v[k];
            let d = t - p as f64;
            *o = d * d + f[p];
        }
    }
}

/// Rectangles (map coordinates) within `reach` of the changed cells, merged where they
/// overlap or touch, clipped to `full`.
fn changed_regions(changes: &[CellChange], reach: usize, full: CellRect) -> Vec<CellRect> {
    let reach = reach.min(u32::MAX as usize) as u32;
    let mut rects: Vec<CellRect> = changes
        .iter()
        .filter(|c| c.x <= full.x1 && c.y <= full.y1)
        .map(|c| {
            CellRect::new(
                c.x.saturating_sub(reach),
                c.y.saturating_sub(reach),
                c.x.saturating_add(reach).min(full.x1),
                c.y.saturating_add(reach).min(full.y1),
            )
        })
        .collect();
    CellRect::merge_touching(&mut rects);
    rects
}

/// The smallest distance in metres from the centre of a cell of `path` to the nearest
/// obstacle cell of `grid` (to the nearest point of that cell, see the [module docs](self)),
/// for cells `resolution` metres wide. The map's edge does not count as an obstacle here.
///
/// `f64::INFINITY` for an empty path or a map without obstacles; 0 when the path touches
/// an obstacle cell. Cells not on the map are ignored.
///
/// The value is the uncapped field's ([`DistanceField::new`] with [`Boundary::Free`]), bit
/// for bit, but only the path's bounding box is computed: grown by 8 cells with the field
/// capped at 8, then by 4× as much while every path cell is at the cap, and over the whole
/// map once the box would cover it (an obstacle square nearer than `cap` to a path cell has
/// its centre at most `cap` columns and rows away, inside the grown box, so a minimum below
/// the cap is exact).
///
/// ```
/// use adfa_grid_maps::{GridMap, layers::min_clearance};
/// let mut grid = GridMap::new(10, 3).unwrap();
/// grid.set_free(5, 0, false).unwrap();
/// let path: Vec<_> = (0..10).map(|x| grid.cell(x, 2).unwrap()).collect();
/// // Row 2 passes one free row below the obstacle: 1.5 cells to its edge.
/// assert!((min_clearance(&grid, &path, 0.05) - 0.075).abs() < 1e-9);
/// ```
pub fn min_clearance(grid: &GridMap, path: &[Cell], resolution: f64) -> f64 {
    f64::from(min_distance_over(grid, path)) * resolution
}

/// The smallest value of the uncapped [`Boundary::Free`] field over the map cells of
/// `cells`, computed on their bounding box (see [`min_clearance`]).
fn min_distance_over(grid: &GridMap, cells: &[Cell]) -> f32 {
    let on_map: Vec<Cell> = cells
        .iter()
        .copied()
        .filter(|&c| grid.contains(c))
        .collect();
    let Some(&first) = on_map.first() else {
        return f32::INFINITY;
    };
    let stride = grid.stride();
    let rows = grid.height() as usize + 2;
    // The padded bounding box of the cells.
    let (mut bx0, mut by0) = (first.index() % stride, first.index() / stride);
    let (mut bx1, mut by1) = (bx0, by0);
    for c in &on_map {
        let (x, y) = (c.index() % stride, c.index() / stride);
        (bx0, bx1, by0, by1) = (bx0.min(x), bx1.max(x), by0.min(y), by1.max(y));
    }
    let mut reach = 8usize;
    loop {
        let (wx0, wy0) = (bx0.saturating_sub(reach), by0.saturating_sub(reach));
        let (wx1, wy1) = ((bx1 + reach).min(stride - 1), (by1 + reach).min(rows - 1));
        let whole = wx0 == 0 && wy0 == 0 && wx1 == stride - 1 && wy1 == rows - 1;
        let cap = if whole { f32::INFINITY } else { reach as f32 };
        let mut field = DistanceField {
            width: grid.width(),
            height: grid.height(),
            stride,
            boundary: Boundary::Free,
            cap,
            dist: vec![0.0; grid.padded_len()],
        };
        field.compute(grid, wx0, wy0, wx1, wy1, (bx0, by0, bx1 + 1, by1 + 1));
        let least = field.min_over(&on_map);
        if whole || least < cap {
            return least;
        }
        reach = reach.saturating_mul(4);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The column pass as it was first written (a column at a time), the reference for
    /// [`column_pass`].
    fn column_pass_by_columns(
        col: &mut [f64],
        ww: usize,
        wh: usize,
        is_obstacle: impl Fn(usize, usize) -> bool,
    ) {
        for x in 0..ww {
            let mut last: Option<usize> = None;
            for y in 0..wh {
                if is_obstacle(x, y) {
                    last = Some(y);
                }
                if let Some(l) = last {
                    col[y * ww + x] = (y - l) as f64;
                }
            }
            let mut next: Option<usize> = None;
            for y in (0..wh).rev() {
                if is_obstacle(x, y) {
                    next = Some(y);
                }
                let v = &mut col[y * ww + x];
                if let Some(n) = next {
                    let t = (n - y) as f64;
                    if t < *v {
                        *v = t;
                    }
                }
                if v.is_finite() {
                    let h = if *v == 0.0 { 0.0 } else { *v - 0.5 };
                    *v = h * h;
                }
            }
        }
    }

    #[test]
    fn row_order_column_pass_is_bit_identical_to_the_column_order_one() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for (ww, wh, percent) in [
            (1, 1, 50),
            (7, 3, 0),
            (40, 25, 5),
            (33, 60, 30),
            (64, 64, 100),
        ] {
            let blocked: Vec<bool> = (0..ww * wh)
                .map(|_| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    state % 100 < percent
                })
                .collect();
            let obstacle = |x: usize, y: usize| blocked[y * ww + x];
            let (mut a, mut b) = (vec![INF; ww * wh], vec![INF; ww * wh]);
            column_pass(&mut a, ww, wh, |y, out: &mut [bool]| {
                for (x, o) in out.iter_mut().enumerate() {
                    *o = obstacle(x, y);
                }
            });
            column_pass_by_columns(&mut b, ww, wh, obstacle);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&a), bits(&b), "{ww}x{wh} at {percent}%");
        }
    }

    /// Brute force: distance from each cell centre to every obstacle square.
    fn brute(grid: &GridMap, boundary: Boundary) -> Vec<f32> {
        let (w, h) = (grid.width() as i64, grid.height() as i64);
        let mut obs = Vec::new();
        for y in -1..=h {
            for x in -1..=w {
                let inside = x >= 0 && y >= 0 && x < w && y < h;
                if (inside && !grid.is_free_xy(x as u32, y as u32))
                    || (!inside && boundary == Boundary::Obstacle)
                {
                    obs.push((x, y));
                }
            }
        }
        let mut out = vec![0.0; grid.padded_len()];
        for c in grid.cells() {
            let (x, y) = grid.xy(c);
            let (x, y) = (i64::from(x), i64::from(y));
            let mut best = f64::INFINITY;
            for &(ox, oy) in &obs {
                let hx = ((x - ox).abs() as f64 - 0.5).max(0.0);
                let hy = ((y - oy).abs() as f64 - 0.5).max(0.0);
                best = best.min(hx.hypot(hy));
            }
            out[c.index()] = best as f32;
        }
        out
    }

    fn random_grid(seed: u64, w: u32, h: u32, density: u64) -> GridMap {
        let mut s = seed | 1;
        let mut g = GridMap::new(w, h).unwrap();
        for y in 0..h {
            for x in 0..w {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                if s % 100 < density {
                    g.set_free(x, y, false).unwrap();
                }
            }
        }
        g
    }

    #[test]
    fn matches_brute_force() {
        for seed in 0..30u64 {
            let g = random_grid(
                seed * 7919 + 1,
                13 + seed as u32 % 7,
                9 + seed as u32 % 5,
                seed % 20,
            );
            for b in [Boundary::Obstacle, Boundary::Free] {
                let f = DistanceField::new(&g, b);
                let want = brute(&g, b);
                for c in g.cells() {
                    let (a, e) = (f.distance(c), want[c.index()]);
                    assert!(
                        (a - e).abs() < 1e-4 || (a.is_infinite() && e.is_infinite()),
                        "seed {seed} {b:?} {:?}: {a} vs {e}",
                        g.xy(c)
                    );
                }
            }
        }
    }

    #[test]
    fn incremental_equals_rebuild() {
        for seed in 0..20u64 {
            let mut g = random_grid(seed * 31 + 5, 40, 30, 8);
            let cap = 1.0 + (seed % 5) as f64;
            let mut f = DistanceField::capped(&g, Boundary::Obstacle, cap).unwrap();
            let mut s = seed + 99;
            for _round in 0..4 {
                let mut cs = crate::ChangeSet::default();
                for _ in 0..(1 + s % 4) {
                    s = s
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let (x, y) = ((s >> 33) as u32 % 40, (s >> 13) as u32 % 30);
                    if (s >> 7) % 2 == 0 {
                        cs.block(x, y);
                    } else {
                        cs.free(x, y);
                    }
                }
                let applied = cs.apply(&mut g).unwrap();
                f.update(&g, &applied).unwrap();
                let fresh = DistanceField::capped(&g, Boundary::Obstacle, cap).unwrap();
                assert_eq!(f.raw(), fresh.raw(), "seed {seed}");
            }
        }
    }

    /// The capped fields of every small cap (the windowed row pass) equal the envelope's
    /// values capped afterwards, bit for bit.
    #[test]
    fn windowed_row_pass_equals_the_envelope() {
        for seed in 0..12u64 {
            let g = random_grid(seed * 131 + 3, 50 + seed as u32, 37, 1 + seed % 12);
            for b in [Boundary::Obstacle, Boundary::Free] {
                let full = DistanceField::new(&g, b);
                for cap in [0.0, 0.3, 0.5, 1.0, 1.5, 2.2, 3.7, 7.0, 15.49, 15.5, 40.0] {
                    let capped = DistanceField::capped(&g, b, cap).unwrap();
                    let want: Vec<u32> = full
                        .raw()
                        .iter()
                        .map(|d| d.min(cap as f32).to_bits())
                        .collect();
                    let got: Vec<u32> = capped.raw().iter().map(|d| d.to_bits()).collect();
                    assert_eq!(got, want, "seed {seed} {b:?} cap {cap}");
                }
            }
        }
    }

    /// `min_clearance` over random cell sets equals the minimum of the whole uncapped
    /// field, bit for bit (sparse maps make it grow its box; empty ones reach the whole map).
    #[test]
    fn min_clearance_equals_the_whole_field() {
        let mut rng = adfa_search_core::rng::SplitMix64::new(0x1234_5678_9abc_def1u64);
        let mut next = move |n: u64| rng.below(n.max(1));
        for case in 0..60 {
            let (w, h) = (1 + next(90) as u32, 1 + next(70) as u32);
            let density = [0, 1, 3, 20][case % 4];
            let g = random_grid(next(1 << 30) + 1, w, h, density);
            let full = DistanceField::new(&g, Boundary::Free);
            let cells: Vec<Cell> = (0..1 + next(12))
                .filter_map(|_| g.cell(next(u64::from(w)) as u32, next(u64::from(h)) as u32))
                .collect();
            let want = full.min_over(&cells);
            let got = min_distance_over(&g, &cells);
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "case {case}: {got} vs {want}"
            );
        }
        // One obstacle at every offset around a cell, across the first cap (8) and the next
        // (32), on every side.
        for dy in -34i32..=34 {
            for dx in [-33i32, -32, -31, -9, -8, -7, -1, 0, 1, 7, 8, 9, 31, 32, 33] {
                let (dx, dy) = if dy % 2 == 0 { (dx, dy) } else { (dy, dx) };
                let mut g = GridMap::new(90, 90).unwrap();
                g.set_free((45 + dx) as u32, (45 + dy) as u32, false)
                    .unwrap();
                let cells = [g.cell(45, 45).unwrap(), g.cell(46, 44).unwrap()];
                let want = DistanceField::new(&g, Boundary::Free).min_over(&cells);
                let got = min_distance_over(&g, &cells);
                assert_eq!(got.to_bits(), want.to_bits(), "obstacle at ({dx}, {dy})");
            }
        }
        // Two obstacles: one straight 8 cells off (7.5 to its edge, just inside the first
        // box) and one nearer the cap (hypot(6.5, 4.5) ≈ 7.9): the minimum is the first's.
        for (ax, ay, bx, by) in [(-8, 0, 7, 5), (8, 0, -7, -5), (0, -8, 5, 7), (0, 8, -5, -7)] {
            let mut g = GridMap::new(90, 90).unwrap();
            g.set_free((45 + ax) as u32, (45 + ay) as u32, false)
                .unwrap();
            g.set_free((45 + bx) as u32, (45 + by) as u32, false)
                .unwrap();
            let cells = [g.cell(45, 45).unwrap()];
            assert_eq!(
                min_distance_over(&g, &cells),
                7.5,
                "({ax}, {ay}) and ({bx}, {by})"
            );
        }
        let g = random_grid(5, 10, 10, 10);
        assert!(min_clearance(&g, &[], 0.1).is_infinite());
    }

    #[test]
    fn empty_map_with_free_boundary_is_infinite() {
        let g = GridMap::new(4, 4).unwrap();
        let f = DistanceField::new(&g, Boundary::Free);
        assert!(f.distance(g.cell(1, 1).unwrap()).is_infinite());
        let f = DistanceField::new(&g, Boundary::Obstacle);
        assert_eq!(f.distance(g.cell(0, 2).unwrap()), 0.5);
        assert_eq!(f.distance(g.cell(1, 2).unwrap()), 1.5);
        assert!(DistanceField::capped(&g, Boundary::Free, f64::NAN).is_err());
    }
}
