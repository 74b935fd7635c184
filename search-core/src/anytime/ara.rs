//! [`AraStar`]: ARA* (Likhachev, Gordon & Thrun 2004) on the reusable engine.

use super::driver::{AnytimeDriver, Repairing};
use super::schedule::validate_into;
use super::{AnytimeEnd, AnytimeOutcome, AnytimeSearch, Improvement, lower_bound_ratio};
use crate::engine::{LoopEnd, LoopRun};
use crate::{
    Budget, BudgetLimit, ClosedPolicy, Cost, DenseSpace, Goal, Heuristic, Observer, SearchError,
    SearchParams, SearchQuery, SearchStats, SearchStatus, path_cost,
};
use std::time::Instant;

/// Anytime repairing A*: weighted A* with a falling ε that reuses the previous iteration.
///
/// Each iteration runs the engine with `f = g + ε·h` and
/// [`ClosedPolicy::Inconsistent`]: a cheaper path to a node already expanded in this
/// iteration only updates its `g` and parent and remembers it as inconsistent. The next
/// iteration starts from the open list and the inconsistent nodes of the previous one,
/// re-keyed with the smaller ε; nothing else is forgotten (every `g` stays valid), so later
/// iterations expand only what the smaller ε changes. An iteration ends when a goal node is
/// taken off the open list (ARA*'s `f(goal) ≤ min f(OPEN)`); the goal node found last stays
/// open for the next iteration.
///
/// After each iteration the bound `min(ε, cost / min over OPEN ∪ INCONS of (g + h))` is
/// proven (1 when nothing is open), and schedule steps at or above it are skipped. Between
/// iterations, open nodes with `g + h > g(goal)` are dropped (they can never be expanded
/// before the goal again).
///
/// Budget: the expansion limit counts all iterations. When the budget ends an iteration, the
/// best solution so far is returned. After a deadline or a cancel the driver returns at once:
/// a solution found past the deadline carries the bound ε (computing the lower bound would
/// take a pass over the open list); an expansion limit instead tightens the bound with the
/// interrupted iteration's open list.
///
/// Goals: any [`Goal`] predicate. Goal nodes are not expanded (as in the engine), and the
/// bounds hold when the heuristic is admissible with respect to the goal set (in particular
/// `h = 0` on goal nodes); with a single [`Target`](crate::Target) and an admissible
/// heuristic that is automatic. Reported costs are the costs of the paths returned (summed
/// with [`SearchSpace::edge_cost`](crate::SearchSpace::edge_cost)), which may be below the
/// goal's `g` when parents improved after the goal was reached.
///
/// ```
/// use adfa_search_core::{AnytimeSearch, AraStar, HashIndexed, SearchQuery, SearchSpace, Target};
/// /// A 6×6 open 4-connected grid.
/// struct Open;
/// impl SearchSpace for Open {
///     type Node = (i32, i32);
///     type Cost = u32;
///     fn successors(&self, (x, y): (i32, i32), out: &mut Vec<((i32, i32), u32)>) {
///         for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
///             let (nx, ny) = (x + dx, y + dy);
///             if (0..6).contains(&nx) && (0..6).contains(&ny) { out.push(((nx, ny), 10)); }
///         }
///     }
/// }
/// let h = |(x, y): (i32, i32)| 10 * ((5 - x).abs() + (5 - y).abs()) as u32;
/// let mut ara = AraStar::default();
/// let r = ara.run(&HashIndexed::new(Open), SearchQuery::new((0, 0), &Target((5, 5)), &h)).unwrap();
/// assert_eq!(r.solution().unwrap().cost, 100);
/// assert_eq!(r.bound, 1.0);
/// assert!(r.improvements.iter().all(|i| i.bound <= i.eps));
/// ```
pub type AraStar<N, C> = AnytimeDriver<N, C, Repairing>;

/// Whether the expansion limit is used up.
fn out_of_expansions(budget: &Budget, stats: &SearchStats) -> bool {
    budget.max_expansions.is_some_and(|m| stats.expanded >= m)
}

