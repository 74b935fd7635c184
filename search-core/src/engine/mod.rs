//! The reusable best-first engine behind A*, weighted A*, Dijkstra and the anytime drivers.
//!
//! State per node is one 16-byte `Slot` (for `f64` costs): `g`, the parent's slot and a
//! generation stamp. Stamps make "forget the last query" an increment instead of a clear, so
//! a warm engine answers a query without touching memory it does not visit and without
//! allocating.
//!
//! The open list (`open`) is a bucket queue while the search stays monotone (A* with a
//! consistent heuristic, Dijkstra with integer costs): a bucket per value of `f` for integer
//! costs, per narrow range of `f` for floats. Anything else (weighted A*, an inconsistent
//! heuristic, edge costs too large for the bucket window) moves it to a 4-ary heap. All of
//! them pop in the same order, so expansions never depend on which one ran.
//!
//! The loop reads each node's successors through
//! [`SearchSpace::successors_padded`](crate::SearchSpace::successors_padded) (a space may
//! pad the list with self-loops, which are never taken, to give the loop one trip count), and
//! before expanding a node it asks the space to
//! [prefetch](crate::DenseSpace::prefetch_successors) around the node the open list will
//! return next, so the cache misses of consecutive expansions overlap.

mod buckets;
mod heap;
mod open;
mod queue;

use crate::{
    Budget, BudgetLimit, Cost, DenseSpace, Goal, Heuristic, Observer, SearchError, SearchOutcome,
    SearchResult, SearchStats, SearchStatus,
};
pub(crate) use heap::Entry;
use open::OpenList;
pub use queue::OpenQueue;
use std::time::Instant;

pub use crate::outcome::Path;

/// What the engine does when it finds a cheaper path to an already expanded node.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default)]
pub enum ClosedPolicy {
    /// Keep the node closed (weighted A* keeps its ε bound without reopening; with a
    /// consistent heuristic and ε = 1 this never happens).
    #[default]
    Ignore,
    /// Put it back on the open list (needed for inconsistent heuristics to stay optimal).
    Reopen,
    /// Record the cheaper cost and remember the node as inconsistent (ARA*), to be reinserted
    /// when the next iteration starts.
    Inconsistent,
}

/// Options of one search.
#[derive(Clone, Debug)]
pub struct SearchParams {
    /// Heuristic weight ε ≥ 1: `f = g + ε·h`. 1 is A*.
    pub weight: f64,
    /// Limits.
    pub budget: Budget,
    /// Handling of cheaper paths to closed nodes.
    pub closed: ClosedPolicy,
}

impl Default for SearchParams {
    fn default() -> Self {
        SearchParams {
            weight: 1.0,
            budget: Budget::unlimited(),
            closed: ClosedPolicy::Ignore,
        }
    }
}

impl SearchParams {
    /// A* (ε = 1) without limits.
    pub fn astar() -> Self {
        SearchParams::default()
    }

    /// Weighted A* with heuristic weight `weight`.
    pub fn weighted(weight: f64) -> Self {
        SearchParams {
            weight,
            ..SearchParams::default()
        }
    }

    /// Replaces the budget.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// Replaces the closed-node policy.
    pub fn with_closed(mut self, closed: ClosedPolicy) -> Self {
        self.closed = closed;
        self
    }
}

/// Search state of one node.
#[derive(Copy, Clone, Debug)]
pub(crate) struct Slot<C> {
    pub g: C,
    pub parent: u32,
    pub stamp: u32,
}

/// Grows `slots` to at least `nodes` entries (new ones unseen).
///
/// The first allocation takes zeroed memory where the cost type allows it
/// ([`zeroed_slots`]): the operating system hands out zero pages on first touch, so a first
/// query on a large space pays only for the pages it visits. (A 16-heading lattice of a
/// 1024² map has 268 MB of slots; writing them all was about 150 ms of a fresh engine's
/// first query.)
fn reserve_slots<C: Cost>(slots: &mut Vec<Slot<C>>, nodes: usize) {
    if slots.capacity() == 0 {
        if let Some(zeroed) = zeroed_slots(nodes) {
            *slots = zeroed;
            return;
        }
    }
    if slots.len() < nodes {
        slots.resize(
            nodes,
            Slot {
                g: C::zero(),
                parent: NO_PARENT,
                stamp: 0,
            },
        );
    }
}

