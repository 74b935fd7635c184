//! Budgets and edge cases of the anytime drivers: zero and past deadlines, the
//! at-least-one-solution policy, cancel flags, expansion limits, bad input.

mod anytime_common;

use adfa_grid_maps::{Cell, GridMap, GridSpace, Octile};
use adfa_search_core::{
    AnytimeConfig, AnytimeEnd, AnytimeSearch, AraStar, Budget, BudgetLimit, DenseSpace,
    EpsDecrement, EpsList, EpsSchedule, HashIndexed, PathSearch, RestartingWeighted, SearchError,
    SearchQuery, SearchSpace, SearchStatus, Target, astar,
};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// A 200×200 grid with a few long walls: big enough that no search finishes within one
/// budget check interval.
fn walls() -> (GridMap, Cell, Cell) {
    let mut g = GridMap::new(200, 200).unwrap();
    for i in 0..6 {
        let x = 20 + 30 * i;
        let (lo, hi) = if i % 2 == 0 { (0, 185) } else { (15, 200) };
        for y in lo..hi {
            g.set_free(x, y, false).unwrap();
        }
    }
    let (s, t) = (g.cell(0, 0).unwrap(), g.cell(199, 199).unwrap());
    (g, s, t)
}

fn both(cfg: AnytimeConfig) -> (AraStar<Cell, f64>, RestartingWeighted<Cell, f64>) {
    (AraStar::new(cfg.clone()), RestartingWeighted::new(cfg))
}

fn run<D: AnytimeSearch<GridSpace<'static, f64>>>(
    d: &mut D,
    space: &GridSpace<'static, f64>,
    s: Cell,
    t: Cell,
    budget: &Budget,
) -> (adfa_search_core::AnytimeOutcome<Cell, f64>, Vec<Cell>) {
    let mut path = Vec::new();
    let h = Octile::new(space, t);
    let o = d
        .search_anytime(
            space,
            SearchQuery::new(s, &Target(t), &h).within(budget),
            &mut path,
            |_, _| {},
        )
        .unwrap();
    (o, path)
}

fn leak(g: GridMap) -> &'static GridMap {
    Box::leak(Box::new(g))
}

#[test]
fn zero_and_past_deadlines_end_without_a_solution() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let past = Instant::now()
        .checked_sub(Duration::from_secs(1))
        .unwrap_or_else(Instant::now);
    for budget in [
        Budget::unlimited().with_time_limit(Duration::ZERO),
        Budget::unlimited().with_deadline(past),
    ] {
        let (mut ara, mut restart) = both(AnytimeConfig::default());
        let (o, path) = run(&mut ara, &space, s, t, &budget);
        assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Deadline));
        assert_eq!(
            o.status,
            SearchStatus::BudgetExhausted(BudgetLimit::Deadline)
        );
        assert_eq!(o.bound, f64::INFINITY);
        assert!(o.stats.expanded == 0, "expanded {}", o.stats.expanded);
        assert!(path.is_empty() && o.cost.is_none());
        assert!(ara.improvements().is_empty());
        let (o, _) = run(&mut restart, &space, s, t, &budget);
        assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Deadline));
        assert!(!o.status.is_found());
        assert!(o.stats.expanded == 0);
        // No hang is shown by the counts: nothing was expanded (no wall-clock threshold).
    }
}

#[test]
fn at_least_one_solution_ignores_the_deadline_once() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let opt = astar(&space, s, t, Octile::new(&space, t))
        .unwrap()
        .solution()
        .unwrap()
        .cost;
    let cfg = AnytimeConfig::default().with_at_least_one_solution(true);
    let (mut ara, mut restart) = both(cfg);
    let budget = Budget::unlimited().with_time_limit(Duration::ZERO);
    for o in [
        run(&mut ara, &space, s, t, &budget),
        run(&mut restart, &space, s, t, &budget),
    ] {
        let (o, path) = o;
        assert_eq!(o.status, SearchStatus::Found);
        assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Deadline));
        assert_eq!(o.eps, 2.5);
        assert!(o.bound <= 2.5 && o.bound >= 1.0);
        let c = o.cost.unwrap();
        assert!(c <= 2.5 * opt + 1e-9 && c <= o.bound * opt + 1e-9);
        assert_eq!((path.first(), path.last()), (Some(&s), Some(&t)));
    }
    assert_eq!(ara.improvements().len(), 1);
    assert_eq!(restart.improvements().len(), 1);
}

#[test]
fn cancel_flag_wins_even_over_at_least_one() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let flag = Arc::new(AtomicBool::new(true));
    let budget = Budget::unlimited().with_cancel(flag);
    let cfg = AnytimeConfig::default().with_at_least_one_solution(true);
    let (mut ara, mut restart) = both(cfg);
    let (o, _) = run(&mut ara, &space, s, t, &budget);
    assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Cancelled));
    assert!(!o.status.is_found());
    let (o, _) = run(&mut restart, &space, s, t, &budget);
    assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Cancelled));
}

