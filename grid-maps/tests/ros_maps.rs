//! ROS map_server maps: Nav2's test image read cell by cell, PGM = PNG, the three modes and
//! `negate`, alpha, malformed input, a write/read round trip and world↔cell conversion.
//!
//! The public maps come from `ADFA_ROS_MAPS` (default `<checkout>/../shared/maps/ros`); the
//! tests that need them print a note and pass when the folder is absent, unless
//! `ADFA_REQUIRE_BENCH_DATA` is set.
#![cfg(feature = "ros")]

use std::path::{Path, PathBuf};

use adfa_grid_maps::Limits;
use adfa_grid_maps::ros::{
    Image, MapMeta, MapMode, Occupancy, Origin, RobotMap, RosMapErrorKind, UnknownPolicy,
    decode_image, parse_yaml, read_robot_map, write_robot_map,
};

fn ros_maps() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_ROS_MAPS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../shared/maps/ros"
            ))
        });
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("ADFA_REQUIRE_BENCH_DATA").is_some() {
        panic!(
            "ADFA_REQUIRE_BENCH_DATA is set but the ROS maps folder {} is absent (set ADFA_ROS_MAPS)",
            dir.display()
        );
    }
    println!(
        "skipping: ROS maps not found at {} (set ADFA_ROS_MAPS)",
        dir.display()
    );
    None
}

/// Nav2's expected `OccupancyGrid` data of testmap (nav2_map_server/test/test_constants.cpp):
/// row-major, LOWER-left pixel first.
const NAV2_TESTMAP: [i8; 100] = [
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
    100, 100, 100, 100, 0, 0, 100, 100, 100, 0, //
    100, 100, 100, 100, 0, 0, 100, 100, 100, 0, //
    100, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
    100, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
    100, 0, 0, 0, 0, 0, 100, 100, 0, 0, //
    100, 0, 0, 0, 0, 0, 100, 100, 0, 0, //
    100, 0, 0, 0, 0, 0, 100, 100, 0, 0, //
    100, 0, 0, 0, 0, 0, 100, 100, 0, 0, //
    100, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
];

fn meta(mode: MapMode, negate: bool) -> MapMeta {
    MapMeta {
        negate,
        mode,
        ..MapMeta::trinary("x.pgm", 0.1, Origin::default())
    }
}

/// A one-row 8-bit grey PGM of `values`.
fn pgm_row(values: &[u8]) -> Vec<u8> {
    let mut v = format!("P5\n{} 1\n255\n", values.len()).into_bytes();
    v.extend_from_slice(values);
    v
}

fn values_of(meta: &MapMeta, image: &[u8]) -> Vec<i8> {
    let img = decode_image(image, &Limits::default()).unwrap();
    RobotMap::from_image(meta, &img, &Limits::default())
        .unwrap()
        .values()
        .to_vec()
}

#[test]
fn testmap_reads_as_nav2_reads_it_pgm_and_png() {
    let Some(dir) = ros_maps() else { return };
    // testmap.yaml names the PNG; the PGM is the same picture.
    let (meta, png_map) = read_robot_map(&dir.join("testmap.yaml"), &Limits::default()).unwrap();
    assert_eq!(meta.image, "testmap.png");
    assert_eq!(
        (meta.origin.x, meta.origin.y, meta.origin.yaw),
        (2.0, 3.0, 1.0)
    );
    assert_eq!(png_map.resolution(), 0.1);
    let pgm = std::fs::read(dir.join("testmap.pgm")).unwrap();
    let pgm_img = decode_image(&pgm, &Limits::default()).unwrap();
    assert_eq!(pgm_img.channels, 1);
    let pgm_map = RobotMap::from_image(&meta, &pgm_img, &Limits::default()).unwrap();
    assert_eq!(pgm_map, png_map, "PGM and PNG give the same map");
    let (w, h) = (png_map.width(), png_map.height());
    assert_eq!((w, h), (10, 10));
    for y in 0..h {
        for x in 0..w {
            // Nav2 row j counts from the bottom: our row y (from the top) is j = h - 1 - y.
            let j = (h - 1 - y) as usize;
            assert_eq!(
                png_map.value(x, y),
                Some(NAV2_TESTMAP[j * w as usize + x as usize]),
                "cell ({x}, {y})"
            );
        }
    }
    let c = png_map.counts();
    assert_eq!((c.free, c.occupied, c.unknown), (71, 29, 0));
}

