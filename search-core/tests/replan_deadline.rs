//! Replanners under a time limit (issue 15, items 1 and 2): a budget built once and reused
//! for every update is a per-update limit, and a replanner whose searches run out of budget
//! keeps the longest still-valid prefix of its old path instead of losing its plan.
//!
//! No wall-clock thresholds: the deterministic tests use `Duration::ZERO` (always expired)
//! or expansion limits; the tests with real limits only rely on "a deadline cannot fire
//! before the limit has passed since the call started".

mod replan_common;

use adfa_search_core::replan::SpliceTarget;
use adfa_search_core::{
    Budget, BudgetLimit, DStarLite, FromScratch, ReplanAction, Replanner, SearchSpace,
    SearchStatus, Splicing, costs_agree, dijkstra, path_cost,
};
use proptest::prelude::*;
use replan_common::{Grid, Rng, octile_to, random_grid};
use std::time::{Duration, Instant};

/// The longest still-valid prefix of `old` from `robot` on `space` (empty when the robot is
/// not on it): what a replanner out of budget must keep.
fn valid_prefix(space: &Grid, old: &[usize], robot: usize) -> Vec<usize> {
    let Some(r) = old.iter().position(|&n| n == robot) else {
        return Vec::new();
    };
    let rest = &old[r..];
    let mut k = 1;
    while k < rest.len()
        && space.is_valid_node(rest[k])
        && space.edge_cost(rest[k - 1], rest[k]).is_some()
    {
        k += 1;
    }
    rest[..k].to_vec()
}

fn optimum(space: &Grid, from: usize, goal: usize) -> Option<f64> {
    dijkstra(space, from, goal)
        .unwrap()
        .solution()
        .map(|p| p.cost)
}

/// The replanners under test, with a way to set their per-call budget.
trait Subject: Replanner<Grid> {
    fn set_budget(&mut self, budget: Budget);
    /// Whether every path found is optimal (D* Lite, A* from scratch).
    fn optimal(&self) -> bool;
}

type Da = Splicing<
    usize,
    f64,
    adfa_search_core::BestFirst<usize, f64>,
    adfa_search_core::replan::MinF,
    fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>,
>;

fn boxed_octile(g: &Grid, t: usize) -> Box<dyn Fn(usize) -> f64> {
    Box::new(octile_to(g, t))
}

fn da(target: SpliceTarget) -> Da {
    Splicing::da(boxed_octile as fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>).with_target(target)
}

impl Subject for Da {
    fn set_budget(&mut self, budget: Budget) {
        self.budget = budget;
    }
    fn optimal(&self) -> bool {
        false
    }
}

type Scratch = FromScratch<
    usize,
    adfa_search_core::BestFirst<usize, f64>,
    fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>,
>;

fn scratch() -> Scratch {
    FromScratch::astar(boxed_octile as fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>)
}

impl Subject for Scratch {
    fn set_budget(&mut self, budget: Budget) {
        self.budget = budget;
    }
    fn optimal(&self) -> bool {
        true
    }
}

type Dsl = DStarLite<usize, f64, fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>>;

fn dstar() -> Dsl {
    DStarLite::new(boxed_octile as fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>)
}

impl Subject for Dsl {
    fn set_budget(&mut self, budget: Budget) {
        self.budget = budget;
    }
    fn optimal(&self) -> bool {
        true
    }
}

fn subjects() -> Vec<(&'static str, Box<dyn Subject>)> {
    vec![
        ("DA* (goal)", Box::new(da(SpliceTarget::Goal))),
        ("DA* (rejoin)", Box::new(da(SpliceTarget::Rejoin))),
        (
            "DA* (rejoin cheapest)",
            Box::new(da(SpliceTarget::RejoinCheapest)),
        ),
        ("A* from scratch", Box::new(scratch())),
        ("D* Lite", Box::new(dstar())),
    ]
}

/// A 40×30 grid with a wall across the middle, open at both ends.
fn two_rooms() -> (Grid, usize, usize) {
    let mut g = Grid::open(40, 30);
    for x in 3..37 {
        let i = g.at(x, 15);
        g.free[i] = false;
    }
    let (s, t) = (g.at(20, 2), g.at(20, 27));
    (g, s, t)
}