#[test]
fn cancel_from_the_callback_stops_after_the_first_solution() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let flag = Arc::new(AtomicBool::new(false));
    let budget = Budget::unlimited().with_cancel(flag.clone());
    let mut ara = AraStar::default();
    let h = Octile::new(&space, t);
    let mut path = Vec::new();
    let o = ara
        .search_anytime(
            &space,
            SearchQuery::new(s, &Target(t), &h).within(&budget),
            &mut path,
            |_, _| flag.store(true, std::sync::atomic::Ordering::Relaxed),
        )
        .unwrap();
    assert_eq!(o.status, SearchStatus::Found);
    assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Cancelled));
    assert_eq!(ara.improvements().len(), 1);
    assert_eq!(o.eps, 2.5);
}

#[test]
fn expansion_limit_keeps_the_best_solution_so_far() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let mut ara = AraStar::default();
    let (full, _) = run(&mut ara, &space, s, t, &Budget::unlimited());
    let first = ara.improvements()[0];
    assert!(full.stats.expanded > first.expansions + 100);
    // Enough for the first iteration, not for the rest.
    let limit = first.expansions + 50;
    let (o, _) = run(
        &mut ara,
        &space,
        s,
        t,
        &Budget::unlimited().with_max_expansions(limit),
    );
    assert_eq!(o.status, SearchStatus::Found);
    assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Expansions));
    assert!(o.stats.expanded <= limit);
    assert_eq!(o.cost, Some(first.cost));
    // The interrupted iteration may tighten the bound, never loosen it.
    assert!(o.bound <= first.bound);
    // Zero expansions: nothing at all, even with at-least-one (a hard limit).
    let mut ara1 = AraStar::new(AnytimeConfig::default().with_at_least_one_solution(true));
    let (o, path) = run(
        &mut ara1,
        &space,
        s,
        t,
        &Budget::unlimited().with_max_expansions(0),
    );
    assert_eq!(o.end, AnytimeEnd::Budget(BudgetLimit::Expansions));
    assert!(path.is_empty());
    // A small limit without a solution: the path leads to the most promising node.
    let (o, path) = run(
        &mut ara,
        &space,
        s,
        t,
        &Budget::unlimited().with_max_expansions(200),
    );
    assert_eq!(
        o.status,
        SearchStatus::BudgetExhausted(BudgetLimit::Expansions)
    );
    assert_eq!(path.first(), Some(&s));
    assert_eq!(o.reached, path.last().copied());
    let walked = adfa_search_core::path_cost(&space, &path).unwrap();
    assert!((walked - o.cost.unwrap()).abs() < 1e-9);
}

#[test]
fn real_deadlines_return_promptly() {
    let (g, s, t) = walls();
    let g = leak(g);
    let space = GridSpace::eight(g);
    let mut ara = AraStar::default();
    for ms in [0u64, 1, 2, 5] {
        let limit = Duration::from_millis(ms);
        let budget = Budget::unlimited().with_time_limit(limit);
        // The relative limit is resolved when the search starts, so no earlier than this.
        let deadline = Instant::now() + limit;
        let (o, _) = run(&mut ara, &space, s, t, &budget);
        // Either it finished, or the deadline stopped it (no timing assertion beyond "it returned").
        assert!(matches!(
            o.end,
            AnytimeEnd::Finished | AnytimeEnd::Budget(BudgetLimit::Deadline)
        ));
        if o.end == AnytimeEnd::Finished {
            assert_eq!(o.bound, 1.0);
        } else {
            assert!(Instant::now() >= deadline);
        }
    }
}

#[test]
fn start_is_goal_and_no_path() {
    let (mut g, s, t) = walls();
    let mut ara = AraStar::default();
    {
        let space = GridSpace::eight(&g);
        let h = Octile::new(&space, s);
        let r = ara
            .run(&space, SearchQuery::new(s, &Target(s), &h))
            .unwrap();
        assert_eq!(r.solution().unwrap().cost, 0.0);
        assert_eq!(r.solution().unwrap().nodes, vec![s]);
        assert_eq!((r.bound, r.end), (1.0, AnytimeEnd::Finished));
        assert_eq!(r.improvements.len(), 1);
    }
    // Wall the goal in.
    for (x, y) in [(198, 199), (199, 198), (198, 198)] {
        g.set_free(x, y, false).unwrap();
    }
    let space = GridSpace::eight(&g);
    let h = Octile::new(&space, t);
    for r in [
        ara.run(&space, SearchQuery::new(s, &Target(t), &h))
            .unwrap(),
        RestartingWeighted::default()
            .run(&space, SearchQuery::new(s, &Target(t), &h))
            .unwrap(),
    ] {
        assert_eq!(
            (r.status, r.end),
            (SearchStatus::NoPath, AnytimeEnd::NoPath)
        );
        assert!(r.path.is_none() && r.improvements.is_empty());
        assert_eq!(r.bound, f64::INFINITY);
    }
}

