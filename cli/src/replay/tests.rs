use super::rng::SplitMix64;
use super::world::{BlobParams, World};
use super::*;
use adfa_grid_maps::{Cell, GridSpace, Octile};
use adfa_search_core::astar;

/// A random map with about `density` blocked cells and `n` queries whose start and goal are
/// connected and at least `min_dist` apart (octile).
fn random_case(
    seed: u64,
    w: u32,
    h: u32,
    density: f64,
    n: usize,
    min_dist: f64,
) -> (GridMap, Vec<Query>) {
    let mut rng = SplitMix64::new(seed);
    let mut map = GridMap::new(w, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            if rng.chance(density) {
                map.set_free(x, y, false).unwrap();
            }
        }
    }
    let mut queries = Vec::new();
    let space = GridSpace::eight(&map);
    while queries.len() < n {
        let s = (
            rng.below(u64::from(w)) as u32,
            rng.below(u64::from(h)) as u32,
        );
        let g = (
            rng.below(u64::from(w)) as u32,
            rng.below(u64::from(h)) as u32,
        );
        let (Some(sc), Some(gc)) = (map.cell(s.0, s.1), map.cell(g.0, g.1)) else {
            continue;
        };
        if !map.is_free(sc) || !map.is_free(gc) {
            continue;
        }
        let r = astar(&space, sc, gc, Octile::new(&space, gc)).unwrap();
        if r.solution().is_some_and(|p| p.cost >= min_dist) {
            queries.push(Query { start: s, goal: g });
        }
    }
    (map, queries)
}

fn all_algos() -> ReplayConfig {
    ReplayConfig {
        algos: DEFAULT_ALGOS.to_vec(),
        seed: 42,
        ..ReplayConfig::default()
    }
}

#[test]
fn every_algorithm_returns_valid_paths_and_dstar_lite_is_optimal() {
    for seed in [2] {
        let (map, queries) = random_case(seed, 48, 40, 0.2, 3, 30.0);
        for splice in [
            SpliceTarget::Goal,
            SpliceTarget::Rejoin,
            SpliceTarget::RejoinCheapest,
        ] {
            let config = ReplayConfig {
                splice,
                blobs_per_tick: 2,
                ..all_algos()
            };
            let report = run(&map, &queries, &config).unwrap();
            for (name, t) in &report.totals {
                assert_eq!(t.invalid_paths, 0, "{name}: {report}");
                assert_eq!(t.no_path, 0, "{name}: the goal stays reachable");
                assert!(t.reached_goal >= 1, "{name}: {report}");
                assert!(t.replans > 0, "{name}");
                assert!(t.ratio_count > 0, "{name}");
                assert!(t.cost_ratio_mean().unwrap() >= 1.0 - 1e-12, "{name}");
            }
            let a = report.totals_of("astar").unwrap();
            assert_eq!(a.cost_ratio_max(), Some(1.0));
            assert_eq!(a.expansion_ratio_vs_astar(), Some(1.0));
            assert_eq!(a.expansions, a.fresh_expansions);
            let d = report.totals_of("dstar-lite").unwrap();
            assert_eq!(d.cost_ratio_max(), Some(1.0), "{report}");
            assert_eq!(d.repaired + d.no_path, d.replans);
            let da = report.totals_of("da").unwrap();
            assert_eq!(
                da.kept + da.spliced + da.full + da.no_path,
                da.replans,
                "{report}"
            );
            assert!(da.kept > 0 && da.spliced > 0, "{report}");
            if splice == SpliceTarget::Goal {
                assert_eq!(da.rejoined, 0);
            } else {
                assert!(da.rejoined > 0, "{report}");
            }
        }
    }
}

#[test]
fn paths_stay_valid_when_blobs_may_seal_the_goal_off() {
    let (map, queries) = random_case(4, 40, 32, 0.25, 3, 25.0);
    let config = ReplayConfig {
        keep_goal_reachable: false,
        blobs_per_tick: 3,
        blob_radius: 3,
        max_ticks: Some(60),
        ..all_algos()
    };
    let report = run(&map, &queries, &config).unwrap();
    for (name, t) in &report.totals {
        assert_eq!(t.invalid_paths, 0, "{name}: {report}");
    }
    assert!(report.totals.iter().any(|(_, t)| t.no_path > 0), "{report}");
}

