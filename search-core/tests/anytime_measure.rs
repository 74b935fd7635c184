//! Measurements behind the anytime figures (not assertions): run with
//! `cargo test --release -p adfa-search-core --test anytime_measure -- --ignored --nocapture`.
//!
//! - `figures`: per query of the longest scenario queries of 512² and larger maps, the time of
//!   optimal A*, of ARA*'s first solution (ε = 2.5) and whole schedule (2.5 → 1.5 → 1), and of
//!   restarting weighted A* over the same schedule; medians of the per-query ratios.
//! - `deadline_lateness`: how late the result comes after the deadline, over many runs with
//!   deadlines spread over the searches' running time.
//! - `per_iteration`, `reexpansion_census`: where ARA*'s later iterations spend their work.
//! - `profile_one`: one query for a profiler (ADFA_PROFILE = astar | ara | restart).
//!
//! Knobs: ADFA_MEASURE_MAPS (comma list), ADFA_MEASURE_QUERIES (per map), ADFA_MEASURE_REPS,
//! ADFA_MEASURE_SCHEDULE (`2.5,1.5,1` or `dec:0.1`), ADFA_MEASURE_INT (10/14 costs in
//! `per_iteration`). Timings are wall-clock: on a loaded machine, read the expansion ratios.

mod anytime_common;

use adfa_grid_maps::{Cell, GridSpace, Octile};
use adfa_search_core::{
    AnytimeConfig, AnytimeEnd, AnytimeSearch, AraStar, BestFirst, Budget, BudgetLimit,
    EpsDecrement, EpsList, PathSearch, RestartingWeighted, SearchQuery, Target,
};
use anytime_common::{data_dir, load_map, load_scen, longest};
use std::time::{Duration, Instant};

fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn maps() -> Vec<String> {
    std::env::var("ADFA_MEASURE_MAPS")
        .unwrap_or_else(|_| {
            "random512-30-0,random512-40-1,maze512-4-0,maze512-32-9,ost100d,brc202d".into()
        })
        .split(',')
        .map(str::to_owned)
        .collect()
}