#[derive(Debug)]
struct Rising;
impl EpsSchedule for Rising {
    fn epsilon(&self, step: usize) -> Option<f64> {
        (step < 3).then_some(1.0 + step as f64)
    }
}

#[derive(Debug)]
struct NanStep;
impl EpsSchedule for NanStep {
    fn epsilon(&self, step: usize) -> Option<f64> {
        [2.0, f64::NAN].get(step).copied()
    }
}

#[derive(Debug)]
struct Empty;
impl EpsSchedule for Empty {
    fn epsilon(&self, _: usize) -> Option<f64> {
        None
    }
}

#[test]
fn bad_schedules_and_inputs_are_errors() {
    let (g, s, t) = walls();
    let space = GridSpace::eight(&g);
    let h = Octile::new(&space, t);
    for cfg in [
        AnytimeConfig::new(Rising),
        AnytimeConfig::new(NanStep),
        AnytimeConfig::new(Empty),
    ] {
        let e = AraStar::new(cfg.clone())
            .run(&space, SearchQuery::new(s, &Target(t), &h))
            .unwrap_err();
        assert!(matches!(e, SearchError::InvalidSchedule(_)), "{e}");
        let e = RestartingWeighted::new(cfg)
            .run(&space, SearchQuery::new(s, &Target(t), &h))
            .unwrap_err();
        assert!(matches!(e, SearchError::InvalidSchedule(_)), "{e}");
    }
    // A blocked start.
    let blocked = g.cell(20, 5).unwrap();
    assert!(matches!(
        AraStar::default().run(&space, SearchQuery::new(blocked, &Target(t), &h)),
        Err(SearchError::InvalidStart(_))
    ));
    // Invalid edge costs from a user space: an error, never a panic.
    struct Bad;
    impl SearchSpace for Bad {
        type Node = u32;
        type Cost = f64;
        fn successors(&self, n: u32, out: &mut Vec<(u32, f64)>) {
            out.push((n + 1, if n == 3 { f64::NAN } else { 1.0 }));
        }
    }
    let bad = HashIndexed::new(Bad);
    let e = AraStar::default()
        .run(
            &bad,
            SearchQuery::new(0, &Target(9), &|n: u32| f64::from(9u32.saturating_sub(n))),
        )
        .unwrap_err();
    assert!(matches!(e, SearchError::InvalidEdgeCost { .. }));
}

#[test]
fn schedules_of_every_kind_run() {
    let (g, s, t) = walls();
    let space = GridSpace::eight(&g);
    let h = Octile::new(&space, t);
    let opt = astar(&space, s, t, h).unwrap().solution().unwrap().cost;
    let cfgs = [
        AnytimeConfig::default(),
        AnytimeConfig::new(EpsDecrement::new(3.0, 0.25, 1.0).unwrap()),
        AnytimeConfig::new("4,2,1.25".parse::<EpsList>().unwrap()),
    ];
    for cfg in cfgs {
        let r = AraStar::new(cfg)
            .run(&space, SearchQuery::new(s, &Target(t), &h))
            .unwrap();
        anytime_common::check_improvements(&r.improvements, opt, 1e-9).unwrap();
        assert_eq!(r.end, AnytimeEnd::Finished);
        assert!(r.bound <= r.eps);
    }
}

#[test]
fn path_search_reports_the_proven_bound() {
    let (g, s, t) = walls();
    let space = GridSpace::eight(&g);
    let h = Octile::new(&space, t);
    let mut path = Vec::new();
    let mut ara = AraStar::default();
    let o = ara
        .search_path(&space, SearchQuery::new(s, &Target(t), &h), &mut path)
        .unwrap();
    assert_eq!((o.status, o.bound), (SearchStatus::Found, 1.0));
    // With only ε = 2 the bound is what was proven, between 1 and 2.
    let mut ara2 = AraStar::new(AnytimeConfig::new(EpsList::new(vec![2.0]).unwrap()));
    let o2 = ara2
        .search_path(&space, SearchQuery::new(s, &Target(t), &h), &mut path)
        .unwrap();
    assert!(o2.bound >= 1.0 && o2.bound <= 2.0);
    assert!(o2.cost.unwrap() <= o2.bound * o.cost.unwrap() + 1e-9);
    // Generic use, as the replanner does.
    fn generic<S: DenseSpace, P: PathSearch<S>>(
        p: &mut P,
        space: &S,
        s: S::Node,
        t: S::Node,
    ) -> bool {
        let mut path = Vec::new();
        p.search_path(
            space,
            SearchQuery::new(s, &Target(t), &|_: S::Node| num_zero::<S::Cost>()),
            &mut path,
        )
        .unwrap()
        .status
        .is_found()
    }
    fn num_zero<C: adfa_search_core::Cost>() -> C {
        C::from_f64(0.0).unwrap()
    }
    assert!(generic(&mut ara, &space, s, t));
    assert!(generic(&mut RestartingWeighted::default(), &space, s, t));
}