/// Item 1 as reported: a 500 ms per-update budget built once, the update 600 ms later still
/// searches (on main the limit was a deadline fixed when the budget was built: the update
/// reported `BudgetExhausted` with an empty path).
#[test]
fn a_reused_per_update_limit_still_plans_later() {
    let limit = Duration::from_millis(500);
    let mut all: Vec<_> = subjects()
        .into_iter()
        .map(|(name, mut r)| {
            let (grid, s, t) = two_rooms();
            r.set_budget(Budget::unlimited().with_time_limit(limit));
            let out = r.plan(&grid, s, t).unwrap();
            assert!(out.solution().is_some(), "{name}: first plan {out:?}");
            (name, r, grid, t)
        })
        .collect();
    std::thread::sleep(Duration::from_millis(600));
    for (name, r, grid, t) in &mut all {
        // Block the opening the path goes through: it must be replanned by a search.
        let crossing = r.path().iter().find(|&&i| grid.xy(i).1 == 15).copied();
        let xs = if grid.xy(crossing.unwrap()).0 < 20 {
            0..3
        } else {
            37..40
        };
        let mut changed = Vec::new();
        for x in xs {
            let i = grid.at(x, 15);
            grid.free[i] = false;
            changed.push(i);
        }
        let robot = r.path()[1];
        let began = Instant::now();
        let out = r.update(grid, robot, &changed).unwrap();
        assert!(out.searches > 0, "{name}: {out:?}");
        if out.status == SearchStatus::BudgetExhausted(BudgetLimit::Deadline) {
            // Only possible if this update itself ran for the whole limit.
            assert!(
                began.elapsed() >= limit,
                "{name}: deadline too early {out:?}"
            );
        } else {
            let cost = out.solution().unwrap_or_else(|| panic!("{name}: {out:?}"));
            let p = r.path();
            assert_eq!((p.first(), p.last()), (Some(&robot), Some(&*t)), "{name}");
            assert!(costs_agree(path_cost(&*grid, p).unwrap(), cost, 1e-9));
        }
    }
}

/// One step of a walking robot: its replanner's answer checked against the map.
fn check_answer(
    name: &str,
    grid: &Grid,
    r: &dyn Subject,
    out: &adfa_search_core::ReplanOutcome<usize, f64>,
    robot: usize,
    goal: usize,
    kept: &[usize],
) -> Result<(), TestCaseError> {
    let p = r.path();
    if !p.is_empty() {
        prop_assert_eq!(p.first(), Some(&robot), "{}: path {:?}", name, p);
        let walked = path_cost(grid, p);
        prop_assert!(walked.is_some(), "{}: not a valid walk {:?}", name, p);
        prop_assert!(costs_agree(walked.unwrap(), out.cost.unwrap(), 1e-9));
    }
    match out.status {
        SearchStatus::Found => {
            prop_assert_eq!(p.last(), Some(&goal), "{}", name);
            prop_assert_eq!(out.solution(), out.cost);
            if r.optimal() {
                let o = optimum(grid, robot, goal).unwrap();
                prop_assert!(costs_agree(out.cost.unwrap(), o, 1e-9), "{}", name);
            }
        }
        SearchStatus::NoPath => {
            prop_assert!(p.is_empty(), "{}", name);
            prop_assert_eq!(optimum(grid, robot, goal), None, "{}", name);
        }
        SearchStatus::BudgetExhausted(_) => {
            // Exactly the longest still-valid prefix of the previous path.
            prop_assert_eq!(p, kept, "{}: {:?}", name, out);
            let complete = kept.last() == Some(&goal);
            prop_assert_eq!(
                out.action,
                ReplanAction::KeptPrefix {
                    nodes: kept.len(),
                    complete
                },
                "{}",
                name
            );
            prop_assert_eq!(out.solution().is_some(), complete, "{}", name);
        }
    }
    Ok(())
}

