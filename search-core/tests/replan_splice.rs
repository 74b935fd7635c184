//! The splicing replanner (DA*) and the from-scratch reference: validity after random change
//! sequences, kept paths, rejoining, relay selection by eq. 2 and eq. 4.

mod replan_common;

use adfa_search_core::replan::{LastBefore, MinF, RelayRule, turning_points};
use adfa_search_core::{
    BestFirst, FromScratch, ReplanAction, ReplanError, Replanner, SearchSpace, SearchStatus,
    SpliceTarget, Splicing, costs_agree, dijkstra, path_cost,
};
use proptest::prelude::*;
use replan_common::{Grid, Rng, SQRT2, octile_to, random_grid};

type Da = Splicing<
    usize,
    f64,
    BestFirst<usize, f64>,
    RelayRule,
    fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>,
>;

fn boxed_octile(grid: &Grid, target: usize) -> Box<dyn Fn(usize) -> f64> {
    Box::new(octile_to(grid, target))
}

fn da(rule: RelayRule, target: SpliceTarget) -> Da {
    Splicing::new(
        BestFirst::astar(),
        rule,
        boxed_octile as fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>,
    )
    .with_target(target)
}

fn optimum(grid: &Grid, from: usize, goal: usize) -> Option<f64> {
    dijkstra(grid, from, goal)
        .unwrap()
        .solution()
        .map(|p| p.cost)
}

/// Independent re-implementation of the relay rule (eq. 2 candidates, eq. 4 choice) on the
/// remaining old path, for a grid whose costs did not change except by walls.
fn expected_min_f_relay(old_grid: &Grid, grid: &Grid, remaining: &[usize], goal: usize) -> usize {
    // First invalid node on the new grid.
    let mut first = remaining.len();
    for i in 1..remaining.len() {
        if path_cost(grid, &remaining[i - 1..=i]).is_none() {
            first = i;
            break;
        }
    }
    // g on the old grid (costs of walls-only grids do not change on valid edges).
    let mut g = vec![0.0];
    for i in 1..remaining.len() {
        let c = path_cost(old_grid, &remaining[i - 1..=i]).unwrap();
        g.push(g[i - 1] + c);
    }
    let h: Vec<f64> = remaining.iter().map(|&n| grid.octile(n, goal)).collect();
    let mut best_f = f64::INFINITY;
    let mut best_i = 0;
    for i in 0..first {
        let turning = i > 0
            && i + 1 < remaining.len()
            && (((g[i + 1] - g[i]) - (g[i] - g[i - 1])).abs() > 1e-7
                || ((h[i + 1] - h[i]) - (h[i] - h[i - 1])).abs() > 1e-7);
        if i == 0 || turning {
            let f = g[i] + h[i];
            if f <= best_f + 1e-7 {
                best_i = i;
                best_f = best_f.min(f);
            }
        }
    }
    best_i
}

