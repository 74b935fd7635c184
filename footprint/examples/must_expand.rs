//! How many lattice states must any A* expand? For the bench's long ost100d and arena2
//! queries (the selection of `benches/footprint.rs`: the three longest scenario queries whose
//! ends suit every model, plus arena2's (259,43)→(268,198)), a full lattice Dijkstra from the
//! start gives `g*` of every state and the optimal cost `C*`; for a consistent heuristic `h`
//! every A* expands each state with `g*(n) + h(n) < C*` (Dechter & Pearl) and may expand
//! those with `g*(n) + h(n) = C*` (ties). The example prints both counts for
//! (a) the Euclidean heuristic, (b) the 2D cost-to-go, (c) its heading-aware variant, and the
//! expansions our A* actually makes with each, so the ratio (a)/(b) bounds what any
//! implementation of the cost-to-go heuristic can gain over straight-line distance.
//!
//! ```text
//! ADFA_BENCH_DATA=/work/shared/benchmarks/movingai \
//!     cargo run --release -p adfa-footprint --example must_expand
//! ```
//!
//! Measured (2026-12-22): the must-expand ratio Euclidean / cost-to-go is 4.0–5.5 on the three
//! ost100d queries and 3.3–5.8 on the two arena2 queries with a lattice path (heading-aware:
//! 5.0–6.2 and 4.6–6.7), and our A* expands within 0.1 % of each must-expand set (ties do
//! not inflate it). So ≥ 10× fewer expansions is out of reach for this heuristic on these
//! queries: its estimate at the start is within 1–5 % of `C*`, but the slack (the turns
//! in place the 2D cost-to-go does not charge) still admits 220–270 k states on ost100d.
//! The states on optimal paths (`f = C*` for the perfect heuristic) are 96–320× fewer
//! than the Euclidean must-expand set.
//!
//! (`ADFA_BENCH_DATA` is the directory of the Moving AI maps; as in the bench, the default is
//! `../shared/benchmarks/movingai` from the working directory.)

mod common;
use adfa_footprint::{
    CellGoal, HEADINGS, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace, NoLayer,
    PoseChecker,
};
use adfa_grid_maps::Cell;
use adfa_search_core::{
    DenseSpace, Engine, Heuristic, Observer, Predecessors, SearchParams, SearchSpace, ZeroHeuristic,
};
use common::{bench_cases, load_scen, long_queries, start_pose};

/// Records `g*` of every state a Dijkstra expands.
struct Record<'s> {
    space: &'s LatticeSpace<'s, f64>,
    g: Vec<f64>,
    order: Vec<u32>,
}
impl Observer<LatticePose, f64> for Record<'_> {
    fn on_expand(&mut self, node: LatticePose, g: f64) {
        let i = self.space.index(node);
        self.g[i] = g;
        self.order.push(i as u32);
    }
}

/// The lattice with its edges reversed, plus a virtual source (the unheaded pose of the
/// goal cell) joined at cost 0 to every pose on the goal cell: a Dijkstra from it gives the
/// exact lattice cost-to-go `h*` of every state (the perfect heuristic).
struct Reversed<'s> {
    space: &'s LatticeSpace<'s, f64>,
    goal: Cell,
}
impl SearchSpace for Reversed<'_> {
    type Node = LatticePose;
    type Cost = f64;
    fn successors(&self, node: LatticePose, out: &mut Vec<(LatticePose, f64)>) {
        if node.is_unheaded() {
            out.extend(self.space.poses_at(self.goal).map(|p| (p, 0.0)));
        } else {
            self.space.predecessors(node, out);
        }
    }
    fn is_valid_node(&self, node: LatticePose) -> bool {
        node == LatticePose::unheaded(self.goal) || self.space.is_valid_node(node)
    }
}
impl DenseSpace for Reversed<'_> {
    fn node_bound(&self) -> usize {
        self.space.grid().padded_len() * (HEADINGS + 1)
    }
    fn index(&self, node: LatticePose) -> usize {
        if node.is_unheaded() {
            self.space.grid().padded_len() * HEADINGS + node.cell.index()
        } else {
            self.space.index(node)
        }
    }
    fn node(&self, index: usize) -> LatticePose {
        let headed = self.space.grid().padded_len() * HEADINGS;
        if index >= headed {
            LatticePose::unheaded(Cell::from_index(index - headed))
        } else {
            self.space.node(index)
        }
    }
}

/// Records the costs a Dijkstra expands at, by lattice index (headed poses only).
struct Costs<'s> {
    space: &'s LatticeSpace<'s, f64>,
    g: Vec<f64>,
}
impl Observer<LatticePose, f64> for Costs<'_> {
    fn on_expand(&mut self, node: LatticePose, g: f64) {
        if !node.is_unheaded() {
            let i = self.space.index(node);
            self.g[i] = g;
        }
    }
}

/// States with `g* + h < C*` and `≤ C*` (relative tolerance 1e-9 for float rounding).
fn must_expand<H: Heuristic<LatticePose, f64>>(
    space: &LatticeSpace<'_, f64>,
    rec: &Record<'_>,
    c_star: f64,
    h: &H,
) -> (u64, u64) {
    let tol = 1e-9 * c_star.max(1.0);
    let (mut lt, mut le) = (0u64, 0u64);
    for &i in &rec.order {
        let n = space.node(i as usize);
        let f = rec.g[i as usize] + h.estimate(n);
        if f < c_star - tol {
            lt += 1;
        }
        if f <= c_star + tol {
            le += 1;
        }
    }
    (lt, le)
}

