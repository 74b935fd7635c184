//! [`LatticeCostToGo`]: an obstacle-aware lattice heuristic, a lazy 2D cost-to-go from the goal
//! (reverse resumable A*, Silver 2005).

use crate::headings::{HEADINGS, PRIMITIVES};
use crate::{LatticeEuclidean, LatticePose, LatticeSpace, PoseChecker};
use adfa_grid_maps::{Cell, GridMap};
use adfa_search_core::{Cost, Heuristic, NodeCost, OpenQueue};
use core::cell::RefCell;

/// The layer "every cell costs nothing to enter", for lattice plans without a cost layer.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct NoLayer;

impl<C: Cost> NodeCost<Cell, C> for NoLayer {
    #[inline(always)]
    fn entry_cost(&self, _node: Cell) -> Option<C> {
        Some(C::zero())
    }
}

/// The backward search's state of one cell: its cost and when it was last seen, side by side
/// (one cache line per look-up).
#[derive(Copy, Clone, Debug)]
struct Mark<C> {
    g: C,
    /// `2·generation` = seen (open) this generation, `2·generation + 1` = closed.
    stamp: u32,
}

#[derive(Debug)]
struct Backward<C> {
    cells: Vec<Mark<C>>,
    generation: u32,
    /// Open cells by `g + h` (cell indices fit 32 bits: the engine's node bound is below
    /// `u32::MAX` for every lattice it searches); a bucket queue, as the search is monotone.
    open: OpenQueue<C>,
    goal: Option<Cell>,
    toward: Cell,
    forward: Vec<C>,
    exhausted: bool,
    expansions: u64,
    searches: u64,
}

