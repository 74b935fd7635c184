//! [`LatticeSpace`]: an (x, y, θ) lattice with 16 headings, forward moves and turns in place.

use crate::headings::{HEADINGS, PRIMITIVES, primitive_length};
use crate::{FootprintError, PoseChecker};
use adfa_grid_maps::{Cell, GridMap};
use adfa_search_core::{Cost, DenseSpace, Goal, Heuristic, NodeCost, Predecessors, SearchSpace};

/// A lattice state: the reference point on a cell centre and one of 16 headings.
#[derive(Copy, Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct LatticePose {
    /// The cell.
    pub cell: Cell,
    /// Heading index 0..16 (see [`PRIMITIVES`]), or [`LatticePose::UNHEADED`].
    pub heading: u8,
}

impl LatticePose {
    /// The heading value of an unheaded pose (see [`LatticePose::unheaded`]).
    pub const UNHEADED: u8 = HEADINGS as u8;

    /// A robot standing at `cell` whose heading is not fixed yet: a start state of a
    /// [`LatticeSpace::with_unheaded_starts`] space. Its successors are the forward moves of
    /// every heading of the space whose pose is free at `cell` (the path begins with the body
    /// at the heading of its first move; no turn in place is needed or charged at the start).
    pub fn unheaded(cell: Cell) -> Self {
        LatticePose {
            cell,
            heading: Self::UNHEADED,
        }
    }

    /// Whether this is an unheaded pose.
    pub fn is_unheaded(&self) -> bool {
        self.heading == Self::UNHEADED
    }
}

/// Costs of lattice actions.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct LatticeCosts<C> {
    /// Cost of the forward move of each heading.
    pub forward: [C; HEADINGS],
    /// Cost of one turn in place (one heading step, about 22.5°).
    pub turn: C,
}

impl LatticeCosts<f64> {
    /// Forward moves cost their length in cells; a turn step costs `turn`.
    pub fn unit(turn: f64) -> Self {
        LatticeCosts {
            forward: core::array::from_fn(primitive_length),
            turn,
        }
    }
}

impl LatticeCosts<u32> {
    /// The paper's units: 10 per cell (10, 14, 22 for the three primitive lengths), and a
    /// turn step of `turn`.
    pub fn paper(turn: u32) -> Self {
        LatticeCosts {
            forward: core::array::from_fn(|h| (10.0 * primitive_length(h)).round() as u32),
            turn,
        }
    }
}

/// The exact footprint-aware space: states (cell, heading); from each state a forward move
/// along the heading's primitive (needs the body free at both ends, and in between for
/// bodies shorter than the move) and turns in place to the neighbouring headings (needs the
/// whole rotation free; see [`PoseChecker`] for the sampling).
///
/// Edges are not symmetric (the robot does not drive backwards); [`Predecessors`] enumerates
/// the true incoming edges, so backward searches (D* Lite) run on it too.
///
/// ```
/// use adfa_footprint::{CellGoal, Footprint, LatticeCosts, LatticePose, LatticeSpace, PoseChecker};
/// use adfa_grid_maps::GridMap;
/// use adfa_search_core::{Engine, SearchParams};
/// let grid = GridMap::new(24, 24).unwrap();
/// let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
/// let checker = PoseChecker::new(&grid, &fp).unwrap();
/// let space = LatticeSpace::new(&grid, &checker, LatticeCosts::unit(0.25)).unwrap();
/// let start = LatticePose { cell: grid.cell(5, 5).unwrap(), heading: 0 };
/// let goal = grid.cell(18, 18).unwrap();
/// let r = Engine::new()
///     .search(&space, start, &CellGoal(goal), &space.euclidean(goal), &SearchParams::astar())
///     .unwrap();
/// assert_eq!(r.path.unwrap().nodes.last().unwrap().cell, goal);
/// ```
#[derive(Copy, Clone, Debug)]
pub struct LatticeSpace<'a, C = f64> {
    grid: &'a GridMap,
    checker: &'a PoseChecker,
    costs: LatticeCosts<C>,
    deltas: [isize; HEADINGS],
    step: usize,
    unheaded: bool,
}

