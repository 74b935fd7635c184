//! What a replay reports: per-algorithm totals (the `--json` keys), per-query rows for the
//! paper's Tables 1–2, and a text table.

use adfa_search_core::{ReplanAction, ReplanOutcome, SpliceTarget, costs_agree};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt;

/// A mission's tick limit and guaranteed progress per tick, from the robot's initial plan
/// (`path_len` nodes) and the fresh optimum `opt0`: the limit is `config.max_ticks` or
/// `4 × nodes / step + 50`; the progress is the initial plan's pace (cost per tick walking
/// it) times `min_progress`.
///
/// A robot whose first plan ran out of time and holds no path (AD* under a tight limit)
/// counts the fresh optimum's cost rounded up plus one as its nodes, at least the optimal
/// path's node count (every move costs at least 1): without it such a robot got 50 ticks in
/// all and no blobs.
pub(crate) fn mission_pace(
    config: &super::ReplayConfig,
    path_len: usize,
    opt0: Option<f64>,
) -> (u32, f64) {
    let n0 = if path_len > 0 {
        path_len
    } else {
        opt0.map_or(0, |o| o.ceil() as usize + 1)
    };
    let max_ticks = config.max_ticks.unwrap_or_else(|| {
        (4 * n0 as u64 / u64::from(config.step) + 50).min(u64::from(u32::MAX)) as u32
    });
    let nodes0 = n0.saturating_sub(1).max(1) as f64;
    let progress = opt0.map_or(0.0, |o0| {
        o0 / nodes0 * f64::from(config.step) * config.min_progress.clamp(0.0, 1.0)
    });
    (max_ticks, progress)
}

/// Totals of one algorithm over a replay (all queries).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct AlgoTotals {
    /// Update calls (one per tick on which the robot had not reached the goal).
    pub replans: u64,
    /// Queries whose robot reached the goal within the tick limit.
    pub reached_goal: u64,
    /// Returned paths that were broken (disconnected, through a blocked cell, wrongly
    /// costed, not from the robot to the goal), or missing although a path existed.
    pub invalid_paths: u64,
    /// Expansions over all updates (vertex expansions for D* Lite).
    pub expansions: u64,
    /// Expansions a fresh A* from the robot needed at the same states (on the algorithm's own
    /// space: with the cost layer for DFA*).
    pub fresh_expansions: u64,
    /// Expansions of the initial plans.
    pub plan_expansions: u64,
    /// Sum, count and maximum of `path cost from the robot / fresh optimum` over updates
    /// where both exist.
    pub ratio_sum: f64,
    /// See `ratio_sum`.
    pub ratio_count: u64,
    /// See `ratio_sum`.
    pub ratio_max: f64,
    /// Wall-clock seconds spent in update calls.
    pub seconds: f64,
    /// Updates that kept the old path.
    pub kept: u64,
    /// Updates that spliced a new piece in.
    pub spliced: u64,
    /// Of the spliced ones, those that rejoined the old path.
    pub rejoined: u64,
    /// Updates that searched from the robot.
    pub full: u64,
    /// Incremental repairs (D* Lite).
    pub repaired: u64,
    /// Updates with no path (the goal cut off for a while).
    pub no_path: u64,
    /// Queries replayed.
    pub queries: u64,
    /// Length walked by the robot over all queries, in cells (1 straight, √2 diagonal).
    pub travelled: f64,
    /// Outcomes (initial plans and updates) that left the robot a path to follow (to the
    /// goal, or a kept prefix): what the bound statistics are over.
    pub bound_paths: u64,
    /// Sum of those paths' proven bounds ([`ReplanOutcome::bound`]); ∞ once one proves none.
    pub bound_sum: f64,
    /// Largest of those bounds (∞ when one proves none).
    pub bound_max: f64,
    /// Of those paths, the ones without a proven bound (∞: spliced, kept, or a prefix).
    pub bound_unproven: u64,
}

