//! [`GridSpace`]: a grid as a search space, 4- or 8-connected.

use crate::{Cell, GridMap};
use adfa_search_core::{Cost, DenseSpace, Predecessors, SearchSpace};

/// Which neighbours a cell has.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash, Default)]
pub enum Connectivity {
    /// North, south, east, west.
    Four,
    /// The four straight neighbours and the four diagonals.
    #[default]
    Eight,
}

/// When a diagonal move may pass the corner of a blocked cell.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash, Default)]
pub enum CornerPolicy {
    /// Never: a diagonal move needs both orthogonal neighbours free (the Moving AI rule, and
    /// the only safe one for a body with width).
    #[default]
    Never,
    /// When at least one of the two orthogonal neighbours is free.
    IfOneFree,
    /// Always (only the target cell must be free).
    Always,
}

/// The cost of a straight and of a diagonal move.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct MoveCosts<C> {
    /// Cost of a move to a side neighbour.
    pub straight: C,
    /// Cost of a diagonal move.
    pub diagonal: C,
}

impl MoveCosts<f64> {
    /// 1 and √2: lengths in cells (the Moving AI convention).
    pub fn unit() -> Self {
        MoveCosts {
            straight: 1.0,
            diagonal: core::f64::consts::SQRT_2,
        }
    }
}

impl MoveCosts<u32> {
    /// The paper's integer costs: 10 and 14.
    pub fn paper() -> Self {
        MoveCosts {
            straight: 10,
            diagonal: 14,
        }
    }
}

/// A [`GridMap`] as a [`SearchSpace`] over [`Cell`]s, with dense indices (no hashing).
///
/// ```
/// use adfa_grid_maps::{GridMap, GridSpace, Octile};
/// use adfa_search_core::astar;
/// let mut grid = GridMap::new(5, 5).unwrap();
/// for y in 0..4 { grid.set_free(2, y, false).unwrap(); } // a wall with a gap at the bottom
/// let space = GridSpace::eight(&grid);
/// let (s, g) = (grid.cell(0, 0).unwrap(), grid.cell(4, 0).unwrap());
/// let r = astar(&space, s, g, Octile::new(&space, g)).unwrap();
/// let path = r.solution().unwrap();
/// assert!(path.nodes.iter().all(|&c| grid.is_free(c)));
/// assert!((path.cost - (8.0 + 2.0 * 2f64.sqrt())).abs() < 1e-9); // around the wall, no corner cutting
/// ```
#[derive(Copy, Clone, Debug)]
pub struct GridSpace<'g, C = f64> {
    grid: &'g GridMap,
    connectivity: Connectivity,
    corners: CornerPolicy,
    costs: MoveCosts<C>,
    /// Allowed moves for each neighbour mask (see [`move_table`]).
    moves: &'static [u8; 256],
}

/// For each [`GridMap::neighbour_mask`], the moves allowed under a connectivity and corner
/// policy (same bit layout): straight moves need their cell free, diagonal ones also need the
/// corner policy's orthogonal cells.
const fn move_table(connectivity: Connectivity, corners: CornerPolicy) -> [u8; 256] {
    let mut table = [0u8; 256];
    let mut m = 0;
    while m < 256 {
        let b = m as u8;
        let mut moves = b & 0x0f;
        if let Connectivity::Eight = connectivity {
            // (diagonal bit, its two orthogonal bits): NE = N+E, NW = N+W, SE = S+E, SW = S+W.
            let diagonals = [(4, 0, 2), (5, 0, 3), (6, 1, 2), (7, 1, 3)];
            let mut j = 0;
            while j < 4 {
                let (dg, a, c) = diagonals[j];
                let corner_ok = match corners {
                    CornerPolicy::Never => has_bit(b, a) && has_bit(b, c),
                    CornerPolicy::IfOneFree => has_bit(b, a) || has_bit(b, c),
                    CornerPolicy::Always => true,
                };
                if has_bit(b, dg) && corner_ok {
                    moves |= 1 << dg;
                }
                j += 1;
            }
        }
        table[m] = moves;
        m += 1;
    }
    table
}

