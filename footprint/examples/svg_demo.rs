//! Draws FA* (paper obstacle level) and footprint-aware A* on a small map, with the body
//! outline along the footprint path: `cargo run -p adfa-footprint --example svg_demo [FILE]`.
use adfa_footprint::{Footprint, FootprintGrid, PoseChecker};
use adfa_grid_maps::{
    GridMap, GridSpace, MoveCosts, ObstacleLevel, Octile, SvgMap, render::Marker,
};
use adfa_search_core::{Layered, astar};
fn main() {
    let out = std::env::args()
        .nth(1)
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("adfa_footprint_demo.svg"));
    let mut g = GridMap::new(40, 26).unwrap();
    for y in 0..16 {
        g.set_free(14, y, false).unwrap();
        g.set_free(15, y, false).unwrap();
    }
    for y in 10..26 {
        g.set_free(27, y, false).unwrap();
    }
    for x in 5..10 {
        for y in 18..22 {
            g.set_free(x, y, false).unwrap();
        }
    }
    let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
    let level = ObstacleLevel::<u32>::paper(&g, fp.inscribed_cells()).unwrap();
    let dil = level.dilated_map(&g);
    let sp = Layered::new(
        GridSpace::new(&dil, Default::default(), MoveCosts::paper()),
        &level,
    );
    let (s, t) = (g.cell(4, 4).unwrap(), g.cell(36, 22).unwrap());
    let p = astar(&sp, s, t, Octile::new(&sp.inner, t))
        .unwrap()
        .path
        .unwrap();
    let pc = PoseChecker::new(&g, &fp).unwrap();
    let fs = FootprintGrid::new(&g, &pc, MoveCosts::paper()).unwrap();
    let q = astar(&fs, s, t, fs.octile(t)).unwrap().path.unwrap();
    let mut m = SvgMap::new(&g)
        .cell_size(16.0)
        .grid_lines(true)
        .title("FA* (level) and footprint-aware A*")
        .level(&g, &level)
        .path(&g, &p.nodes, "#1f77b4", "FA*")
        .path(&g, &q.nodes, "#d62728", "footprint A*");
    for w in q.nodes.windows(2).step_by(4) {
        let (a, b) = (g.xy(w[0]), g.xy(w[1]));
        let th = (b.1 as f64 - a.1 as f64).atan2(b.0 as f64 - a.0 as f64);
        m = m.polygon(
            &fp.outline(a.0 as f64, a.1 as f64, th),
            "#d62728",
            "#d62728",
            0.1,
        );
    }
    m.marker(4, 4, Marker::Start, "start")
        .marker(36, 22, Marker::Goal, "goal")
        .save(&out)
        .unwrap();
    println!("wrote {}", out.display());
}