impl AlgoTotals {
    /// Adds the totals of another run (e.g. one query) to these.
    pub fn merge(&mut self, o: &AlgoTotals) {
        self.replans += o.replans;
        self.reached_goal += o.reached_goal;
        self.invalid_paths += o.invalid_paths;
        self.expansions += o.expansions;
        self.fresh_expansions += o.fresh_expansions;
        self.plan_expansions += o.plan_expansions;
        self.ratio_sum += o.ratio_sum;
        self.ratio_count += o.ratio_count;
        self.ratio_max = self.ratio_max.max(o.ratio_max);
        self.seconds += o.seconds;
        self.kept += o.kept;
        self.spliced += o.spliced;
        self.rejoined += o.rejoined;
        self.full += o.full;
        self.repaired += o.repaired;
        self.no_path += o.no_path;
        self.queries += o.queries;
        self.travelled += o.travelled;
        self.bound_paths += o.bound_paths;
        self.bound_sum += o.bound_sum;
        self.bound_max = self.bound_max.max(o.bound_max);
        self.bound_unproven += o.bound_unproven;
    }

    /// Records the proven bound of the path a plan or update left the robot (the tick loop
    /// calls it once per outcome). Outcomes without a path (no path to the goal, nothing
    /// kept) are not counted.
    pub fn record_bound<N, C>(&mut self, out: &ReplanOutcome<N, C>) {
        if out.cost.is_none() {
            return;
        }
        self.bound_paths += 1;
        if !out.bound.is_finite() {
            self.bound_unproven += 1;
        }
        self.bound_sum += out.bound;
        self.bound_max = self.bound_max.max(out.bound);
    }

    /// Records one timed update of the tick loop (point or lattice): its expansions, its
    /// bound, what it did, the fresh search's expansions, its cost ratio to the fresh optimum
    /// `opt`, and whether its path was valid (`path_ok`: from the robot to the goal,
    /// correctly costed, collision-free); a path where none exists, or none where one does,
    /// is invalid too.
    pub(crate) fn record_update<N>(
        &mut self,
        row: &mut QueryRow,
        out: &ReplanOutcome<N, f64>,
        seconds: f64,
        fresh: u64,
        opt: Option<f64>,
        path_ok: bool,
    ) {
        self.seconds += seconds;
        self.replans += 1;
        self.expansions += out.stats.expanded;
        self.record_bound(out);
        row.expansions += out.stats.expanded;
        match out.action {
            _ if out.solution().is_none() => self.no_path += 1,
            // Out of budget with the whole old path still valid: it was kept.
            ReplanAction::Kept | ReplanAction::KeptPrefix { .. } => self.kept += 1,
            ReplanAction::Spliced { target } => {
                self.spliced += 1;
                if target == SpliceTarget::Rejoin {
                    self.rejoined += 1;
                }
            }
            ReplanAction::Full => self.full += 1,
            ReplanAction::Repaired => self.repaired += 1,
        }
        self.fresh_expansions += fresh;
        row.fresh_expansions += fresh;
        let mut valid = path_ok;
        match (out.solution(), opt) {
            (Some(c), Some(o)) => {
                let r = if costs_agree(c, o, 1e-9) {
                    1.0
                } else if o > 0.0 {
                    c / o
                } else {
                    f64::INFINITY
                };
                self.ratio_sum += r;
                self.ratio_count += 1;
                self.ratio_max = self.ratio_max.max(r);
            }
            (None, None) => {}
            _ => valid = false,
        }
        if !valid {
            self.invalid_paths += 1;
        }
    }

    /// Closes one mission: its row's `reached` and the totals' counts.
    pub(crate) fn finish_query(&mut self, row: &mut QueryRow, reached: bool) {
        row.reached = reached;
        self.queries += 1;
        self.travelled += row.travelled;
        if reached {
            self.reached_goal += 1;
        }
    }

    /// Mean proven bound of the paths the robot followed: `None` without any, ∞ when one
    /// of them had no proven bound.
    pub fn bound_mean(&self) -> Option<f64> {
        (self.bound_paths > 0).then(|| self.bound_sum / self.bound_paths as f64)
    }

    /// Largest proven bound of the paths the robot followed (`None` without any).
    pub fn bound_max(&self) -> Option<f64> {
        (self.bound_paths > 0).then_some(self.bound_max)
    }

    /// Mean of the cost ratios (path cost from the robot / fresh optimum) over all updates.
    pub fn cost_ratio_mean(&self) -> Option<f64> {
        (self.ratio_count > 0).then(|| self.ratio_sum / self.ratio_count as f64)
    }

    /// Maximum cost ratio, when there was at least one comparison.
    pub fn cost_ratio_max(&self) -> Option<f64> {
        (self.ratio_count > 0).then_some(self.ratio_max)
    }