/// The goal "reach this cell at any heading".
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub struct CellGoal(pub Cell);

impl Goal<LatticePose> for CellGoal {
    #[inline(always)]
    fn is_goal(&self, node: LatticePose) -> bool {
        node.cell == self.0
    }
}

/// Euclidean distance to a goal cell, times the cheapest forward cost per cell of length:
/// admissible on the lattice (turns cost ≥ 0).
#[derive(Copy, Clone, Debug)]
pub struct LatticeEuclidean<C> {
    stride: usize,
    gx: f64,
    gy: f64,
    scale: f64,
    integral: bool,
    _c: core::marker::PhantomData<C>,
}

impl<C: Cost> LatticeEuclidean<C> {
    /// The estimate at padded coordinates `(x, y)` (the cell's index is `x + y·stride`), for
    /// callers that already know them (no division by the stride).
    #[inline(always)]
    pub(crate) fn estimate_padded(&self, x: f64, y: f64) -> C {
        // Integral coordinates: the sum of squares is exact, so `sqrt` is correctly rounded
        // (as accurate as `hypot`, which costs ~5% of a long cost-to-go query in libm).
        let (dx, dy) = (x - self.gx, y - self.gy);
        let d = (dx * dx + dy * dy).sqrt() * self.scale;
        // Integer costs round to nearest in `from_f64`: floor first to stay admissible. `d`
        // is ≥ 0, so truncation is the floor; `f64::floor` is a libm call on baseline x86-64
        // that LLVM hoists out of the branch (it is pure), paid by float costs too.
        let d = if self.integral { (d as u64) as f64 } else { d };
        C::from_f64(d).unwrap_or_else(C::zero)
    }
}

impl<C: Cost> Heuristic<LatticePose, C> for LatticeEuclidean<C> {
    #[inline]
    fn estimate(&self, node: LatticePose) -> C {
        let i = node.cell.index();
        self.estimate_padded((i % self.stride) as f64, (i / self.stride) as f64)
    }
}

/// A cell layer applied to lattice states: entering a state pays the entry cost of its
/// cell (turning in place on a costly cell pays it again per turn step).
#[derive(Copy, Clone, Debug)]
pub struct OnCell<L>(pub L);

impl<C, L: NodeCost<Cell, C>> NodeCost<LatticePose, C> for OnCell<L> {
    #[inline(always)]
    fn entry_cost(&self, node: LatticePose) -> Option<C> {
        self.0.entry_cost(node.cell)
    }
}

impl<'a, C: Cost> LatticeSpace<'a, C> {
    /// The lattice over `grid` for the checker's footprint.
    ///
    /// Memory: nothing per cell (it borrows the grid and checker); a search over it keeps 16
    /// bytes of engine state per pose, 16 poses per padded cell (256 bytes per cell).
    ///
    /// # Errors
    /// [`FootprintError::SizeMismatch`] when the checker was built for another grid size.
    pub fn new(
        grid: &'a GridMap,
        checker: &'a PoseChecker,
        costs: LatticeCosts<C>,
    ) -> Result<Self, FootprintError> {
        if checker.size() != (grid.width(), grid.height()) {
            return Err(FootprintError::SizeMismatch {
                expected: checker.size(),
                found: (grid.width(), grid.height()),
            });
        }
        let w = grid.stride() as isize;
        let deltas = core::array::from_fn(|h| {
            let (dx, dy) = PRIMITIVES[h];
            dx as isize + dy as isize * w
        });
        Ok(LatticeSpace {
            grid,
            checker,
            costs,
            deltas,
            step: 1,
            unheaded: false,
        })
    }

