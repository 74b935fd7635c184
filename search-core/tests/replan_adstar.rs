//! AD*: every path it reports is valid and within its proven bound of a fresh Dijkstra; once
//! ε reaches 1 it equals Dijkstra after every update; an update out of budget keeps a valid
//! path and the next one resumes.

mod replan_common;

use adfa_search_core::{
    AdStar, Budget, DStarLite, DenseSpace, EpsList, Layered, ReplanAction, ReplanError,
    ReplanOutcome, Replanner, SearchStatus, costs_agree, dijkstra, path_cost,
};
use proptest::prelude::*;
use replan_common::{Grid, Rng, octile_to, random_grid};
use std::time::Duration;

fn optimum<S: DenseSpace<Node = usize, Cost = f64>>(
    space: &S,
    from: usize,
    goal: usize,
) -> Option<f64> {
    dijkstra(space, from, goal)
        .unwrap()
        .solution()
        .map(|p| p.cost)
}

/// The outcome against Dijkstra: same reachability, a valid path from the robot to the
/// goal costing `cost`, `cost ≤ bound × optimum`, and `cost = optimum` when the bound is 1.
fn check<S, R>(
    space: &S,
    replanner: &R,
    out: &ReplanOutcome<usize, f64>,
    robot: usize,
    goal: usize,
) -> Result<(), TestCaseError>
where
    S: DenseSpace<Node = usize, Cost = f64>,
    R: Replanner<S>,
{
    let opt = optimum(space, robot, goal);
    prop_assert_eq!(
        out.cost.is_some(),
        opt.is_some(),
        "cost {:?} vs optimum {:?}",
        out.cost,
        opt
    );
    match (out.cost, opt) {
        (Some(c), Some(o)) => {
            prop_assert_eq!(out.status, SearchStatus::Found);
            prop_assert!(out.bound >= 1.0 && out.bound.is_finite());
            prop_assert!(
                c <= out.bound * o * (1.0 + 1e-9) + 1e-9,
                "AD* {} > bound {} x Dijkstra {}",
                c,
                out.bound,
                o
            );
            if out.bound == 1.0 {
                prop_assert!(costs_agree(c, o, 1e-9), "AD* {} vs Dijkstra {}", c, o);
            }
            let p = replanner.path();
            prop_assert_eq!(p.first(), Some(&robot));
            prop_assert_eq!(p.last(), Some(&goal));
            let walked = path_cost(space, p);
            prop_assert!(
                walked.is_some_and(|w| costs_agree(w, c, 1e-9)),
                "path {:?}",
                p
            );
        }
        _ => {
            prop_assert_eq!(out.status, SearchStatus::NoPath);
            prop_assert!(replanner.path().is_empty());
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Walls appear (mostly on the path) and vanish, the robot walks, and ε falls; some
    /// updates change nothing (the anytime step), some change many cells (ε raised again).
    #[test]
    fn adstar_within_bound_and_exact_at_one(seed in any::<u64>()) {
        plain_case(seed)?;
    }

    /// Entry costs change (a cost layer), including cells becoming impassable.
    #[test]
    fn adstar_on_a_changing_cost_layer(seed in any::<u64>()) {
        layer_case(seed)?;
    }

    /// Out of budget (zero time or a few expansions) every call keeps a valid walk from the
    /// robot; with the budget back, the next call completes within its bound.
    #[test]
    fn adstar_out_of_budget_keeps_a_valid_path(seed in any::<u64>()) {
        budget_case(seed)?;
    }
}

fn plain_case(seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 13, 11, 0.2);
    let schedule = EpsList::new(vec![3.0, 2.0, 1.5, 1.0]).unwrap();
    let mut d = AdStar::new(octile_to)
        .with_schedule(&schedule)
        .unwrap()
        .with_significant_change(4)
        .with_fresh_fallback(false);
    let out = d.plan(&grid, start, goal).unwrap();
    prop_assert_eq!(d.epsilon(), 3.0);
    check(&grid, &d, &out, start, goal)?;
    let mut robot = start;
    let mut eps = 3.0;
    for _ in 0..16 {
        let path = d.path().to_vec();
        if path.len() > 1 && rng.chance(0.7) {
            robot = path[(1 + rng.below(3)).min(path.len() - 1)];
        }
        if robot == goal {
            break;
        }
        let mut changed = Vec::new();
        let n_changes = if rng.chance(0.15) {
            4 + rng.below(6)
        } else {
            rng.below(3)
        };
        for _ in 0..n_changes {
            let cell = if path.len() > 2 && rng.chance(0.6) {
                path[rng.below(path.len())]
            } else {
                rng.below(grid.w * grid.h)
            };
            if cell != robot && !changed.contains(&cell) {
                grid.free[cell] = !grid.free[cell];
                changed.push(cell);
            }
        }
        let out = d.update(&grid, robot, &changed).unwrap();
        prop_assert_eq!(out.action, ReplanAction::Repaired);
        // The paper's Fig. 4: raised on significant changes, else one step lower.
        let expected = if changed.len() >= 4 {
            3.0
        } else {
            match eps {
                3.0 => 2.0,
                2.0 => 1.5,
                _ => 1.0,
            }
        };
        prop_assert_eq!(d.epsilon(), expected);
        eps = expected;
        if out.cost.is_some() {
            // ε, or tighter when `cost / h(goal)` proves more (`check` holds it to Dijkstra).
            prop_assert!(out.bound <= expected);
            prop_assert_eq!(d.proven_bound(), out.bound);
        }
        check(&grid, &d, &out, robot, goal)?;
    }
    Ok(())
}

fn layer_case(seed: u64) -> Result<(), TestCaseError> {
    layer_case_with(seed, false)?;
    layer_case_with(seed, true)
}

/// Random cost-layer changes; with `fallback` the repair of a broken path may give way to a
/// fresh plan ([`AdStar::fresh_fallback`]), which restarts ε.
fn layer_case_with(seed: u64, fallback: bool) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (grid, start, goal) = random_grid(&mut rng, 12, 10, 0.1);
    let n = grid.w * grid.h;
    let mut layer: Vec<Option<f64>> = (0..n)
        .map(|_| {
            Some(if rng.chance(0.3) {
                0.5 * rng.below(4) as f64
            } else {
                0.0
            })
        })
        .collect();
    let factory =
        |s: &Layered<&Grid, &dyn Fn(usize) -> Option<f64>>, t: usize| octile_to(s.inner, t);
    let mut d = AdStar::new(factory)
        .with_significant_change(usize::MAX)
        .with_fresh_fallback(fallback);
    {
        let l = |i: usize| layer[i];
        let space = Layered::new(&grid, &l as &dyn Fn(usize) -> Option<f64>);
        let out = d.plan(&space, start, goal).unwrap();
        check(&space, &d, &out, start, goal)?;
    }
    let mut robot = start;
    let mut updates = 0;
    for _ in 0..12 {
        let path = d.path().to_vec();
        if path.len() > 1 {
            robot = path[1.min(path.len() - 1)];
        }
        if robot == goal {
            break;
        }
        let mut changed = Vec::new();
        for _ in 0..1 + rng.below(4) {
            let cell = if path.len() > 2 && rng.chance(0.6) {
                path[1 + rng.below(path.len() - 1)]
            } else {
                rng.below(n)
            };
            if cell == robot {
                continue;
            }
            layer[cell] = match rng.below(4) {
                0 => None,
                k => Some(0.75 * (k - 1) as f64),
            };
            changed.push(cell);
        }
        let l = |i: usize| layer[i];
        let space = Layered::new(&grid, &l as &dyn Fn(usize) -> Option<f64>);
        let out = d.update(&space, robot, &changed).unwrap();
        updates += 1;
        check(&space, &d, &out, robot, goal)?;
    }
    // Never raised: ε reached 1 after two updates and stayed.
    if updates >= 2 && !fallback {
        prop_assert_eq!(d.epsilon(), 1.0);
    }
    Ok(())
}