    /// How many times fewer cells this algorithm expanded than A* from scratch at the same
    /// states (`fresh_expansions / expansions`); `None` without updates, infinite when it
    /// expanded nothing at all.
    pub fn expansion_ratio_vs_astar(&self) -> Option<f64> {
        if self.replans == 0 {
            return None;
        }
        Some(if self.expansions == 0 {
            f64::INFINITY
        } else {
            self.fresh_expansions as f64 / self.expansions as f64
        })
    }
}

/// One query replayed by one algorithm (a row of the paper's Tables 1–2).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QueryRow {
    /// Index of the query in the list given.
    pub query: usize,
    /// Algorithm name.
    pub algo: String,
    /// Whether the robot reached the goal.
    pub reached: bool,
    /// Ticks simulated.
    pub ticks: u32,
    /// Length walked, in cells (1 straight, √2 diagonal).
    pub travelled: f64,
    /// Length of the initial optimal path (on the algorithm's space, in cost units).
    pub initial_cost: Option<f64>,
    /// Expansions of the initial plan plus every update (the paper's "traversed grids").
    pub expansions: u64,
    /// Expansions a fresh A* needed for the initial plan and at every update.
    pub fresh_expansions: u64,
}

/// The result of [`run`](super::run).
///
/// Serialises to the keys `missions`, `finished`, `reached_goal` (the same as `finished`,
/// kept for older readers), `replans`, `invalid_paths`, `expansions`, `plan_expansions`,
/// `expansion_ratio_vs_astar`, `expansion_ratio_reference`, `cost_ratio_mean`,
/// `cost_ratio_max`, `bound_mean`, `bound_max`, `bound_unproven`, `seconds`, each a map from
/// algorithm name to value (each algorithm
/// replays its own robot, so counts such as `replans` differ between algorithms), and
/// `ratios_over_missions`: the ratios are computed over the missions **every** algorithm
/// finished, whose number this is. Ratios without data are `null`; an infinite ratio is
/// written as `null` too (expansion ratio: an algorithm that expanded nothing, told apart by
/// `expansions` = 0; cost ratio: a path of positive cost where the optimum was 0). The bound
/// keys are over all missions: `bound_mean`/`bound_max` are `null` when no path was followed
/// or when one of them had no proven bound (∞: splicing proves none), which
/// `bound_unproven` > 0 tells apart. The README's command-line section lists every key that
/// can be `null`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplayReport {
    /// Missions (queries) replayed per algorithm.
    pub missions: BTreeMap<String, u64>,
    /// Missions whose robot reached the goal within the tick limit, per algorithm.
    pub finished: BTreeMap<String, u64>,
    /// Update calls per algorithm.
    pub replans: BTreeMap<String, u64>,
    /// The same as `finished` (the older name).
    pub reached_goal: BTreeMap<String, u64>,
    /// Invalid or missing paths per algorithm (should be 0 everywhere).
    pub invalid_paths: BTreeMap<String, u64>,
    /// Expansions over all updates per algorithm (all missions).
    pub expansions: BTreeMap<String, u64>,
    /// Expansions of the initial plans per algorithm (all missions), not in `expansions`.
    /// An anytime algorithm improves its first plan during the ticks that follow, so that
    /// work is in `expansions`: compare `plan_expansions + expansions` across algorithms for
    /// the whole work of a mission.
    pub plan_expansions: BTreeMap<String, u64>,
    /// `from-scratch expansions / algorithm expansions` at the same states, over the
    /// missions every algorithm finished. The reference is A\* from scratch on the grid for
    /// the point algorithms and FA\* from scratch (A\* on the cost layer) for the layer's
    /// (`fa`, `dfa`, `adfa`, `adstar-fa`): see `expansion_ratio_reference`.
    pub expansion_ratio_vs_astar: BTreeMap<String, Option<f64>>,
    /// The reference of each expansion ratio: `astar` or `fa-star` (from scratch).
    pub expansion_ratio_reference: BTreeMap<String, &'static str>,
    /// Mean of `path cost from the robot / fresh optimum` (same reference), over the missions
    /// every algorithm finished.
    pub cost_ratio_mean: BTreeMap<String, Option<f64>>,
    /// Maximum of the same.
    pub cost_ratio_max: BTreeMap<String, Option<f64>>,
    /// Mean proven bound (`cost ≤ bound × optimal`) of the paths the robot followed (the
    /// initial plan's and every update's), all missions; `null`: none, or ∞ (one had no
    /// proven bound, see `bound_unproven`).
    pub bound_mean: BTreeMap<String, Option<f64>>,
    /// Largest of the same; `null` as for `bound_mean`.
    pub bound_max: BTreeMap<String, Option<f64>>,
    /// Paths followed without a proven bound (spliced or kept paths, prefixes).
    pub bound_unproven: BTreeMap<String, u64>,
    /// Missions every algorithm finished: the ratios are over these.
    pub ratios_over_missions: u64,
    /// Seconds spent in update calls (all missions).
    pub seconds: BTreeMap<String, f64>,
    /// Everything, per algorithm in the order given, over all missions (not serialised).
    #[serde(skip)]
    pub totals: Vec<(String, AlgoTotals)>,
    /// The same over the missions every algorithm finished (not serialised).
    #[serde(skip)]
    pub finished_totals: Vec<(String, AlgoTotals)>,
    /// One row per query and algorithm (not serialised).
    #[serde(skip)]
    pub rows: Vec<QueryRow>,
}