#[test]
fn trinary_thresholds_and_negate() {
    // p = (255 - v) / 255: 0 → 1, 89 → 0.651, 90 → 0.647, 100 → 0.608, 205 → 0.19608 (just
    // above free_thresh 0.196, so unknown), 206 → 0.192, 254 → 0.004.
    let img = pgm_row(&[0, 89, 90, 100, 205, 206, 254, 255]);
    assert_eq!(
        values_of(&meta(MapMode::Trinary, false), &img),
        [100, 100, -1, -1, -1, 0, 0, 0]
    );
    // negate: p = v / 255: 0 → 0 free, 254 → occupied, 166 → 0.651 occupied, 50 → 0.196078
    // unknown, 49 → 0.192 free.
    let img = pgm_row(&[0, 49, 50, 166, 254]);
    assert_eq!(
        values_of(&meta(MapMode::Trinary, true), &img),
        [0, 0, -1, 100, 100]
    );
}

#[test]
fn scale_mode_interpolates_between_the_thresholds() {
    // v = 100: p = 155/255 = 0.6078; (0.6078 - 0.196) / (0.65 - 0.196) * 100 = 90.7 → 91.
    // v = 205: p = 0.19608 → 0.017 → 0. v = 150: p = 0.41176 → 47.5 → 48 (not a tie).
    let img = pgm_row(&[0, 100, 150, 205, 254]);
    assert_eq!(
        values_of(&meta(MapMode::Scale, false), &img),
        [100, 91, 48, 0, 0]
    );
    // negate: v = 155 gives p = 0.6078 again.
    let img = pgm_row(&[155, 255, 0]);
    assert_eq!(values_of(&meta(MapMode::Scale, true), &img), [91, 100, 0]);
}

#[test]
fn raw_mode_takes_the_value_and_ignores_negate() {
    let img = pgm_row(&[0, 37, 100, 101, 255]);
    for negate in [false, true] {
        assert_eq!(
            values_of(&meta(MapMode::Raw, negate), &img),
            [0, 37, 100, -1, -1]
        );
    }
    // Raw values 1..=99 are free, 100 occupied (Nav2's static layer defaults).
    assert_eq!(Occupancy::of(37), Occupancy::Free);
    assert_eq!(Occupancy::of(100), Occupancy::Occupied);
    assert_eq!(Occupancy::of(-1), Occupancy::Unknown);
}

#[test]
fn alpha_is_averaged_in_trinary_and_makes_scale_unknown() {
    // Grey + alpha pixels: opaque black, transparent white, opaque white.
    let img = Image {
        width: 3,
        height: 1,
        channels: 2,
        max: 255,
        samples: vec![0, 255, 254, 0, 254, 255],
    };
    let tri =
        RobotMap::from_image(&meta(MapMode::Trinary, false), &img, &Limits::default()).unwrap();
    // Trinary: mean (0·3 + 255) / 4 = 63.75 → p = 0.75 occupied; (254·3 + 0) / 4 = 190.5 →
    // p = 0.253 unknown; (254·3 + 255) / 4 = 254.25 → free.
    assert_eq!(tri.values(), [100, -1, 0]);
    let scale =
        RobotMap::from_image(&meta(MapMode::Scale, false), &img, &Limits::default()).unwrap();
    assert_eq!(scale.values(), [100, -1, 0]);
    // In scale mode alpha is not averaged: an opaque black pixel is plain occupied, and an
    // opaque mid-grey sits between the thresholds.
    let img = Image {
        samples: vec![0, 255, 100, 255, 100, 254],
        ..img
    };
    let scale =
        RobotMap::from_image(&meta(MapMode::Scale, false), &img, &Limits::default()).unwrap();
    assert_eq!(scale.values(), [100, 91, -1]);
}