/// A reusable obstacle-aware heuristic for [`LatticeSpace`] queries: `max(Euclidean, h2d)`,
/// with `h2d` the lazily computed 2D cost-to-go from the goal (admissible and consistent,
/// proof below).
///
///
/// # Admissibility
///
/// The 2D graph has one node per map cell and, from each cell `u`, one move per lattice
/// heading `h` to `u + PRIMITIVES[h]`, costing `forward[h] + entry(v)` (the lattice's forward
/// cost of that heading plus the cost layer's entry cost of the target `v`). A cell may be
/// used when it is free on the grid and its distance-field value (the checker's own field) is
/// at least the inscribed radius the checker tests against
/// ([`PoseChecker::may_stand`]); a move needs both ends usable and the target enterable by the
/// layer. `h2d(c)` is the cheapest 2D cost from `c` to the goal cell.
///
/// *Claim*: for every lattice pose `(c, θ)`, `h2d(c)` ≤ the lattice cost from `(c, θ)` to the
/// goal cell (at any heading), with the same costs and the same layer
/// ([`OnCell`](crate::OnCell)).
///
/// *Proof*: take any lattice path `(c0, θ0) → … → (ck, θk)` with `ck` the goal. Every pose on
/// it is a valid lattice node, so the pose is free, so [`PoseChecker::pose_free`] held, which
/// first rejects every cell whose field value is below the inscribed radius (the same test as
/// `may_stand`), and the lattice also needs the cell free on the grid: every cell of the path
/// is usable in 2D. Each step is either a turn in place (same cell, cost `turn + entry(c)`,
/// both ≥ 0) or a forward move `(u, h) → (u + PRIMITIVES[h], h)` costing
/// `forward[h] + entry(v)`, exactly the cost of the 2D move from `u` along `h`, which exists
/// in 2D since both ends are usable and `v` was enterable. Deleting the turns maps the lattice
/// path to a 2D path from `c0` to the goal whose cost is the lattice cost minus the (non-
/// negative) turn costs, so `h2d(c0)` ≤ the lattice cost. ∎
///
/// It is also consistent on the lattice: a forward move changes `h2d` by at most its cost
/// (triangle inequality in 2D, the same move exists there), a turn leaves it unchanged and
/// costs ≥ 0. The maximum with the (consistent) Euclidean heuristic stays consistent, so A*
/// with it returns optimal lattice costs and never reopens.
///
/// *Heading-aware variant* ([`LatticeHeuristic::heading_aware`]): from a pose `(c, θ)` away
/// from the goal, every lattice path first leaves `c`: `k ≥ 0` turns in place (each costing
/// `turn + entry(c)`, and `k` is at least the shorter heading distance from `θ` to the exit
/// heading `θ'`), then the forward move along `θ'` to `c' = c + PRIMITIVES[θ']` costing
/// `forward[θ'] + entry(c')`, then a lattice path from `c'` costing ≥ `h2d(c')`. The minimum
/// over `θ'` of those sums is therefore a lower bound. It is consistent too: for a lattice
/// edge `n → m`, `bound(n) ≤ cost(n, m) + h2d(m)` (the edge itself is one of the ways out, or a
/// turn towards one) and `h2d(m) ≤ bound(m)` (2D triangle inequality), so
/// `bound(n) ≤ cost(n, m) + bound(m)`.
///
/// (An 8-connected grid distance would not do: the lattice's knight moves cost √5 where
/// the grid charges 1 + √2 for the same displacement.)
///
/// # Laziness
///
/// The backward search runs A* from the goal towards the lattice query's start cell (with the
/// Euclidean distance to that cell as its consistent heuristic), and is resumed only until the
/// cell whose estimate is asked for is closed: closed cells carry exact 2D costs. A cell the
/// goal cannot reach is known once the backward open list empties; its estimate is
/// `C::max_value()`. The state lives in flat arrays with generation stamps (no clearing, no
/// hashing); the open list (the engine's bucket queue, [`OpenQueue`]) is reused between queries.
///
/// # Use
///
/// Keep one per map: [`LatticeCostToGo::heuristic`] hands out the heuristic of one query and
/// keeps the backward search while the goal (and the backward target) stay the same, so
/// replans towards the same goal only pay for the cells the earlier searches did not reach.
/// After the map, the layer or the costs change, call [`LatticeCostToGo::reset`] (the next
/// query starts a fresh backward search; a lazy one costs about two point A* searches of the
/// same query: 41 ms against 21 ms for the bench's three long ost100d queries).
///
/// Memory: one cost and one stamp per padded cell (8 bytes for `u32`, 16 for `f64`), plus the
/// open list. Nothing is allocated per expansion once it has grown.
///
/// ```
/// use adfa_footprint::{CellGoal, Footprint, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace, NoLayer, PoseChecker};
/// use adfa_grid_maps::GridMap;
/// use adfa_search_core::{Engine, SearchParams};
/// let mut grid = GridMap::new(40, 30).unwrap();
/// for y in 0..24 { grid.set_free(20, y, false).unwrap(); } // a wall with a gap at the top
/// let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
/// let checker = PoseChecker::new(&grid, &fp).unwrap();
/// let space = LatticeSpace::new(&grid, &checker, LatticeCosts::unit(0.25)).unwrap();
/// let start = LatticePose { cell: grid.cell(5, 5).unwrap(), heading: 0 };
/// let goal = grid.cell(34, 5).unwrap();
/// let ctg = LatticeCostToGo::new(&grid);
/// let h = ctg.heuristic(&space, NoLayer, goal, start.cell);
/// let fast = Engine::new().search(&space, start, &CellGoal(goal), &h, &SearchParams::astar()).unwrap();
/// let slow = Engine::new()
///     .search(&space, start, &CellGoal(goal), &space.euclidean(goal), &SearchParams::astar())
///     .unwrap();
/// assert_eq!(fast.path.as_ref().map(|p| p.cost), slow.path.as_ref().map(|p| p.cost));
/// assert!(fast.stats.expanded < slow.stats.expanded);
/// ```
#[derive(Debug)]
pub struct LatticeCostToGo<C> {
    inner: RefCell<Backward<C>>,
    stride: usize,
    width: i64,
    height: i64,
}