fn budget_case(seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 13, 11, 0.15);
    let mut d = AdStar::new(octile_to);
    let out = d.plan(&grid, start, goal).unwrap();
    check(&grid, &d, &out, start, goal)?;
    let mut robot = start;
    for round in 0..10 {
        let path = d.path().to_vec();
        if path.len() > 1 {
            robot = path[1];
        }
        if robot == goal {
            break;
        }
        let mut changed = Vec::new();
        for _ in 0..1 + rng.below(3) {
            let cell = if path.len() > 2 && rng.chance(0.7) {
                path[1 + rng.below(path.len() - 1)]
            } else {
                rng.below(grid.w * grid.h)
            };
            if cell != robot && !changed.contains(&cell) {
                grid.free[cell] = !grid.free[cell];
                changed.push(cell);
            }
        }
        d.budget = if round % 2 == 0 {
            Budget::unlimited().with_time_limit(Duration::ZERO)
        } else {
            Budget::unlimited().with_max_expansions(rng.below(4) as u64)
        };
        let eps_before = d.epsilon();
        let old = d.path().to_vec();
        let out = d.update(&grid, robot, &changed).unwrap();
        match out.status {
            SearchStatus::BudgetExhausted(_) => {
                let ReplanAction::KeptPrefix { nodes, complete } = out.action else {
                    return Err(TestCaseError::fail(format!("action {:?}", out.action)));
                };
                let p = d.path();
                prop_assert_eq!(p.len(), nodes);
                prop_assert_eq!(d.proven_bound(), out.bound);
                if complete {
                    // A kept path to the goal: `cost / h(goal)` still proves a bound.
                    let o = optimum(&grid, robot, goal).expect("a path exists");
                    prop_assert!(out.cost.unwrap() <= out.bound * o * (1.0 + 1e-9) + 1e-9);
                } else {
                    prop_assert_eq!(out.bound, f64::INFINITY);
                }
                if let Some(r) = old.iter().position(|&n| n == robot) {
                    // A prefix of the old path from the robot, valid on the new map.
                    prop_assert_eq!(p, &old[r..r + nodes]);
                    prop_assert!(nodes >= 1);
                    prop_assert_eq!(p[0], robot);
                    prop_assert!(path_cost(&grid, p).is_some(), "invalid kept path {:?}", p);
                    prop_assert_eq!(complete, p.last() == Some(&goal));
                } else {
                    prop_assert!(p.is_empty());
                }
                // An interrupted iteration keeps its ε, unless changes came while it was
                // unfinished below the first ε (`EpsRaise::OnOverrun`): then ε restarts.
                prop_assert!(d.epsilon() <= eps_before || d.epsilon() == 2.5);
            }
            _ => check(&grid, &d, &out, robot, goal)?,
        }
        // With the budget back, the next call (no new changes) completes within its bound.
        d.budget = Budget::unlimited();
        let out = d.update(&grid, robot, &[]).unwrap();
        check(&grid, &d, &out, robot, goal)?;
    }
    Ok(())
}