#[test]
fn replays_are_deterministic() {
    let (map, queries) = random_case(7, 40, 32, 0.15, 2, 20.0);
    let config = all_algos();
    let a = run(&map, &queries, &config).unwrap();
    let b = run(&map, &queries, &config).unwrap();
    let strip = |r: &ReplayReport| {
        let mut r = r.clone();
        r.seconds.clear();
        for (_, t) in r.totals.iter_mut().chain(r.finished_totals.iter_mut()) {
            t.seconds = 0.0;
        }
        r
    };
    assert_eq!(strip(&a), strip(&b));
    // The same report on two worker threads (merged in the fixed order).
    let parallel = run(
        &map,
        &queries,
        &ReplayConfig {
            jobs: 2,
            ..config.clone()
        },
    )
    .unwrap();
    assert_eq!(strip(&a), strip(&parallel));
    let other = run(
        &map,
        &queries,
        &ReplayConfig {
            seed: 43,
            ..config.clone()
        },
    )
    .unwrap();
    assert_ne!(strip(&a).rows, strip(&other).rows);
}

#[test]
fn ticks_draw_the_same_numbers_whatever_the_path() {
    // Algorithms stay in step: a tick consumes the same draws whether the path is long,
    // short or missing, and blobs are placed relative to each algorithm's own path.
    let (map, _) = random_case(11, 30, 30, 0.1, 0, 0.0);
    let free: Vec<Cell> = map.cells().filter(|&c| map.is_free(c)).collect();
    let (robot, goal) = (free[0], free[free.len() - 1]);
    let params = BlobParams {
        per_tick: 2,
        max_radius: 2,
        sensor: 10,
        vanish: 0.5,
    };
    let long: Vec<Cell> = free.iter().copied().take(40).collect();
    let short: Vec<Cell> = free.iter().copied().take(3).collect();
    let mut next = Vec::new();
    for remaining in [&long[..], &short[..], &[][..]] {
        let mut world = World::new(&map);
        let mut rng = SplitMix64::for_tick(5, 1, 0);
        world.tick(&mut rng, 0, robot, goal, remaining, &params);
        let mut rng2 = SplitMix64::for_tick(5, 1, 1);
        world.tick(&mut rng2, 1, robot, goal, remaining, &params);
        next.push((rng.next_u64(), rng2.next_u64()));
    }
    assert!(next.windows(2).all(|w| w[0] == w[1]), "{next:?}");
}

#[test]
fn json_has_exactly_the_documented_keys() {
    let (map, queries) = random_case(3, 32, 24, 0.1, 1, 15.0);
    let report = run(&map, &queries, &all_algos()).unwrap();
    let v = serde_json::to_value(&report).unwrap();
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    let mut want = vec![
        "missions",
        "finished",
        "replans",
        "reached_goal",
        "invalid_paths",
        "expansions",
        "plan_expansions",
        "expansion_ratio_vs_astar",
        "expansion_ratio_reference",
        "cost_ratio_mean",
        "cost_ratio_max",
        "bound_mean",
        "bound_max",
        "bound_unproven",
        "seconds",
        "ratios_over_missions",
    ];
    want.sort();
    let mut got = keys.clone();
    got.sort();
    assert_eq!(got, want);
    assert!(v["ratios_over_missions"].is_u64());
    for k in want.iter().filter(|&&k| k != "ratios_over_missions") {
        let m = v[k].as_object().unwrap();
        let mut names: Vec<&str> = m.keys().map(String::as_str).collect();
        names.sort();
        assert_eq!(
            names,
            vec!["adfa", "ara", "astar", "da", "dfa", "dstar-lite"],
            "{k}"
        );
    }
    let text = report.to_string();
    assert!(
        text.lines().count() == 2 + DEFAULT_ALGOS.len()
            && text.contains("dstar-lite")
            && text.contains("missions every algorithm finished"),
        "{text}"
    );
    let tables = report.paper_tables("astar", "da").unwrap();
    assert!(tables.contains("mean"));
    assert!(report.paper_tables("astar", "nope").is_none());
}

