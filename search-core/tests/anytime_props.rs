//! Property tests of the anytime drivers on random grids, against Dijkstra as the oracle:
//! every reported solution satisfies cost ≤ ε·optimal, bounds are never below the true ratio,
//! and the last solution at ε = 1 is optimal.

mod anytime_common;

use adfa_grid_maps::{Cell, Connectivity, GridMap, GridSpace, Manhattan, MoveCosts, Octile};
use adfa_search_core::{
    AnytimeConfig, AnytimeEnd, AnytimeSearch, AraStar, Budget, Cost, DenseSpace, Engine, EpsList,
    Heuristic, RestartingWeighted, SearchParams, SearchQuery, SearchSpace, Target, ZeroHeuristic,
};
use anytime_common::{TOL, check_improvements, check_path, grid_from_mask};
use proptest::prelude::*;

/// Dijkstra's cost from `s` to `g`, or `None` when unreachable.
fn oracle<S: DenseSpace>(space: &S, s: S::Node, g: S::Node) -> Option<f64> {
    let r = Engine::new()
        .search(space, s, &Target(g), &ZeroHeuristic, &SearchParams::astar())
        .unwrap();
    r.solution().map(|p| p.cost.to_f64())
}

/// Runs `driver` and checks everything it reports against the oracle.
fn check_driver<S, D, H>(
    driver: &mut D,
    space: &S,
    s: S::Node,
    g: S::Node,
    h: &H,
    budget: &Budget,
    last_eps: f64,
) -> Result<(), TestCaseError>
where
    S: DenseSpace,
    D: AnytimeSearch<S>,
    H: Heuristic<S::Node, S::Cost>,
{
    let opt = oracle(space, s, g);
    let mut path = Vec::new();
    let mut seen = Vec::new();
    let o = driver
        .search_anytime(
            space,
            SearchQuery::new(s, &Target(g), h).within(budget),
            &mut path,
            |imp, p| seen.push((*imp, p.to_vec())),
        )
        .unwrap();
    let imps = driver.improvements().to_vec();
    prop_assert_eq!(seen.len(), imps.len());
    for ((a, p), b) in seen.iter().zip(&imps) {
        prop_assert_eq!(a, b);
        // Each reported path costs what its record says.
        let walked = adfa_search_core::path_cost(space, p).unwrap().to_f64();
        prop_assert!((walked - a.cost.to_f64()).abs() <= TOL * walked.max(1.0));
    }
    let Some(opt) = opt else {
        prop_assert!(!o.status.is_found());
        if budget.max_expansions.is_none() {
            prop_assert_eq!(o.end, AnytimeEnd::NoPath);
        }
        prop_assert!(imps.is_empty());
        return Ok(());
    };
    check_improvements(&imps, opt, TOL).map_err(TestCaseError::fail)?;
    if o.status.is_found() {
        check_path(space, &o, &path, s, g, opt, TOL).map_err(TestCaseError::fail)?;
        let last = imps.last().unwrap();
        prop_assert_eq!(o.cost.unwrap().to_f64(), last.cost.to_f64());
        prop_assert!(o.bound <= last.bound);
    }
    if budget.max_expansions.is_none() {
        // Unlimited: the whole schedule ran.
        prop_assert!(o.status.is_found());
        prop_assert_eq!(o.end, AnytimeEnd::Finished);
        if last_eps == 1.0 {
            let c = o.cost.unwrap().to_f64();
            prop_assert!(
                (c - opt).abs() <= TOL * opt.max(1.0),
                "{} vs optimal {}",
                c,
                opt
            );
            prop_assert_eq!(o.bound, 1.0);
        } else {
            prop_assert!(o.bound <= last_eps);
        }
    }
    Ok(())
}

/// Width, height, free mask, start, goal.
type GridCase = (u32, u32, Vec<bool>, (u32, u32), (u32, u32));

fn grid_strategy() -> impl Strategy<Value = GridCase> {
    (3u32..28, 3u32..28, 0.0f64..0.45).prop_flat_map(|(w, h, density)| {
        let n = (w * h) as usize;
        (
            Just(w),
            Just(h),
            proptest::collection::vec(proptest::bool::weighted(1.0 - density), n),
            (0..w, 0..h),
            (0..w, 0..h),
        )
    })
}

fn schedule_strategy() -> impl Strategy<Value = Vec<f64>> {
    prop_oneof![
        Just(vec![2.5, 1.5, 1.0]),
        Just(vec![5.0, 3.0, 2.0, 1.5, 1.2, 1.1, 1.0]),
        Just(vec![1.0]),
        Just(vec![3.0, 2.0]),
        proptest::collection::vec(1.0f64..4.0, 1..5).prop_map(|mut v| {
            v.sort_by(|a, b| b.total_cmp(a));
            v.dedup();
            v
        }),
    ]
}