/// Seeds that failed while closed under-consistent nodes were deferred to INCONS (float
/// ties close a node an ulp before the node it depends on; its too-low `g` then led the
/// path into a dead end or a costlier detour).
#[test]
fn reopening_regressions() {
    for seed in [4381228766636763696, 10279534869515371383] {
        plain_case(seed).unwrap();
        layer_case(seed).unwrap();
        budget_case(seed).unwrap();
    }
}

#[test]
fn anytime_steps_on_a_still_map_reach_the_optimum() {
    let mut rng = Rng::new(11);
    let (grid, start, goal) = random_grid(&mut rng, 40, 30, 0.25);
    let opt = optimum(&grid, start, goal);
    let mut d = AdStar::new(octile_to);
    let mut out = d.plan(&grid, start, goal).unwrap();
    let mut bounds = vec![out.bound];
    let mut eps = vec![d.epsilon()];
    let mut costs = vec![out.cost];
    while d.epsilon() > 1.0 {
        out = d.improve(&grid).unwrap();
        bounds.push(out.bound);
        eps.push(d.epsilon());
        costs.push(out.cost);
    }
    assert_eq!(out.cost.is_some(), opt.is_some());
    if let Some(o) = opt {
        assert_eq!(eps, [2.5, 1.5, 1.0]);
        assert!(bounds.iter().zip(&eps).all(|(b, e)| b <= e) && bounds[2] == 1.0);
        for (c, b) in costs.iter().zip(&bounds) {
            assert!(c.unwrap() <= b * o + 1e-9, "{c:?} > {b} x {o}");
        }
        assert!(costs_agree(out.cost.unwrap(), o, 1e-9));
    }
    // Further steps on a still map cost nothing and change nothing.
    let again = d.improve(&grid).unwrap();
    assert_eq!(
        (again.cost, again.bound, again.stats.expanded),
        (out.cost, 1.0, 0)
    );
}

