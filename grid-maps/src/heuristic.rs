//! Grid heuristics: Manhattan, octile and Euclidean distance to a goal cell.

use crate::{Cell, GridMap, GridSpace, MoveCosts};
use adfa_search_core::{Cost, Heuristic};

/// Column/row differences between a cell and the goal, computed on padded ids.
#[derive(Copy, Clone, Debug)]
struct GoalOffset {
    stride: u32,
    gx: u32,
    gy: u32,
}

impl GoalOffset {
    fn new(grid: &GridMap, goal: Cell) -> Self {
        let stride = grid.stride() as u32;
        GoalOffset {
            stride,
            gx: goal.0 % stride,
            gy: goal.0 / stride,
        }
    }

    #[inline(always)]
    fn delta(&self, c: Cell) -> (u32, u32) {
        let (x, y) = (c.0 % self.stride, c.0 / self.stride);
        (x.abs_diff(self.gx), y.abs_diff(self.gy))
    }
}

/// Octile distance: exact on an empty 8-connected grid, admissible and consistent with
/// obstacles and without corner cutting. `straight·(max−min) + diagonal·min`.
#[derive(Copy, Clone, Debug)]
pub struct Octile<C> {
    to: GoalOffset,
    costs: MoveCosts<C>,
}

impl<C: Cost> Octile<C> {
    /// Octile distance to `goal`, with the space's move costs.
    pub fn new(space: &GridSpace<'_, C>, goal: Cell) -> Self {
        Octile {
            to: GoalOffset::new(space.grid(), goal),
            costs: space.costs(),
        }
    }
}

impl<C: Cost> Heuristic<Cell, C> for Octile<C> {
    #[inline(always)]
    fn estimate(&self, node: Cell) -> C {
        let (dx, dy) = self.to.delta(node);
        let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
        self.costs
            .straight
            .times(hi - lo)
            .add_saturating(self.costs.diagonal.times(lo))
    }
}

/// Manhattan distance: exact on an empty 4-connected grid; not admissible with diagonals.
#[derive(Copy, Clone, Debug)]
pub struct Manhattan<C> {
    to: GoalOffset,
    straight: C,
}

impl<C: Cost> Manhattan<C> {
    /// Manhattan distance to `goal`, times the space's straight cost.
    pub fn new(space: &GridSpace<'_, C>, goal: Cell) -> Self {
        Manhattan {
            to: GoalOffset::new(space.grid(), goal),
            straight: space.costs().straight,
        }
    }
}

impl<C: Cost> Heuristic<Cell, C> for Manhattan<C> {
    #[inline(always)]
    fn estimate(&self, node: Cell) -> C {
        let (dx, dy) = self.to.delta(node);
        self.straight.times(dx + dy)
    }
}

/// Euclidean distance, scaled so it never exceeds the octile cost (admissible for both
/// connectivities).
#[derive(Copy, Clone, Debug)]
pub struct Euclidean<C> {
    to: GoalOffset,
    scale: f64,
    _c: core::marker::PhantomData<C>,
}

impl<C: Cost> Euclidean<C> {
    /// Euclidean distance to `goal` in the space's cost units.
    pub fn new(space: &GridSpace<'_, C>, goal: Cell) -> Self {
        let c = space.costs();
        let scale = c
            .straight
            .to_f64()
            .min(c.diagonal.to_f64() / core::f64::consts::SQRT_2);
        Euclidean {
            to: GoalOffset::new(space.grid(), goal),
            scale,
            _c: core::marker::PhantomData,
        }
    }
}

impl<C: Cost> Heuristic<Cell, C> for Euclidean<C> {
    #[inline(always)]
    fn estimate(&self, node: Cell) -> C {
        let (dx, dy) = self.to.delta(node);
        let d = f64::from(dx).hypot(f64::from(dy)) * self.scale;
        // Round integer costs down (never up): that keeps the heuristic consistent.
        match C::from_f64(d) {
            Some(c) if c.to_f64() <= d => c,
            _ => C::from_f64(d - 1.0).unwrap_or_else(C::zero),
        }
    }
}