/// `n` unseen slots in zeroed memory, for the cost types whose all-zero bytes are a value
/// (the primitive types [`Cost`] is implemented for): a zeroed slot has `g = 0`, parent 0 and
/// stamp 0, which no query uses (stamps start at 2), so it is unseen. `None` for other cost
/// types, for no slots, or when the allocation fails (the caller's `resize` then reports it
/// as usual).
fn zeroed_slots<C: Cost>(n: usize) -> Option<Vec<Slot<C>>> {
    use core::any::TypeId;
    let c = TypeId::of::<C>();
    let primitive = [
        TypeId::of::<u16>(),
        TypeId::of::<u32>(),
        TypeId::of::<u64>(),
        TypeId::of::<usize>(),
        TypeId::of::<i32>(),
        TypeId::of::<i64>(),
        TypeId::of::<f32>(),
        TypeId::of::<f64>(),
    ]
    .contains(&c);
    if !primitive || n == 0 {
        return None;
    }
    let layout = std::alloc::Layout::array::<Slot<C>>(n).ok()?;
    // SAFETY: the layout's size is not zero (`n > 0` slots of at least 8 bytes).
    let p = unsafe { std::alloc::alloc_zeroed(layout) }.cast::<Slot<C>>();
    if p.is_null() {
        return None;
    }
    // SAFETY: `p` comes from the global allocator with the layout of `n` slots (the layout a
    // `Vec` of capacity `n` frees with); all `n` are initialised, since all-zero bytes are a
    // valid `Slot<C>` for these primitive `C` (padding included).
    Some(unsafe { Vec::from_raw_parts(p, n, n) })
}

/// Grows `slots` past index `i` (doubling, up to the space's bound), or says why `i` is
/// not a slot.
#[cold]
#[inline(never)]
fn grow_slots_for<S: DenseSpace>(
    slots: &mut Vec<Slot<S::Cost>>,
    space: &S,
    i: usize,
) -> Result<(), SearchError> {
    let bound = space.node_bound();
    if i >= bound || i >= u32::MAX as usize - 1 {
        return Err(SearchError::IndexOutOfBounds { index: i, bound });
    }
    let grow = (i + 1).max(slots.len() * 2).min(bound);
    reserve_slots(slots, grow);
    Ok(())
}

/// A cheaper path to the expanded node in slot `j` (only inconsistent heuristics or ε > 1
/// get here): applies the closed-node policy and says whether to put the node back on the
/// open list.
#[cold]
#[inline(never)]
fn reopen_closed<C: Cost>(
    policy: ClosedPolicy,
    t: &mut Slot<C>,
    g: C,
    parent: u32,
    j: u32,
    inconsistent: &mut Vec<u32>,
    stats: &mut SearchStats,
) -> bool {
    match policy {
        ClosedPolicy::Ignore => false,
        ClosedPolicy::Reopen => {
            stats.reopened += 1;
            true
        }
        ClosedPolicy::Inconsistent => {
            stats.reopened += 1;
            t.g = g;
            t.parent = parent;
            inconsistent.push(j);
            false
        }
    }
}

/// What one run of the best-first loop reads and fills: the space, the goal and the
/// heuristic, the parameters, the observer, and the counters and best node carried across
/// the iterations of one query.
pub(crate) struct LoopRun<'a, S, G: ?Sized, H, O, C> {
    pub(crate) space: &'a S,
    pub(crate) goal: &'a G,
    pub(crate) heuristic: &'a H,
    pub(crate) params: &'a SearchParams,
    pub(crate) observer: &'a mut O,
    pub(crate) stats: &'a mut SearchStats,
    pub(crate) best: &'a mut Option<(C, u32)>,
}

/// Why the inner loop stopped.
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
pub(crate) enum LoopEnd {
    Goal(u32),
    Exhausted,
    Budget(BudgetLimit),
}