#[test]
fn zero_time_first_plan_then_resume() {
    let mut rng = Rng::new(5);
    let (grid, start, goal) = random_grid(&mut rng, 20, 20, 0.1);
    let mut d =
        AdStar::new(octile_to).with_budget(Budget::unlimited().with_time_limit(Duration::ZERO));
    let out = d.plan(&grid, start, goal).unwrap();
    assert!(matches!(out.status, SearchStatus::BudgetExhausted(_)));
    assert_eq!(
        out.action,
        ReplanAction::KeptPrefix {
            nodes: 0,
            complete: false
        }
    );
    assert!(d.path().is_empty() && out.solution().is_none());
    assert_eq!(d.epsilon(), 2.5);
    // Resumed with time: the interrupted first iteration completes at its ε.
    d.budget = Budget::unlimited();
    let out = d.update(&grid, start, &[]).unwrap();
    assert_eq!(d.epsilon(), 2.5);
    assert!(out.bound <= 2.5);
    let opt = optimum(&grid, start, goal);
    assert_eq!(out.cost.is_some(), opt.is_some());
    if let (Some(c), Some(o)) = (out.cost, opt) {
        assert!(c <= 2.5 * o + 1e-9);
    }
}

#[test]
fn errors_and_bad_schedules() {
    let grid = Grid::open(6, 6);
    let mut d = AdStar::new(octile_to);
    assert_eq!(d.update(&grid, 0, &[]), Err(ReplanError::NotPlanned));
    assert_eq!(d.improve(&grid), Err(ReplanError::NotPlanned));
    assert!(matches!(
        d.plan(&grid, 0, 99),
        Err(ReplanError::InvalidGoal(_))
    ));
    d.plan(&grid, 0, 35).unwrap();
    assert!(d.update(&grid, 0, &[1000]).is_err());
    // Nothing was touched by the failed call.
    assert!(d.update(&grid, 0, &[]).unwrap().cost.is_some());
    let bad = EpsList::new(vec![2.0, 1.0]).unwrap();
    assert!(
        AdStar::<usize, f64, _>::new(octile_to)
            .with_schedule(&bad)
            .is_ok()
    );
    struct Rising;
    impl std::fmt::Debug for Rising {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("Rising")
        }
    }
    impl adfa_search_core::EpsSchedule for Rising {
        fn epsilon(&self, step: usize) -> Option<f64> {
            Some(1.0 + step as f64)
        }
    }
    assert!(
        AdStar::<usize, f64, _>::new(octile_to)
            .with_schedule(&Rising)
            .is_err()
    );
}

/// Not a timed test: prints AD*'s and D* Lite's expansions over the same random change
/// sequences (`cargo test -p adfa-search-core --test replan_adstar -- --nocapture
/// expansions`), and checks both against Dijkstra at ε = 1.
#[test]
fn expansions_against_dstar_lite() {
    for seed in [1u64, 2, 3, 4, 5] {
        let mut rng = Rng::new(seed);
        let (mut grid, start, goal) = random_grid(&mut rng, 120, 90, 0.2);
        let mut ad = AdStar::new(octile_to);
        let mut ds = DStarLite::new(octile_to);
        let a = ad.plan(&grid, start, goal).unwrap();
        let b = ds.plan(&grid, start, goal).unwrap();
        let (first_ad, first_ds) = (a.stats.expanded, b.stats.expanded);
        let (mut sum_ad, mut sum_ds) = (first_ad, first_ds);
        let mut ticks = 0;
        for _ in 0..40 {
            let path = ds.path().to_vec();
            if path.len() < 3 {
                break;
            }
            let robot = path[1];
            let mut changed = Vec::new();
            for _ in 0..3 {
                let cell = if rng.chance(0.5) {
                    path[2 + rng.below(path.len() - 2)]
                } else {
                    rng.below(grid.w * grid.h)
                };
                if cell != robot && cell != goal && !changed.contains(&cell) {
                    grid.free[cell] = !grid.free[cell];
                    changed.push(cell);
                }
            }
            let a = ad.update(&grid, robot, &changed).unwrap();
            let b = ds.update(&grid, robot, &changed).unwrap();
            sum_ad += a.stats.expanded;
            sum_ds += b.stats.expanded;
            ticks += 1;
            if a.bound == 1.0 {
                assert_eq!(a.cost.is_some(), b.cost.is_some());
                if let (Some(x), Some(y)) = (a.cost, b.cost) {
                    assert!(
                        costs_agree(x, y, 1e-9),
                        "seed {seed}: AD* {x} vs D* Lite {y}"
                    );
                }
            } else if let (Some(x), Some(y)) = (a.cost, b.cost) {
                assert!(x <= a.bound * y + 1e-9);
            }
        }
        println!(
            "seed {seed}: 120x90, {ticks} updates: first plan AD* {first_ad} vs D* Lite \
             {first_ds}; total AD* {sum_ad} vs D* Lite {sum_ds} ({:.2}x)",
            sum_ad as f64 / sum_ds.max(1) as f64
        );
    }
}