#[test]
fn png_colour_types_decode_like_the_pgm() {
    let grey = [0u8, 100, 205, 254];
    let expect = values_of(&meta(MapMode::Trinary, false), &pgm_row(&grey));
    let encode = |colour: png::ColorType, depth: png::BitDepth, data: &[u8]| {
        let mut out = Vec::new();
        let channels = match colour {
            png::ColorType::Rgb => 3,
            _ => 1,
        };
        let bytes = if depth == png::BitDepth::Sixteen {
            2
        } else {
            1
        };
        let width = (data.len() / channels / bytes) as u32;
        {
            let mut enc = png::Encoder::new(&mut out, width, 1);
            enc.set_color(colour);
            enc.set_depth(depth);
            let mut w = enc.write_header().unwrap();
            w.write_image_data(data).unwrap();
        }
        out
    };
    let rgb: Vec<u8> = grey.iter().flat_map(|&g| [g, g, g]).collect();
    let wide: Vec<u8> = grey
        .iter()
        .flat_map(|&g| (u16::from(g) * 257).to_be_bytes())
        .collect();
    for (name, png) in [
        (
            "grey8",
            encode(png::ColorType::Grayscale, png::BitDepth::Eight, &grey),
        ),
        (
            "rgb8",
            encode(png::ColorType::Rgb, png::BitDepth::Eight, &rgb),
        ),
        (
            "grey16",
            encode(png::ColorType::Grayscale, png::BitDepth::Sixteen, &wide),
        ),
    ] {
        assert_eq!(
            values_of(&meta(MapMode::Trinary, false), &png),
            expect,
            "{name}"
        );
    }
    // RGB channels are averaged: (0 + 255 + 255) / 3 = 170 → p = 0.333 unknown.
    let png = encode(png::ColorType::Rgb, png::BitDepth::Eight, &[0, 255, 255]);
    let img = decode_image(&png, &Limits::default()).unwrap();
    assert_eq!(img.width, 1);
    assert_eq!(
        RobotMap::from_image(&meta(MapMode::Trinary, false), &img, &Limits::default())
            .unwrap()
            .values(),
        [-1]
    );
}

#[test]
fn ascii_and_16_bit_pgm() {
    let ascii = b"P2\n# a comment\n4 1\n255\n0 100\n205 254\n";
    let binary = pgm_row(&[0, 100, 205, 254]);
    let m = meta(MapMode::Trinary, false);
    assert_eq!(values_of(&m, ascii), values_of(&m, &binary));
    let mut wide = b"P5 4 1 65535\n".to_vec();
    for g in [0u16, 100, 205, 254] {
        wide.extend_from_slice(&(g * 257).to_be_bytes());
    }
    assert_eq!(values_of(&m, &wide), values_of(&m, &binary));
}