/// A reusable best-first search engine.
///
/// Create one, keep it, and run many queries: its buffers grow to the largest query seen and
/// are then reused (zero allocations per query once warm). Works on any [`DenseSpace`]; wrap
/// other spaces in [`HashIndexed`](crate::HashIndexed).
///
/// ```
/// use adfa_search_core::{Engine, SearchParams, SearchSpace, DenseSpace, Target, ZeroHeuristic};
/// /// A ring of 10 nodes, edges i → i+1 (cost 1) and i → i+3 (cost 2).
/// struct Ring;
/// impl SearchSpace for Ring {
///     type Node = usize;
///     type Cost = u32;
///     fn successors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
///         out.push(((n + 1) % 10, 1));
///         out.push(((n + 3) % 10, 2));
///     }
/// }
/// impl DenseSpace for Ring {
///     fn node_bound(&self) -> usize { 10 }
///     fn index(&self, n: usize) -> usize { n }
///     fn node(&self, i: usize) -> usize { i }
/// }
/// let mut engine = Engine::new();
/// let r = engine.search(&Ring, 0, &Target(7), &ZeroHeuristic, &SearchParams::astar()).unwrap();
/// let path = r.solution().unwrap();
/// assert_eq!(path.cost, 5); // 0 → 3 → 6 → 7 or 0 → 3 → 4 → 7
/// assert_eq!(path.nodes.len(), 4);
/// ```
#[derive(Debug)]
pub struct Engine<N, C: Cost> {
    pub(crate) slots: Vec<Slot<C>>,
    /// Stamp of nodes open (seen) in the current iteration; `current + 1` marks closed ones.
    /// No slot's stamp exceeds `current + 1` (stamps only grow, and the wrap-around resets
    /// them all), so `stamp >= query_base` says "seen in this query".
    pub(crate) current: u32,
    /// Stamps in `query_base..current` belong to earlier iterations of this query: their `g`
    /// is valid, they are neither open nor closed now.
    pub(crate) query_base: u32,
    /// The open list (buckets while the search is monotone, a heap otherwise).
    pub(crate) open: OpenList,
    pub(crate) successors: Vec<(N, C)>,
    pub(crate) inconsistent: Vec<u32>,
    pub(crate) start_slot: u32,
}

impl<N: Copy + core::fmt::Debug, C: Cost> Default for Engine<N, C> {
    fn default() -> Self {
        Self::new()
    }
}

/// Stamps at or above this value trigger a full reset of the slot stamps.
const STAMP_LIMIT: u32 = u32::MAX - 1024;
const NO_PARENT: u32 = u32::MAX;

impl<N: Copy + core::fmt::Debug, C: Cost> Engine<N, C> {
    /// Whether this cost type's keys go to the exact (integer) bucket queue.
    const EXACT: bool = C::BUCKET_SHIFT == 0;

    /// An empty engine; it sizes itself on first use.
    ///
    /// Memory: one slot per node of the largest space searched (16 bytes for `f64` costs on
    /// a dense space: 16 bytes per padded grid cell), plus the open list (16 bytes per entry, 8
    /// for integer costs while on buckets).
    pub fn new() -> Self {
        Engine {
            slots: Vec::new(),
            current: 2,
            query_base: 2,
            open: OpenList::new(C::BUCKET_SHIFT),
            successors: Vec::new(),
            inconsistent: Vec::new(),
            start_slot: 0,
        }
    }

    /// An engine with slot storage for `nodes` nodes already allocated.
    pub fn with_capacity(nodes: usize) -> Self {
        let mut e = Self::new();
        e.reserve_slots(nodes);
        e
    }

    /// Bytes of per-node search state (one slot): 16 for `f64` and `u64` costs.
    pub const fn bytes_per_node() -> usize {
        core::mem::size_of::<Slot<C>>()
    }

    fn reserve_slots(&mut self, nodes: usize) {
        reserve_slots(&mut self.slots, nodes);
    }

    /// Starts a new query: every slot becomes "unseen" without being touched.
    pub(crate) fn begin_query(&mut self, bound: usize) {
        if self.current >= STAMP_LIMIT {
            for s in &mut self.slots {
                s.stamp = 0;
            }
            self.current = 0;
        }
        self.current += 2;
        self.query_base = self.current;
        self.open.clear();
        self.inconsistent.clear();
        self.reserve_slots(bound.min(u32::MAX as usize - 1));
    }

    /// Starts a new iteration of the same query (anytime drivers): g values stay valid,
    /// nothing is open or closed any more. Collect the open entries before calling it.
    pub(crate) fn begin_iteration(&mut self) {
        if self.current >= STAMP_LIMIT {
            // Keep g valid: collapse every stamp of this query onto the new base.
            let (base, cur) = (self.query_base, self.current);
            for s in &mut self.slots {
                s.stamp = if s.stamp >= base && s.stamp <= cur + 1 {
                    2
                } else {
                    0
                };
            }
            self.query_base = 2;
            self.current = 2;
        }
        self.current += 2;
        self.open.clear();
    }

