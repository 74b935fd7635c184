//! Roadmap edges against a brute-force geometric oracle that does not use parry: usable edges
//! never overlap an obstacle, and blocked edges really do (up to a small tolerance).
//!
//! Oracle: two simple regions overlap iff a boundary point of one lies inside the other or
//! their boundaries cross, so dense samples of the swept rectangle (boundary and interior) are
//! tested against the polygons (winding number), and dense samples of every polygon boundary
//! against the rectangle.

use adfa_footprint::roadmap::{
    Bounds, Point2, Polygon, PrmConfig, Roadmap, RoadmapConfig, VisibilityConfig,
};
use adfa_search_core::SearchSpace;
use proptest::prelude::*;

/// The rectangle swept by a `length × width` body driving `a → b` at heading `a → b`, as
/// centre, unit axis, half extents — computed here independently of the library.
struct Swept {
    c: Point2,
    u: Point2,
    v: Point2,
    hl: f64,
    hw: f64,
}

impl Swept {
    fn new(a: Point2, b: Point2, length: f64, width: f64, grow: f64) -> Swept {
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = d[0].hypot(d[1]);
        let u = [d[0] / len, d[1] / len];
        Swept {
            c: [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            u,
            v: [-u[1], u[0]],
            hl: (len + length) / 2.0 + grow,
            hw: width / 2.0 + grow,
        }
    }

    fn contains(&self, p: Point2) -> bool {
        let r = [p[0] - self.c[0], p[1] - self.c[1]];
        let s = r[0] * self.u[0] + r[1] * self.u[1];
        let t = r[0] * self.v[0] + r[1] * self.v[1];
        s.abs() < self.hl && t.abs() < self.hw
    }

    /// Samples of the rectangle: its boundary every `step`, and an interior grid.
    fn samples(&self, step: f64) -> Vec<Point2> {
        let at = |s: f64, t: f64| {
            [
                self.c[0] + s * self.u[0] + t * self.v[0],
                self.c[1] + s * self.u[1] + t * self.v[1],
            ]
        };
        let mut out = Vec::new();
        let ns = ((2.0 * self.hl) / step).ceil().max(1.0) as usize;
        let nt = ((2.0 * self.hw) / step).ceil().max(1.0) as usize;
        for i in 0..=ns {
            let s = -self.hl + 2.0 * self.hl * i as f64 / ns as f64;
            out.push(at(s, -self.hw));
            out.push(at(s, self.hw));
        }
        for j in 0..=nt {
            let t = -self.hw + 2.0 * self.hw * j as f64 / nt as f64;
            out.push(at(-self.hl, t));
            out.push(at(self.hl, t));
        }
        for i in 0..=8 {
            for j in 0..=4 {
                out.push(at(
                    -self.hl + 2.0 * self.hl * i as f64 / 8.0,
                    -self.hw + 2.0 * self.hw * j as f64 / 4.0,
                ));
            }
        }
        out
    }
}

/// Winding-number point-in-polygon (strict interior up to floating point).
fn inside(poly: &[Point2], p: Point2) -> bool {
    let mut wn = 0i32;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
        if a[1] <= p[1] {
            if b[1] > p[1] && side > 0.0 {
                wn += 1;
            }
        } else if b[1] <= p[1] && side < 0.0 {
            wn -= 1;
        }
    }
    wn != 0
}

