//! Size limits of the readers: a map, patch or dynamic scenario whose size exceeds the cap is
//! refused at its header, before anything is allocated, and the limit is named in the error.

use adfa_grid_maps::movingai::{
    ParseErrorKind, parse_dynamic_scen, parse_dynamic_scen_with, parse_map, parse_map_with,
    parse_patches_with, read_map_with, read_patches_with,
};
use adfa_grid_maps::{GridError, Limits};

fn too_large(kind: &ParseErrorKind) -> Option<u64> {
    match kind {
        ParseErrorKind::Grid(GridError::TooLarge { max_cells, .. }) => Some(*max_cells),
        _ => None,
    }
}

#[test]
fn map_header_over_the_cap_is_refused_at_the_header_line() {
    let text = "type octile\nheight 10\nwidth 10\nmap\n";
    // 12 × 12 padded cells.
    let e = parse_map_with(text, &Limits::new(143)).unwrap_err();
    assert_eq!((e.line, too_large(&e.kind)), (3, Some(143)));
    // At the cap, the header passes and the missing rows are the problem.
    let e = parse_map_with(text, &Limits::new(144)).unwrap_err();
    assert!(
        matches!(e.kind, ParseErrorKind::WrongRowCount { .. }),
        "{e}"
    );
    // The default cap refuses a representable but absurd map.
    let e = parse_map("type octile\nheight 65000\nwidth 65000\nmap\n").unwrap_err();
    assert_eq!(too_large(&e.kind), Some(Limits::default().max_cells));
}

/// The tiny header that used to make `initial_grid` allocate ~4 GB.
const HUGE_DYNAMIC: &str =
    "version 2\nheight 65000\nwidth 65000\ncost 1 octile\npatch p.patch\ncommands\n";

#[test]
fn dynamic_scenario_map_is_capped_at_parse_and_at_allocation() {
    let e = parse_dynamic_scen(HUGE_DYNAMIC).unwrap_err();
    assert_eq!(e.line, 3);
    assert!(too_large(&e.kind).is_some(), "{e}");
    // Parsed without a cap, the allocation itself is still guarded.
    let scen = parse_dynamic_scen_with(HUGE_DYNAMIC, &Limits::unlimited()).unwrap();
    assert!(matches!(
        scen.initial_grid(),
        Err(GridError::TooLarge { .. })
    ));
    assert!(matches!(
        scen.initial_grid_with(&Limits::new(1 << 20)),
        Err(GridError::TooLarge {
            max_cells: 1_048_576,
            ..
        })
    ));
    let small = parse_dynamic_scen_with(
        "version 2\nheight 3\nwidth 4\ncost 1 octile\npatch p\ncommands\n",
        &Limits::new(30),
    )
    .unwrap();
    assert_eq!(
        small
            .initial_grid_with(&Limits::new(30))
            .unwrap()
            .free_count(),
        12
    );
    assert!(small.initial_grid_with(&Limits::new(29)).is_err());
}

#[test]
fn patch_over_the_cap_is_refused_at_its_header() {
    let text = "type patch\npatches 2\npatch 0\nheight 1\nwidth 1\nmap\n.\npatch 1\nheight 5\nwidth 5\nmap\n";
    let e = parse_patches_with(text, &Limits::new(48)).unwrap_err();
    assert_eq!((e.line, too_large(&e.kind)), (10, Some(48)));
}

#[test]
fn files_longer_than_the_cap_allows_are_not_read_whole() {
    let dir = std::env::temp_dir().join(format!("adfa-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let map = dir.join("long.map");
    // A valid 4 × 1 map followed by 2 MiB of blank lines.
    let mut text = String::from("type octile\nheight 1\nwidth 4\nmap\n....\n");
    text.push_str(&"\n".repeat(2 << 20));
    std::fs::write(&map, &text).unwrap();
    let limits = Limits::new(100); // 2 × 100 + 1 MiB bytes at most
    // A map file is capped by its header first: a 4 × 1 map takes far less than 2 MiB.
    for limits in [limits, Limits::new(1 << 20)] {
        let e = read_map_with(&map, &limits).unwrap_err();
        assert!(
            matches!(e.kind, ParseErrorKind::LongerThanHeader { max_bytes, width: 4, height: 1 } if max_bytes < 1 << 20),
            "{e}"
        );
        assert!(e.to_string().contains("long.map"));
    }
    // Some blank lines at the end are fine.
    std::fs::write(&map, &text[..60_000]).unwrap();
    assert!(read_map_with(&map, &limits).is_ok());
    let patch = dir.join("long.patch");
    std::fs::write(&patch, text.replace("type octile", "type patch\npatches 0")).unwrap();
    let e = read_patches_with(&patch, &limits).unwrap_err();
    assert!(matches!(e.kind, ParseErrorKind::FileTooLarge { .. }), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