fn setup(w: u32, h: u32, mask: &[bool], s: (u32, u32), g: (u32, u32)) -> (GridMap, Cell, Cell) {
    let mut grid = grid_from_mask(w, h, mask);
    let s = anytime_common::free_cell(&mut grid, s);
    let g = anytime_common::free_cell(&mut grid, g);
    (grid, s, g)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// 8-connected, costs 1 and √2 (f64), octile heuristic: both drivers.
    #[test]
    fn eight_connected_float((w, h, mask, s, g) in grid_strategy(), steps in schedule_strategy()) {
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let space = GridSpace::eight(&grid);
        let heur = Octile::new(&space, g);
        let last = *steps.last().unwrap();
        let cfg = AnytimeConfig::new(EpsList::new(steps).unwrap());
        check_driver(&mut AraStar::new(cfg.clone()), &space, s, g, &heur, &Budget::unlimited(), last)?;
        check_driver(&mut RestartingWeighted::new(cfg), &space, s, g, &heur, &Budget::unlimited(), last)?;
    }

    /// The paper's integer costs (10/14), 8- and 4-connected.
    #[test]
    fn integer_costs((w, h, mask, s, g) in grid_strategy(), steps in schedule_strategy(), four in any::<bool>()) {
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let conn = if four { Connectivity::Four } else { Connectivity::Eight };
        let space = GridSpace::new(&grid, conn, MoveCosts::paper());
        let last = *steps.last().unwrap();
        let cfg = AnytimeConfig::new(EpsList::new(steps).unwrap());
        if four {
            let heur = Manhattan::new(&space, g);
            check_driver(&mut AraStar::new(cfg), &space, s, g, &heur, &Budget::unlimited(), last)?;
        } else {
            let heur = Octile::new(&space, g);
            check_driver(&mut AraStar::new(cfg), &space, s, g, &heur, &Budget::unlimited(), last)?;
        }
    }

    /// An expansion budget cuts the schedule anywhere: whatever is reported still holds.
    #[test]
    fn expansion_budget((w, h, mask, s, g) in grid_strategy(), limit in 0u64..300, at_least_one in any::<bool>()) {
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let space = GridSpace::eight(&grid);
        let heur = Octile::new(&space, g);
        let cfg = AnytimeConfig::default().with_at_least_one_solution(at_least_one);
        let budget = Budget::unlimited().with_max_expansions(limit);
        check_driver(&mut AraStar::new(cfg.clone()), &space, s, g, &heur, &budget, 1.0)?;
        check_driver(&mut RestartingWeighted::new(cfg), &space, s, g, &heur, &budget, 1.0)?;
        // The limit holds (expansions are counted over all iterations).
        let mut ara = AraStar::default();
        let o = ara.search_anytime(&space, SearchQuery::new(s, &Target(g), &heur).within(&budget), &mut Vec::new(), |_, _| {}).unwrap();
        prop_assert!(o.stats.expanded <= limit);
    }

    /// An inadmissible-looking but still admissible weaker heuristic (Euclidean/2) and the
    /// zero heuristic: more reopening, same guarantees.
    #[test]
    fn weak_heuristics((w, h, mask, s, g) in grid_strategy()) {
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let space = GridSpace::eight(&grid);
        let oct = Octile::new(&space, g);
        let half = |c: Cell| oct.estimate(c) * 0.5;
        check_driver(&mut AraStar::default(), &space, s, g, &half, &Budget::unlimited(), 1.0)?;
        check_driver(&mut AraStar::default(), &space, s, g, &ZeroHeuristic, &Budget::unlimited(), 1.0)?;
    }

    /// One driver reused across many queries answers exactly like a fresh one.
    #[test]
    fn warm_driver_matches_fresh((w, h, mask, s, g) in grid_strategy(), others in proptest::collection::vec((0u32..28, 0u32..28), 1..4)) {
        let (mut grid, s, g) = setup(w, h, &mask, s, g);
        let goals: Vec<Cell> = others
            .iter()
            .map(|&(x, y)| anytime_common::free_cell(&mut grid, (x % w, y % h)))
            .chain([g])
            .collect();
        let space = GridSpace::eight(&grid);
        let mut warm = AraStar::default();
        for &goal in &goals {
            let heur = Octile::new(&space, goal);
            let a = warm.run(&space, SearchQuery::new(s, &Target(goal), &heur)).unwrap();
            let b = AraStar::default().run(&space, SearchQuery::new(s, &Target(goal), &heur)).unwrap();
            prop_assert_eq!(&a.path, &b.path);
            prop_assert_eq!(a.stats.expanded, b.stats.expanded);
            prop_assert_eq!(a.improvements.len(), b.improvements.len());
        }
    }
}