/// FNV-1a over a sequence of numbers: a fingerprint of every call's work.
struct Fingerprint(u64);

impl Fingerprint {
    fn add(&mut self, x: u64) {
        for b in x.to_le_bytes() {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x100_0000_01b3);
        }
    }

    fn outcome(&mut self, out: &ReplanOutcome<usize, f64>, path: &[usize]) {
        self.add(out.stats.expanded);
        self.add(out.stats.generated);
        self.add(out.cost.map_or(u64::MAX, f64::to_bits));
        self.add(out.bound.to_bits());
        self.add(path.len() as u64);
    }
}

/// One replanner over a seeded change sequence (walls toggled, entry costs changed on odd
/// seeds, some calls with no change), into `fp`; returns the expansions.
fn fingerprint_run<R: Replanner<Grid>>(seed: u64, r: &mut R, fp: &mut Fingerprint) -> u64 {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 30, 24, 0.2);
    let weighted = seed % 2 == 1;
    if weighted {
        for e in &mut grid.extra {
            if rng.chance(0.3) {
                *e = 0.5 * rng.below(4) as f64;
            }
        }
    }
    let out = r.plan(&grid, start, goal).unwrap();
    fp.outcome(&out, r.path());
    let mut total = out.stats.expanded;
    let mut robot = start;
    for _ in 0..20 {
        let path = r.path().to_vec();
        if path.len() > 1 && rng.chance(0.7) {
            robot = path[1];
        }
        if robot == goal {
            break;
        }
        let mut changed = Vec::new();
        for _ in 0..rng.below(4) {
            let cell = if path.len() > 2 && rng.chance(0.6) {
                path[rng.below(path.len())]
            } else {
                rng.below(grid.w * grid.h)
            };
            if cell != robot && !changed.contains(&cell) {
                if weighted && rng.chance(0.5) {
                    grid.extra[cell] = 0.75 * rng.below(3) as f64;
                } else {
                    grid.free[cell] = !grid.free[cell];
                }
                changed.push(cell);
            }
        }
        let out = r.update(&grid, robot, &changed).unwrap();
        fp.outcome(&out, r.path());
        total += out.stats.expanded;
    }
    total
}

/// Not a timed test: prints a fingerprint of D* Lite's and AD*'s work (expansions,
/// generated nodes, costs, bounds, path lengths of every call) over 200 seeded change
/// sequences, so that a refactoring of their shared core can show it changed nothing
/// (`cargo test -p adfa-search-core --test replan_adstar -- --nocapture fingerprint`).
#[test]
fn expansion_fingerprint() {
    let (mut fp_ds, mut fp_ad, mut fp_cut) = (Fingerprint(0), Fingerprint(0), Fingerprint(0));
    let (mut ex_ds, mut ex_ad, mut ex_cut) = (0, 0, 0);
    for seed in 0..200u64 {
        ex_ds += fingerprint_run(seed, &mut DStarLite::new(octile_to), &mut fp_ds);
        ex_ad += fingerprint_run(seed, &mut AdStar::new(octile_to), &mut fp_ad);
        let limit = Budget::unlimited().with_max_expansions(40 + seed % 50);
        ex_cut += fingerprint_run(
            seed,
            &mut DStarLite::new(octile_to).with_budget(limit.clone()),
            &mut fp_cut,
        );
        ex_cut += fingerprint_run(
            seed,
            &mut AdStar::new(octile_to).with_budget(limit),
            &mut fp_cut,
        );
    }
    assert!(ex_ad > 0 && ex_ds > 0 && ex_cut > 0);
    println!(
        "fingerprint: D* Lite {ex_ds} expansions {:016x}; AD* {ex_ad} expansions {:016x}; \
         expansion-limited both {ex_cut} expansions {:016x}",
        fp_ds.0, fp_ad.0, fp_cut.0
    );
}