    /// The 8-connected footprint model with checked turns: only the 8 even headings (the
    /// grid directions, forward moves of 1 or √2 cells), and a heading change at a cell is a
    /// turn in place of 45° whose whole sweep is checked (both 22.5° halves, each costing
    /// `costs.turn`). Unlike [`FootprintGrid`](crate::FootprintGrid), whose heading changes
    /// are unchecked, every path on it is executable; start poses need an even heading.
    ///
    /// # Errors
    /// As [`LatticeSpace::new`].
    pub fn eight_headings(
        grid: &'a GridMap,
        checker: &'a PoseChecker,
        costs: LatticeCosts<C>,
    ) -> Result<Self, FootprintError> {
        let mut s = Self::new(grid, checker, costs)?;
        s.step = 2;
        Ok(s)
    }

    /// The same space with unheaded poses ([`LatticePose::unheaded`]) as extra states: a
    /// search may start at a cell without choosing a heading, as a robot whose heading is
    /// unknown or free to choose (the exact 8-connected footprint model of the CLI plans this
    /// way). Nothing enters an unheaded pose, so it only ever is a start; it is listed among
    /// the predecessors of the poses its forward moves reach (backward searches see the same
    /// edges), and it adds one search state per padded cell ([`DenseSpace::node_bound`]).
    /// [`LatticeChanges`](crate::LatticeChanges) lists headed poses only.
    ///
    /// ```
    /// use adfa_footprint::{CellGoal, Footprint, LatticeCosts, LatticePose, LatticeSpace, PoseChecker};
    /// use adfa_grid_maps::GridMap;
    /// use adfa_search_core::{Engine, SearchParams};
    /// let grid = GridMap::new(24, 24).unwrap();
    /// let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
    /// let checker = PoseChecker::new(&grid, &fp).unwrap();
    /// let space = LatticeSpace::eight_headings(&grid, &checker, LatticeCosts::unit(0.25))
    ///     .unwrap()
    ///     .with_unheaded_starts();
    /// let (s, g) = (grid.cell(5, 12).unwrap(), grid.cell(5, 20).unwrap());
    /// let r = Engine::new()
    ///     .search(&space, LatticePose::unheaded(s), &CellGoal(g), &space.euclidean(g), &SearchParams::astar())
    ///     .unwrap();
    /// let path = r.path.unwrap();
    /// assert_eq!(path.cost, 8.0); // straight south (heading 4): no turn charged at the start
    /// assert_eq!(path.nodes[1].heading, 4);
    /// ```
    pub fn with_unheaded_starts(mut self) -> Self {
        self.unheaded = true;
        self
    }

    /// Whether the space has unheaded start states
    /// ([`LatticeSpace::with_unheaded_starts`]).
    pub fn has_unheaded_starts(&self) -> bool {
        self.unheaded
    }

    /// Headings between neighbouring states: 1 (16 headings) or 2 (8 headings, see
    /// [`LatticeSpace::eight_headings`]).
    pub fn heading_step(&self) -> usize {
        self.step
    }

    /// Whether turning in place at `c` from heading `from` by `step` headings
    /// anticlockwise sweeps free space.
    #[inline]
    fn turn_ok(&self, c: Cell, from: usize) -> bool {
        (0..self.step).all(|k| self.checker.turn_free(c, (from + k) % HEADINGS))
    }

    #[inline]
    fn turn_cost(&self) -> C {
        if self.step == 1 {
            self.costs.turn
        } else {
            self.costs.turn.times(self.step as u32)
        }
    }