    /// The slot of `node`: always below `self.slots.len()` (the slots grow, up to the
    /// space's bound, when the index lies past them), so callers may index without a check.
    #[inline(always)]
    fn slot_of<S: DenseSpace<Node = N, Cost = C>>(
        &mut self,
        space: &S,
        node: N,
    ) -> Result<u32, SearchError> {
        let i = space.index(node);
        if i >= self.slots.len() {
            grow_slots_for(&mut self.slots, space, i)?;
        }
        Ok(i as u32)
    }

    /// Puts a node on the open list with cost `g` (first call of a query: the start).
    pub(crate) fn seed<S, H>(
        &mut self,
        space: &S,
        node: N,
        g: C,
        heuristic: &H,
        weight: f64,
    ) -> Result<u32, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        H: Heuristic<N, C>,
    {
        let slot = self.slot_of(space, node)?;
        let cur = self.current;
        let s = &mut self.slots[slot as usize];
        s.g = g;
        s.parent = NO_PARENT;
        s.stamp = cur;
        let f = g.add_saturating(heuristic.estimate(node).weighted(weight));
        self.open
            .push(Entry::new(f.key(), g.tie_key(), slot), Self::EXACT);
        Ok(slot)
    }

    /// The best-first loop: expands until a goal is expanded, the open list empties or the
    /// budget ends. Expansions already counted in `run.stats` (earlier iterations of the same
    /// query) count against the budget's expansion limit.
    #[inline]
    pub(crate) fn run_loop<S, G, H, O>(
        &mut self,
        run: LoopRun<'_, S, G, H, O, C>,
    ) -> Result<LoopEnd, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        G: Goal<N> + ?Sized,
        H: Heuristic<N, C>,
        O: Observer<N, C>,
    {
        // A* and Dijkstra get a loop without the weighting: for integer costs it is a float
        // multiply and two conversions on the way to every push.
        let LoopRun {
            space,
            goal,
            heuristic,
            params,
            observer,
            stats,
            best,
        } = run;
        if params.weight == 1.0 {
            self.run_loop_weighted::<false, _, _, _, _>(
                space, goal, heuristic, params, observer, stats, best,
            )
        } else {
            self.run_loop_weighted::<true, _, _, _, _>(
                space, goal, heuristic, params, observer, stats, best,
            )
        }
    }

