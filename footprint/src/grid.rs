//! [`FootprintGrid`]: an 8-connected grid where every move needs the body free at both ends.

use crate::{FootprintError, PoseChecker};
use adfa_grid_maps::{Cell, Connectivity, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Cost, DenseSpace, Predecessors, SearchSpace};

/// An 8-connected grid for a rectangular body: a move in direction `d` (east, south-east,
/// south, ... as in [`PRIMITIVES`](crate::PRIMITIVES) at even headings) is allowed when the
/// body at heading `d` is free at both ends (and, for a body shorter than the move, in
/// between). Heading changes at a cell are not checked (the body is assumed to turn on the
/// spot where needed; [`LatticeSpace`](crate::LatticeSpace) checks turns).
///
/// Moves are symmetric for a centred body; with an offset, a reverse move uses the reverse
/// heading, so successors and predecessors differ and both are computed exactly.
///
/// ```
/// use adfa_footprint::{Footprint, FootprintGrid, PoseChecker};
/// use adfa_grid_maps::{GridMap, MoveCosts};
/// use adfa_search_core::astar;
/// let grid = GridMap::new(30, 12).unwrap();
/// let fp = Footprint::new(0.6, 0.3, 0.1).unwrap(); // 6 × 3 cells
/// let checker = PoseChecker::new(&grid, &fp).unwrap();
/// let space = FootprintGrid::new(&grid, &checker, MoveCosts::unit()).unwrap();
/// let (s, g) = (grid.cell(4, 6).unwrap(), grid.cell(25, 6).unwrap());
/// let path = astar(&space, s, g, space.octile(g)).unwrap().path.unwrap();
/// assert_eq!(path.cost, 21.0);
/// ```
#[derive(Copy, Clone, Debug)]
pub struct FootprintGrid<'a, C = f64> {
    grid: &'a GridMap,
    checker: &'a PoseChecker,
    costs: MoveCosts<C>,
    deltas: [isize; 8],
}

impl<'a, C: Cost> FootprintGrid<'a, C> {
    /// The space over `grid` for the checker's footprint.
    ///
    /// Memory: nothing per cell (it borrows the grid and checker); a search over it keeps 16
    /// bytes of engine state per padded cell.
    ///
    /// # Errors
    /// [`FootprintError::SizeMismatch`] when the checker was built for another grid size.
    pub fn new(
        grid: &'a GridMap,
        checker: &'a PoseChecker,
        costs: MoveCosts<C>,
    ) -> Result<Self, FootprintError> {
        if checker.size() != (grid.width(), grid.height()) {
            return Err(FootprintError::SizeMismatch {
                expected: checker.size(),
                found: (grid.width(), grid.height()),
            });
        }
        let w = grid.stride() as isize;
        let mut deltas = [0; 8];
        for (d, delta) in deltas.iter_mut().enumerate() {
            let (dx, dy) = crate::PRIMITIVES[2 * d];
            *delta = dx as isize + dy as isize * w;
        }
        Ok(FootprintGrid {
            grid,
            checker,
            costs,
            deltas,
        })
    }

    /// The grid.
    pub fn grid(&self) -> &'a GridMap {
        self.grid
    }

    /// The collision checker.
    pub fn checker(&self) -> &'a PoseChecker {
        self.checker
    }

    /// The octile heuristic to `goal` with this space's move costs (admissible: footprint
    /// moves are a subset of the grid's).
    pub fn octile(&self, goal: Cell) -> Octile<C> {
        Octile::new(
            &GridSpace::new(self.grid, Connectivity::Eight, self.costs),
            goal,
        )
    }

    #[inline(always)]
    fn cost(&self, d: usize) -> C {
        if d % 2 == 0 {
            self.costs.straight
        } else {
            self.costs.diagonal
        }
    }

    /// Whether the move from `from` in direction `d` (0..8) is allowed; `from` must be a cell
    /// of the map.
    #[inline]
    pub fn move_ok(&self, from: Cell, d: usize) -> bool {
        let to = Cell::from_index((from.index() as isize + self.deltas[d]) as usize);
        let h = 2 * d;
        self.grid.is_free(to) && self.checker.move_free(from, to, h)
    }

    fn in_map(&self, c: Cell) -> bool {
        self.grid.contains(c)
    }
}

impl<C: Cost> SearchSpace for FootprintGrid<'_, C> {
    type Node = Cell;
    type Cost = C;

    #[inline]
    fn successors(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        let i = node.index() as isize;
        for d in 0..8 {
            if self.move_ok(node, d) {
                out.push((
                    Cell::from_index((i + self.deltas[d]) as usize),
                    self.cost(d),
                ));
            }
        }
    }

    fn edge_cost(&self, from: Cell, to: Cell) -> Option<C> {
        if !self.in_map(from) || !self.in_map(to) {
            return None;
        }
        let delta = to.index() as isize - from.index() as isize;
        let d = self.deltas.iter().position(|&x| x == delta)?;
        self.move_ok(from, d).then(|| self.cost(d))
    }

    fn is_valid_node(&self, node: Cell) -> bool {
        self.in_map(node)
            && self.grid.is_free(node)
            && (0..8).any(|d| self.checker.pose_free(node, 2 * d))
    }
}

impl<C: Cost> DenseSpace for FootprintGrid<'_, C> {
    #[inline(always)]
    fn node_bound(&self) -> usize {
        self.grid.padded_len()
    }
    #[inline(always)]
    fn index(&self, node: Cell) -> usize {
        node.index()
    }
    #[inline(always)]
    fn node(&self, index: usize) -> Cell {
        Cell::from_index(index)
    }
}

impl<C: Cost> Predecessors for FootprintGrid<'_, C> {
    fn predecessors(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        let i = node.index() as isize;
        for d in 0..8 {
            let from = Cell::from_index((i - self.deltas[d]) as usize);
            if self.grid.is_free(from) && self.move_ok(from, d) {
                out.push((from, self.cost(d)));
            }
        }
    }
}