/// Goal predicates (several goal cells, h = distance to the nearest): the bounds still hold.
#[test]
fn goal_predicate_with_several_goals() {
    let mut grid = GridMap::new(30, 20).unwrap();
    for y in 2..18 {
        grid.set_free(15, y, false).unwrap();
    }
    let space = GridSpace::eight(&grid);
    let s = grid.cell(0, 10).unwrap();
    let goals = [
        grid.cell(29, 0).unwrap(),
        grid.cell(29, 19).unwrap(),
        grid.cell(20, 10).unwrap(),
    ];
    let hs: Vec<Octile<f64>> = goals.iter().map(|&g| Octile::new(&space, g)).collect();
    let h = |c: Cell| {
        hs.iter()
            .map(|o| o.estimate(c))
            .fold(f64::INFINITY, f64::min)
    };
    let is_goal = |c: Cell| goals.contains(&c);
    let opt = goals
        .iter()
        .filter_map(|&g| oracle(&space, s, g))
        .fold(f64::INFINITY, f64::min);
    let mut ara = AraStar::default();
    let r = ara.run(&space, SearchQuery::new(s, &is_goal, &h)).unwrap();
    check_improvements(&r.improvements, opt, TOL).unwrap();
    let p = r.solution().unwrap();
    assert!(goals.contains(p.nodes.last().unwrap()));
    assert!((p.cost - opt).abs() < 1e-9);
    assert_eq!(r.bound, 1.0);
    // The space is the trait object the replanner would see.
    let _: &dyn SearchSpace<Node = Cell, Cost = f64> = &space;
}

/// A deterministic sweep over many small random grids (fixed seeds, so a regression shows up
/// on every run, not just on lucky proptest seeds): ARA*'s proven bounds are checked where
/// they are tight, which is where a lower bound that forgot part of OPEN ∪ INCONS would fail.
#[test]
fn seeded_sweep_of_tight_bounds() {
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as u32
    };
    let schedules = [vec![2.5, 1.5, 1.0], vec![5.0, 3.0, 2.0, 1.5, 1.2, 1.1, 1.0]];
    let mut ara = [
        AraStar::new(AnytimeConfig::new(
            EpsList::new(schedules[0].clone()).unwrap(),
        )),
        AraStar::new(AnytimeConfig::new(
            EpsList::new(schedules[1].clone()).unwrap(),
        )),
    ];
    let mut checked = 0;
    for case in 0..10_000 {
        let (w, h) = (8 + next() % 17, 8 + next() % 17);
        let density = 15 + next() % 25;
        let mask: Vec<bool> = (0..w * h).map(|_| next() % 100 >= density).collect();
        let s = (next() % w, next() % h);
        let g = (next() % w, next() % h);
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let space = GridSpace::eight(&grid);
        let heur = Octile::new(&space, g);
        let Some(opt) = oracle(&space, s, g) else {
            continue;
        };
        let driver = &mut ara[case % 2];
        let r = driver
            .run(&space, SearchQuery::new(s, &Target(g), &heur))
            .unwrap();
        check_improvements(&r.improvements, opt, TOL)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        let c = r.solution().unwrap().cost;
        assert!(
            (c - opt).abs() <= TOL * opt.max(1.0),
            "case {case}: {c} vs {opt}"
        );
        checked += 1;
    }
    assert!(checked > 7000, "only {checked} solvable cases");
}

/// Records, per node, the g of its last expansion and fails on a re-expansion that does not
/// lower g (ARA* re-expands a node only when its g improved).
#[derive(Default)]
struct ReexpansionCheck {
    last: std::collections::HashMap<Cell, f64>,
    goal: Option<Cell>,
    violations: usize,
    reexpanded: usize,
}

impl adfa_search_core::Observer<Cell, f64> for ReexpansionCheck {
    fn on_expand(&mut self, node: Cell, g: f64) {
        if Some(node) == self.goal {
            return; // the goal is taken off the open list, never expanded
        }
        if let Some(&prev) = self.last.get(&node) {
            self.reexpanded += 1;
            if g >= prev {
                self.violations += 1;
            }
        }
        self.last.insert(node, g);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// No wasted work: a node is expanded again only with a strictly smaller g.
    #[test]
    fn reexpansions_only_after_improvement((w, h, mask, s, g) in grid_strategy(), steps in schedule_strategy()) {
        let (grid, s, g) = setup(w, h, &mask, s, g);
        let space = GridSpace::eight(&grid);
        let heur = Octile::new(&space, g);
        let mut ara = AraStar::new(AnytimeConfig::new(EpsList::new(steps).unwrap()));
        let mut check = ReexpansionCheck { goal: Some(g), ..Default::default() };
        ara.search_observed(&space, SearchQuery::new(s, &Target(g), &heur), &mut Vec::new(), |_, _| {}, &mut check).unwrap();
        prop_assert_eq!(check.violations, 0, "{} of {} re-expansions without improvement", check.violations, check.reexpanded);
    }
}