#[test]
fn malformed_input_is_an_error() {
    let ok = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    assert!(parse_yaml(ok).is_ok());
    let kind = |text: &str| parse_yaml(text).unwrap_err().kind;
    for key in [
        "image",
        "resolution",
        "origin",
        "negate",
        "occupied_thresh",
        "free_thresh",
    ] {
        let text: String = ok
            .lines()
            .filter(|l| !l.starts_with(key))
            .map(|l| format!("{l}\n"))
            .collect();
        assert_eq!(kind(&text), RosMapErrorKind::MissingKey(key), "{key}");
    }
    assert!(matches!(
        kind(&ok.replace("0.05", "fast")),
        RosMapErrorKind::BadValue {
            key: "resolution",
            ..
        }
    ));
    assert!(matches!(
        kind(&ok.replace("0.05", "-1")),
        RosMapErrorKind::BadValue {
            key: "resolution",
            ..
        }
    ));
    assert!(matches!(
        kind(&ok.replace("[0, 0, 0]", "[0, 0]")),
        RosMapErrorKind::BadValue { key: "origin", .. }
    ));
    assert!(matches!(
        kind(&ok.replace("[0, 0, 0]", "[0, .nan, 0]")),
        RosMapErrorKind::BadValue { key: "origin", .. }
    ));
    assert!(matches!(
        kind(&ok.replace("0.196", "0.7")),
        RosMapErrorKind::Thresholds { .. }
    ));
    assert!(matches!(
        kind(&ok.replace("0.65", "1.5")),
        RosMapErrorKind::Thresholds { .. }
    ));
    assert!(matches!(
        kind(&format!("{ok}mode: fancy\n")),
        RosMapErrorKind::BadValue { key: "mode", .. }
    ));
    assert!(matches!(kind("[1, 2"), RosMapErrorKind::Yaml(_)));
    assert_eq!(kind("just text"), RosMapErrorKind::NotAMapping);
    assert_eq!(kind(""), RosMapErrorKind::NotAMapping);
    let deep = "[".repeat(100_000);
    assert!(parse_yaml(&deep).is_err());
    // negate as a boolean, numbers as quoted strings (yaml-cpp accepts both).
    let m = parse_yaml(
        &ok.replace("negate: 0", "negate: true")
            .replace("0.05", "\"0.05\""),
    )
    .unwrap();
    assert!(m.negate);
    assert_eq!(m.resolution, 0.05);

    // Images.
    let l = Limits::default();
    for bad in [
        &b""[..],
        b"GIF89a",
        b"P5\n10 10\n255\n\x00\x00",
        b"P5\n0 10\n255\n",
        b"P5\n10 10\n0\n",
        b"P2\n2 1\n255\n0 300\n",
        b"P4\n1 1\n\x00",
        b"\x89PNG\r\n\x1a\nnot really",
    ] {
        assert!(decode_image(bad, &l).is_err(), "{bad:?}");
    }
    // Over the memory limit: refused from the header, before the raster is read.
    let err = decode_image(b"P5\n60000 60000\n255\n", &Limits::new(1 << 20)).unwrap_err();
    assert!(matches!(err.kind, RosMapErrorKind::Grid(_)), "{err}");
}