fn finite(v: Option<f64>) -> Option<f64> {
    v.filter(|x| x.is_finite())
}

/// The from-scratch search an algorithm's ratios are measured against: FA* for the ones
/// that search the cost layer (`fa`, `dfa`, `adfa`, `adstar-fa`), A* for the others.
pub(crate) fn reference_of(algo: &str) -> &'static str {
    match algo.parse::<adfa::planner::Algorithm>() {
        Ok(a) if a.uses_layer() => "fa-star",
        _ => "astar",
    }
}

impl ReplayReport {
    /// Builds the report from per-algorithm totals and rows, every mission counting for
    /// the ratios (as if every algorithm finished every mission).
    pub fn new(totals: Vec<(String, AlgoTotals)>, rows: Vec<QueryRow>) -> Self {
        let common = totals.iter().map(|(_, t)| t.queries).min().unwrap_or(0);
        let finished = totals.clone();
        Self::with_finished(totals, finished, common, rows)
    }

    /// Builds the report from per-algorithm totals over all missions, the totals over the
    /// `common` missions every algorithm finished (for the ratios), and rows.
    pub fn with_finished(
        totals: Vec<(String, AlgoTotals)>,
        finished_totals: Vec<(String, AlgoTotals)>,
        common: u64,
        rows: Vec<QueryRow>,
    ) -> Self {
        let map = |f: &dyn Fn(&AlgoTotals) -> u64| {
            totals
                .iter()
                .map(|(n, t)| (n.clone(), f(t)))
                .collect::<BTreeMap<_, _>>()
        };
        let fmap = |f: &dyn Fn(&AlgoTotals) -> Option<f64>| {
            finished_totals
                .iter()
                .map(|(n, t)| (n.clone(), finite(f(t))))
                .collect::<BTreeMap<_, _>>()
        };
        let all = |f: &dyn Fn(&AlgoTotals) -> Option<f64>| {
            totals
                .iter()
                .map(|(n, t)| (n.clone(), finite(f(t))))
                .collect::<BTreeMap<_, _>>()
        };
        ReplayReport {
            missions: map(&|t| t.queries),
            finished: map(&|t| t.reached_goal),
            replans: map(&|t| t.replans),
            reached_goal: map(&|t| t.reached_goal),
            invalid_paths: map(&|t| t.invalid_paths),
            expansions: map(&|t| t.expansions),
            plan_expansions: map(&|t| t.plan_expansions),
            expansion_ratio_vs_astar: fmap(&|t| t.expansion_ratio_vs_astar()),
            expansion_ratio_reference: totals
                .iter()
                .map(|(n, _)| (n.clone(), reference_of(n)))
                .collect(),
            cost_ratio_mean: fmap(&|t| t.cost_ratio_mean()),
            cost_ratio_max: fmap(&|t| t.cost_ratio_max()),
            bound_mean: all(&|t| t.bound_mean()),
            bound_max: all(&|t| t.bound_max()),
            bound_unproven: map(&|t| t.bound_unproven),
            ratios_over_missions: common,
            seconds: totals.iter().map(|(n, t)| (n.clone(), t.seconds)).collect(),
            totals,
            finished_totals,
            rows,
        }
    }

