//! [`RestartingWeighted`]: weighted A* from scratch at every ε (the reference ARA* must beat).

use super::driver::{AnytimeDriver, Restarting};
use super::schedule::validate_into;
use super::{AnytimeEnd, AnytimeOutcome, AnytimeSearch, Improvement};
use crate::{
    BudgetLimit, ClosedPolicy, DenseSpace, Goal, Heuristic, SearchError, SearchParams, SearchQuery,
    SearchStats, SearchStatus,
};
use std::time::Instant;

/// Anytime search by restarting: one independent weighted A* per schedule step (closed nodes
/// are never reopened), keeping the best path. Each run proves `cost ≤ ε·optimal`, so the
/// bound is the smallest ε completed (no lower bound is available without reuse). Same
/// budget, deadline policy and reports as [`AraStar`](crate::AraStar).
///
/// ```
/// use adfa_search_core::{AnytimeSearch, HashIndexed, SearchQuery, RestartingWeighted, SearchSpace, Target};
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = i64;
///     type Cost = u32;
///     fn successors(&self, n: i64, out: &mut Vec<(i64, u32)>) { out.push((n + 1, 1)); }
/// }
/// let mut restart = RestartingWeighted::default();
/// let h = |n: i64| (4 - n) as u32;
/// let r = restart.run(&HashIndexed::new(Line), SearchQuery::new(0, &Target(4), &h)).unwrap();
/// assert_eq!((r.solution().unwrap().cost, r.bound), (4, 1.0));
/// assert_eq!(r.improvements.len(), 3); // one per step: the bound tightens each time
/// ```
pub type RestartingWeighted<N, C> = AnytimeDriver<N, C, Restarting>;

impl<S: DenseSpace> AnytimeSearch<S> for RestartingWeighted<S::Node, S::Cost> {
    fn search_anytime<G, H, F>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
        mut on_improvement: F,
    ) -> Result<AnytimeOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
        F: FnMut(&Improvement<S::Cost>, &[S::Node]),
    {
        let t0 = Instant::now();
        // One deadline for the whole run, shared by every ε step.
        let budget = &query.budget.resolve_at(t0);
        path.clear();
        self.improvements.clear();
        validate_into(&*self.config.schedule, &mut self.steps)?;
        let mut stats = SearchStats::default();
        let mut incumbent: Option<S::Cost> = None;
        let mut partial = None;
        let mut proven = f64::INFINITY;
        let mut done_eps = f64::INFINITY;
        let mut end = AnytimeEnd::Finished;
        let mut params = SearchParams {
            weight: 1.0,
            budget: budget.clone(),
            closed: ClosedPolicy::Ignore,
        };
        for (k, &eps) in self.steps.iter().enumerate() {
            if k > 0 {
                if let Some(limit) = budget.interrupted() {
                    end = AnytimeEnd::Budget(limit);
                    break;
                }
            }
            params.weight = eps;
            params.budget.deadline_at = if k == 0 && self.config.at_least_one_solution {
                None
            } else {
                budget.deadline_at
            };
            params.budget.max_expansions = budget
                .max_expansions
                .map(|m| m.saturating_sub(stats.expanded));
            let o = self.engine.search_into(
                space,
                query.start,
                query.goal,
                query.heuristic,
                &params,
                &mut self.candidate,
                &mut (),
            )?;
            stats.accumulate(&o.stats);
            match o.status {
                SearchStatus::Found => {
                    let Some(c) = o.cost else { break };
                    done_eps = eps;
                    let better = incumbent.is_none_or(|b| c < b);
                    if better {
                        core::mem::swap(path, &mut self.candidate);
                        incumbent = Some(c);
                    }
                    if better || eps < proven {
                        proven = proven.min(eps);
                        let imp = Improvement {
                            eps,
                            cost: incumbent.unwrap_or(c),
                            bound: proven,
                            seconds: t0.elapsed().as_secs_f64(),
                            expansions: stats.expanded,
                        };
                        self.improvements.push(imp);
                        on_improvement(&imp, path);
                    }
                }
                SearchStatus::NoPath => {
                    end = AnytimeEnd::NoPath;
                    break;
                }
                SearchStatus::BudgetExhausted(limit) => {
                    if incumbent.is_none() {
                        core::mem::swap(path, &mut self.candidate);
                        partial = o.cost;
                    }
                    end = AnytimeEnd::Budget(limit);
                    break;
                }
            }
            if proven <= 1.0 {
                break;
            }
            if budget.max_expansions.is_some_and(|m| stats.expanded >= m)
                && k + 1 < self.steps.len()
            {
                end = AnytimeEnd::Budget(BudgetLimit::Expansions);
                break;
            }
        }
        let status = match (incumbent, end) {
            (Some(_), _) => SearchStatus::Found,
            (None, AnytimeEnd::Budget(limit)) => SearchStatus::BudgetExhausted(limit),
            (None, _) => SearchStatus::NoPath,
        };
        stats.elapsed = t0.elapsed();
        Ok(AnytimeOutcome {
            status,
            end,
            cost: incumbent.or(partial),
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
