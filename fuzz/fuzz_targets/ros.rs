//! ROS map_server maps: the YAML parser, the PGM/PNG decoder and the occupancy classification,
//! then the writer and the world↔cell conversion on what they produce.
//!
//! Input: the YAML text, a NUL byte, the image bytes (a PGM/PPM or PNG).
#![no_main]

use adfa_grid_maps::Limits;
use adfa_grid_maps::ros::{
    MapMeta, Occupancy, RobotMap, UnknownPolicy, decode_image, parse_yaml, write_yaml,
};
use libfuzzer_sys::fuzz_target;

/// Keeps every map small.
const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let (text, image) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &[][..]),
    };
    let meta = std::str::from_utf8(text).ok().and_then(|t| parse_yaml(t).ok());
    if let Some(meta) = &meta {
        assert!(meta.resolution.is_finite() && meta.resolution > 0.0);
        assert!(0.0 <= meta.free_thresh && meta.free_thresh < meta.occupied_thresh);
        assert!(meta.occupied_thresh <= 1.0);
        let again = parse_yaml(&write_yaml(meta)).expect("write_yaml output parses");
        assert_eq!(&again, meta);
    }
    let Ok(img) = decode_image(image, &LIMITS) else {
        return;
    };
    assert_eq!(
        img.samples.len(),
        img.width as usize * img.height as usize * usize::from(img.channels)
    );
    let meta = meta.unwrap_or_else(|| {
        MapMeta::trinary("fuzz.pgm", 0.05, adfa_grid_maps::ros::Origin::default())
    });
    let map = RobotMap::from_image(&meta, &img, &LIMITS).expect("a decoded image converts");
    assert!(map.values().iter().all(|&v| (-1..=100).contains(&v)));
    let c = map.counts();
    assert_eq!(
        c.free + c.occupied + c.unknown,
        u64::from(map.width()) * u64::from(map.height())
    );
    // The trinary PGM reads back to the same classes.
    let pgm = decode_image(&map.to_pgm(), &LIMITS).expect("to_pgm output decodes");
    let back = RobotMap::from_image(
        &MapMeta::trinary("x.pgm", map.resolution(), map.origin()),
        &pgm,
        &LIMITS,
    )
    .expect("to_pgm output converts");
    let classes = |m: &RobotMap| m.values().iter().map(|&v| Occupancy::of(v)).collect::<Vec<_>>();
    assert_eq!(classes(&back), classes(&map));
    let grid = map
        .to_grid(UnknownPolicy::Obstacle, &LIMITS)
        .expect("grid within the limits");
    assert_eq!(grid.free_count() as u64, c.free);
    // Cell centres map back to their cells when the geometry is numerically tame.
    let o = map.origin();
    if (1e-3..=1e3).contains(&map.resolution()) && o.x.abs() < 1e6 && o.y.abs() < 1e6 && o.yaw.abs() < 1e3 {
        let (w, h) = (map.width(), map.height());
        for (x, y) in [(0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1), (w / 2, h / 2)] {
            let (wx, wy) = map.cell_centre(x, y);
            assert_eq!(map.world_to_cell(wx, wy), Some((x, y)));
        }
    }
});