impl<C: Cost> LatticeCostToGo<C> {
    /// Storage for the cost-to-go on `grid` (nothing is searched yet).
    pub fn new(grid: &GridMap) -> Self {
        let n = grid.padded_len();
        LatticeCostToGo {
            inner: RefCell::new(Backward {
                cells: vec![
                    Mark {
                        g: C::zero(),
                        stamp: 0
                    };
                    n
                ],
                generation: 1,
                open: OpenQueue::new(),
                goal: None,
                toward: Cell::from_index(0),
                forward: Vec::new(),
                exhausted: false,
                expansions: 0,
                searches: 0,
            }),
            stride: grid.stride(),
            width: i64::from(grid.width()),
            height: i64::from(grid.height()),
        }
    }

    /// Forgets the backward search (call after the map, the layer or the costs changed; also
    /// cheap: one generation step, no clearing).
    pub fn reset(&mut self) {
        self.inner.get_mut().restart();
    }

    /// Cells expanded by the backward searches since construction (all queries).
    pub fn expansions(&self) -> u64 {
        self.inner.borrow().expansions
    }

    /// Backward searches started since construction (a query towards a kept goal starts none).
    pub fn searches(&self) -> u64 {
        self.inner.borrow().searches
    }

    /// The heuristic of a lattice query on `space` (with `layer` as the lattice's
    /// [`OnCell`](crate::OnCell) layer, or [`NoLayer`]) to `goal`, started from `start`
    /// (a new backward search heads there). The backward search is kept when the goal and
    /// the forward costs are those of the previous call, even from another start (it keeps
    /// heading for the first start; closed cells stay exact whatever the order, as in
    /// Silver's reverse resumable A*); otherwise it restarts.
    ///
    /// `space` and `layer` must be the ones of the previous calls for the kept search to be
    /// valid (call [`LatticeCostToGo::reset`] when they changed); a grid of another size
    /// than the one given to [`LatticeCostToGo::new`] restarts nothing but makes every
    /// estimate zero (still admissible).
    pub fn heuristic<'h, 'a, L: NodeCost<Cell, C>>(
        &'h self,
        space: &'h LatticeSpace<'a, C>,
        layer: L,
        goal: Cell,
        start: Cell,
    ) -> LatticeHeuristic<'h, 'a, C, L> {
        let grid = space.grid();
        let same_grid = grid.stride() == self.stride
            && i64::from(grid.width()) == self.width
            && i64::from(grid.height()) == self.height;
        let forward: [C; HEADINGS] = space.costs().forward;
        let toward = {
            let mut b = self.inner.borrow_mut();
            let keep = b.goal == Some(goal)
                && b.forward.len() == HEADINGS
                && b.forward.iter().zip(forward.iter()).all(|(a, c)| a == c);
            if !keep && same_grid {
                b.restart();
                b.goal = Some(goal);
                b.toward = start;
                b.forward = forward.to_vec();
                b.searches += 1;
                let gi = goal.index();
                if gi < b.cells.len()
                    && may_use(grid, space.checker(), goal)
                    && layer.entry_cost(goal).is_some()
                {
                    let generation = b.generation;
                    b.cells[gi] = Mark {
                        g: C::zero(),
                        stamp: 2 * generation,
                    };
                    let k = self.back_h(goal, start, space);
                    b.open.push(k, C::zero(), gi as u32);
                } else {
                    b.exhausted = true;
                }
            }
            b.toward
        };
        LatticeHeuristic {
            ctg: self,
            space,
            layer,
            euclid: space.euclidean(goal),
            back: space.euclidean(toward),
            forward,
            turn_action: if space.heading_step() > 1 {
                space.costs().turn.times(space.heading_step() as u32)
            } else {
                space.costs().turn
            },
            goal,
            valid: same_grid,
            leave: false,
        }
    }