    /// [`run_loop`](Self::run_loop) with `f = g + ε·h` when `WEIGHTED`, `g + h` otherwise.
    /// (The arguments stay apart here: references passed inside a struct lose their
    /// no-alias facts, which cost 1.5 % more instructions in grid A*, by callgrind.)
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn run_loop_weighted<const WEIGHTED: bool, S, G, H, O>(
        &mut self,
        space: &S,
        goal: &G,
        heuristic: &H,
        params: &SearchParams,
        observer: &mut O,
        stats: &mut SearchStats,
        best: &mut Option<(C, u32)>,
    ) -> Result<LoopEnd, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        G: Goal<N> + ?Sized,
        H: Heuristic<N, C>,
        O: Observer<N, C>,
    {
        let weight = params.weight;
        let max_expansions = params.budget.max_expansions.unwrap_or(u64::MAX);
        // Callers resolve relative limits when their search starts (`Budget::resolve`).
        debug_assert!(params.budget.time_limit.is_none(), "unresolved budget");
        let clocked = params.budget.deadline_at.is_some() || params.budget.cancel.is_some();
        let track_best = clocked || params.budget.max_expansions.is_some();
        let cur = self.current;
        let closed = cur + 1;
        let base = self.query_base;
        let reopens = params.closed == ClosedPolicy::Reopen;
        let mut succ = core::mem::take(&mut self.successors);
        let end = loop {
            // Without reopening, a closed node stays closed for the rest of the iteration, so
            // the bucket queues may drop its stale entries in bulk (exactly the ones skipped
            // below).
            let slots = &self.slots;
            let popped = self
                .open
                .pop(|j| reopens || slots[j as usize].stamp == cur, Self::EXACT);
            let Some(entry) = popped else {
                break LoopEnd::Exhausted;
            };
            let slot = entry.slot();
            let s = self.slots[slot as usize];
            if s.stamp != cur {
                // Stale: the node was closed through a cheaper entry. (A cheaper entry of the
                // same node has a smaller f, as h is fixed per node, so it always pops first.)
                continue;
            }
            if stats.expanded >= max_expansions {
                self.open.push(entry, Self::EXACT); // keep it for a later run
                break LoopEnd::Budget(BudgetLimit::Expansions);
            }
            if clocked && stats.expanded % crate::budget::CHECK_INTERVAL == 0 {
                if let Some(limit) = params.budget.interrupted() {
                    self.open.push(entry, Self::EXACT);
                    break LoopEnd::Budget(limit);
                }
            }
            self.slots[slot as usize].stamp = closed;
            stats.expanded += 1;
            // Start loading what the next expansion reads while this one runs.
            if let Some(next) = self.open.peek_slot(Self::EXACT) {
                let slots = self.slots.as_ptr();
                space.prefetch_successors(next as usize, &mut |i| {
                    crate::prefetch(slots.wrapping_add(i));
                });
                heuristic.prefetch_around(space.node(next as usize));
            }
            let node = space.node(slot as usize);
            observer.on_expand(node, s.g);
            if goal.is_goal(node) {
                break LoopEnd::Goal(slot);
            }
            if track_best {
                let h = heuristic.estimate(node);
                match best {
                    Some((bh, _)) if *bh <= h => {}
                    _ => *best = Some((h, slot)),
                }
            }
            succ.clear();
            space.successors_padded(node, &mut succ);
            // The slots through a local slice: its pointer and length are read once per
            // expansion (through `self.slots` they were reloaded from the engine for every
            // successor, as the open list's writes might alias them). Re-taken after the
            // rare growth.
            let mut slot_view = self.slots.as_mut_slice();
            for &(m, c) in succ.iter() {
                if !c.is_valid_edge() {
                    self.successors = succ;
                    return Err(SearchError::InvalidEdgeCost {
                        from: format!("{node:?}"),
                        to: format!("{m:?}"),
                        cost: format!("{c}"),
                    });
                }
                let i = space.index(m);
                if i >= slot_view.len() {
                    if let Err(e) = grow_slots_for(&mut self.slots, space, i) {
                        self.successors = succ;
                        return Err(e);
                    }
                    slot_view = self.slots.as_mut_slice();
                }
                let j = i as u32;
                let ng = s.g.add_saturating(c);
                // SAFETY: `i < slot_view.len()`, checked (and grown to) just above.
                let t = unsafe { slot_view.get_unchecked_mut(i) };
                let stamp = t.stamp;
                // One hard-to-predict branch per successor instead of three: `seen` covers
                // every stamp of this query (earlier iterations, open, closed), whose `g` is
                // valid; an unseen node always improves. `|` on bools does not branch. (No
                // stamp exceeds `closed`, so one comparison covers the range.)
                debug_assert!(
                    stamp <= closed,
                    "stamp {stamp} above the closed mark {closed}"
                );
                let seen = stamp >= base;
                if !(!seen | (ng < t.g)) {
                    continue;
                }
                if stamp == closed
                    && !reopen_closed(params.closed, t, ng, slot, j, &mut self.inconsistent, stats)
                {
                    continue;
                }
                t.stamp = cur;
                t.g = ng;
                t.parent = slot;
                let h = heuristic.estimate(m);
                let f = ng.add_saturating(if WEIGHTED { h.weighted(weight) } else { h });
                self.open
                    .push(Entry::new(f.key(), ng.tie_key(), j), Self::EXACT);
                stats.generated += 1;
                observer.on_generate(m, node, ng);
            }
        };
        self.successors = succ;
        Ok(end)
    }

    /// Writes the path from the query's start to `slot` into `out` (cleared first).
    pub(crate) fn write_path<S: DenseSpace<Node = N, Cost = C>>(
        &self,
        space: &S,
        slot: u32,
        out: &mut Vec<N>,
    ) {
        out.clear();
        let mut s = slot;
        loop {
            out.push(space.node(s as usize));
            let p = self.slots[s as usize].parent;
            if p == NO_PARENT || out.len() > self.slots.len() {
                break;
            }
            s = p;
        }
        out.reverse();
    }

    /// The cost recorded for `slot` in this query.
    #[inline]
    pub(crate) fn g(&self, slot: u32) -> C {
        self.slots[slot as usize].g
    }