    /// The totals over the missions every algorithm finished, of one algorithm.
    pub fn finished_totals_of(&self, algo: &str) -> Option<&AlgoTotals> {
        self.finished_totals
            .iter()
            .find(|(n, _)| n == algo)
            .map(|(_, t)| t)
    }

    /// The totals of one algorithm.
    pub fn totals_of(&self, algo: &str) -> Option<&AlgoTotals> {
        self.totals.iter().find(|(n, _)| n == algo).map(|(_, t)| t)
    }

    /// The paper's Tables 1–2 side by side for two algorithms (e.g. `astar` and `da`): per
    /// query the length walked and the cells expanded (initial plan plus updates) by each,
    /// and the expansion ratio. `None` when either algorithm was not replayed.
    pub fn paper_tables(&self, a: &str, b: &str) -> Option<String> {
        use fmt::Write;
        let rows_a: Vec<&QueryRow> = self.rows.iter().filter(|r| r.algo == a).collect();
        let rows_b: Vec<&QueryRow> = self.rows.iter().filter(|r| r.algo == b).collect();
        if rows_a.is_empty() || rows_b.is_empty() {
            return None;
        }
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:>5} {:>10} {:>10} {:>10} {:>10} {:>8}",
            "query",
            format!("len {a}"),
            format!("len {b}"),
            format!("grids {a}"),
            format!("grids {b}"),
            "ratio"
        );
        let (mut la, mut lb, mut ga, mut gb) = (0.0, 0.0, 0u64, 0u64);
        for (ra, rb) in rows_a.iter().zip(&rows_b) {
            let ratio = ra.expansions as f64 / rb.expansions.max(1) as f64;
            let _ = writeln!(
                s,
                "{:>5} {:>10.2} {:>10.2} {:>10} {:>10} {:>8.2}",
                ra.query, ra.travelled, rb.travelled, ra.expansions, rb.expansions, ratio
            );
            la += ra.travelled;
            lb += rb.travelled;
            ga += ra.expansions;
            gb += rb.expansions;
        }
        let n = rows_a.len().min(rows_b.len()).max(1) as f64;
        let _ = writeln!(
            s,
            "{:>5} {:>10.2} {:>10.2} {:>10.0} {:>10.0} {:>8.2}",
            "mean",
            la / n,
            lb / n,
            ga as f64 / n,
            gb as f64 / n,
            ga as f64 / gb.max(1) as f64
        );
        Some(s)
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x:.digits$}"),
        Some(_) => "inf".into(),
        None => "-".into(),
    }
}