/// Runs a random walk-and-change sequence on `replanner`, checking every returned path.
fn check_sequence<R: Replanner<Grid>>(
    replanner: &mut R,
    seed: u64,
    min_f_oracle: bool,
) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 14, 12, 0.22);
    let first = replanner.plan(&grid, start, goal).unwrap();
    let opt = optimum(&grid, start, goal);
    prop_assert_eq!(first.cost.is_some(), opt.is_some());
    if let (Some(c), Some(o)) = (first.cost, opt) {
        prop_assert!(costs_agree(c, o, 1e-9), "first plan {} vs {}", c, o);
    }
    let mut robot = start;
    for _step in 0..12 {
        if robot == goal {
            break;
        }
        // Walk 1..3 nodes along the current path.
        let path = replanner.path().to_vec();
        if path.len() > 1 {
            robot = path[(1 + rng.below(3)).min(path.len() - 1)];
        }
        let remaining: Vec<usize> = match path.iter().position(|&n| n == robot) {
            Some(r) => path[r..].to_vec(),
            None => vec![robot],
        };
        // Changes: block cells on the remaining path (most of the time) and elsewhere, free
        // some walls. Never the robot's cell.
        let old_grid = grid.clone();
        let mut changed = Vec::new();
        for _ in 0..1 + rng.below(3) {
            let cell = if remaining.len() > 1 && rng.chance(0.7) {
                remaining[1 + rng.below(remaining.len() - 1)]
            } else {
                rng.below(grid.w * grid.h)
            };
            if cell != robot && grid.free[cell] {
                grid.free[cell] = false;
                changed.push(cell);
            }
        }
        for _ in 0..rng.below(4) {
            let cell = rng.below(grid.w * grid.h);
            if !grid.free[cell] {
                grid.free[cell] = true;
                changed.push(cell);
            }
        }
        let out = replanner.update(&grid, robot, &changed).unwrap();
        let opt = optimum(&grid, robot, goal);
        let p = replanner.path();
        match out.cost {
            Some(c) => {
                prop_assert_eq!(out.status, SearchStatus::Found);
                prop_assert_eq!(p.first(), Some(&robot));
                prop_assert_eq!(p.last(), Some(&goal));
                let walked = path_cost(&grid, p);
                prop_assert!(
                    walked.is_some(),
                    "path invalid on the current grid: {:?}",
                    p
                );
                prop_assert!(costs_agree(walked.unwrap(), c, 1e-9));
                let o = opt.expect("a valid path exists, so the optimum must");
                prop_assert!(c >= o - 1e-9, "cost {} below optimum {}", c, o);
            }
            None => {
                prop_assert!(p.is_empty());
                prop_assert!(opt.is_none(), "replanner found no path but one exists");
            }
        }
        if out.action == ReplanAction::Kept {
            prop_assert_eq!(out.stats.expanded, 0);
            prop_assert_eq!(out.searches, 0);
            prop_assert_eq!(p, &remaining[..]);
        }
        if min_f_oracle && matches!(out.action, ReplanAction::Spliced { .. }) && remaining.len() > 1
        {
            let want = expected_min_f_relay(&old_grid, &grid, &remaining, goal);
            prop_assert_eq!(out.relay, Some(remaining[want]));
        }
        if out.cost.is_none() {
            // Nothing to follow: the robot waits and the walls are lifted for the next step.
            for &c in &changed {
                grid.free[c] = true;
            }
            grid.free[goal] = true;
            replanner.update(&grid, robot, &changed).unwrap();
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn spliced_paths_stay_valid_paper_rule(seed in any::<u64>()) {
        check_sequence(&mut da(RelayRule::MinF, SpliceTarget::Goal), seed, true)?;
    }

    #[test]
    fn spliced_paths_stay_valid_rejoin(seed in any::<u64>()) {
        check_sequence(&mut da(RelayRule::MinF, SpliceTarget::Rejoin), seed, true)?;
    }

    #[test]
    fn spliced_paths_stay_valid_rejoin_cheapest(seed in any::<u64>()) {
        check_sequence(&mut da(RelayRule::MinF, SpliceTarget::RejoinCheapest), seed, true)?;
    }

    #[test]
    fn spliced_paths_stay_valid_last_before(seed in any::<u64>()) {
        check_sequence(&mut da(RelayRule::LastBefore(3), SpliceTarget::Rejoin), seed, false)?;
        check_sequence(&mut da(RelayRule::Robot, SpliceTarget::Goal), seed, false)?;
    }

    #[test]
    fn from_scratch_is_optimal(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let (grid, start, goal) = random_grid(&mut rng, 14, 12, 0.25);
        let mut astar = FromScratch::astar(boxed_octile as fn(&Grid, usize) -> Box<dyn Fn(usize) -> f64>);
        let out = astar.plan(&grid, start, goal).unwrap();
        let opt = optimum(&grid, start, goal);
        prop_assert_eq!(out.cost.is_some(), opt.is_some());
        if let (Some(c), Some(o)) = (out.cost, opt) {
            prop_assert!(costs_agree(c, o, 1e-9));
        }
    }
}

#[test]
fn untouched_path_is_kept_with_zero_expansions() {
    let mut grid = Grid::open(20, 10);
    let (start, goal) = (grid.at(0, 5), grid.at(19, 5));
    let mut da = Splicing::da(octile_to);
    let first = da.plan(&grid, start, goal).unwrap();
    assert_eq!(first.cost, Some(19.0));
    assert!(first.stats.expanded > 0);
    // A wall far from the path, the robot moved 4 cells.
    let wall = grid.at(10, 0);
    grid.free[wall] = false;
    let robot = da.path()[4];
    let out = da.update(&grid, robot, &[wall]).unwrap();
    assert_eq!(out.action, ReplanAction::Kept);
    assert_eq!((out.stats.expanded, out.searches), (0, 0));
    assert_eq!(out.cost, Some(15.0));
    assert_eq!(da.path().first(), Some(&robot));
    assert_eq!(da.path().len(), 16);
}

#[test]
fn rejoin_keeps_the_old_suffix_and_expands_little() {
    // Baffles from alternate sides make the path zigzag, so it has turning points.
    let mut grid = Grid::open(60, 9);
    for (k, x) in [10, 20, 30, 40, 50].into_iter().enumerate() {
        let rows = if k % 2 == 0 { 0..=5 } else { 3..=8 };
        for y in rows {
            let c = grid.at(x, y);
            grid.free[c] = false;
        }
    }
    let (start, goal) = (grid.at(0, 4), grid.at(59, 4));
    let mut da = Splicing::new(BestFirst::astar(), LastBefore { margin: 2 }, octile_to)
        .with_target(SpliceTarget::Rejoin);
    da.plan(&grid, start, goal).unwrap();
    let old: Vec<usize> = da.path().to_vec();
    // A 3-cell wall across the path at x = 45.
    let at45 = *old.iter().find(|&&n| grid.xy(n).0 == 45).unwrap();
    let y45 = grid.xy(at45).1;
    let wall: Vec<usize> = (y45.saturating_sub(1)..=(y45 + 1).min(8))
        .map(|y| grid.at(45, y))
        .collect();
    for &c in &wall {
        grid.free[c] = false;
    }
    let robot = old[2];
    let out = da.update(&grid, robot, &wall).unwrap();
    assert_eq!(
        out.action,
        ReplanAction::Spliced {
            target: SpliceTarget::Rejoin
        }
    );
    let relay_x = grid.xy(out.relay.unwrap()).0;
    assert!((38..45).contains(&relay_x), "relay at x = {relay_x}");
    let p = da.path();
    assert!(costs_agree(
        path_cost(&grid, p).unwrap(),
        out.cost.unwrap(),
        1e-12
    ));
    // The old path from x = 48 on is kept verbatim.
    let keep = old.iter().position(|&n| grid.xy(n).0 == 48).unwrap();
    assert!(p.ends_with(&old[keep..]));
    assert!(p.starts_with(&old[2..old.iter().position(|&n| n == out.relay.unwrap()).unwrap()]));
    // Near-optimal, and far fewer expansions than a search to the goal from the robot.
    let opt = optimum(&grid, robot, goal).unwrap();
    assert!(out.cost.unwrap() <= opt * 1.05, "{:?} vs {opt}", out.cost);
    let mut scratch = FromScratch::astar(octile_to);
    let fresh = scratch.plan(&grid, robot, goal).unwrap();
    assert!(
        out.stats.expanded * 3 < fresh.stats.expanded,
        "rejoin {} vs fresh {}",
        out.stats.expanded,
        fresh.stats.expanded
    );
    // The cost-aware rejoin is at least as good, still local.
    let mut grid2 = grid.clone();
    for &c in &wall {
        grid2.free[c] = true;
    }
    let mut cheapest = Splicing::new(BestFirst::astar(), LastBefore { margin: 2 }, octile_to)
        .with_target(SpliceTarget::RejoinCheapest);
    cheapest.plan(&grid2, start, goal).unwrap();
    let out2 = cheapest.update(&grid, robot, &wall).unwrap();
    let (c2, c1) = (out2.cost.unwrap(), out.cost.unwrap());
    assert!(
        c2 <= c1 + 1e-9 && c2 >= opt - 1e-9,
        "{c2} vs {c1}, optimum {opt}"
    );
    assert!(out2.stats.expanded * 3 < fresh.stats.expanded);
    assert!(path_cost(&grid, cheapest.path()).is_some());
}

#[test]
fn rejoin_cheapest_repairs_a_stale_detour() {
    // Plan around a wall, the wall vanishes, a new wall appears closer: plain rejoin keeps
    // the stale detour behind it, the cost-aware target finds the straight way.
    let mut grid = Grid::open(40, 11);
    let old_wall: Vec<usize> = (2..=8).map(|y| grid.at(30, y)).collect();
    for &c in &old_wall {
        grid.free[c] = false;
    }
    let (start, goal) = (grid.at(0, 5), grid.at(39, 5));
    let mut plain = Splicing::new(BestFirst::astar(), LastBefore { margin: 1 }, octile_to)
        .with_target(SpliceTarget::Rejoin);
    let mut cheapest = Splicing::new(BestFirst::astar(), LastBefore { margin: 1 }, octile_to)
        .with_target(SpliceTarget::RejoinCheapest);
    plain.plan(&grid, start, goal).unwrap();
    cheapest.plan(&grid, start, goal).unwrap();
    let mut changed = old_wall.clone();
    for &c in &old_wall {
        grid.free[c] = true;
    }
    let new_wall: Vec<usize> = (4..=6).map(|y| grid.at(10, y)).collect();
    for &c in &new_wall {
        grid.free[c] = false;
    }
    changed.extend(&new_wall);
    let robot = plain.path()[2];
    assert_eq!(cheapest.path()[2], robot);
    let a = plain.update(&grid, robot, &changed).unwrap();
    let b = cheapest.update(&grid, robot, &changed).unwrap();
    let opt = optimum(&grid, robot, goal).unwrap();
    assert!(path_cost(&grid, plain.path()).is_some());
    assert!(path_cost(&grid, cheapest.path()).is_some());
    assert!(a.cost.unwrap() > opt + 0.5, "plain rejoin keeps the detour");
    assert!(
        costs_agree(b.cost.unwrap(), opt, 1e-9),
        "{:?} vs {opt}",
        b.cost
    );
}

#[test]
fn paper_rule_picks_the_last_turning_point_of_the_straight_stretch() {
    // Open 12×12 grid; path from (0, 0) to (11, 5): A* goes diagonally and straight; f is
    // constant along it (octile is exact on an open grid), so MinF picks the candidate
    // closest to the blockage.
    let mut grid = Grid::open(12, 12);
    let (start, goal) = (grid.at(0, 0), grid.at(11, 5));
    let mut da = Splicing::da(octile_to);
    da.plan(&grid, start, goal).unwrap();
    let old = da.path().to_vec();
    let marks = da.turning_marks().to_vec();
    let turning: Vec<usize> = (0..old.len()).filter(|&i| marks[i]).collect();
    assert!(
        !turning.is_empty(),
        "a diagonal-then-straight path has a turning point"
    );
    // Block the second-to-last node: every turning point before it ties on f.
    let blocked = old[old.len() - 2];
    grid.free[blocked] = false;
    let out = da.update(&grid, start, &[blocked]).unwrap();
    let last_before = turning
        .iter()
        .rfind(|&&i| i < old.len() - 2)
        .copied()
        .unwrap_or(0);
    assert_eq!(out.relay, Some(old[last_before]));
    assert!(path_cost(&grid, da.path()).is_some());
}

#[test]
fn turning_points_on_hand_made_paths() {
    let mut m = Vec::new();
    // g: straight, straight, diagonal, diagonal, straight. h constant rate: marks where the
    // step changes.
    let g = [
        0.0,
        1.0,
        2.0,
        2.0 + SQRT2,
        2.0 + 2.0 * SQRT2,
        3.0 + 2.0 * SQRT2,
    ];
    let h = [10.0, 9.0, 8.0, 7.0, 6.0, 5.0];
    turning_points(&g, &h, &mut m);
    assert_eq!(m, vec![false, false, true, false, true, false]);
    // Equal steps, but the path passes the goal's column: h falls then rises (Δ²h ≠ 0).
    let g = [0u32, 10, 20, 30, 40];
    let h = [20u32, 10, 0, 10, 20];
    turning_points(&g, &h, &mut m);
    assert_eq!(m, vec![false, false, true, false, false]);
    // A straight line toward the goal has no turning point; short paths have none.
    turning_points(&[0u32, 1, 2, 3], &[3u32, 2, 1, 0], &mut m);
    assert_eq!(m, vec![false; 4]);
    turning_points(&[0u32, 1], &[1u32, 0], &mut m);
    assert_eq!(m, vec![false; 2]);
    turning_points::<u32>(&[], &[], &mut m);
    assert!(m.is_empty());
}

#[test]
fn min_f_ties_go_toward_the_end_and_last_before_keeps_its_margin() {
    use adfa_search_core::replan::{RelayCandidate, RelayPolicy};
    let c = |index, g: f64, h: f64| RelayCandidate { index, g, h };
    let s = SQRT2;
    // f = 10, 10 (rounded differently), 11, 10.5 → the second one.
    let cands = [
        c(0, 0.0, 10.0),
        c(2, 2.0 * s, 10.0 - 2.0 * s),
        c(4, 5.0, 6.0),
        c(6, 6.0, 4.5),
    ];
    assert_eq!(MinF.choose(&cands, 7), 2);
    assert_eq!(LastBefore { margin: 1 }.choose(&cands, 7), 6);
    assert_eq!(LastBefore { margin: 2 }.choose(&cands, 7), 4);
    assert_eq!(LastBefore { margin: 100 }.choose(&cands, 7), 0);
    assert_eq!(RelayRule::Robot.choose(&cands, 7), 0);
}

#[test]
fn errors_are_typed() {
    let mut grid = Grid::open(5, 5);
    let mut da = Splicing::da(octile_to);
    assert_eq!(da.update(&grid, 0, &[]), Err(ReplanError::NotPlanned));
    grid.free[0] = false;
    assert!(matches!(
        da.plan(&grid, 0, 24),
        Err(ReplanError::InvalidRobot(_))
    ));
    assert!(matches!(
        da.plan(&grid, 1, 99),
        Err(ReplanError::InvalidGoal(_))
    ));
    da.plan(&grid, 1, 24).unwrap();
    assert!(matches!(
        da.update(&grid, 0, &[]),
        Err(ReplanError::InvalidRobot(_))
    ));
    // A blocked goal: no path, no panic, and the path comes back once it is freed.
    grid.free[24] = false;
    let out = da.update(&grid, 1, &[24]).unwrap();
    assert_eq!((out.status, out.cost), (SearchStatus::NoPath, None));
    assert!(da.path().is_empty());
    grid.free[24] = true;
    let out = da.update(&grid, 1, &[24]).unwrap();
    assert!(out.cost.is_some());
    assert!(grid.is_valid_node(da.path()[0]));
}