/// AD* run as an anytime search: one improvement per ε on a still map, each within its
/// bound of Dijkstra, the last optimal; the same after a map change (an update run).
#[test]
fn run_anytime_records_every_iteration() {
    use adfa_search_core::AdStarStart;
    for seed in 0..20u64 {
        let mut rng = Rng::new(seed);
        let (mut grid, start, goal) = random_grid(&mut rng, 30, 24, 0.2);
        let mut d = AdStar::new(octile_to);
        let run = d
            .run_anytime(
                &grid,
                AdStarStart::Plan { start, goal },
                &Budget::unlimited(),
            )
            .unwrap();
        let Some(opt) = optimum(&grid, start, goal) else {
            assert!(run.improvements.is_empty() && run.last.cost.is_none());
            continue;
        };
        let eps: Vec<f64> = run.improvements.iter().map(|i| i.eps).collect();
        assert_eq!(eps, [2.5, 1.5, 1.0], "seed {seed}");
        assert!(run.improvements.iter().all(|i| i.bound <= i.eps));
        assert_eq!(run.calls, 3);
        for w in run.improvements.windows(2) {
            assert!(w[1].cost <= w[0].cost && w[1].expansions >= w[0].expansions);
            assert!(w[1].seconds >= w[0].seconds);
        }
        for i in &run.improvements {
            assert!(
                i.cost <= i.bound * opt + 1e-9,
                "seed {seed}: {i:?} vs {opt}"
            );
        }
        assert!(costs_agree(run.improvements[2].cost, opt, 1e-9));
        assert_eq!(run.stats.expanded, run.improvements[2].expansions);
        // Block the middle of the path: the update run starts at ε = 1 (the change is not
        // significant) and is optimal at once.
        let path = d.path().to_vec();
        if path.len() < 5 {
            continue;
        }
        let changed = vec![path[path.len() / 2]];
        grid.free[changed[0]] = false;
        let robot = path[1];
        let again = d
            .run_anytime(
                &grid,
                AdStarStart::Update {
                    robot,
                    changed: &changed,
                },
                &Budget::unlimited(),
            )
            .unwrap();
        match optimum(&grid, robot, goal) {
            Some(o) => {
                // Repaired at ε = 1, or (the repair outgrew a fresh plan) planned afresh
                // from the first ε; either way the run ends optimal.
                let eps: Vec<f64> = again.improvements.iter().map(|i| i.eps).collect();
                assert!(
                    eps == [1.0] || eps == [2.5, 1.5, 1.0],
                    "seed {seed}: {eps:?}"
                );
                let last = again.improvements.last().unwrap();
                assert_eq!(last.bound, 1.0);
                assert!(costs_agree(last.cost, o, 1e-9));
            }
            None => assert!(again.improvements.is_empty()),
        }
    }
}

/// [`AdStar::fresh_fallback`]: an update whose changes break the path costs at most the last
/// fresh plan's first iteration (the repair's cap) plus a fresh plan from the robot, and its
/// path is within its bound of Dijkstra; without the fallback the same update is repaired.
#[test]
fn fresh_fallback_caps_a_broken_paths_repair() {
    let mut fell_back = 0;
    for seed in 0..40u64 {
        let mut rng = Rng::new(seed);
        let (mut grid, start, goal) = random_grid(&mut rng, 40, 30, 0.15);
        let mut on = AdStar::new(octile_to).with_fresh_fallback(true);
        let mut off = AdStar::new(octile_to);
        let first = on.plan(&grid, start, goal).unwrap();
        off.plan(&grid, start, goal).unwrap();
        while on.epsilon() > 1.0 {
            on.improve(&grid).unwrap();
            off.improve(&grid).unwrap();
        }
        let path = on.path().to_vec();
        if path.len() < 9 {
            continue;
        }
        // Block a 3-cell wall across the middle of the path.
        let mid = path[path.len() / 2];
        let changed: Vec<usize> = [mid.wrapping_sub(1), mid, mid + 1]
            .into_iter()
            .filter(|&c| c < grid.w * grid.h && c != path[1] && c != goal)
            .collect();
        for &c in &changed {
            grid.free[c] = false;
        }
        let robot = path[1];
        let a = on.update(&grid, robot, &changed).unwrap();
        let b = off.update(&grid, robot, &changed).unwrap();
        assert_eq!(b.action, ReplanAction::Repaired);
        check(&grid, &on, &a, robot, goal).unwrap();
        check(&grid, &off, &b, robot, goal).unwrap();
        if a.action == ReplanAction::Full {
            fell_back += 1;
            let fresh = AdStar::new(octile_to).plan(&grid, robot, goal).unwrap();
            assert!(
                a.stats.expanded <= first.stats.expanded + fresh.stats.expanded,
                "seed {seed}: {} > {} + {}",
                a.stats.expanded,
                first.stats.expanded,
                fresh.stats.expanded
            );
            assert!(b.stats.expanded >= first.stats.expanded);
        }
    }
    assert!(fell_back > 0, "no case exercised the fallback");
}