    /// Euclidean distance from `c` to the backward target, scaled and floored like
    /// [`LatticeEuclidean`] (consistent on the 2D graph). (The exact free-space cost of the
    /// 16 moves, a maximum of 16 dual planes, is up to 2.7 % larger: measured, it saved 2 % of
    /// the backward expansions on ost100d and cost 5 % more instructions in all.)
    fn back_h(&self, c: Cell, toward: Cell, space: &LatticeSpace<'_, C>) -> C {
        space.euclidean(toward).estimate(LatticePose {
            cell: c,
            heading: 0,
        })
    }

    #[inline(always)]
    fn xy(&self, i: usize) -> (i64, i64) {
        ((i % self.stride) as i64 - 1, (i / self.stride) as i64 - 1)
    }
}

#[inline(always)]
fn may_use(grid: &GridMap, checker: &PoseChecker, c: Cell) -> bool {
    grid.is_free(c) && checker.may_stand(c)
}

impl<C: Cost> Backward<C> {
    fn restart(&mut self) {
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 || self.generation >= u32::MAX / 2 {
            self.cells.iter_mut().for_each(|m| m.stamp = 0);
            self.generation = 1;
        }
        self.open.clear();
        self.goal = None;
        self.exhausted = false;
    }
}

/// The heuristic of one lattice query, from [`LatticeCostToGo::heuristic`]: the maximum of
/// the Euclidean heuristic and the lazily computed 2D cost-to-go (admissible, consistent).
#[derive(Debug)]
pub struct LatticeHeuristic<'h, 'a, C, L> {
    ctg: &'h LatticeCostToGo<C>,
    space: &'h LatticeSpace<'a, C>,
    layer: L,
    euclid: LatticeEuclidean<C>,
    back: LatticeEuclidean<C>,
    forward: [C; HEADINGS],
    /// The cost of one turn action of the space (two steps of 22.5° in the 8-heading model).
    turn_action: C,
    goal: Cell,
    valid: bool,
    leave: bool,
}

impl<C: Cost, L: NodeCost<Cell, C>> LatticeHeuristic<'_, '_, C, L> {
    /// The 2D cost-to-go of `cell` (`None`: the goal cannot be reached from it in 2D, so not
    /// on the lattice either), resuming the backward search as far as needed.
    #[inline]
    pub fn cost_to_go(&self, cell: Cell) -> Option<C> {
        if !self.valid {
            return Some(C::zero());
        }
        {
            // The common case, inlined: a closed cell.
            let b = self.ctg.inner.borrow();
            let i = cell.index();
            let m = *b.cells.get(i)?;
            if m.stamp == 2 * b.generation + 1 {
                return Some(m.g);
            }
        }
        self.resume(cell)
    }

