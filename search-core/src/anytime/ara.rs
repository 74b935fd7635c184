//! [`AraStar`]: ARA* (Likhachev, Gordon & Thrun 2004) on the reusable engine.

use super::schedule::validate_into;
use super::{
    AnytimeConfig, AnytimeEnd, AnytimeOutcome, AnytimeSearch, Improvement, lower_bound_ratio,
    walked_cost,
};
use crate::engine::LoopEnd;
use crate::{
    Budget, BudgetLimit, ClosedPolicy, Cost, DenseSpace, Engine, Goal, Heuristic, PathSearch,
    SearchError, SearchOutcome, SearchParams, SearchStats, SearchStatus,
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
/// proven (1 when nothing is open), and schedule steps at or above it are skipped. When the
/// budget ends an iteration, the best solution so far is returned with the bound tightened by
/// the interrupted iteration's open list.
///
/// Goals: any [`Goal`] predicate. Goal nodes are not expanded (as in the engine), and the
/// bounds hold when the heuristic is admissible with respect to the goal set (in particular
/// `h = 0` on goal nodes); with a single [`Target`](crate::Target) and an admissible
/// heuristic that is automatic. Reported costs are the costs of the paths returned (summed
/// with [`SearchSpace::edge_cost`](crate::SearchSpace::edge_cost)), which may be below the
/// goal's `g` when parents improved after the goal was reached.
///
/// ```
/// use adfa_search_core::{AnytimeSearch, AraStar, Budget, HashIndexed, SearchSpace, Target};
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
/// let r = ara.run(&HashIndexed::new(Open), (0, 0), &Target((5, 5)), &h, &Budget::unlimited()).unwrap();
/// assert_eq!(r.solution().unwrap().cost, 100);
/// assert_eq!(r.bound, 1.0);
/// assert!(r.improvements.iter().all(|i| i.bound <= i.eps));
/// ```
#[derive(Debug)]
pub struct AraStar<N, C: Cost> {
    /// The kept engine (reused across queries).
    pub engine: Engine<N, C>,
    /// Schedule and deadline policy.
    pub config: AnytimeConfig,
    steps: Vec<f64>,
    candidate: Vec<N>,
    improvements: Vec<Improvement<C>>,
}

impl<N: Copy + core::fmt::Debug, C: Cost> Default for AraStar<N, C> {
    fn default() -> Self {
        AraStar::new(AnytimeConfig::default())
    }
}

impl<N: Copy + core::fmt::Debug, C: Cost> AraStar<N, C> {
    /// An ARA* driver with `config`.
    pub fn new(config: AnytimeConfig) -> Self {
        AraStar {
            engine: Engine::new(),
            config,
            steps: Vec::new(),
            candidate: Vec::new(),
            improvements: Vec::new(),
        }
    }

    /// The improvements of the last search, in order.
    pub fn improvements(&self) -> &[Improvement<C>] {
        &self.improvements
    }
}

/// Whether the expansion limit is used up.
fn out_of_expansions(budget: &Budget, stats: &SearchStats) -> bool {
    budget.max_expansions.is_some_and(|m| stats.expanded >= m)
}

impl<S: DenseSpace> AnytimeSearch<S> for AraStar<S::Node, S::Cost> {
    fn search_anytime<G, H, F>(
        &mut self,
        space: &S,
        start: S::Node,
        goal: &G,
        heuristic: &H,
        budget: &Budget,
        path: &mut Vec<S::Node>,
        mut on_improvement: F,
    ) -> Result<AnytimeOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
        F: FnMut(&Improvement<S::Cost>, &[S::Node]),
    {
        let t0 = Instant::now();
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
            <S::Cost as num_traits::Zero>::zero(),
            heuristic,
            eps,
        )?;
        let mut params = SearchParams {
            weight: eps,
            budget: if self.config.at_least_one_solution {
                Budget {
                    deadline: None,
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
        let mut incumbent: Option<S::Cost> = None;
        let mut proven = f64::INFINITY;
        let mut done_eps = f64::INFINITY;
        let end = loop {
            let r = eng.run_loop(
                space,
                goal,
                heuristic,
                &params,
                &mut (),
                &mut stats,
                &mut best,
            )?;
            match r {
                LoopEnd::Goal(slot) => {
                    goal_slot = Some(slot);
                    done_eps = eps;
                    eng.write_path(space, slot, &mut self.candidate);
                    let c = walked_cost(space, &self.candidate).unwrap_or(eng.g(slot));
                    let better = incumbent.is_none_or(|b| c < b);
                    if better {
                        core::mem::swap(path, &mut self.candidate);
                        incumbent = Some(c);
                    }
                    let cost = incumbent.unwrap_or(c);
                    let (gathered, lb) = eng.gather_open(space, heuristic, goal_slot);
                    let tightened = proven.min(eps).min(lower_bound_ratio(cost, lb)).max(1.0);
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
                    if proven <= 1.0 || k >= steps.len() {
                        eng.drop_gathered(gathered);
                        break AnytimeEnd::Finished;
                    }
                    if let Some(limit) = budget.interrupted() {
                        eng.drop_gathered(gathered);
                        break AnytimeEnd::Budget(limit);
                    }
                    if out_of_expansions(budget, &stats) {
                        eng.drop_gathered(gathered);
                        break AnytimeEnd::Budget(BudgetLimit::Expansions);
                    }
                    eps = steps[k];
                    eng.reopen_gathered(space, heuristic, gathered, eps);
                    params.weight = eps;
                    params.budget.deadline = budget.deadline;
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
                    if let Some(cost) = incumbent {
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
                    cost = Some(walked_cost(space, path).unwrap_or(eng.g(slot)));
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

    fn improvements(&self) -> &[Improvement<S::Cost>] {
        &self.improvements
    }
}

impl<S: DenseSpace> PathSearch<S> for AraStar<S::Node, S::Cost> {
    /// The whole anytime run under `budget`; the outcome's bound is the proven one.
    fn search_path<G, H>(
        &mut self,
        space: &S,
        start: S::Node,
        goal: &G,
        heuristic: &H,
        budget: &Budget,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        self.search_anytime(space, start, goal, heuristic, budget, path, |_, _| {})
            .map(Into::into)
    }
}