/// Random walls toggled (never the robot's cell or the goal); returns the changed cells.
fn toggle(rng: &mut Rng, grid: &mut Grid, path: &[usize], robot: usize, goal: usize) -> Vec<usize> {
    let mut changed = Vec::new();
    for _ in 0..rng.below(4) {
        let cell = if path.len() > 2 && rng.chance(0.6) {
            path[rng.below(path.len())]
        } else {
            rng.below(grid.w * grid.h)
        };
        if cell != robot && cell != goal {
            grid.free[cell] = !grid.free[cell];
            changed.push(cell);
        }
    }
    changed
}

/// Item 2's property: random change sequences under tiny budgets (a zero time limit, small
/// expansion limits) never leave the robot without the longest still-valid prefix of its
/// previous path; every held path is a valid walk; a roomy budget again reaches the goal
/// (optimally for D* Lite and A* from scratch).
fn tiny_budget_case(seed: u64, which: usize) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 14, 12, 0.2);
    let (name, mut r) = subjects().swap_remove(which);
    let tiny = |rng: &mut Rng| match rng.below(4) {
        0 => Budget::unlimited().with_time_limit(Duration::ZERO),
        1 => Budget::unlimited().with_max_expansions(rng.below(40) as u64),
        2 => Budget::unlimited()
            .with_time_limit(Duration::ZERO)
            .with_max_expansions(5),
        _ => Budget::unlimited().with_max_expansions(rng.below(200) as u64),
    };
    r.set_budget(tiny(&mut rng));
    let out = r.plan(&grid, start, goal).unwrap();
    check_answer(name, &grid, &*r, &out, start, goal, &[])?;
    let mut robot = start;
    for _ in 0..25 {
        let path = r.path().to_vec();
        if path.len() > 1 {
            robot = path[rng.below(3).min(path.len() - 1)];
        }
        if robot == goal {
            break;
        }
        let changed = toggle(&mut rng, &mut grid, &path, robot, goal);
        let kept = valid_prefix(&grid, &path, robot);
        r.set_budget(tiny(&mut rng));
        let out = r.update(&grid, robot, &changed).unwrap();
        check_answer(name, &grid, &*r, &out, robot, goal, &kept)?;
    }
    // A roomy budget again: the path reaches the goal whenever the goal is reachable.
    r.set_budget(Budget::unlimited().with_time_limit(Duration::from_secs(3600)));
    let path = r.path().to_vec();
    let kept = valid_prefix(&grid, &path, robot);
    let out = r.update(&grid, robot, &[]).unwrap();
    check_answer(name, &grid, &*r, &out, robot, goal, &kept)?;
    prop_assert!(
        !matches!(out.status, SearchStatus::BudgetExhausted(_)),
        "{}: {:?}",
        name,
        out
    );
    prop_assert_eq!(
        out.solution().is_some(),
        optimum(&grid, robot, goal).is_some(),
        "{}",
        name
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn tiny_budgets_keep_the_valid_prefix(seed in any::<u64>(), which in 0usize..5) {
        tiny_budget_case(seed, which)?;
    }
}

