//! The registry's algorithms as replanners: one `match` shared by every body model (the
//! cell space of the dilated model and the pose spaces of the exact models differ in type
//! only).

/// `Result<$boxed, PlannerError>`: `algorithm` ([`Algorithm`](super::Algorithm)) as a boxed
/// replanner over `$space` (nodes `$node`), with the heuristic factory `h` and the relay,
/// splice target, weight, schedule and time limit of the options `o`; the anytime ones
/// (ARA*, ADFA*, AD*) leave their improvements in `log` ([`anytime::Log`](super::anytime)).
macro_rules! registry_replanner {
    ($algorithm:expr, $o:expr, $h:expr, $space:ty, $node:ty, $boxed:ty, $log:expr) => {{
        use ::adfa_search_core::{
            AdStar, AnytimeConfig, AraStar, BestFirst, Budget, DStarLite, FromScratch, ReplanError,
            SearchError, Splicing, ZeroHeuristic,
        };
        let (algorithm, o, h): (Algorithm, &PlannerOptions, _) = ($algorithm, $o, $h);
        let log: &$crate::planner::anytime::Log = $log;
        let budget = match o.time_limit {
            Some(l) => Budget::unlimited().with_time_limit(l),
            None => Budget::unlimited(),
        };
        let ara = || {
            $crate::planner::anytime::LoggedAra::new(
                AraStar::new(
                    AnytimeConfig::new(o.schedule.clone())
                        .with_at_least_one_solution(o.at_least_one),
                ),
                log.clone(),
            )
        };
        let splicing = |search| {
            Splicing::new(search, o.relay, h)
                .with_target(o.splice)
                .with_budget(budget.clone())
        };
        let adstar = || -> Result<$boxed, SearchError> {
            Ok(Box::new($crate::planner::anytime::LoggedAdStar::new(
                AdStar::new(h)
                    .with_schedule(&o.schedule)?
                    .with_budget(budget.clone())
                    .with_at_least_one_solution(o.at_least_one)
                    .with_fresh_fallback(o.adstar_fresh_fallback),
                log.clone(),
            )))
        };
        let r: Result<$boxed, PlannerError> = Ok(match algorithm {
            Algorithm::Astar | Algorithm::Fa => {
                Box::new(FromScratch::astar(h).with_budget(budget.clone()))
            }
            Algorithm::Dijkstra => Box::new(
                FromScratch::astar(|_: &$space, _: $node| ZeroHeuristic)
                    .with_budget(budget.clone()),
            ),
            Algorithm::Wastar => Box::new(
                FromScratch::new(BestFirst::weighted(o.weight), h).with_budget(budget.clone()),
            ),
            Algorithm::Da | Algorithm::Dfa => Box::new(splicing(BestFirst::astar())),
            Algorithm::Ara => Box::new(FromScratch::new(ara(), h).with_budget(budget.clone())),
            Algorithm::Adfa => Box::new(
                Splicing::new(ara(), o.relay, h)
                    .with_target(o.splice)
                    .with_budget(budget.clone()),
            ),
            Algorithm::DstarLite => Box::new(DStarLite::new(h).with_budget(budget.clone())),
            Algorithm::Adstar | Algorithm::AdstarFa => adstar().map_err(ReplanError::from)?,
        });
        r
    }};
}