const fn has_bit(mask: u8, k: u32) -> bool {
    (mask >> k) & 1 == 1
}

static MOVES_FOUR: [u8; 256] = move_table(Connectivity::Four, CornerPolicy::Never);
static MOVES_NEVER: [u8; 256] = move_table(Connectivity::Eight, CornerPolicy::Never);
static MOVES_ONE_FREE: [u8; 256] = move_table(Connectivity::Eight, CornerPolicy::IfOneFree);
static MOVES_ALWAYS: [u8; 256] = move_table(Connectivity::Eight, CornerPolicy::Always);

fn moves_for(connectivity: Connectivity, corners: CornerPolicy) -> &'static [u8; 256] {
    match (connectivity, corners) {
        (Connectivity::Four, _) => &MOVES_FOUR,
        (Connectivity::Eight, CornerPolicy::Never) => &MOVES_NEVER,
        (Connectivity::Eight, CornerPolicy::IfOneFree) => &MOVES_ONE_FREE,
        (Connectivity::Eight, CornerPolicy::Always) => &MOVES_ALWAYS,
    }
}

impl<'g> GridSpace<'g, f64> {
    /// 8-connected, no corner cutting, costs 1 and √2.
    pub fn eight(grid: &'g GridMap) -> Self {
        GridSpace::new(grid, Connectivity::Eight, MoveCosts::unit())
    }

    /// 4-connected, cost 1.
    pub fn four(grid: &'g GridMap) -> Self {
        GridSpace::new(grid, Connectivity::Four, MoveCosts::unit())
    }
}

impl<'g, C: Cost> GridSpace<'g, C> {
    /// A grid space with the given connectivity and move costs, never cutting corners.
    pub fn new(grid: &'g GridMap, connectivity: Connectivity, costs: MoveCosts<C>) -> Self {
        GridSpace {
            grid,
            connectivity,
            corners: CornerPolicy::Never,
            costs,
            moves: moves_for(connectivity, CornerPolicy::Never),
        }
    }

    /// Replaces the corner-cutting policy.
    pub fn with_corners(mut self, corners: CornerPolicy) -> Self {
        self.corners = corners;
        self.moves = moves_for(self.connectivity, corners);
        self
    }

    /// The grid.
    pub fn grid(&self) -> &'g GridMap {
        self.grid
    }

    /// The connectivity.
    pub fn connectivity(&self) -> Connectivity {
        self.connectivity
    }

    /// The move costs.
    pub fn costs(&self) -> MoveCosts<C> {
        self.costs
    }

    /// The corner policy.
    pub fn corners(&self) -> CornerPolicy {
        self.corners
    }

    #[inline(always)]
    fn diagonal_ok(&self, a: bool, b: bool) -> bool {
        match self.corners {
            CornerPolicy::Never => a & b,
            CornerPolicy::IfOneFree => a | b,
            CornerPolicy::Always => true,
        }
    }
}