    /// The grid.
    pub fn grid(&self) -> &'a GridMap {
        self.grid
    }

    /// The collision checker.
    pub fn checker(&self) -> &'a PoseChecker {
        self.checker
    }

    /// The action costs.
    pub fn costs(&self) -> LatticeCosts<C> {
        self.costs
    }

    /// The admissible Euclidean heuristic to `goal`.
    pub fn euclidean(&self, goal: Cell) -> LatticeEuclidean<C> {
        let i = goal.index();
        let s = self.grid.stride();
        let scale = (0..HEADINGS)
            .map(|h| self.costs.forward[h].to_f64() / primitive_length(h))
            .fold(f64::INFINITY, f64::min);
        LatticeEuclidean {
            stride: s,
            gx: (i % s) as f64,
            gy: (i / s) as f64,
            scale: scale.max(0.0),
            integral: C::from_f64(0.5).map(Cost::to_f64) != Some(0.5),
            _c: core::marker::PhantomData,
        }
    }

    /// Every heading at `cell` whose pose is free, as states.
    pub fn poses_at(&self, cell: Cell) -> impl Iterator<Item = LatticePose> + '_ {
        (0..HEADINGS as u8)
            .step_by(self.step)
            .map(move |heading| LatticePose { cell, heading })
            .filter(move |p| self.is_valid_node(*p))
    }

    /// The target of the forward move from `from`, if it stays on the map.
    #[inline]
    fn forward_target(&self, from: Cell, h: usize) -> Option<Cell> {
        let s = self.grid.stride();
        let i = from.index();
        // The checker's field counts the map's outside as obstacles (border cells hold 0), so
        // a cell at least 2.5 from every obstacle is at least 2 cells inside the map: every
        // primitive (at most 2 cells per axis) stays on it, and no division is needed.
        if self.checker.field().raw().get(i).is_some_and(|&d| d >= 2.5) {
            return Some(Cell::from_index((i as isize + self.deltas[h]) as usize));
        }
        let (px, py) = ((i % s) as i64, (i / s) as i64);
        let (dx, dy) = PRIMITIVES[h];
        let (nx, ny) = (px + i64::from(dx), py + i64::from(dy));
        (nx >= 1
            && ny >= 1
            && nx <= i64::from(self.grid.width())
            && ny <= i64::from(self.grid.height()))
        .then(|| Cell::from_index((i as isize + self.deltas[h]) as usize))
    }

    #[inline]
    fn forward_ok(&self, from: Cell, to: Cell, h: usize) -> bool {
        self.grid.is_free(to) && self.checker.move_free(from, to, h)
    }

    /// Pushes the forward move of heading `h` out of `c` when it stays on the map and the
    /// body's sweep is free (the pose at `c` is checked by the caller).
    #[inline(always)]
    fn push_forward(&self, c: Cell, h: usize, out: &mut Vec<(LatticePose, C)>) {
        if let Some(to) = self.forward_target(c, h) {
            if self.forward_ok(c, to, h) {
                out.push((
                    LatticePose {
                        cell: to,
                        heading: h as u8,
                    },
                    self.costs.forward[h],
                ));
            }
        }
    }

    fn in_map(&self, c: Cell) -> bool {
        self.grid.contains(c)
    }
}

impl<C: Cost> SearchSpace for LatticeSpace<'_, C> {
    type Node = LatticePose;
    type Cost = C;

    #[inline]
    fn successors(&self, node: LatticePose, out: &mut Vec<(LatticePose, C)>) {
        let c = node.cell;
        if node.is_unheaded() {
            if self.unheaded && self.in_map(c) && self.grid.is_free(c) {
                for h in (0..HEADINGS).step_by(self.step) {
                    if self.checker.pose_free(c, h) {
                        self.push_forward(c, h, out);
                    }
                }
            }
            return;
        }
        let h = node.heading as usize % HEADINGS;
        if !self.checker.pose_free(c, h) {
            return;
        }
        self.push_forward(c, h, out);
        let st = self.step;
        let left = (h + st) % HEADINGS;
        if self.turn_ok(c, h) {
            out.push((
                LatticePose {
                    cell: c,
                    heading: left as u8,
                },
                self.turn_cost(),
            ));
        }
        let right = (h + HEADINGS - st) % HEADINGS;
        if self.turn_ok(c, right) {
            out.push((
                LatticePose {
                    cell: c,
                    heading: right as u8,
                },
                self.turn_cost(),
            ));
        }
    }

    fn edge_cost(&self, from: LatticePose, to: LatticePose) -> Option<C> {
        if !self.is_valid_node(from) || !self.is_valid_node(to) {
            return None;
        }
        let mut buf = Vec::with_capacity(3);
        self.successors(from, &mut buf);
        buf.into_iter().find(|&(n, _)| n == to).map(|(_, c)| c)
    }

    fn is_valid_node(&self, node: LatticePose) -> bool {
        if node.is_unheaded() {
            return self.unheaded
                && self.in_map(node.cell)
                && self.grid.is_free(node.cell)
                && (0..HEADINGS)
                    .step_by(self.step)
                    .any(|h| self.checker.pose_free(node.cell, h));
        }
        (node.heading as usize) < HEADINGS
            && (node.heading as usize) % self.step == 0
            && self.in_map(node.cell)
            && self.grid.is_free(node.cell)
            && self.checker.pose_free(node.cell, node.heading as usize)
    }
}