    /// Runs one best-first search and writes the path into `path` (cleared first).
    ///
    /// Allocates nothing once the engine and `path` have grown to the query's size.
    ///
    /// # Errors
    /// [`SearchError::InvalidWeight`] for ε that is NaN or below 1, and the errors of the
    /// space: invalid start, invalid edge cost, index out of bounds.
    #[allow(clippy::too_many_arguments)]
    pub fn search_into<S, G, H, O>(
        &mut self,
        space: &S,
        start: N,
        goal: &G,
        heuristic: &H,
        params: &SearchParams,
        path: &mut Vec<N>,
        observer: &mut O,
    ) -> Result<SearchOutcome<N, C>, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        G: Goal<N> + ?Sized,
        H: Heuristic<N, C>,
        O: Observer<N, C>,
    {
        let t0 = Instant::now();
        // A relative time limit counts from here.
        let resolved;
        let params = if params.budget.time_limit.is_some() {
            resolved = SearchParams {
                weight: params.weight,
                budget: params.budget.resolve_at(t0),
                closed: params.closed,
            };
            &resolved
        } else {
            params
        };
        check_weight(params.weight)?;
        path.clear();
        if !space.is_valid_node(start) {
            return Err(SearchError::InvalidStart(format!("{start:?}")));
        }
        let bound = space.node_bound();
        if bound > u32::MAX as usize - 1 {
            return Err(SearchError::TooManyNodes(bound));
        }
        self.begin_query(bound);
        self.start_slot = self.seed(space, start, C::zero(), heuristic, params.weight)?;
        let mut stats = SearchStats::default();
        let mut best = None;
        let end = self.run_loop(LoopRun {
            space,
            goal,
            heuristic,
            params,
            observer,
            stats: &mut stats,
            best: &mut best,
        })?;

        let (status, reached) = match end {
            LoopEnd::Goal(slot) => (SearchStatus::Found, Some(slot)),
            LoopEnd::Exhausted => (SearchStatus::NoPath, None),
            LoopEnd::Budget(limit) => (SearchStatus::BudgetExhausted(limit), best.map(|(_, s)| s)),
        };
        let mut cost = None;
        let mut reached_node = None;
        if let Some(slot) = reached {
            self.write_path(space, slot, path);
            cost = Some(self.g(slot));
            reached_node = path.last().copied();
        }
        stats.elapsed = t0.elapsed();
        let bound = match status {
            SearchStatus::Found => params.weight,
            _ => f64::INFINITY,
        };
        Ok(SearchOutcome {
            status,
            cost,
            reached: reached_node,
            bound,
            stats,
        })
    }

    /// Runs one best-first search and returns an owned path (allocates the path only).
    ///
    /// # Errors
    /// As [`Engine::search_into`].
    pub fn search<S, G, H>(
        &mut self,
        space: &S,
        start: N,
        goal: &G,
        heuristic: &H,
        params: &SearchParams,
    ) -> Result<SearchResult<N, C>, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        G: Goal<N> + ?Sized,
        H: Heuristic<N, C>,
    {
        let mut nodes = Vec::new();
        let o = self.search_into(space, start, goal, heuristic, params, &mut nodes, &mut ())?;
        Ok(SearchResult {
            status: o.status,
            path: o.cost.map(|cost| Path { nodes, cost }),
            bound: o.bound,
            stats: o.stats,
        })
    }
}