impl<C: Cost> GridSpace<'_, C> {
    /// Appends the moves out of `node`: the allowed ones only, or (`PAD`) every move of the
    /// connectivity with each blocked one written as the self-loop `(node, cost)`.
    #[inline(always)]
    fn write_moves<const PAD: bool>(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        let masks = self.grid.raw_neighbours();
        let i = node.index();
        let w = self.grid.stride();
        // Every map cell has its eight neighbours inside the padded storage (the blocked
        // border); anything else (a padding cell, an id past the end) has no successors.
        if i <= w || i + w + 1 >= masks.len() {
            return;
        }
        // One byte says which neighbours are free; the table turns it into the allowed moves
        // under this connectivity and corner policy.
        let moves = self.moves[usize::from(masks[i])];
        let (st, d) = (self.costs.straight, self.costs.diagonal);
        // Branch-free: every candidate is written, and the count advances only for allowed
        // moves (obstacle patterns are unpredictable: branching here mispredicts often on
        // random maps). Padded, a blocked candidate becomes the self-loop and the count
        // always advances.
        out.reserve(8);
        let len = out.len();
        // SAFETY: `reserve(8)` left room for eight elements after `len`.
        let spare = unsafe { out.as_mut_ptr().add(len) };
        let mut k = 0usize;
        let mut put = |cell: usize, cost: C, bit: u8| {
            let allowed = (moves >> bit) & 1;
            let to = if PAD && allowed == 0 { i } else { cell };
            // SAFETY: k < 8 here (eight calls, each advancing it by at most one, this one
            // after the write), inside the reserved room.
            unsafe { spare.add(k).write((Cell(to as u32), cost)) };
            k += if PAD { 1 } else { usize::from(allowed) };
        };
        put(i - w, st, 0);
        put(i + w, st, 1);
        put(i + 1, st, 2);
        put(i - 1, st, 3);
        put(i - w + 1, d, 4);
        put(i - w - 1, d, 5);
        put(i + w + 1, d, 6);
        put(i + w - 1, d, 7);
        if PAD && self.connectivity == Connectivity::Four {
            k = 4; // the straight moves come first
        }
        // SAFETY: `put` wrote the slots `len..len + k` (k ≤ 8, the reserved room) before
        // advancing past them, so the first `len + k` elements are initialised.
        unsafe { out.set_len(len + k) };
    }
}

impl<C: Cost> SearchSpace for GridSpace<'_, C> {
    type Node = Cell;
    type Cost = C;

    #[inline]
    fn successors(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        self.write_moves::<false>(node, out);
    }

    /// Always 8 entries (4 when 4-connected) for a map cell: blocked moves are self-loops.
    #[inline(always)]
    fn successors_padded(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        self.write_moves::<true>(node, out);
    }

    fn edge_cost(&self, from: Cell, to: Cell) -> Option<C> {
        if !self.is_valid_node(from) || !self.is_valid_node(to) {
            return None;
        }
        let (fx, fy) = self.grid.xy(from);
        let (tx, ty) = self.grid.xy(to);
        let dx = i64::from(tx) - i64::from(fx);
        let dy = i64::from(ty) - i64::from(fy);
        match (dx.abs(), dy.abs()) {
            (1, 0) | (0, 1) => Some(self.costs.straight),
            (1, 1) if self.connectivity == Connectivity::Eight => {
                let a = self.grid.is_free_offset((fx, fy), dx, 0);
                let b = self.grid.is_free_offset((fx, fy), 0, dy);
                self.diagonal_ok(a, b).then_some(self.costs.diagonal)
            }
            _ => None,
        }
    }

    #[inline]
    fn is_valid_node(&self, node: Cell) -> bool {
        self.grid.contains(node) && self.grid.is_free(node)
    }
}

impl<C: Cost> DenseSpace for GridSpace<'_, C> {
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
        Cell(index as u32)
    }
    /// Prefetches the cell's neighbour mask and names the cells around it (the slots of a
    /// row's three neighbours share one or two cache lines).
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        adfa_search_core::prefetch(self.grid.raw_neighbours().as_ptr().wrapping_add(index));
        let w = self.grid.stride();
        for i in [
            index.wrapping_sub(w + 1),
            index.wrapping_sub(w - 1),
            index.wrapping_sub(1),
            index.wrapping_add(1),
            index.wrapping_add(w - 1),
            index.wrapping_add(w + 1),
        ] {
            slot(i);
        }
    }
}

impl<C: Cost> Predecessors for GridSpace<'_, C> {
    /// Grid moves are symmetric: the predecessors are the successors.
    fn predecessors(&self, node: Cell, out: &mut Vec<(Cell, C)>) {
        self.successors(node, out)
    }
}