#[test]
fn bad_input_is_a_typed_error() {
    let (map, queries) = random_case(3, 16, 16, 0.0, 1, 5.0);
    let ok = ReplayConfig::default();
    let bad = |c: ReplayConfig| run(&map, &queries, &c).unwrap_err();
    assert!(matches!(
        bad(ReplayConfig {
            step: 0,
            ..ok.clone()
        }),
        ReplayError::InvalidParameter { name: "step", .. }
    ));
    assert!(matches!(
        bad(ReplayConfig {
            sensor: 0,
            ..ok.clone()
        }),
        ReplayError::InvalidParameter { name: "sensor", .. }
    ));
    for v in [f64::NAN, -0.1, 1.5, f64::INFINITY] {
        assert!(matches!(
            bad(ReplayConfig {
                vanish: v,
                ..ok.clone()
            }),
            ReplayError::InvalidParameter { name: "vanish", .. }
        ));
    }
    assert!(matches!(
        bad(ReplayConfig {
            blob_radius: 10_000,
            ..ok.clone()
        }),
        ReplayError::InvalidParameter { .. }
    ));
    assert!(matches!(
        bad(ReplayConfig {
            queries: Some(0),
            ..ok.clone()
        }),
        ReplayError::InvalidParameter { .. }
    ));
    assert!(matches!(
        bad(ReplayConfig {
            algos: vec![],
            ..ok.clone()
        }),
        ReplayError::NoAlgorithms
    ));
    assert!(matches!(
        bad(ReplayConfig {
            relay: RelayRule::LastBefore(0),
            ..ok.clone()
        }),
        ReplayError::InvalidParameter { .. }
    ));
    assert_eq!(run(&map, &[], &ok).unwrap_err(), ReplayError::NoQueries);
    let out = [Query {
        start: (0, 0),
        goal: (99, 0),
    }];
    assert!(matches!(
        run(&map, &out, &ok).unwrap_err(),
        ReplayError::InvalidQuery { index: 0, .. }
    ));
    let mut blocked = map.clone();
    blocked.set_free(1, 1, false).unwrap();
    let q = [Query {
        start: (1, 1),
        goal: (5, 5),
    }];
    assert!(matches!(
        run(&blocked, &q, &ok).unwrap_err(),
        ReplayError::InvalidQuery { .. }
    ));
    assert_eq!(
        parse_algos("da, astar,da").unwrap(),
        vec![Algorithm::Da, Algorithm::Astar]
    );
    assert!(matches!(
        parse_algos("astar,dstar"),
        Err(ReplayError::UnknownAlgorithm(s)) if s == "dstar"
    ));
    assert_eq!(parse_algos(" , "), Err(ReplayError::NoAlgorithms));
    assert_eq!(parse_splice("rejoin"), Ok(SpliceTarget::Rejoin));
    assert_eq!(parse_splice("goal"), Ok(SpliceTarget::Goal));
    assert_eq!(
        parse_splice("rejoin-cheapest"),
        Ok(SpliceTarget::RejoinCheapest)
    );
    assert!(parse_splice("nope").is_err());
    assert_eq!(parse_relay("min-f"), Ok(RelayRule::MinF));
    assert_eq!(parse_relay("robot"), Ok(RelayRule::Robot));
    assert_eq!(parse_relay("last-before:4"), Ok(RelayRule::LastBefore(4)));
    for bad in [
        "last-before:0",
        "last-before:x",
        "last-before:-1",
        "minf",
        "",
    ] {
        assert!(parse_relay(bad).is_err(), "{bad}");
    }
}

#[test]
fn blobs_spare_the_robot_the_goal_and_the_base_obstacles() {
    let (map, _) = random_case(5, 30, 30, 0.2, 0, 0.0);
    let mut world = World::new(&map);
    let free: Vec<Cell> = map.cells().filter(|&c| map.is_free(c)).collect();
    let robot = free[0];
    let goal = free[free.len() - 1];
    let remaining: Vec<Cell> = free.iter().copied().step_by(7).collect();
    let params = BlobParams {
        per_tick: 3,
        max_radius: 3,
        sensor: 20,
        vanish: 0.3,
    };
    let mut any_blocked = false;
    for tick in 0..60 {
        let mut rng = SplitMix64::for_tick(9, 0, tick);
        let before = world.grid.clone();
        let changed = world.tick(&mut rng, tick, robot, goal, &remaining, &params);
        assert!(world.grid.is_free(robot) && world.grid.is_free(goal));
        for c in map.cells() {
            if !map.is_free(c) {
                assert!(!world.grid.is_free(c), "a base obstacle was freed");
            }
            let flipped = before.is_free(c) != world.grid.is_free(c);
            if flipped {
                assert!(changed.contains(&c), "unreported change");
            }
            any_blocked |= map.is_free(c) && !world.grid.is_free(c);
        }
    }
    assert!(any_blocked);
}

/// Minimal Moving AI `.map` reader for the measurement below (the real parser lives in
/// grid-maps): `.`, `G` and `S` are free, everything else blocked.
fn read_map_minimal(text: &str) -> Option<GridMap> {
    let mut lines = text.lines();
    let (mut w, mut h) = (0u32, 0u32);
    for line in lines.by_ref() {
        let mut it = line.split_whitespace();
        match (it.next(), it.next()) {
            (Some("height"), Some(v)) => h = v.parse().ok()?,
            (Some("width"), Some(v)) => w = v.parse().ok()?,
            (Some("map"), None) => break,
            _ => {}
        }
    }
    let mut map = GridMap::new(w, h).ok()?;
    for (y, row) in lines.take(h as usize).enumerate() {
        for (x, ch) in row.bytes().take(w as usize).enumerate() {
            if !matches!(ch, b'.' | b'G' | b'S') {
                map.set_free(x as u32, y as u32, false).ok()?;
            }
        }
    }
    Some(map)
}

