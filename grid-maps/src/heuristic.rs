//! Grid heuristics: Manhattan, octile and Euclidean distance to a goal cell, and the
//! factories ([`OctileTo`], [`GridDistanceTo`]) that build them toward any target for the
//! replanners, through any stack of cost layers.

use crate::{Cell, Connectivity, GridMap, GridSpace, MoveCosts};
use adfa_search_core::{Cost, Heuristic, HeuristicFactory, Layered, SearchSpace};

/// Column/row differences between a cell and the goal, computed on padded ids.
///
/// The row is found by multiplying with a precomputed reciprocal instead of dividing by the
/// stride (the heuristic runs for every generated node, and a multiply is cheaper than a
/// division).
#[derive(Copy, Clone, Debug)]
struct GoalOffset {
    stride: u32,
    /// `⌊2⁶⁴ / stride⌋ + 1`: `(id · reciprocal) >> 64` is `id / stride` for every 32-bit id
    /// (Lemire, Kaser & Kurz, "Faster remainder by direct computation", 2019).
    reciprocal: u64,
    gx: u32,
    gy: u32,
}

impl GoalOffset {
    fn new(grid: &GridMap, goal: Cell) -> Self {
        // A padded stride is at least 3, so the reciprocal fits in 64 bits.
        let stride = grid.stride() as u32;
        GoalOffset {
            stride,
            reciprocal: u64::MAX / u64::from(stride) + 1,
            gx: goal.0 % stride,
            gy: goal.0 / stride,
        }
    }

    #[inline(always)]
    fn delta(&self, c: Cell) -> (u32, u32) {
        let y = ((u128::from(self.reciprocal) * u128::from(c.0)) >> 64) as u32;
        let x = c.0 - y * self.stride;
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

/// A space that is a [`GridSpace`] underneath, possibly decorated by cost layers
/// ([`Layered`], stacked any number of times): where grid heuristics read the map and the
/// move costs. Layer entry costs are non-negative, so a heuristic admissible on the grid stays
/// admissible (and consistent) under every layer.
pub trait OnGrid<C> {
    /// The grid space underneath.
    fn grid_space(&self) -> &GridSpace<'_, C>;
}

impl<C> OnGrid<C> for GridSpace<'_, C> {
    #[inline]
    fn grid_space(&self) -> &GridSpace<'_, C> {
        self
    }
}

impl<C, S: OnGrid<C>, L> OnGrid<C> for Layered<S, L> {
    #[inline]
    fn grid_space(&self) -> &GridSpace<'_, C> {
        self.inner.grid_space()
    }
}

/// Builds the [`Octile`] heuristic toward any target, on a [`GridSpace`] or on any stack of
/// layers over one: the heuristic factory of the replanners on grids.
///
/// ```
/// use adfa_grid_maps::{GridMap, GridSpace, ObstacleLevel, OctileTo};
/// use adfa_search_core::{Layered, Replanner, Splicing};
/// let grid = GridMap::new(20, 10).unwrap();
/// let level = ObstacleLevel::<f64>::unit(&grid, 0.0).unwrap();
/// let space = Layered::new(GridSpace::eight(&grid), &level);
/// let mut dfa = Splicing::da(OctileTo); // DFA*: DA* over the obstacle level
/// let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(18, 8).unwrap());
/// assert!(dfa.plan(&space, s, g).unwrap().cost.is_some());
/// ```
#[derive(Copy, Clone, Debug, Default)]
pub struct OctileTo;

/// `HeuristicFactory` for a grid-heuristic factory: `$factory` builds `$heuristic::new` on
/// the grid space under any stack of layers.
macro_rules! grid_factory {
    ($factory:ident, $heuristic:ident) => {
        impl<C: Cost, S> HeuristicFactory<S> for $factory
        where
            S: SearchSpace<Node = Cell, Cost = C> + OnGrid<C>,
        {
            type Heuristic<'s>
                = $heuristic<C>
            where
                S: 's;
            #[inline]
            fn toward(&self, space: &S, target: Cell) -> $heuristic<C> {
                $heuristic::new(space.grid_space(), target)
            }
        }
    };
}

grid_factory!(OctileTo, Octile);

/// The tightest admissible grid distance for the space's connectivity: [`Octile`] on
/// 8-connected grids, [`Manhattan`] on 4-connected ones.
#[derive(Copy, Clone, Debug)]
pub enum GridDistance<C> {
    /// Octile distance (8-connected).
    Octile(Octile<C>),
    /// Manhattan distance (4-connected).
    Manhattan(Manhattan<C>),
}

impl<C: Cost> GridDistance<C> {
    /// The distance to `goal` matching `space`'s connectivity.
    pub fn new(space: &GridSpace<'_, C>, goal: Cell) -> Self {
        match space.connectivity() {
            Connectivity::Eight => GridDistance::Octile(Octile::new(space, goal)),
            Connectivity::Four => GridDistance::Manhattan(Manhattan::new(space, goal)),
        }
    }
}

impl<C: Cost> Heuristic<Cell, C> for GridDistance<C> {
    #[inline(always)]
    fn estimate(&self, node: Cell) -> C {
        match self {
            GridDistance::Octile(h) => h.estimate(node),
            GridDistance::Manhattan(h) => h.estimate(node),
        }
    }
}

/// Builds [`GridDistance`] (octile or Manhattan, by the space's connectivity) toward any
/// target, on a [`GridSpace`] or any stack of layers over one.
///
/// ```
/// use adfa_grid_maps::{GridDistanceTo, GridMap, GridSpace};
/// use adfa_search_core::{DStarLite, Replanner};
/// let grid = GridMap::new(20, 10).unwrap();
/// let space = GridSpace::four(&grid);
/// let mut dstar = DStarLite::new(GridDistanceTo);
/// let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(18, 8).unwrap());
/// assert_eq!(dstar.plan(&space, s, g).unwrap().cost, Some(24.0));
/// ```
#[derive(Copy, Clone, Debug, Default)]
pub struct GridDistanceTo;

grid_factory!(GridDistanceTo, GridDistance);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reciprocal_row_equals_division() {
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        for stride in (3u32..=4099).chain([65_537, 1 << 20, u32::MAX / 3]) {
            let o = GoalOffset {
                stride,
                reciprocal: u64::MAX / u64::from(stride) + 1,
                gx: 0,
                gy: 0,
            };
            let edge = [0, 1, stride - 1, stride, stride + 1, u32::MAX - 1, u32::MAX];
            for _ in 0..64 {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                let id = state as u32;
                assert_eq!(
                    o.delta(Cell(id)),
                    (id % stride, id / stride),
                    "{id} / {stride}"
                );
            }
            for id in edge {
                assert_eq!(
                    o.delta(Cell(id)),
                    (id % stride, id / stride),
                    "{id} / {stride}"
                );
            }
        }
    }
}
