//! Graph benchmarks: our A* on a petgraph graph against `petgraph::algo::astar` (same graph,
//! same queries, same heuristic), our A* on the roadmap itself, and roadmap construction.
//!
//! Run: `cargo bench --bench graphs -- --measurement-time 3 --warm-up-time 1`

use adfa::footprint::roadmap::{Bounds, NodeId, Polygon, PrmConfig, Roadmap, RoadmapConfig};
use adfa_search_core::{Engine, PetgraphSpace, SearchParams, Target, costs_agree};
use criterion::{Criterion, criterion_group, criterion_main};
use petgraph::csr::Csr;
use petgraph::graph::{NodeIndex, UnGraph};
use petgraph::visit::EdgeRef;
use std::hint::black_box;

const NODES: usize = 100_000;
const K: usize = 8;
const QUERIES: usize = 20;
const SIDE: f64 = 1000.0;

/// A random geometric graph: 100k uniform points, each joined to its 8 nearest (built with
/// the obstacle-free roadmap builder, which numbers nodes along a Z-order curve), edge
/// weight = Euclidean length. With `shuffle`, node indices are randomly permuted instead (no
/// memory locality between neighbours).
fn geometric(shuffle: bool) -> (Roadmap, UnGraph<[f64; 2], f64>) {
    let cfg = RoadmapConfig::new(0.5, 0.5).expect("valid");
    let bounds = Bounds::new([0.0, 0.0], [SIDE, SIDE]).expect("valid");
    let rm =
        Roadmap::prm(cfg, Vec::new(), &PrmConfig::new(bounds, NODES, K, 2024)).expect("builds");
    let n = rm.node_count();
    let mut perm: Vec<usize> = (0..n).collect();
    if shuffle {
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
        for i in (1..n).rev() {
            perm.swap(i, rng.below(i + 1));
        }
    }
    let mut pos = vec![[0.0; 2]; n];
    for (id, p) in rm.nodes() {
        pos[perm[id.index()]] = p;
    }
    let mut g = UnGraph::with_capacity(n, rm.edge_count());
    for p in pos {
        g.add_node(p);
    }
    for e in rm.edges() {
        g.add_edge(
            NodeIndex::new(perm[e.a.index()]),
            NodeIndex::new(perm[e.b.index()]),
            e.length,
        );
    }
    (rm, g)
}

struct XorShift(u64);

impl XorShift {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }
}

fn queries(n: usize) -> Vec<(usize, usize)> {
    let mut rng = XorShift(0x2545_F491_4F6C_DD1D);
    (0..QUERIES).map(|_| (rng.below(n), rng.below(n))).collect()
}

#[inline]
fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).sqrt()
}