/// Minimal `.scen` (version 1) reader: the queries, longest bucket last.
fn read_scen_minimal(text: &str) -> Vec<(u32, Query)> {
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f.len() >= 8).then(|| {
                let n = |i: usize| f[i].parse::<u32>().unwrap_or(0);
                (
                    n(0),
                    Query {
                        start: (n(4), n(5)),
                        goal: (n(6), n(7)),
                    },
                )
            })
        })
        .collect()
}

fn bench_dir() -> std::path::PathBuf {
    std::env::var_os("ADFA_BENCH_DATA").map_or_else(
        || {
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../shared/benchmarks/movingai")
        },
        Into::into,
    )
}

fn print_measurement(label: &str, map: &GridMap, queries: &[Query], config: &ReplayConfig) {
    let report = run(map, queries, config).unwrap();
    println!(
        "== {label}: {} queries, splice {:?}, relay {:?}",
        queries.len(),
        config.splice,
        config.relay
    );
    println!("{report}");
    if let Some(t) = report.paper_tables("astar", "da") {
        println!("{t}");
    }
    println!("{}", serde_json::to_string(&report).unwrap());
}

/// The measurement behind the paper comparison (run in release):
/// `cargo test --release -p adfa --lib measure_replay -- --ignored --nocapture`.
#[test]
#[ignore = "measurement, run in release with --nocapture"]
fn measure_replay() {
    let variants = [
        (SpliceTarget::Goal, RelayRule::MinF),
        (SpliceTarget::RejoinCheapest, RelayRule::MinF),
        (SpliceTarget::Rejoin, RelayRule::MinF),
        (SpliceTarget::RejoinCheapest, RelayRule::LastBefore(3)),
    ];
    for density in [0.2, 0.3] {
        let (map, queries) = random_case(2024, 256, 256, density, 10, 150.0);
        for (splice, relay) in variants {
            let config = ReplayConfig {
                splice,
                relay,
                seed: 7,
                ..ReplayConfig::default()
            };
            print_measurement(
                &format!("random 256x256 density {density}"),
                &map,
                &queries,
                &config,
            );
        }
    }
    let dir = bench_dir();
    for name in [
        "arena2.map",
        "den011d.map",
        "random512-30-0.map",
        "maze512-4-0.map",
    ] {
        let (Ok(m), Ok(s)) = (
            std::fs::read_to_string(dir.join(name)),
            std::fs::read_to_string(dir.join(format!("{name}.scen"))),
        ) else {
            println!("note: {name} not found under {}, skipped", dir.display());
            continue;
        };
        let Some(map) = read_map_minimal(&m) else {
            println!("note: {name} unreadable, skipped");
            continue;
        };
        let mut qs = read_scen_minimal(&s);
        // Ten long queries, as in the paper's runs: the highest buckets.
        qs.sort_by_key(|(b, _)| core::cmp::Reverse(*b));
        let queries: Vec<Query> = qs.into_iter().take(10).map(|(_, q)| q).collect();
        for (splice, relay) in &variants[..3] {
            let config = ReplayConfig {
                splice: *splice,
                relay: *relay,
                seed: 7,
                ..ReplayConfig::default()
            };
            print_measurement(name, &map, &queries, &config);
        }
    }
}

#[test]
fn ratios_are_over_the_missions_every_algorithm_finished() {
    let (map, queries) = random_case(5, 40, 32, 0.1, 3, 25.0);
    // One tick: no robot gets there, so no mission counts for the ratios.
    let short = ReplayConfig {
        max_ticks: Some(1),
        ..all_algos()
    };
    let r = run(&map, &queries, &short).unwrap();
    assert_eq!(r.ratios_over_missions, 0, "{r}");
    assert!(r.finished.values().all(|&n| n == 0), "{r}");
    assert!(r.missions.values().all(|&n| n == 3), "{r}");
    assert!(r.cost_ratio_mean.values().all(Option::is_none), "{r}");
    assert!(r.to_string().contains("over the 0 of 3 missions"), "{r}");
    // Unlimited: every mission finishes and counts.
    let r = run(&map, &queries, &all_algos()).unwrap();
    assert_eq!(r.ratios_over_missions, 3, "{r}");
    assert!(r.finished.values().all(|&n| n == 3), "{r}");
    assert_eq!(r.expansion_ratio_reference["dfa"], "fa-star");
    assert_eq!(r.expansion_ratio_reference["astar"], "astar");
    // Every algorithm on the layer is measured against FA* (its fresh A* runs on the layer).
    for a in Algorithm::ALL {
        let want = if a.uses_layer() { "fa-star" } else { "astar" };
        assert_eq!(
            super::report::reference_of(a.as_str()),
            want,
            "{}",
            a.as_str()
        );
    }
}