/// An expansion limit covers the whole run, and the budget AD* had is restored.
#[test]
fn run_anytime_shares_one_budget() {
    use adfa_search_core::AdStarStart;
    let mut rng = Rng::new(3);
    let (grid, start, goal) = random_grid(&mut rng, 60, 40, 0.2);
    let opt = optimum(&grid, start, goal).unwrap();
    for limit in [0u64, 5, 50, 300, 1000] {
        let mut d = AdStar::new(octile_to).with_budget(Budget::unlimited().with_max_expansions(7));
        let run = d
            .run_anytime(
                &grid,
                AdStarStart::Plan { start, goal },
                &Budget::unlimited().with_max_expansions(limit),
            )
            .unwrap();
        assert!(
            run.stats.expanded <= limit,
            "{} > {limit}",
            run.stats.expanded
        );
        assert_eq!(d.budget.max_expansions, Some(7));
        for i in &run.improvements {
            assert!(i.expansions <= limit && i.cost <= i.bound * opt + 1e-9);
        }
        if run.improvements.len() < 3 {
            assert!(matches!(run.last.status, SearchStatus::BudgetExhausted(_)));
        }
    }
}

/// The profiles of ARA* and restarting weighted A*: at every instant the best-so-far cost
/// is within the proven bound of Dijkstra, and neither cost nor bound ever rises.
#[test]
fn quality_profiles_hold_their_bounds() {
    use adfa_search_core::{AraStar, QualityProfile, RestartingWeighted, Target, profile_anytime};
    let mut rng = Rng::new(9);
    let (grid, start, goal) = random_grid(&mut rng, 80, 60, 0.25);
    let Some(opt) = optimum(&grid, start, goal) else {
        return;
    };
    let instants: Vec<Duration> = [0u64, 1, 2, 5, 10, 20, 50, 2000]
        .iter()
        .map(|&ms| Duration::from_millis(ms))
        .collect();
    let h = octile_to(&grid, goal);
    let check = |p: &QualityProfile<f64>| {
        assert_eq!(p.points.len(), instants.len());
        for (pt, &at) in p.points.iter().zip(&instants) {
            assert_eq!(pt.at, at);
            match pt.cost {
                Some(c) => assert!(c <= pt.bound * opt + 1e-9 && pt.bound >= 1.0),
                None => assert_eq!(pt.bound, f64::INFINITY),
            }
        }
        for w in p.points.windows(2) {
            assert!(w[1].bound <= w[0].bound);
            if let (Some(a), Some(b)) = (w[0].cost, w[1].cost) {
                assert!(b <= a);
            } else {
                assert!(w[0].cost.is_none());
            }
        }
    };
    let profile = |search: &mut dyn FnMut(&Budget) -> QualityProfile<f64>| {
        check(&search(&Budget::unlimited()));
    };
    let target = Target(goal);
    let mut ara = AraStar::default();
    profile(&mut |b: &Budget| {
        profile_anytime(&mut ara, &grid, start, &target, &h, b, &instants).unwrap()
    });
    let mut restart = RestartingWeighted::default();
    profile(&mut |b: &Budget| {
        profile_anytime(&mut restart, &grid, start, &target, &h, b, &instants).unwrap()
    });
    // AD*'s improvements sample the same way.
    let mut d = AdStar::new(octile_to);
    let run = d
        .run_anytime(
            &grid,
            adfa_search_core::AdStarStart::Plan { start, goal },
            &Budget::unlimited().with_time_limit(Duration::from_secs(2)),
        )
        .unwrap();
    check(&QualityProfile::from_improvements(
        &run.improvements,
        &instants,
    ));
}