fn boundary_samples(poly: &[Point2], step: f64) -> Vec<Point2> {
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let k = (len / step).ceil().max(1.0) as usize;
        for j in 0..k {
            let t = j as f64 / k as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// Whether the oracle sees the swept rectangle (grown by `grow`) overlap any obstacle.
fn oracle_overlaps(
    polys: &[(Vec<Point2>, Vec<Point2>)],
    a: Point2,
    b: Point2,
    cfg: &RoadmapConfig,
    grow: f64,
) -> bool {
    let r = Swept::new(a, b, cfg.length, cfg.width, cfg.clearance + grow);
    let samples = r.samples(0.01);
    polys.iter().any(|(poly, boundary)| {
        samples.iter().any(|&p| inside(poly, p)) || boundary.iter().any(|&p| r.contains(p))
    })
}

/// A random star-shaped (hence simple) polygon: convex or not.
fn star_polygon() -> impl Strategy<Value = Vec<Point2>> {
    (
        1.0..19.0f64,
        1.0..19.0f64,
        3usize..9,
        prop::collection::vec((0.0..1.0f64, 0.3..2.0f64), 9),
    )
        .prop_map(|(cx, cy, k, raw)| {
            let mut angles: Vec<(f64, f64)> = raw[..k]
                .iter()
                .enumerate()
                .map(|(i, &(j, r))| ((i as f64 + 0.8 * j) / k as f64 * std::f64::consts::TAU, r))
                .collect();
            angles.sort_by(|x, y| x.0.total_cmp(&y.0));
            angles
                .into_iter()
                .map(|(t, r)| [cx + r * t.cos(), cy + r * t.sin()])
                .collect()
        })
}

fn footprint() -> impl Strategy<Value = RoadmapConfig> {
    (0.1..1.2f64, 0.1..0.8f64, prop::bool::ANY, 0.0..0.1f64).prop_map(|(l, w, turn, c)| {
        RoadmapConfig::new(l, w)
            .unwrap()
            .with_turn_in_place(turn)
            .with_clearance(c)
    })
}

fn check_roadmap(rm: &Roadmap, polys: &[(Vec<Point2>, Vec<Point2>)]) -> Result<(), TestCaseError> {
    let cfg = *rm.config();
    let mut succ = Vec::new();
    for e in rm.edges() {
        let (a, b) = (rm.position(e.a).unwrap(), rm.position(e.b).unwrap());
        succ.clear();
        rm.successors(e.a, &mut succ);
        let offered = succ.iter().any(|&(m, _)| m == e.b);
        prop_assert_eq!(offered, e.free, "successors and the free flag disagree");
        if e.free {
            // Shrunk by 1e-4 m: contact within f32 rounding is not an overlap.
            prop_assert!(
                !oracle_overlaps(polys, a, b, &cfg, -1e-4),
                "usable edge {:?} -> {:?} overlaps an obstacle",
                a,
                b
            );
        } else if rm.is_node_free(e.a) && rm.is_node_free(e.b) {
            prop_assert!(
                oracle_overlaps(polys, a, b, &cfg, 1e-3),
                "blocked edge {:?} -> {:?} overlaps nothing",
                a,
                b
            );
        }
    }
    // Usable nodes: the node disc is clear (centre outside, boundary samples outside).
    let r = cfg.node_radius() - 1e-4;
    for (n, p) in rm.nodes() {
        if rm.is_node_free(n) {
            for (poly, boundary) in polys {
                prop_assert!(!inside(poly, p));
                prop_assert!(
                    boundary
                        .iter()
                        .all(|q| (q[0] - p[0]).hypot(q[1] - p[1]) >= r),
                    "usable node {:?} too close to an obstacle",
                    p
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10))]

    #[test]
    fn prm_edges_never_overlap_obstacles(polys in prop::collection::vec(star_polygon(), 1..5), cfg in footprint(), seed in 0u64..1000) {
        let polygons: Vec<Polygon> = polys.iter().map(|p| Polygon::new(p.clone()).unwrap()).collect();
        let oracle: Vec<(Vec<Point2>, Vec<Point2>)> = polygons
            .iter()
            .map(|p| (p.points().to_vec(), boundary_samples(p.points(), 0.01)))
            .collect();
        let prm = PrmConfig::new(Bounds::new([0.0, 0.0], [20.0, 20.0]).unwrap(), 60, 6, seed);
        let rm = Roadmap::prm(cfg, polygons, &prm).unwrap();
        prop_assert!(rm.node_count() > 0);
        check_roadmap(&rm, &oracle)?;
    }

    #[test]
    fn visibility_edges_never_overlap_obstacles(polys in prop::collection::vec(star_polygon(), 1..4), cfg in footprint()) {
        let polygons: Vec<Polygon> = polys.iter().map(|p| Polygon::new(p.clone()).unwrap()).collect();
        let oracle: Vec<(Vec<Point2>, Vec<Point2>)> = polygons
            .iter()
            .map(|p| (p.points().to_vec(), boundary_samples(p.points(), 0.01)))
            .collect();
        let rm = Roadmap::visibility(cfg, polygons, &VisibilityConfig { keep_blocked_edges: true, ..VisibilityConfig::default() }).unwrap();
        check_roadmap(&rm, &oracle)?;
    }
}

#[test]
fn a_long_body_sticks_out_past_the_end_of_an_edge() {
    // Square obstacle; an edge passing 0.3 m beside its corner. A 0.2 m wide body fits, but a
    // 2 m long body driving *towards* the corner sticks its front past the edge's end.
    let sq = Polygon::rectangle([0.0, 0.0], [1.0, 1.0]).unwrap();
    let narrow = RoadmapConfig::new(0.2, 0.2).unwrap();
    let long = RoadmapConfig::new(2.0, 0.2).unwrap();
    for (cfg, free) in [(narrow, true), (long, false)] {
        let mut rm = Roadmap::new(cfg).unwrap();
        rm.add_obstacle(sq.clone()).unwrap();
        // Ends 0.5 m left of the square, heading +x.
        let a = rm.add_node([-3.0, 0.5]).unwrap();
        let b = rm.add_node([-0.5, 0.5]).unwrap();
        let e = rm.connect(a, b).unwrap();
        assert_eq!(rm.edge(e).unwrap().free, free, "{cfg:?}");
        let oracle = vec![(sq.points().to_vec(), boundary_samples(sq.points(), 0.01))];
        assert_eq!(
            oracle_overlaps(
                &oracle,
                [-3.0, 0.5],
                [-0.5, 0.5],
                &cfg,
                if free { -1e-4 } else { 1e-3 }
            ),
            !free
        );
    }
}

/// An edge grazing a sliver of a non-convex obstacle (found by the visibility property test):
/// ear clipping cuts off the triangle at a vertex whose edges turn by 0.7°, which parry's
/// polygon constructors used to flatten away, leaving a 0.7 mm overlap unseen.
#[test]
fn a_sliver_of_a_non_convex_obstacle_still_blocks() {
    let pts = vec![
        [3.953409541217061, 3.3501007034070347],
        [3.6717217266763273, 3.5886640188346],
        [2.3163013449551517, 4.466571821245714],
        [3.3123393660605442, 3.368804497972593],
        [2.799182439177886, 2.4630449824138716],
        [3.3723804961280246, 2.218019166118485],
        [4.850235527312305, 2.570724882891598],
    ];
    let poly = Polygon::new(pts).unwrap();
    let cfg = RoadmapConfig::new(1.115962293947716, 0.4329262761878253)
        .unwrap()
        .with_clearance(0.012266526752346985);
    let (a, b) = (
        [4.3517541701083475, 3.8144195366511693],
        [5.743539992939712, 7.162129236082723],
    );
    let oracle = vec![(
        poly.points().to_vec(),
        boundary_samples(poly.points(), 0.01),
    )];
    assert!(
        oracle_overlaps(&oracle, a, b, &cfg, -1e-4),
        "the oracle sees the overlap"
    );
    let mut rm = Roadmap::new(cfg).unwrap();
    rm.add_obstacle(poly).unwrap();
    assert!(!rm.segment_is_free(a, b));
}