impl<C: Cost> DenseSpace for LatticeSpace<'_, C> {
    #[inline(always)]
    fn node_bound(&self) -> usize {
        self.grid.padded_len() * (HEADINGS + usize::from(self.unheaded))
    }
    #[inline(always)]
    fn index(&self, node: LatticePose) -> usize {
        if node.is_unheaded() {
            // After every headed pose (only states of a space with unheaded starts).
            self.grid.padded_len() * HEADINGS + node.cell.index()
        } else {
            node.cell.index() * HEADINGS + node.heading as usize
        }
    }
    #[inline(always)]
    fn node(&self, index: usize) -> LatticePose {
        let headed = self.grid.padded_len() * HEADINGS;
        if index >= headed {
            return LatticePose::unheaded(Cell::from_index(index - headed));
        }
        LatticePose {
            cell: Cell::from_index(index / HEADINGS),
            heading: (index % HEADINGS) as u8,
        }
    }

    /// Names the slots of the node itself, of its turns (the neighbouring headings of its
    /// cell) and of its forward move, and prefetches the distance-field values of its cell
    /// (the pose and turn checks) and of the move's target, and the target's free flag.
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        let (cell, h) = (index / HEADINGS, index % HEADINGS);
        if cell >= self.grid.padded_len() {
            return; // an unheaded pose
        }
        let base = cell * HEADINGS;
        slot(index);
        slot(base + (h + self.step) % HEADINGS);
        slot(base + (h + HEADINGS - self.step) % HEADINGS);
        let to = cell.wrapping_add_signed(self.deltas[h]);
        slot(to.wrapping_mul(HEADINGS).wrapping_add(h));
        let field = self.checker.field().raw().as_ptr();
        adfa_search_core::prefetch(field.wrapping_add(cell));
        adfa_search_core::prefetch(field.wrapping_add(to));
        adfa_search_core::prefetch(self.grid.raw().as_ptr().wrapping_add(to));
    }
}

impl<C: Cost> Predecessors for LatticeSpace<'_, C> {
    fn predecessors(&self, node: LatticePose, out: &mut Vec<(LatticePose, C)>) {
        if node.is_unheaded() {
            return; // nothing enters an unheaded pose
        }
        let h = node.heading as usize % HEADINGS;
        let c = node.cell;
        if !self.checker.pose_free(c, h) {
            return;
        }
        // Forward move into `node`: from the cell one primitive behind, same heading.
        let back = (h + HEADINGS / 2) % HEADINGS;
        if let Some(from) = self.forward_target(c, back) {
            if self.forward_ok(from, c, h) {
                out.push((
                    LatticePose {
                        cell: from,
                        heading: h as u8,
                    },
                    self.costs.forward[h],
                ));
                if self.unheaded && h % self.step == 0 && self.grid.is_free(from) {
                    out.push((LatticePose::unheaded(from), self.costs.forward[h]));
                }
            }
        }
        // Turns are symmetric: the same sweep in either direction.
        let st = self.step;
        let right = (h + HEADINGS - st) % HEADINGS;
        if self.turn_ok(c, right) {
            out.push((
                LatticePose {
                    cell: c,
                    heading: right as u8,
                },
                self.turn_cost(),
            ));
        }
        if self.turn_ok(c, h) {
            out.push((
                LatticePose {
                    cell: c,
                    heading: ((h + st) % HEADINGS) as u8,
                },
                self.turn_cost(),
            ));
        }
    }
}