    /// [`LatticeHeuristic::cost_to_go`] of a cell not closed yet: resumes the backward search.
    #[inline(never)]
    fn resume(&self, cell: Cell) -> Option<C> {
        let ctg = self.ctg;
        let mut guard = ctg.inner.borrow_mut();
        let b = &mut *guard;
        let i = cell.index();
        if i >= b.cells.len() {
            return None;
        }
        let closed = 2 * b.generation + 1;
        if b.cells[i].stamp == closed {
            return Some(b.cells[i].g);
        }
        if b.exhausted {
            return None;
        }
        let grid = self.space.grid();
        let checker = self.space.checker();
        let field = checker.field().raw();
        let stride = ctg.stride as isize;
        let offsets: [isize; HEADINGS] =
            core::array::from_fn(|h| PRIMITIVES[h].0 as isize + PRIMITIVES[h].1 as isize * stride);
        let back = &self.back;
        let open = 2 * b.generation;
        loop {
            let (open_cells, cells) = (&mut b.open, &b.cells);
            let Some(v) = open_cells.pop_live(|u| cells[u as usize].stamp != closed) else {
                break;
            };
            let v = v as usize;
            if b.cells[v].stamp == closed {
                continue; // stale entry
            }
            b.cells[v].stamp = closed;
            b.expansions += 1;
            let gv = b.cells[v].g;
            let vc = Cell::from_index(v);
            // Every 2D move into `v` pays `entry(v)` (`v` is enterable: it was pushed).
            let extra = self.layer.entry_cost(vc).unwrap_or_else(C::zero);
            let (vx, vy) = ctg.xy(v);
            // The field counts the outside as obstacles: a cell at least 2.5 from every
            // obstacle has all 16 neighbours (at most 2 cells per axis) on the map.
            let interior = field[v] >= 2.5;
            for (h, &(dx, dy)) in PRIMITIVES.iter().enumerate() {
                let (ux, uy) = (vx - i64::from(dx), vy - i64::from(dy));
                if !interior && (ux < 0 || uy < 0 || ux >= ctg.width || uy >= ctg.height) {
                    continue;
                }
                let u = (v as isize - offsets[h]) as usize;
                let st = b.cells[u].stamp;
                if st == closed {
                    continue;
                }
                let uc = Cell::from_index(u);
                if !may_use(grid, checker, uc) {
                    continue;
                }
                let ng = gv.add_saturating(self.forward[h]).add_saturating(extra);
                if st != open || ng < b.cells[u].g {
                    b.cells[u] = Mark { g: ng, stamp: open };
                    // Padded coordinates of `u` are (ux + 1, uy + 1): no division.
                    let k =
                        ng.add_saturating(back.estimate_padded(ux as f64 + 1.0, uy as f64 + 1.0));
                    b.open.push(k, ng, u as u32);
                }
            }
            if v == i {
                return Some(gv);
            }
        }
        b.exhausted = true;
        None
    }
}

impl<C: Cost, L: NodeCost<Cell, C>> LatticeHeuristic<'_, '_, C, L> {
    /// The heading-aware variant: `max(Euclidean, leave bound)` (see [`LatticeCostToGo`]):
    /// fewer expansions (the bench's three long ost100d queries: 657 k against 752 k) but
    /// about six look-ups per estimate instead of one, measured 1.52 G instructions against
    /// 1.07 G for the default `max(Euclidean, h2d(cell))` (`examples/lattice_query.rs` under
    /// callgrind). Truncating the exit search after `K` turns (admissible and consistent,
    /// with `turns(K + 1) + h2d(c)` for the rest) does not pay either: K = 0 expands 727 k for
    /// 1.21 G instructions.
    pub fn heading_aware(mut self) -> Self {
        self.leave = true;
        self
    }

    /// The heading-aware bound (see [`LatticeCostToGo`]): the cheapest way to leave the cell
    /// (turns in place, each paying the space's turn cost plus `entry(c)`, then the forward
    /// move of the exit heading, paying `forward + entry(c')`) plus the 2D cost-to-go of the
    /// cell left to.
    ///
    /// Exits are tried by the number of turns they need, nearest first, and the search stops
    /// once `turns(k) + h2d(c)` reaches the best found: every exit costs at least `h2d(c)`
    /// after its turns (`h2d(c)` is the minimum over the exits, by the backward search's
    /// Bellman equation). Typically two or four look-ups instead of sixteen, for the same
    /// value.
    fn leave_bound(&self, node: LatticePose) -> Option<C> {
        let c = node.cell;
        let here = self.cost_to_go(c)?;
        if node.is_unheaded() {
            // An unheaded start leaves along any heading without turning: the minimum over
            // the exits is `h2d(c)` itself.
            return Some(here);
        }
        // A turn of `k` sixteenths is `ceil(k / step)` turn actions of the space, each
        // paying its turn cost and the cell's entry cost (`OnCell`).
        let step = self.space.heading_step().max(1);
        let per_turn = self
            .layer
            .entry_cost(c)
            .map(|e| self.turn_action.add_saturating(e));
        let h0 = node.heading as usize % HEADINGS;
        let i = c.index();
        let at = Exits {
            i,
            xy: self.ctg.xy(i),
            // The field counts the outside as obstacles: at 2.5 or more from every obstacle,
            // all 16 neighbours (at most 2 cells per axis) are on the map.
            interior: self.space.checker().field().raw()[i] >= 2.5,
        };
        let mut best = self.exit(&at, h0);
        for k in 1..=HEADINGS / 2 {
            let Some(per_turn) = per_turn else {
                break; // the cell cannot be re-entered: no turns
            };
            let turns = per_turn.times(k.div_ceil(step) as u32);
            if best.is_some_and(|b| turns.add_saturating(here) >= b) {
                break;
            }

            for t in [(h0 + k) % HEADINGS, (h0 + HEADINGS - k) % HEADINGS] {
                if let Some(a) = self.exit(&at, t) {
                    let v = turns.add_saturating(a);
                    if best.is_none_or(|b| v < b) {
                        best = Some(v);
                    }
                }
                if k == HEADINGS / 2 {
                    break; // both sides name the same heading
                }
            }
        }
        best
    }