/// Checks a heuristic weight: a number ≥ 1.
///
/// # Errors
/// [`SearchError::InvalidWeight`] otherwise.
pub fn check_weight(weight: f64) -> Result<(), SearchError> {
    if weight.is_nan() || weight < 1.0 || weight.is_infinite() {
        return Err(SearchError::InvalidWeight(weight));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ExpansionTrace, SearchSpace, Target};

    /// A random 8-connected grid (side 40, about 30 % blocked) with costs `straight` /
    /// `diagonal` of type `C`; no corner rule (not needed for this test).
    struct RandomGrid<C> {
        free: Vec<bool>,
        straight: C,
        diagonal: C,
    }

    const SIDE: i64 = 40;

    impl<C: Cost> RandomGrid<C> {
        fn new(seed: u64, straight: C, diagonal: C) -> Self {
            let mut state = seed;
            let free = (0..SIDE * SIDE)
                .map(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (state >> 33) % 10 >= 3
                })
                .collect();
            RandomGrid {
                free,
                straight,
                diagonal,
            }
        }

        fn octile(&self, goal: usize) -> impl Fn(usize) -> C + '_ {
            let (gx, gy) = (goal as i64 % SIDE, goal as i64 / SIDE);
            move |n: usize| {
                let (dx, dy) = ((n as i64 % SIDE - gx).abs(), (n as i64 / SIDE - gy).abs());
                let (lo, hi) = (dx.min(dy) as u32, dx.max(dy) as u32);
                self.diagonal.times(lo) + self.straight.times(hi - lo)
            }
        }
    }

    impl<C: Cost> SearchSpace for RandomGrid<C> {
        type Node = usize;
        type Cost = C;
        fn successors(&self, n: usize, out: &mut Vec<(usize, C)>) {
            let (x, y) = (n as i64 % SIDE, n as i64 / SIDE);
            for (dx, dy) in [
                (0, -1),
                (0, 1),
                (1, 0),
                (-1, 0),
                (1, -1),
                (-1, -1),
                (1, 1),
                (-1, 1),
            ] {
                let (nx, ny) = (x + dx, y + dy);
                if (0..SIDE).contains(&nx) && (0..SIDE).contains(&ny) {
                    let m = (ny * SIDE + nx) as usize;
                    if self.free[m] {
                        let c = if dx != 0 && dy != 0 {
                            self.diagonal
                        } else {
                            self.straight
                        };
                        out.push((m, c));
                    }
                }
            }
        }
    }

    impl<C: Cost> DenseSpace for RandomGrid<C> {
        fn node_bound(&self) -> usize {
            (SIDE * SIDE) as usize
        }
        fn index(&self, n: usize) -> usize {
            n
        }
        fn node(&self, i: usize) -> usize {
            i
        }
    }

    /// Expansion order, cost and generated count of one search on `space` (the grid or a
    /// space over its nodes), on buckets or on the heap only, and whether the search ended on
    /// buckets.
    fn trace_on<C: Cost, S: DenseSpace<Node = usize, Cost = C>>(
        space: &S,
        grid: &RandomGrid<C>,
        (start, goal): (usize, usize),
        params: &SearchParams,
        heap_only: bool,
        zero_h: bool,
    ) -> (Vec<usize>, Option<C>, u64, bool) {
        let mut engine = Engine::new();
        if heap_only {
            engine.open.disallow_buckets();
        }
        let mut observer = ExpansionTrace::default();
        let mut path = Vec::new();
        let octile = grid.octile(goal);
        let h = |n: usize| if zero_h { C::zero() } else { octile(n) };
        let outcome = engine
            .search_into(
                space,
                start,
                &Target(goal),
                &h,
                params,
                &mut path,
                &mut observer,
            )
            .unwrap();
        (
            observer.expanded,
            outcome.cost,
            outcome.stats.generated,
            engine.open.is_bucketed(),
        )
    }

    /// Runs A*, Dijkstra, weighted A* and weighted A* with reopening on buckets and on the
    /// heap; returns how many of the bucket runs stayed on buckets and how many fell back to
    /// the heap.
    fn compare_on<C: Cost>(seed: u64, straight: C, diagonal: C) -> (u32, u32) {
        let grid = RandomGrid::new(seed, straight, diagonal);
        let free: Vec<usize> = (0..grid.free.len()).filter(|&i| grid.free[i]).collect();
        let start = free[(seed as usize * 7919) % free.len()];
        let goal = free[(seed as usize * 104_729 + 13) % free.len()];
        let (mut stayed, mut left) = (0, 0);
        for (params, zero_h) in [
            (SearchParams::astar(), false),
            (SearchParams::astar(), true),
            (SearchParams::weighted(2.5), false),
            (
                SearchParams::weighted(1.5).with_closed(ClosedPolicy::Reopen),
                false,
            ),
        ] {
            let (bucket_order, bucket_cost, _, bucketed) =
                trace_on(&grid, &grid, (start, goal), &params, false, zero_h);
            let (heap_order, heap_cost, _, _) =
                trace_on(&grid, &grid, (start, goal), &params, true, zero_h);
            assert_eq!(bucket_cost, heap_cost, "seed {seed}");
            assert_eq!(bucket_order, heap_order, "seed {seed}, {params:?}");
            if bucketed {
                stayed += 1;
            } else {
                left += 1;
            }
        }
        (stayed, left)
    }

    /// The bucket queue pops in exactly the heap's order: the same expansions, one for one,
    /// for A* and Dijkstra (which stay on buckets), weighted A* (which leaves them when a
    /// successor's `f` falls below the current bucket) and costs too large for the window.
    /// Fresh slots come zeroed (unseen) for every primitive cost type, and a search on them
    /// finds what a search on written slots finds.
    #[test]
    fn zeroed_slots_are_unseen() {
        fn check<C: Cost>() {
            let slots = zeroed_slots::<C>(1000).expect("a primitive cost type");
            assert!(slots.iter().all(|s| s.stamp == 0 && s.g == C::zero()));
            assert!(zeroed_slots::<C>(0).is_none());
        }
        check::<u16>();
        check::<u32>();
        check::<u64>();
        check::<usize>();
        check::<i32>();
        check::<i64>();
        check::<f32>();
        check::<f64>();
        let space = RandomGrid::new(1, 10u32, 14u32);
        let goal = (SIDE * SIDE - 1) as usize;
        let h = space.octile(goal);
        let fresh = Engine::new()
            .search(&space, 0, &Target(goal), &h, &SearchParams::astar())
            .unwrap();
        let mut written = Engine::new();
        written.slots = vec![
            Slot {
                g: 0,
                parent: NO_PARENT,
                stamp: 0
            };
            space.node_bound()
        ];
        let again = written
            .search(&space, 0, &Target(goal), &h, &SearchParams::astar())
            .unwrap();
        assert!(fresh.path.is_some(), "the test grid connects its corners");
        assert_eq!(fresh.path.map(|p| p.nodes), again.path.map(|p| p.nodes));
        assert_eq!(fresh.stats.expanded, again.stats.expanded);
    }

    #[test]
    fn buckets_expand_exactly_as_the_heap() {
        let (mut stayed, mut left) = (0, 0);
        for seed in 0..40u64 {
            let (s, l) = match seed % 4 {
                0 => compare_on(seed, 10u32, 14),
                1 => compare_on(seed, 1.0f64, core::f64::consts::SQRT_2),
                2 => compare_on(seed, 100u32, 141),
                _ => compare_on(seed, 1000u32, 1414),
            };
            stayed += s;
            left += l;
        }
        // Both paths of the open list were exercised.
        assert!(stayed > 20, "{stayed}");
        assert!(left > 10, "{left}");
    }

    /// The grid, read through `successors_padded` with self-loops (cost 0 and the straight
    /// cost) mixed in, and a prefetch hint naming indices in and out of range.
    struct SelfLooped<'a, C>(&'a RandomGrid<C>);

    impl<C: Cost> SearchSpace for SelfLooped<'_, C> {
        type Node = usize;
        type Cost = C;
        fn successors(&self, n: usize, out: &mut Vec<(usize, C)>) {
            self.0.successors(n, out);
        }
        fn successors_padded(&self, n: usize, out: &mut Vec<(usize, C)>) {
            out.push((n, C::zero()));
            self.0.successors(n, out);
            out.push((n, self.0.straight));
            if n % 3 == 0 {
                out.insert(out.len() / 2, (n, self.0.diagonal));
            }
        }
    }

    impl<C: Cost> DenseSpace for SelfLooped<'_, C> {
        fn node_bound(&self) -> usize {
            self.0.node_bound()
        }
        fn index(&self, n: usize) -> usize {
            n
        }
        fn node(&self, i: usize) -> usize {
            i
        }
        fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
            for i in [
                index.wrapping_sub(41),
                index + 1,
                usize::MAX,
                self.node_bound(),
            ] {
                slot(i);
            }
        }
    }

    /// Self-loops in the padded successor list change nothing: the same expansions in the
    /// same order, the same cost, the same generated count, for every closed-node policy.
    #[test]
    fn self_loops_in_padded_successors_are_never_taken() {
        for seed in 0..12u64 {
            let grid = RandomGrid::new(seed, 10u32, 14);
            let free: Vec<usize> = (0..grid.free.len()).filter(|&i| grid.free[i]).collect();
            let ends = (
                free[seed as usize * 31 % free.len()],
                free[free.len() - 1 - seed as usize],
            );
            for params in [
                SearchParams::astar(),
                SearchParams::weighted(2.5),
                SearchParams::weighted(1.5).with_closed(ClosedPolicy::Reopen),
                SearchParams::weighted(2.0).with_closed(ClosedPolicy::Inconsistent),
            ] {
                for heap_only in [false, true] {
                    let plain = trace_on(&grid, &grid, ends, &params, heap_only, false);
                    let looped =
                        trace_on(&SelfLooped(&grid), &grid, ends, &params, heap_only, false);
                    assert_eq!(plain, looped, "seed {seed}, {params:?}");
                    assert!(plain.1.is_some(), "seed {seed}: the ends are connected");
                }
            }
        }
    }
}