fn main() {
    println!(
        "map query | C* | reachable states | must expand (f < C*) / may expand (f <= C*) / A* expanded: \
         euclid | cost-to-go | heading-aware | ratio euclid/ctg (must; A*) | ratio euclid/heading-aware (must; A*) | perfect h*: must/may (euclid must / h* may)"
    );
    for (name, fp, extra) in bench_cases() {
        let Some((grid, all)) = load_scen(name) else {
            continue;
        };
        let pc = PoseChecker::new(&grid, &fp).unwrap();
        let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
        let mut engine: Engine<LatticePose, f64> = Engine::new();
        let mut path = Vec::new();
        for (s, g) in long_queries(&grid, &pc, &fp, &all, extra, 3) {
            let Some(start) = start_pose(&grid, &pc, s, g) else {
                continue;
            };
            // Full Dijkstra from the start: no goal stops it.
            let mut rec = Record {
                space: &lattice,
                g: vec![f64::INFINITY; lattice.node_bound()],
                order: Vec::new(),
            };
            let never = |_: LatticePose| false;
            engine
                .search_into(
                    &lattice,
                    start,
                    &never,
                    &ZeroHeuristic,
                    &SearchParams::astar(),
                    &mut path,
                    &mut rec,
                )
                .unwrap();
            let c_star = (0..HEADINGS as u8)
                .map(|h| {
                    rec.g[lattice.index(LatticePose {
                        cell: g,
                        heading: h,
                    })]
                })
                .fold(f64::INFINITY, f64::min);
            if !c_star.is_finite() {
                println!(
                    "{name} {:?}->{:?} | no lattice path ({} reachable states)",
                    grid.xy(s),
                    grid.xy(g),
                    rec.order.len()
                );
                continue;
            }
            // The perfect heuristic h*: a reverse Dijkstra from the goal cell.
            let rev = Reversed {
                space: &lattice,
                goal: g,
            };
            let mut exact = Costs {
                space: &lattice,
                g: vec![f64::INFINITY; lattice.node_bound()],
            };
            let mut rengine: Engine<LatticePose, f64> = Engine::new();
            let never = |_: LatticePose| false;
            rengine
                .search_into(
                    &rev,
                    LatticePose::unheaded(g),
                    &never,
                    &ZeroHeuristic,
                    &SearchParams::astar(),
                    &mut path,
                    &mut exact,
                )
                .unwrap();
            let h_star = |n: LatticePose| exact.g[lattice.index(n)];
            let p = must_expand(&lattice, &rec, c_star, &h_star);
            let mut astar = |h: &dyn Fn(LatticePose) -> f64| {
                let o = engine
                    .search_into(
                        &lattice,
                        start,
                        &CellGoal(g),
                        &h,
                        &SearchParams::astar(),
                        &mut path,
                        &mut (),
                    )
                    .unwrap();
                assert!(
                    (o.cost.unwrap() - c_star).abs() < 1e-6,
                    "A* cost {:?} != C* {c_star}",
                    o.cost
                );
                o.stats.expanded
            };
            let eu = lattice.euclidean(g);
            let e_run = astar(&|n| eu.estimate(n));
            let e = must_expand(&lattice, &rec, c_star, &eu);
            let ctg = LatticeCostToGo::<f64>::new(&grid);
            let c_run = {
                let h = ctg.heuristic(&lattice, NoLayer, g, s);
                astar(&|n| h.estimate(n))
            };
            let c = must_expand(
                &lattice,
                &rec,
                c_star,
                &ctg.heuristic(&lattice, NoLayer, g, s),
            );
            let ctg2 = LatticeCostToGo::<f64>::new(&grid);
            let k_run = {
                let h = ctg2.heuristic(&lattice, NoLayer, g, s).heading_aware();
                astar(&|n| h.estimate(n))
            };
            let k = must_expand(
                &lattice,
                &rec,
                c_star,
                &ctg2.heuristic(&lattice, NoLayer, g, s).heading_aware(),
            );
            println!(
                "{name} {:?}->{:?} | {c_star:.3} | {} | {}/{}/{} | {}/{}/{} | {}/{}/{} | {:.2}; {:.2} | {:.2}; {:.2} | {}/{} ({:.1}x)",
                grid.xy(s),
                grid.xy(g),
                rec.order.len(),
                e.0,
                e.1,
                e_run,
                c.0,
                c.1,
                c_run,
                k.0,
                k.1,
                k_run,
                e.0 as f64 / c.0.max(1) as f64,
                e_run as f64 / c_run.max(1) as f64,
                e.0 as f64 / k.0.max(1) as f64,
                e_run as f64 / k_run.max(1) as f64,
                p.0,
                p.1,
                e.0 as f64 / p.1.max(1) as f64,
            );
            println!(
                "    h(start): euclid {:.3}, cost-to-go {:.3}, heading-aware {:.3} (C* {c_star:.3})",
                eu.estimate(start),
                ctg.heuristic(&lattice, NoLayer, g, s).estimate(start),
                ctg2.heuristic(&lattice, NoLayer, g, s)
                    .heading_aware()
                    .estimate(start),
            );
        }
    }
}