    /// The cost of leaving the cell by the forward move of heading `t` and going on in 2D:
    /// `forward[t] + entry(c') + h2d(c')` for `c' = c + PRIMITIVES[t]`, `None` when `c'` is
    /// off the map, unusable, not enterable or cannot reach the goal.
    #[inline]
    fn exit(&self, at: &Exits, t: usize) -> Option<C> {
        let (dx, dy) = PRIMITIVES[t];
        if !at.interior {
            let (nx, ny) = (at.xy.0 + i64::from(dx), at.xy.1 + i64::from(dy));
            if nx < 0 || ny < 0 || nx >= self.ctg.width || ny >= self.ctg.height {
                return None;
            }
        }
        let stride = self.ctg.stride as isize;
        let n = Cell::from_index((at.i as isize + dx as isize + dy as isize * stride) as usize);
        let e = self.layer.entry_cost(n)?;
        if !may_use(self.space.grid(), self.space.checker(), n) {
            return None;
        }
        let rest = self.cost_to_go(n)?;
        Some(self.forward[t].add_saturating(e).add_saturating(rest))
    }
}

/// The cell a leave bound starts from: padded index, map coordinates, and whether every
/// neighbour is on the map.
struct Exits {
    i: usize,
    xy: (i64, i64),
    interior: bool,
}

impl<C: Cost, L: NodeCost<Cell, C>> Heuristic<LatticePose, C> for LatticeHeuristic<'_, '_, C, L> {
    #[inline]
    fn estimate(&self, node: LatticePose) -> C {
        if node.cell == self.goal {
            return C::zero();
        }
        if !self.valid {
            return self.euclid.estimate(node);
        }
        // Both bounds dominate the Euclidean one, so the maximum with it is the bound itself:
        // every 2D move costs at least `scale` times its length (the scale is the cheapest
        // forward cost per cell), so `h2d(c) ≥ scale·|c − goal|` (triangle inequality), and
        // the leave bound is `h2d` of a neighbour plus at least the 2D move there, so
        // `≥ h2d(c)`. (A cell without a way out has no 2D cost-to-go either.)
        let bound = if self.leave {
            self.leave_bound(node)
        } else {
            self.cost_to_go(node.cell)
        };
        bound.unwrap_or_else(C::max_value)
    }

    /// Prefetches the cost-to-go of the cell the node's forward move enters (its turns stay
    /// on its own cell, whose value was read when it was pushed).
    #[inline(always)]
    fn prefetch_around(&self, node: LatticePose) {
        if node.is_unheaded() {
            return;
        }
        let (dx, dy) = PRIMITIVES[node.heading as usize % HEADINGS];
        let to = node
            .cell
            .index()
            .wrapping_add_signed(dx as isize + dy as isize * self.ctg.stride as isize);
        // A hint only: any address may be prefetched (off-map targets included).
        let b = self.ctg.inner.borrow();
        adfa_search_core::prefetch(b.cells.as_ptr().wrapping_add(to));
    }
}