/// `n` replanning calls under the replanner's (reused) budget: the robot walks, walls come
/// and go, a new reachable goal is planned on arrival (or when cut off). Returns how many
/// calls reported a path to the goal;
/// panics if a path is lost or invalid, or if a call ran out of time before `limit`.
fn walk_updates(name: &str, r: &mut dyn Subject, n: usize, limit: Duration) -> usize {
    let mut rng = Rng::new(0x5EED ^ name.len() as u64);
    let (mut grid, start, mut goal) = random_grid(&mut rng, 30, 30, 0.15);
    let out = r.plan(&grid, start, goal).unwrap();
    let mut robot = start;
    let mut solved = usize::from(out.solution().is_some());
    let mut updates = 0;
    while updates < n {
        let path = r.path().to_vec();
        if path.len() > 1 {
            robot = path[1];
        }
        if robot == goal || path.is_empty() {
            // Arrived (or cut off): a new goal, planned under the same reused budget (a
            // call like the updates: it counts).
            // A reachable goal when there is one (a fresh plan needs no list of changes, so
            // the walls around an enclosed robot may simply go).
            let mut tries = 0;
            goal = loop {
                let g = rng.below(grid.w * grid.h);
                tries += 1;
                if grid.free[g] && optimum(&grid, robot, g).is_some() {
                    break g;
                }
                if tries % 20 == 0 {
                    for i in 0..grid.w * grid.h {
                        if grid.octile(i, robot) < 2.0 {
                            grid.free[i] = true;
                        }
                    }
                }
            };
            let began = Instant::now();
            let out = r.plan(&grid, robot, goal).unwrap();
            updates += 1;
            solved += usize::from(out.solution().is_some());
            if let SearchStatus::BudgetExhausted(_) = out.status {
                assert!(
                    began.elapsed() >= limit,
                    "{name}: plan out of time after {:?}: {out:?}",
                    began.elapsed()
                );
            }
            continue;
        }
        // Half the time a wall appears on the path ahead, and one wall somewhere vanishes
        // (the density stays about the same over the 1,000 updates).
        let mut changed = Vec::new();
        if rng.chance(0.5) && path.len() > 2 {
            let cell = path[1 + rng.below(path.len() - 2)];
            if cell != robot && cell != goal {
                grid.free[cell] = false;
                changed.push(cell);
            }
        }
        let cell = rng.below(grid.w * grid.h);
        if !grid.free[cell] {
            grid.free[cell] = true;
            changed.push(cell);
        }
        let kept = valid_prefix(&grid, &path, robot);
        let began = Instant::now();
        let out = r.update(&grid, robot, &changed).unwrap();
        updates += 1;
        let p = r.path();
        match out.status {
            SearchStatus::Found => {
                assert_eq!((p.first(), p.last()), (Some(&robot), Some(&goal)), "{name}");
                assert!(path_cost(&grid, p).is_some(), "{name}: invalid path");
                solved += 1;
            }
            SearchStatus::NoPath => {
                assert_eq!(optimum(&grid, robot, goal), None, "{name}");
            }
            SearchStatus::BudgetExhausted(limit_hit) => {
                // Only the clock can stop these searches, and only after the whole limit.
                assert_eq!(limit_hit, BudgetLimit::Deadline, "{name}");
                assert!(
                    began.elapsed() >= limit,
                    "{name}: update {updates} out of time after {:?} (limit {limit:?}): {out:?}",
                    began.elapsed()
                );
                assert_eq!(p, &kept[..], "{name}: the valid prefix was not kept");
            }
        }
    }
    solved
}

/// The "show": under a reused small per-update limit, 1,000 updates never lose the
/// path. The budget is built before a pause longer than the limit, so a limit fixed when
/// the budget was built (main) has expired before the first update.
#[test]
fn a_thousand_updates_under_a_reused_limit_keep_their_path() {
    let limit = Duration::from_millis(20);
    for (name, mut r) in subjects() {
        r.set_budget(Budget::unlimited().with_time_limit(limit));
        std::thread::sleep(limit + Duration::from_millis(10));
        let solved = walk_updates(name, &mut *r, 1000, limit);
        println!("{name}: {solved} of 1000 calls with a path to the goal");
        assert!(solved > 0, "{name}");
    }
}

/// The absolute deadline stays available and means the same instant for every call.
#[test]
fn an_absolute_deadline_expires_for_every_later_call() {
    let (grid, s, t) = two_rooms();
    for (name, mut r) in subjects() {
        r.set_budget(Budget::unlimited());
        r.plan(&grid, s, t).unwrap();
        let old = r.path().to_vec();
        r.set_budget(Budget::unlimited().with_deadline(Instant::now()));
        // Moved one step, nothing changed: the splicing replanners keep the path without
        // searching; the searching ones run out and keep the whole (valid) old path.
        let out = r.update(&grid, old[1], &[]).unwrap();
        assert_eq!(r.path(), &old[1..], "{name}");
        assert!(out.solution().is_some(), "{name}: {out:?}");
        if matches!(out.status, SearchStatus::BudgetExhausted(_)) {
            assert_eq!(
                out.action,
                ReplanAction::KeptPrefix {
                    nodes: old.len() - 1,
                    complete: true
                }
            );
        }
        // A fresh plan under the passed deadline has nothing to keep.
        let out = r.plan(&grid, s, t).unwrap();
        assert_eq!(
            (out.status, out.solution(), r.path().len()),
            (
                SearchStatus::BudgetExhausted(BudgetLimit::Deadline),
                None,
                0
            ),
            "{name}"
        );
    }
}