#[test]
fn missing_image_names_the_image() {
    let Some(dir) = ros_maps() else { return };
    let err = read_robot_map(&dir.join("invalid_image.yaml"), &Limits::default()).unwrap_err();
    assert!(matches!(err.kind, RosMapErrorKind::Io(_)), "{err}");
    assert!(err.to_string().contains("invalid.png"), "{err}");
    assert!(!err.to_string().contains('\n'));
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("adfa-ros-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn write_read_round_trip() {
    let mut map = RobotMap::new(
        7,
        5,
        0.05,
        Origin {
            x: -1.5,
            y: 2.25,
            yaw: 0.5,
        },
        0,
    )
    .unwrap();
    map.set_value(0, 0, 100);
    map.set_value(6, 4, -1);
    map.set_value(3, 2, 100);
    map.set_value(2, 1, -1);
    assert!(!map.set_value(7, 0, 100));
    let dir = temp_dir("roundtrip");
    let yaml = dir.join("out map.yaml");
    let image = write_robot_map(&map, &yaml).unwrap();
    assert_eq!(image, dir.join("out map.pgm"));
    let (meta, back) = read_robot_map(&yaml, &Limits::default()).unwrap();
    assert_eq!(meta.mode, MapMode::Trinary);
    assert_eq!(back, map);
    // Through a GridMap: unknown as chosen.
    let blocked = back
        .to_grid(UnknownPolicy::Obstacle, &Limits::default())
        .unwrap();
    let free = back
        .to_grid(UnknownPolicy::Free, &Limits::default())
        .unwrap();
    assert!(!blocked.is_free_xy(6, 4) && free.is_free_xy(6, 4));
    assert!(!blocked.is_free_xy(3, 2) && !free.is_free_xy(3, 2));
    assert_eq!(blocked.free_count(), 35 - 4);
    assert_eq!(free.free_count(), 35 - 2);
    let again = RobotMap::from_grid(&blocked, 0.05, map.origin()).unwrap();
    assert_eq!(again.counts().occupied, 4);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn public_maps_round_trip() {
    let Some(dir) = ros_maps() else { return };
    let out = temp_dir("public");
    for name in ["depot", "tb3_sandbox", "TenByTen"] {
        let (_, map) = read_robot_map(&dir.join(format!("{name}.yaml")), &Limits::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let yaml = out.join(format!("{name}.yaml"));
        write_robot_map(&map, &yaml).unwrap();
        let (_, back) = read_robot_map(&yaml, &Limits::default()).unwrap();
        // Same classes (the written values are 0/100/-1).
        let classes = |m: &RobotMap| {
            m.values()
                .iter()
                .map(|&v| Occupancy::of(v))
                .collect::<Vec<_>>()
        };
        assert_eq!(classes(&back), classes(&map), "{name}");
        let c = map.counts();
        assert_eq!(
            c.free + c.occupied + c.unknown,
            u64::from(map.width() * map.height())
        );
        if name == "tb3_sandbox" {
            assert!(c.unknown > 0, "tb3_sandbox has an unknown border");
        }
    }
    let (_, depot) = read_robot_map(&dir.join("depot.yaml"), &Limits::default()).unwrap();
    assert_eq!((depot.width(), depot.height()), (604, 307));
    std::fs::remove_dir_all(&out).ok();
}

fn close(a: (f64, f64), b: (f64, f64)) -> bool {
    (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9
}

#[test]
fn world_cell_conversion_at_the_corners() {
    for yaw in [0.0, 1.0, -2.5] {
        let o = Origin {
            x: 2.0,
            y: 3.0,
            yaw,
        };
        let map = RobotMap::new(10, 6, 0.1, o, 0).unwrap();
        let (s, c) = yaw.sin_cos();
        // The map frame point at grid-local (lx, ly) metres (x right, y up from the corner).
        let at = |lx: f64, ly: f64| (2.0 + c * lx - s * ly, 3.0 + s * lx + c * ly);
        // Lower-left cell is (0, 5) (row 0 is the top); upper-right is (9, 0).
        assert!(close(map.cell_centre(0, 5), at(0.05, 0.05)), "yaw {yaw}");
        assert!(close(map.cell_centre(9, 0), at(0.95, 0.55)), "yaw {yaw}");
        assert!(close(map.cell_centre(9, 5), at(0.95, 0.05)), "yaw {yaw}");
        assert!(close(map.cell_centre(0, 0), at(0.05, 0.55)), "yaw {yaw}");
        let eps = 1e-6;
        for (lx, ly, cell) in [
            (eps, eps, Some((0, 5))),
            (1.0 - eps, 0.6 - eps, Some((9, 0))),
            (1.0 - eps, eps, Some((9, 5))),
            (eps, 0.6 - eps, Some((0, 0))),
            (-eps, eps, None),
            (eps, -eps, None),
            (1.0 + eps, 0.3, None),
            (0.5, 0.6 + eps, None),
        ] {
            let (wx, wy) = at(lx, ly);
            assert_eq!(
                map.world_to_cell(wx, wy),
                cell,
                "yaw {yaw} local ({lx}, {ly})"
            );
        }
        for y in 0..6 {
            for x in 0..10 {
                let (wx, wy) = map.cell_centre(x, y);
                assert_eq!(map.world_to_cell(wx, wy), Some((x, y)));
            }
        }
        // Headings: the map's own +x axis is grid heading 0, its +y axis (up) is −π/2 in grid
        // terms (rows grow downwards).
        assert!((map.heading_to_grid(yaw)).abs() < 1e-12);
        let up = map.heading_to_grid(yaw + std::f64::consts::FRAC_PI_2);
        assert!((up + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((map.heading_from_grid(map.heading_to_grid(0.3)) - 0.3).abs() < 1e-12);
    }
    assert_eq!(
        RobotMap::new(2, 2, 1.0, Origin::default(), 0)
            .unwrap()
            .world_to_cell(f64::NAN, 0.5),
        None
    );
}

#[test]
fn yaml_image_path_is_relative_to_the_yaml() {
    let m = parse_yaml("image: sub/m.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n").unwrap();
    assert_eq!(
        adfa_grid_maps::ros::image_path(&m, Path::new("/a/b/map.yaml")),
        Path::new("/a/b/sub/m.pgm")
    );
    assert_eq!(
        adfa_grid_maps::ros::image_path(&m, Path::new("map.yaml")),
        Path::new("sub/m.pgm")
    );
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    fn limits() -> Limits {
        Limits::new(1 << 12)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// Arbitrary bytes, and PNM headers with arbitrary numbers, never panic the decoder.
        #[test]
        fn decoder_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..200),
                                magic in 0usize..6, w in 0u32..80, h in 0u32..80, max in 0u32..70_000) {
            let _ = decode_image(&bytes, &limits());
            let m = ["P1", "P2", "P3", "P4", "P5", "P6"][magic];
            let mut v = format!("{m}\n{w} {h}\n{max}\n").into_bytes();
            v.extend_from_slice(&bytes);
            if let Ok(img) = decode_image(&v, &limits()) {
                prop_assert_eq!(img.samples.len(), (w * h) as usize * usize::from(img.channels));
                let map = RobotMap::from_image(&meta(MapMode::Scale, false), &img, &limits()).unwrap();
                prop_assert!(map.values().iter().all(|&v| (-1..=100).contains(&v)));
            }
        }

        /// Arbitrary text never panics the YAML reader; what it accepts, write_yaml reproduces.
        #[test]
        fn yaml_never_panics(text in "[a-z_:\\[\\], .0-9\\n\"'-]{0,200}") {
            if let Ok(m) = parse_yaml(&text) {
                prop_assert_eq!(parse_yaml(&adfa_grid_maps::ros::write_yaml(&m)).unwrap(), m);
            }
        }

        /// Any map written as YAML + PGM reads back with the same classes.
        #[test]
        fn write_read(values in proptest::collection::vec(prop_oneof![Just(-1i8), 0i8..=100], 1..60),
                      res in 0.01f64..10.0, x in -1e3f64..1e3, yaw in -4.0f64..4.0) {
            let w = values.len().min(7) as u32;
            let h = (values.len() as u32).div_ceil(w);
            let mut map = RobotMap::new(w, h, res, Origin { x, y: -x, yaw }, 0).unwrap();
            for (i, &v) in values.iter().enumerate() {
                map.set_value(i as u32 % w, i as u32 / w, v);
            }
            let img = decode_image(&map.to_pgm(), &limits()).unwrap();
            let back = RobotMap::from_image(
                &MapMeta::trinary("x.pgm", res, map.origin()), &img, &limits()).unwrap();
            let classes = |m: &RobotMap| m.values().iter().map(|&v| Occupancy::of(v)).collect::<Vec<_>>();
            prop_assert_eq!(classes(&back), classes(&map));
            for (cx, cy) in [(0, 0), (w - 1, h - 1), (w - 1, 0), (0, h - 1)] {
                let (wx, wy) = map.cell_centre(cx, cy);
                prop_assert_eq!(map.world_to_cell(wx, wy), Some((cx, cy)));
            }
        }
    }
}