impl fmt::Display for ReplayReport {
    /// A table: one line per algorithm (`walked`: mean length walked per mission), then a
    /// line saying which missions the ratios are over.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<11} {:>7} {:>8} {:>7} {:>11} {:>13} {:>9} {:>9} {:>9} {:>8} {:>8}  kept/spliced(rejoin)/full/repaired/none",
            "algo",
            "replans",
            "finished",
            "invalid",
            "expansions",
            "ratio vs ref",
            "cost mean",
            "cost max",
            "bound max",
            "walked",
            "seconds"
        )?;
        for (name, t) in &self.totals {
            let ft = self.finished_totals_of(name).unwrap_or(t);
            let r = reference_of(name);
            writeln!(
                f,
                "{:<11} {:>7} {:>8} {:>7} {:>11} {:>13} {:>9} {:>9} {:>9} {:>8.1} {:>8.3}  {}/{}({})/{}/{}/{}",
                name,
                t.replans,
                format!("{}/{}", t.reached_goal, t.queries),
                t.invalid_paths,
                t.expansions,
                format!(
                    "{} {}",
                    opt(ft.expansion_ratio_vs_astar(), 2),
                    if r == "fa-star" { "FA*" } else { "A*" }
                ),
                opt(ft.cost_ratio_mean(), 4),
                opt(ft.cost_ratio_max(), 4),
                opt(t.bound_max(), 2),
                t.travelled / t.queries.max(1) as f64,
                t.seconds,
                t.kept,
                t.spliced,
                t.rejoined,
                t.full,
                t.repaired,
                t.no_path
            )?;
        }
        let missions = self
            .totals
            .iter()
            .map(|(_, t)| t.queries)
            .max()
            .unwrap_or(0);
        writeln!(
            f,
            "ratios over the {} of {} missions every algorithm finished; reference: A* from scratch (FA* from scratch, on the cost layer, for fa/dfa/adfa/adstar-fa)",
            self.ratios_over_missions, missions
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use adfa_search_core::{ReplanAction, SearchStats, SearchStatus, SpliceTarget};

    fn outcome(cost: Option<f64>, bound: f64, action: ReplanAction) -> ReplanOutcome<u32, f64> {
        ReplanOutcome {
            status: if cost.is_some() {
                SearchStatus::Found
            } else {
                SearchStatus::NoPath
            },
            action,
            cost,
            relay: None,
            bound,
            stats: SearchStats::default(),
            searches: 1,
        }
    }

    #[test]
    fn bounds_of_the_followed_paths() {
        let mut t = AlgoTotals::default();
        assert_eq!((t.bound_mean(), t.bound_max()), (None, None));
        t.record_bound(&outcome(Some(10.0), 2.5, ReplanAction::Full));
        t.record_bound(&outcome(Some(9.0), 1.5, ReplanAction::Repaired));
        t.record_bound(&outcome(Some(9.0), 1.0, ReplanAction::Repaired));
        // No path: nothing followed, not counted.
        t.record_bound(&outcome(None, f64::INFINITY, ReplanAction::Repaired));
        assert_eq!(t.bound_paths, 3);
        assert_eq!(t.bound_unproven, 0);
        assert!((t.bound_mean().unwrap() - 5.0 / 3.0).abs() < 1e-12);
        assert_eq!(t.bound_max(), Some(2.5));
        // A spliced path proves nothing: the mean and the maximum become infinite.
        let mut s = AlgoTotals::default();
        let spliced = ReplanAction::Spliced {
            target: SpliceTarget::Goal,
        };
        s.record_bound(&outcome(Some(1.0), 1.0, ReplanAction::Full));
        s.record_bound(&outcome(Some(3.0), f64::INFINITY, spliced));
        assert_eq!((s.bound_paths, s.bound_unproven), (2, 1));
        assert_eq!(s.bound_mean(), Some(f64::INFINITY));
        assert_eq!(s.bound_max(), Some(f64::INFINITY));
        // Merging adds the counts and keeps the larger maximum.
        let mut m = t.clone();
        m.merge(&t);
        assert_eq!((m.bound_paths, m.bound_max()), (6, Some(2.5)));
        assert!((m.bound_mean().unwrap() - 5.0 / 3.0).abs() < 1e-12);
        m.merge(&s);
        assert_eq!((m.bound_paths, m.bound_unproven), (8, 1));
        assert_eq!(m.bound_max(), Some(f64::INFINITY));
    }

    #[test]
    fn bounds_in_the_json_are_finite_or_null() {
        let mut proven = AlgoTotals::default();
        proven.record_bound(&outcome(Some(4.0), 1.5, ReplanAction::Full));
        proven.record_bound(&outcome(Some(4.0), 1.0, ReplanAction::Repaired));
        let mut spliced = AlgoTotals::default();
        spliced.record_bound(&outcome(Some(4.0), 1.0, ReplanAction::Full));
        spliced.record_bound(&outcome(Some(4.0), f64::INFINITY, ReplanAction::Kept));
        let none = AlgoTotals::default();
        let r = ReplayReport::new(
            vec![
                ("adstar".into(), proven),
                ("da".into(), spliced),
                ("astar".into(), none),
            ],
            Vec::new(),
        );
        let v: serde_json::Value = serde_json::to_value(&r).unwrap();
        assert_eq!(v["bound_mean"]["adstar"], serde_json::json!(1.25));
        assert_eq!(v["bound_max"]["adstar"], serde_json::json!(1.5));
        assert_eq!(v["bound_unproven"]["adstar"], serde_json::json!(0));
        // ∞ is null, told apart from "no data" by bound_unproven.
        assert!(v["bound_mean"]["da"].is_null() && v["bound_max"]["da"].is_null());
        assert_eq!(v["bound_unproven"]["da"], serde_json::json!(1));
        assert!(v["bound_mean"]["astar"].is_null());
        assert_eq!(v["bound_unproven"]["astar"], serde_json::json!(0));
        let text = r.to_string();
        assert!(text.contains("bound max"), "{text}");
    }
}