impl<N: Copy + core::fmt::Debug, C: Cost> AraStar<N, C> {
    /// [`AnytimeSearch::search_anytime`] with an [`Observer`] that sees every expansion and
    /// generation of every iteration (expansion traces for replays; `()` costs nothing).
    ///
    /// # Errors
    /// As [`AnytimeSearch::search_anytime`].
    pub fn search_observed<S, G, H, F, O>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, N, G, H>,
        path: &mut Vec<N>,
        mut on_improvement: F,
        observer: &mut O,
    ) -> Result<AnytimeOutcome<N, C>, SearchError>
    where
        S: DenseSpace<Node = N, Cost = C>,
        G: Goal<N> + ?Sized,
        H: Heuristic<N, C>,
        F: FnMut(&Improvement<C>, &[N]),
        O: Observer<N, C>,
    {
        let SearchQuery {
            start,
            goal,
            heuristic,
            budget,
        } = query;
        let t0 = Instant::now();
        // One deadline for the whole run, shared by every ε iteration.
        let budget = &budget.resolve_at(t0);
        path.clear();
        self.improvements.clear();
        validate_into(&*self.config.schedule, &mut self.steps)?;
        if !space.is_valid_node(start) {
            return Err(SearchError::InvalidStart(format!("{start:?}")));
        }
        let bound = space.node_bound();
        if bound > u32::MAX as usize - 1 {
            return Err(SearchError::TooManyNodes(bound));
        }
        let steps = &self.steps;
        let eng = &mut self.engine;
        eng.begin_query(bound);
        let mut k = 0;
        let mut eps = steps[0];
        eng.start_slot = eng.seed(
            space,
            start,
            <C as num_traits::Zero>::zero(),
            heuristic,
            eps,
        )?;
        let mut params = SearchParams {
            weight: eps,
            budget: if self.config.at_least_one_solution {
                Budget {
                    deadline_at: None,
                    ..budget.clone()
                }
            } else {
                budget.clone()
            },
            closed: ClosedPolicy::Inconsistent,
        };
        let mut stats = SearchStats::default();
        let mut best = None;
        let mut goal_slot = None;
        let mut incumbent: Option<C> = None;
        let mut proven = f64::INFINITY;
        let mut done_eps = f64::INFINITY;
        let end = loop {
            let r = eng.run_loop(LoopRun {
                space,
                goal,
                heuristic,
                params: &params,
                observer,
                stats: &mut stats,
                best: &mut best,
            })?;

            match r {
                LoopEnd::Goal(slot) => {
                    goal_slot = Some(slot);
                    done_eps = eps;
                    eng.write_path(space, slot, &mut self.candidate);
                    let c = path_cost(space, &self.candidate).unwrap_or(eng.g(slot));
                    let better = incumbent.is_none_or(|b| c < b);
                    if better {
                        core::mem::swap(path, &mut self.candidate);
                        incumbent = Some(c);
                    }
                    let cost = incumbent.unwrap_or(c);
                    // After the deadline (or a cancel) the answer goes back at once, with
                    // the ε bound: the lower bound costs a pass over OPEN.
                    let late = budget.interrupted();
                    let gathered = match late {
                        None => Some(eng.gather_open(space, heuristic, goal_slot)),
                        Some(_) => None,
                    };
                    let ratio = gathered
                        .as_ref()
                        .map_or(f64::INFINITY, |(_, lb)| lower_bound_ratio(cost, *lb));
                    let tightened = proven.min(eps).min(ratio).max(1.0);
                    if better || tightened < proven {
                        proven = tightened;
                        let imp = Improvement {
                            eps,
                            cost,
                            bound: proven,
                            seconds: t0.elapsed().as_secs_f64(),
                            expansions: stats.expanded,
                        };
                        self.improvements.push(imp);
                        on_improvement(&imp, path);
                    }
                    k += 1;
                    while k < steps.len() && steps[k] >= proven {
                        k += 1; // already proven: nothing to search for
                    }
                    let finished = proven <= 1.0 || k >= steps.len();
                    // Checked again: the callback may have cancelled.
                    let late = late.or_else(|| budget.interrupted());
                    let gathered = match (gathered, late) {
                        (Some((gathered, _)), None) if !finished => gathered,
                        (gathered, late) => {
                            if let Some((gathered, _)) = gathered {
                                eng.drop_gathered(gathered);
                            }
                            break match (finished, late) {
                                (false, Some(limit)) => AnytimeEnd::Budget(limit),
                                _ => AnytimeEnd::Finished,
                            };
                        }
                    };
                    if out_of_expansions(budget, &stats) {
                        eng.drop_gathered(gathered);
                        break AnytimeEnd::Budget(BudgetLimit::Expansions);
                    }
                    eps = steps[k];
                    eng.reopen_gathered(space, heuristic, gathered, eps, slot);
                    params.weight = eps;
                    params.budget.deadline_at = budget.deadline_at;
                }
                LoopEnd::Exhausted => {
                    // With a solution the goal is always open, so this means "no path".
                    break if incumbent.is_some() {
                        AnytimeEnd::Finished
                    } else {
                        AnytimeEnd::NoPath
                    };
                }
                LoopEnd::Budget(limit) => {
                    // Without clock pressure (an expansion limit), tighten the bound with the
                    // interrupted iteration's open list; after a deadline or cancel, return.
                    if let (Some(cost), BudgetLimit::Expansions) = (incumbent, limit) {
                        let (gathered, lb) = eng.gather_open(space, heuristic, goal_slot);
                        proven = proven.min(lower_bound_ratio(cost, lb)).max(1.0);
                        eng.drop_gathered(gathered);
                    }
                    break AnytimeEnd::Budget(limit);
                }
            }
        };
        let mut cost = incumbent;
        let status = match (incumbent, end) {
            (Some(_), _) => SearchStatus::Found,
            (None, AnytimeEnd::Budget(limit)) => {
                if let Some((_, slot)) = best {
                    eng.write_path(space, slot, path);
                    cost = Some(path_cost(space, path).unwrap_or(eng.g(slot)));
                }
                SearchStatus::BudgetExhausted(limit)
            }
            (None, _) => SearchStatus::NoPath,
        };
        stats.elapsed = t0.elapsed();
        Ok(AnytimeOutcome {
            status,
            end,
            cost,
            reached: path.last().copied(),
            bound: if incumbent.is_some() {
                proven
            } else {
                f64::INFINITY
            },
            eps: done_eps,
            stats,
        })
    }
}

impl<S: DenseSpace> AnytimeSearch<S> for AraStar<S::Node, S::Cost> {
    fn search_anytime<G, H, F>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
        on_improvement: F,
    ) -> Result<AnytimeOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
        F: FnMut(&Improvement<S::Cost>, &[S::Node]),
    {
        self.search_observed(space, query, path, on_improvement, &mut ())
    }

    fn improvements(&self) -> &[Improvement<S::Cost>] {
        &self.improvements
    }
}