fn bench_astar(c: &mut Criterion) {
    for shuffle in [false, true] {
        let (rm, g) = geometric(shuffle);
        let qs = queries(g.node_count());
        let space = PetgraphSpace::weights(&g);
        let mut engine = Engine::new();

        // Same costs from both implementations.
        let mut expanded = 0u64;
        for &(s, t) in &qs {
            let (s, t) = (NodeIndex::new(s), NodeIndex::new(t));
            let goal = g[t];
            let h = |n: NodeIndex| dist(g[n], goal);
            let ours = engine
                .search(&space, s, &Target(t), &h, &SearchParams::astar())
                .expect("valid");
            let theirs = petgraph::algo::astar(&g, s, |n| n == t, |e| *e.weight(), h);
            match (ours.solution(), theirs) {
                (Some(p), Some((cost, _))) => {
                    assert!(costs_agree(p.cost, cost, 1e-9), "{} vs {cost}", p.cost)
                }
                (None, None) => {}
                (a, b) => panic!("disagree: {a:?} vs {b:?}"),
            }
            expanded += ours.stats.expanded;
        }
        let name = if shuffle {
            "astar_100k_geometric_shuffled"
        } else {
            "astar_100k_geometric"
        };
        eprintln!(
            "{name}: {} nodes, {} edges; {} queries, {} expansions in total (ours)",
            g.node_count(),
            g.edge_count(),
            qs.len(),
            expanded
        );

        let mut group = c.benchmark_group(name);
        group.sample_size(10);
        group.bench_function("adfa_engine_on_petgraph", |b| {
            b.iter(|| {
                let mut total = 0.0;
                for &(s, t) in &qs {
                    let (s, t) = (NodeIndex::new(s), NodeIndex::new(t));
                    let goal = g[t];
                    let h = |n: NodeIndex| dist(g[n], goal);
                    let r = engine
                        .search(&space, s, &Target(t), &h, &SearchParams::astar())
                        .expect("valid");
                    total += r.path.map_or(0.0, |p| p.cost);
                }
                black_box(total)
            })
        });
        group.bench_function("petgraph_algo_astar", |b| {
            b.iter(|| {
                let mut total = 0.0;
                for &(s, t) in &qs {
                    let (s, t) = (NodeIndex::new(s), NodeIndex::new(t));
                    let goal = g[t];
                    let r = petgraph::algo::astar(
                        &g,
                        s,
                        |n| n == t,
                        |e| *e.weight(),
                        |n| dist(g[n], goal),
                    );
                    total += r.map_or(0.0, |(c, _)| c);
                }
                black_box(total)
            })
        });
        if !shuffle {
            // The same graph as petgraph's compressed sparse rows (edges sorted per node).
            let mut arcs: Vec<(u32, u32, f64)> = g
                .edge_references()
                .flat_map(|e| {
                    let (a, b) = (e.source().index() as u32, e.target().index() as u32);
                    [(a, b, *e.weight()), (b, a, *e.weight())]
                })
                .collect();
            arcs.sort_by_key(|&(a, b, _)| (a, b));
            let csr: Csr<(), f64> = Csr::from_sorted_edges(&arcs).expect("sorted");
            let pos: Vec<[f64; 2]> = g.node_weights().copied().collect();
            let cspace = PetgraphSpace::weights(&csr);
            let mut csr_engine = Engine::new();
            group.bench_function("adfa_engine_on_petgraph_csr", |b| {
                b.iter(|| {
                    let mut total = 0.0;
                    for &(s, t) in &qs {
                        let (s, t) = (s as u32, t as u32);
                        let goal = pos[t as usize];
                        let h = |n: u32| dist(pos[n as usize], goal);
                        let r = csr_engine
                            .search(&cspace, s, &Target(t), &h, &SearchParams::astar())
                            .expect("valid");
                        total += r.path.map_or(0.0, |p| p.cost);
                    }
                    black_box(total)
                })
            });
            group.bench_function("petgraph_algo_astar_csr", |b| {
                b.iter(|| {
                    let mut total = 0.0;
                    for &(s, t) in &qs {
                        let (s, t) = (s as u32, t as u32);
                        let goal = pos[t as usize];
                        let r = petgraph::algo::astar(
                            &csr,
                            s,
                            |n| n == t,
                            |e| *e.weight(),
                            |n: u32| dist(pos[n as usize], goal),
                        );
                        total += r.map_or(0.0, |(c, _)| c);
                    }
                    black_box(total)
                })
            });
            let mut rm_engine = Engine::new();
            group.bench_function("adfa_engine_on_roadmap", |b| {
                b.iter(|| {
                    let mut total = 0.0;
                    for &(s, t) in &qs {
                        let (s, t) = (NodeId(s as u32), NodeId(t as u32));
                        let r = rm_engine
                            .search(&rm, s, &Target(t), &rm.euclidean(t), &SearchParams::astar())
                            .expect("valid");
                        total += r.path.map_or(0.0, |p| p.cost);
                    }
                    black_box(total)
                })
            });
        }
        group.finish();
    }
}

fn obstacles() -> Vec<Polygon> {
    // 60 boxes and triangles on a 100 m × 100 m map.
    (0..60)
        .map(|i| {
            let (cx, cy) = (5.0 + (i % 10) as f64 * 9.5, 5.0 + (i / 10) as f64 * 15.0);
            if i % 2 == 0 {
                Polygon::rectangle([cx - 2.0, cy - 1.0], [cx + 2.0, cy + 1.0]).expect("valid")
            } else {
                Polygon::regular([cx, cy], 2.0, 3).expect("valid")
            }
        })
        .collect()
}

fn bench_build(c: &mut Criterion) {
    let cfg = RoadmapConfig::new(0.8, 0.5).expect("valid");
    let bounds = Bounds::new([0.0, 0.0], [100.0, 100.0]).expect("valid");
    let obs = obstacles();
    let prm = PrmConfig::new(bounds, 10_000, 10, 7);
    let rm = Roadmap::prm(cfg, obs.clone(), &prm).expect("builds");
    eprintln!(
        "roadmap: {} nodes, {} edges ({} usable), {} obstacles",
        rm.node_count(),
        rm.edge_count(),
        rm.edges().filter(|e| e.free).count(),
        obs.len()
    );
    let mut group = c.benchmark_group("roadmap_build");
    group.sample_size(10);
    group.bench_function("prm_10k_k10_60_obstacles", |b| {
        b.iter(|| {
            black_box(
                Roadmap::prm(cfg, obs.clone(), &prm)
                    .expect("builds")
                    .edge_count(),
            )
        })
    });
    group.bench_function("visibility_60_obstacles", |b| {
        b.iter(|| {
            black_box(
                Roadmap::visibility(cfg, obs.clone(), &Default::default())
                    .expect("builds")
                    .edge_count(),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, bench_astar, bench_build);
criterion_main!(benches);