/// ADFA_MEASURE_SCHEDULE: a list such as `2.5,1.5,1`, or `dec:<step>` for 2.5 down to 1.
fn schedule() -> AnytimeConfig {
    match std::env::var("ADFA_MEASURE_SCHEDULE") {
        Ok(s) if s.starts_with("dec:") => {
            AnytimeConfig::new(EpsDecrement::new(2.5, s[4..].parse().unwrap(), 1.0).unwrap())
        }
        Ok(s) => AnytimeConfig::new(s.parse::<EpsList>().unwrap()),
        Err(_) => AnytimeConfig::default(),
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

/// Smallest of `reps` timings of `f` (the least disturbed run on a shared machine).
fn best_of<R>(reps: usize, mut f: impl FnMut() -> R) -> (Duration, R) {
    let mut best = Duration::MAX;
    let mut out = None;
    for _ in 0..reps.max(1) {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed());
        out = Some(r);
    }
    (best, out.unwrap())
}

#[test]
#[ignore = "measurement; run with --release --ignored --nocapture"]
fn figures() {
    let Some(dir) = data_dir() else { return };
    let nq = env_usize("ADFA_MEASURE_QUERIES", 20);
    let reps = env_usize("ADFA_MEASURE_REPS", 3);
    println!(
        "{:<15} {:>3} {:>7} | {:>8} {:>8} {:>8} | {:>7} {:>7} {:>8} | {:>8} {:>8} {:>8}",
        "map",
        "n",
        "A* ms",
        "first/A*",
        "full/A*",
        "rst/full",
        "Σfirst",
        "Σfull",
        "Σrst/full",
        "xfirst",
        "xfull",
        "xrst/full"
    );
    let mut astar = BestFirst::<Cell, f64>::astar();
    let cfg = schedule();
    println!("schedule {:?}", cfg.schedule);
    let mut ara = AraStar::<Cell, f64>::new(cfg.clone());
    let mut restart = RestartingWeighted::<Cell, f64>::new(cfg);
    for name in maps() {
        let Some(grid) = load_map(&dir, &name) else {
            println!("{name}: missing");
            continue;
        };
        let space = GridSpace::eight(&grid);
        let qs = longest(&load_scen(&dir, &name), nq);
        let mut r: [Vec<f64>; 6] = Default::default();
        let (mut s_astar, mut s_first, mut s_full, mut s_rst) = (0.0, 0.0, 0.0, 0.0);
        let mut path = Vec::new();
        for q in &qs {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            let h = Octile::new(&space, g);
            let target = Target(g);
            let query = SearchQuery::new(s, &target, &h);
            // Interleaved repetitions, the fastest of each kept (least disturbed by load).
            let (mut ta, mut tf, mut t1, mut tr) = (f64::MAX, f64::MAX, f64::MAX, f64::MAX);
            let (mut oa, mut of, mut or) = (None, None, None);
            let mut x1 = 0;
            for _ in 0..reps.max(1) {
                let (t, o) = best_of(1, || astar.search_path(&space, query, &mut path).unwrap());
                ta = ta.min(t.as_secs_f64());
                oa = Some(o);
                let (t, o) = best_of(1, || {
                    ara.search_anytime(&space, query, &mut path, |_, _| {})
                        .unwrap()
                });
                tf = tf.min(t.as_secs_f64());
                t1 = t1.min(ara.improvements()[0].seconds);
                x1 = ara.improvements()[0].expansions;
                of = Some(o);
                let (t, o) = best_of(1, || {
                    restart
                        .search_anytime(&space, query, &mut path, |_, _| {})
                        .unwrap()
                });
                tr = tr.min(t.as_secs_f64());
                or = Some(o);
            }
            let (oa, of, or) = (oa.unwrap(), of.unwrap(), or.unwrap());
            assert!((of.cost.unwrap() - oa.cost.unwrap()).abs() < 1e-6);
            let xa = oa.stats.expanded as f64;
            for (v, x) in r.iter_mut().zip([
                t1 / ta,
                tf / ta,
                tr / tf,
                x1 as f64 / xa,
                of.stats.expanded as f64 / xa,
                or.stats.expanded as f64 / of.stats.expanded as f64,
            ]) {
                v.push(x);
            }
            s_astar += ta;
            s_first += t1;
            s_full += tf;
            s_rst += tr;
        }
        let [a, b, c, d, e, f] = &mut r;
        println!(
            "{:<15} {:>3} {:>7.2} | {:>8.3} {:>8.3} {:>8.2} | {:>7.3} {:>7.3} {:>8.2} | {:>8.3} {:>8.3} {:>8.2}",
            name,
            qs.len(),
            1e3 * s_astar / qs.len() as f64,
            median(a),
            median(b),
            median(c),
            s_first / s_astar,
            s_full / s_astar,
            s_rst / s_full,
            median(d),
            median(e),
            median(f),
        );
    }
    println!(
        "first = ARA*'s first solution, full = ARA* to the end of the schedule, rst = restarting WA*;"
    );
    println!(
        "columns 4-6: medians of per-query time ratios (fastest of {reps} interleaved runs); Σ: summed"
    );
    println!("times; x: medians of per-query expansion ratios (load-independent).");
}

#[test]
#[ignore = "measurement; run with --release --ignored --nocapture"]
fn deadline_lateness() {
    let Some(dir) = data_dir() else { return };
    let nq = env_usize("ADFA_MEASURE_QUERIES", 20);
    let runs_per_query = env_usize("ADFA_MEASURE_REPS", 25);
    let mut ara = AraStar::<Cell, f64>::new(schedule());
    let mut restart = RestartingWeighted::<Cell, f64>::new(schedule());
    let mut all_ara = Vec::new();
    let mut all_rst = Vec::new();
    println!(
        "{:<16} {:>6} {:>9} {:>9} {:>9} {:>9} {:>8}   (lateness in µs, deadline-stopped runs)",
        "map", "runs", "median", "p90", "p99", "worst", "≤100µs"
    );
    for name in maps() {
        let Some(grid) = load_map(&dir, &name) else {
            continue;
        };
        let space = GridSpace::eight(&grid);
        let qs = longest(&load_scen(&dir, &name), nq);
        let mut late = Vec::new();
        let mut path = Vec::new();
        for (qi, q) in qs.iter().enumerate() {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            let h = Octile::new(&space, g);
            let t = Instant::now();
            ara.search_anytime(
                &space,
                SearchQuery::new(s, &Target(g), &h),
                &mut path,
                |_, _| {},
            )
            .unwrap();
            let full = t.elapsed();
            for r in 0..runs_per_query {
                // Deadlines spread evenly over (0, 1.1 × the full run), shifted per query.
                let frac =
                    ((r as f64 + 0.5 + qi as f64 * 0.37) / runs_per_query as f64).fract() * 1.1;
                let limit = full.mul_f64(frac);
                for (which, sink) in [(0, &mut late), (1, &mut all_rst)] {
                    let deadline = Instant::now() + limit;
                    let budget = Budget::unlimited().with_deadline(deadline);
                    let o = if which == 0 {
                        ara.search_anytime(
                            &space,
                            SearchQuery::new(s, &Target(g), &h).within(&budget),
                            &mut path,
                            |_, _| {},
                        )
                    } else {
                        restart.search_anytime(
                            &space,
                            SearchQuery::new(s, &Target(g), &h).within(&budget),
                            &mut path,
                            |_, _| {},
                        )
                    }
                    .unwrap();
                    let back = Instant::now();
                    if o.end == AnytimeEnd::Budget(BudgetLimit::Deadline) {
                        let l = back.saturating_duration_since(deadline).as_secs_f64() * 1e6;
                        sink.push(l);
                        if which == 0 && std::env::var_os("ADFA_MEASURE_VERBOSE").is_some() {
                            println!(
                                "  {name} q{qi} found {} eps {} exp {} late {l:.1}µs",
                                o.status.is_found(),
                                o.eps,
                                o.stats.expanded
                            );
                        }
                    }
                }
            }
        }
        all_ara.extend_from_slice(&late);
        summary(&name, &mut late);
    }
    summary("ARA* all", &mut all_ara);
    summary("restart all", &mut all_rst);
}

/// Prints count, median, p90, p99, worst and the share at most 100 µs of lateness samples.
fn summary(label: &str, v: &mut [f64]) {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let q = |p: usize| {
        if n > 0 {
            v[(n * p / 100).min(n - 1)]
        } else {
            f64::NAN
        }
    };
    let under = v.iter().filter(|&&x| x <= 100.0).count() as f64 / n.max(1) as f64;
    println!(
        "{:<16} {:>6} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>7.1}%",
        label,
        n,
        q(50),
        q(90),
        q(99),
        v.last().copied().unwrap_or(f64::NAN),
        100.0 * under
    );
}

#[test]
#[ignore = "measurement; run with --release --ignored --nocapture"]
fn per_iteration() {
    if std::env::var_os("ADFA_MEASURE_INT").is_some() {
        return per_iteration_int();
    }
    let Some(dir) = data_dir() else { return };
    let nq = env_usize("ADFA_MEASURE_QUERIES", 5);
    let mut astar = BestFirst::<Cell, f64>::astar();
    let mut ara = AraStar::<Cell, f64>::new(AnytimeConfig::default());
    for name in maps() {
        let Some(grid) = load_map(&dir, &name) else {
            continue;
        };
        let space = GridSpace::eight(&grid);
        for q in longest(&load_scen(&dir, &name), nq) {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            let h = Octile::new(&space, g);
            let target = Target(g);
            let query = SearchQuery::new(s, &target, &h);
            let mut path = Vec::new();
            let oa = astar.search_path(&space, query, &mut path).unwrap();
            let o = ara
                .search_anytime(&space, query, &mut path, |_, _| {})
                .unwrap();
            let mut imps: Vec<String> = ara
                .improvements()
                .iter()
                .map(|i| {
                    format!(
                        "eps {} cost {:.1} bound {:.3} exp {} t {:.1}ms",
                        i.eps,
                        i.cost,
                        i.bound,
                        i.expansions,
                        i.seconds * 1e3
                    )
                })
                .collect();
            let mut restart = RestartingWeighted::<Cell, f64>::new(AnytimeConfig::default());
            let orst = restart
                .search_anytime(&space, query, &mut path, |_, _| {})
                .unwrap();
            imps.push(format!(
                "restart: {:?} total exp {} {:.1}ms",
                restart
                    .improvements()
                    .iter()
                    .map(|i| (i.eps, i.expansions))
                    .collect::<Vec<_>>(),
                orst.stats.expanded,
                orst.stats.elapsed.as_secs_f64() * 1e3
            ));
            println!(
                "{name} opt {:.1} A* exp {} {:.1}ms | ARA* exp {} reopened {} {:.1}ms\n   {}",
                oa.cost.unwrap(),
                oa.stats.expanded,
                oa.stats.elapsed.as_secs_f64() * 1e3,
                o.stats.expanded,
                o.stats.reopened,
                o.stats.elapsed.as_secs_f64() * 1e3,
                imps.join("\n   ")
            );
        }
    }
}

fn per_iteration_int() {
    let Some(dir) = data_dir() else { return };
    let nq = env_usize("ADFA_MEASURE_QUERIES", 5);
    let mut astar = BestFirst::<Cell, u32>::astar();
    let mut ara = AraStar::<Cell, u32>::new(AnytimeConfig::default());
    for name in maps() {
        let Some(grid) = load_map(&dir, &name) else {
            continue;
        };
        let space = GridSpace::new(
            &grid,
            adfa_grid_maps::Connectivity::Eight,
            adfa_grid_maps::MoveCosts::paper(),
        );
        for q in longest(&load_scen(&dir, &name), nq) {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            let h = Octile::new(&space, g);
            let target = Target(g);
            let query = SearchQuery::new(s, &target, &h);
            let mut path = Vec::new();
            let oa = astar.search_path(&space, query, &mut path).unwrap();
            let o = ara
                .search_anytime(&space, query, &mut path, |_, _| {})
                .unwrap();
            let imps: Vec<String> = ara
                .improvements()
                .iter()
                .map(|i| {
                    format!(
                        "eps {} cost {:.1} bound {:.3} exp {} t {:.1}ms",
                        i.eps,
                        i.cost as f64,
                        i.bound,
                        i.expansions,
                        i.seconds * 1e3
                    )
                })
                .collect();
            println!(
                "{name} opt {:.1} A* exp {} {:.1}ms | ARA* exp {} reopened {} {:.1}ms\n   {}",
                oa.cost.unwrap() as f64,
                oa.stats.expanded,
                oa.stats.elapsed.as_secs_f64() * 1e3,
                o.stats.expanded,
                o.stats.reopened,
                o.stats.elapsed.as_secs_f64() * 1e3,
                imps.join("\n   ")
            );
        }
    }
}

/// Why later iterations cost what they cost: per re-expansion, how much g improved.
#[test]
#[ignore = "measurement; run with --release --ignored --nocapture"]
fn reexpansion_census() {
    #[derive(Default)]
    struct Census {
        last: std::collections::HashMap<Cell, f64>,
        goal: Option<Cell>,
        deltas: Vec<f64>,
        same: usize,
    }
    impl adfa_search_core::Observer<Cell, f64> for Census {
        fn on_expand(&mut self, node: Cell, g: f64) {
            if Some(node) == self.goal {
                return;
            }
            if let Some(prev) = self.last.insert(node, g) {
                if g >= prev {
                    self.same += 1;
                } else {
                    self.deltas.push(prev - g);
                }
            }
        }
    }
    let Some(dir) = data_dir() else { return };
    for name in maps() {
        let Some(grid) = load_map(&dir, &name) else {
            continue;
        };
        let space = GridSpace::eight(&grid);
        let q = longest(&load_scen(&dir, &name), 1)[0];
        let s = grid.cell(q.start.0, q.start.1).unwrap();
        let g = grid.cell(q.goal.0, q.goal.1).unwrap();
        let h = Octile::new(&space, g);
        let mut ara = AraStar::<Cell, f64>::new(AnytimeConfig::default());
        let mut c = Census {
            goal: Some(g),
            ..Default::default()
        };
        let o = ara
            .search_observed(
                &space,
                SearchQuery::new(s, &Target(g), &h),
                &mut Vec::new(),
                |_, _| {},
                &mut c,
            )
            .unwrap();
        let n = c.deltas.len();
        let mut d = c.deltas.clone();
        let med = median(&mut d);
        let small = c.deltas.iter().filter(|&&x| x < 1.0).count();
        println!(
            "{name}: {} expansions, {} distinct nodes, {n} re-expansions (median g drop {med:.3}, {small} below 1 cell), {} without improvement",
            o.stats.expanded,
            c.last.len(),
            c.same
        );
    }
}

/// One query, for profilers (`valgrind --tool=callgrind`, `perf`): ADFA_PROFILE =
/// `astar` | `ara` | `restart`, on the longest query of the first ADFA_MEASURE_MAPS map.
#[test]
#[ignore = "profiling target"]
fn profile_one() {
    let Some(dir) = data_dir() else { return };
    let name = maps()[0].clone();
    let Some(grid) = load_map(&dir, &name) else {
        return;
    };
    let space = GridSpace::eight(&grid);
    let q = longest(&load_scen(&dir, &name), 1)[0];
    let s = grid.cell(q.start.0, q.start.1).unwrap();
    let g = grid.cell(q.goal.0, q.goal.1).unwrap();
    let h = Octile::new(&space, g);
    let target = Target(g);
    let query = SearchQuery::new(s, &target, &h);
    let mut path = Vec::new();
    let which = std::env::var("ADFA_PROFILE").unwrap_or_else(|_| "ara".into());
    let t = Instant::now();
    let exp = match which.as_str() {
        "astar" => {
            BestFirst::<Cell, f64>::astar()
                .search_path(&space, query, &mut path)
                .unwrap()
                .stats
        }
        "restart" => {
            RestartingWeighted::<Cell, f64>::new(schedule())
                .search_anytime(&space, query, &mut path, |_, _| {})
                .unwrap()
                .stats
        }
        _ => {
            AraStar::<Cell, f64>::new(schedule())
                .search_anytime(&space, query, &mut path, |_, _| {})
                .unwrap()
                .stats
        }
    };
    println!("{which} on {name}: {exp:?}, in {:?}", t.elapsed());
}
