//! Moving AI parsers: hand-written examples of every format and, when available, the full
//! benchmark data set (directory from `ADFA_BENCH_DATA`, default `<workspace>/../shared/...`).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use adfa_grid_maps::movingai::{
    DynamicCommand, ParseError, ParseErrorKind, ScenKind, detect_scen_kind, parse_dynamic_scen,
    parse_map, parse_patches, parse_scen, read_dynamic_scen, read_map, read_patches, read_scen,
    write_map,
};
use adfa_grid_maps::{GridError, GridMap};

fn err_at(result: Result<impl std::fmt::Debug, ParseError>, line: usize) -> ParseErrorKind {
    let err = result.expect_err("expected a parse error");
    assert_eq!(err.line, line, "wrong line for {err}");
    err.kind
}

/// A fresh file in the temp directory holding `bytes`.
fn temp_file(name: &str, bytes: &[u8]) -> PathBuf {
    let path = std::env::temp_dir().join(format!("adfa-movingai-{}-{name}", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    path
}

// ---------------------------------------------------------------- .map

const MAP: &str = "type octile\nheight 3\nwidth 4\nmap\n.@..\nGTSW\n..O.\n";

#[test]
fn map_basic_and_crlf_agree() {
    let lf = parse_map(MAP).unwrap();
    let crlf = parse_map(&MAP.replace('\n', "\r\n")).unwrap();
    assert_eq!(lf, crlf);
    assert_eq!((lf.width(), lf.height()), (4, 3));
    assert_eq!(lf.free_count(), 8);
    assert!(!lf.is_free_xy(1, 0) && lf.is_free_xy(0, 1) && !lf.is_free_xy(3, 1));
}

#[test]
fn map_width_before_height_trailing_whitespace_and_blank_tail() {
    let text = "type octile\nwidth 4\nheight 3\nmap\n.@.. \n GTSW"; // leading space: bad
    assert_eq!(
        err_at(parse_map(text), 6),
        ParseErrorKind::UnknownCell { ch: ' ', column: 0 }
    );
    let text =
        "type octile\r\nwidth 4\r\nheight 3\r\nmap\r\n.@..\t \r\nGTSW  \r\n..O.\r\n\r\n\n  \n";
    assert_eq!(parse_map(text).unwrap(), parse_map(MAP).unwrap());
}

#[test]
fn map_header_errors() {
    assert_eq!(
        err_at(parse_map("height 3\nwidth 4\nmap\n"), 3),
        ParseErrorKind::MissingHeader {
            expected: "type octile"
        }
    );
    assert_eq!(
        err_at(parse_map("type octile\nwidth 4\nmap\n"), 3),
        ParseErrorKind::MissingHeader { expected: "height" }
    );
    assert_eq!(
        err_at(parse_map("type octile\nheight 4\n"), 3),
        ParseErrorKind::MissingHeader { expected: "width" }
    );
    assert_eq!(
        err_at(parse_map("type octile\nheight 1\nwidth 1\n"), 4),
        ParseErrorKind::MissingHeader { expected: "map" }
    );
    assert_eq!(
        err_at(parse_map(""), 1),
        ParseErrorKind::MissingHeader {
            expected: "type octile"
        }
    );
    assert!(matches!(
        err_at(parse_map("type tile\nheight 1\nwidth 1\nmap\n.\n"), 1),
        ParseErrorKind::BadHeader {
            expected: "`type octile`",
            ..
        }
    ));
    assert!(matches!(
        err_at(parse_map("type octile\nheigth 1\nwidth 1\nmap\n.\n"), 2),
        ParseErrorKind::BadHeader { found, .. } if found == "heigth 1"
    ));
    assert!(matches!(
        err_at(parse_map("type octile\nheight 1 2\nwidth 1\nmap\n.\n"), 2),
        ParseErrorKind::BadHeader {
            expected: "`height <rows>`",
            ..
        }
    ));
    assert_eq!(
        err_at(
            parse_map("type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n"),
            3
        ),
        ParseErrorKind::DuplicateHeader { name: "height" }
    );
    assert_eq!(
        err_at(parse_map("type octile\nheight -3\nwidth 4\nmap\n"), 2),
        ParseErrorKind::BadNumber {
            field: "height",
            text: "-3".into()
        }
    );
    assert_eq!(
        err_at(parse_map("type octile\nheight 3\nwidth 4x\nmap\n"), 3),
        ParseErrorKind::BadNumber {
            field: "width",
            text: "4x".into()
        }
    );
    assert!(matches!(
        err_at(
            parse_map("type octile\nheight 99999999999\nwidth 5\nmap\n"),
            2
        ),
        ParseErrorKind::BadNumber {
            field: "height",
            ..
        }
    ));
    assert!(matches!(
        err_at(
            parse_map("type octile\nheight 100000\nwidth 100000\nmap\n"),
            3
        ),
        ParseErrorKind::Grid(GridError::TooLarge { .. })
    ));
    assert!(matches!(
        err_at(parse_map("type octile\nwidth 0\nheight 3\nmap\n"), 3),
        ParseErrorKind::Grid(GridError::EmptyGrid {
            width: 0,
            height: 3
        })
    ));
}

#[test]
fn map_row_errors() {
    let header = "type octile\nheight 3\nwidth 4\nmap\n";
    let row_length = |found| ParseErrorKind::WrongRowLength {
        row: 1,
        found,
        expected: 4,
    };
    let row_count = |found| ParseErrorKind::WrongRowCount { found, expected: 3 };
    let cases = [
        ("....\n...\n....\n", 6, row_length(3)),
        ("....\n.....\n....\n", 6, row_length(5)),
        (
            "....\n....\n.x..\n",
            7,
            ParseErrorKind::UnknownCell { ch: 'x', column: 1 },
        ),
        (
            "....\n..😀.\n....\n",
            6,
            ParseErrorKind::UnknownCell {
                ch: '😀',
                column: 2,
            },
        ),
        ("....\n....\n", 7, row_count(2)),
        ("....\n....\n....\n....\n\n@@@@\n", 8, row_count(5)),
        ("....\n....\n....\nthe end\n", 8, row_count(4)),
    ];
    for (rows, line, want) in cases {
        let got = err_at(parse_map(&format!("{header}{rows}")), line);
        assert_eq!(got, want, "{rows:?}");
    }
}

#[test]
fn map_error_display() {
    let err = parse_map("type octile\nheight 3\nwidth 12\nmap\n............\n..........\n")
        .unwrap_err()
        .with_file(Path::new("maps/x.map"));
    assert_eq!(
        err.to_string(),
        "maps/x.map:6: row 1 has 10 cells, expected 12"
    );
    let err = parse_map("type octile\nheight 1\nwidth 1\nmap\n%\n").unwrap_err();
    assert_eq!(
        err.to_string(),
        "line 5: unknown cell character '%' in column 0"
    );
}

#[test]
fn map_round_trip() {
    let mut grid = GridMap::new(17, 9).unwrap();
    for i in 0..40u32 {
        grid.set_free((i * 7) % 17, (i * 5) % 9, false).unwrap();
    }
    let text = write_map(&grid);
    assert_eq!(parse_map(&text).unwrap(), grid);
    // And text in the canonical alphabet survives the other way round.
    let canonical = "type octile\nheight 2\nwidth 3\nmap\n.@.\n@..\n";
    assert_eq!(write_map(&parse_map(canonical).unwrap()), canonical);
}

#[test]
fn read_map_errors_carry_the_path() {
    let path = temp_file("bad.map", b"type octile\nheight 1\nwidth 2\nmap\n.\xff\n");
    let err = read_map(&path).unwrap_err();
    assert_eq!((err.line, &err.kind), (5, &ParseErrorKind::NotUtf8));
    assert_eq!(err.file.as_deref(), Some(path.as_path()));
    std::fs::write(&path, b"type octile\nheight 1\nwidth 2\nmap\n.\n").unwrap();
    let err = read_map(&path).unwrap_err();
    assert_eq!(
        err.kind,
        ParseErrorKind::WrongRowLength {
            row: 0,
            found: 1,
            expected: 2
        }
    );
    assert_eq!(
        err.to_string(),
        format!("{}:5: row 0 has 1 cells, expected 2", path.display())
    );
    std::fs::remove_file(&path).unwrap();

    let err = read_map(&path).unwrap_err();
    assert!(matches!(
        err.kind,
        ParseErrorKind::Io {
            kind: std::io::ErrorKind::NotFound,
            ..
        }
    ));
    assert_eq!(err.line, 0);
    assert!(
        err.to_string()
            .starts_with(&format!("{}: cannot read file", path.display()))
    );
}

// ---------------------------------------------------------------- .scen v1

#[test]
fn scen_tabs_spaces_crlf_and_versions() {
    let text = "version 1.0\r\n\r\n0\tmaps/dao/arena.map\t49\t49\t1\t11\t1\t12\t1\r\n\
                12  arena.map 49 49  3 4 \t 5 6 3892.6\r\n";
    let scen = parse_scen(text).unwrap();
    assert_eq!(scen.queries.len(), 2);
    let q = &scen.queries[0];
    assert_eq!(
        (q.bucket, q.map_width, q.map_height, q.line),
        (0, 49, 49, 3)
    );
    assert_eq!(q.map_name, "maps/dao/arena.map");
    assert_eq!(q.map_base_name(), "arena.map");
    let q = &scen.queries[1];
    assert_eq!((q.bucket, q.start, q.goal, q.line), (12, (3, 4), (5, 6), 4));
    assert_eq!((q.optimal, q.tolerance), (3892.6, 0.1));
    assert_eq!(q.map_base_name(), "arena.map");
    assert_eq!(parse_scen("version 1\n").unwrap().queries.len(), 0);
}

#[test]
fn scen_errors() {
    assert_eq!(
        err_at(parse_scen("version 2\nheight 3\n"), 1),
        ParseErrorKind::BadVersion {
            text: "2".into(),
            expected: "1"
        }
    );
    assert!(matches!(
        err_at(parse_scen("version\n"), 1),
        ParseErrorKind::BadVersion { .. }
    ));
    assert_eq!(
        err_at(parse_scen("versoin 1\n0 a 1 1 0 0 0 0 0\n"), 1),
        ParseErrorKind::MissingHeader {
            expected: "version 1"
        }
    );
    assert_eq!(
        err_at(parse_scen("version 1\n0 a.map 4 4 0 0 1 1\n"), 2),
        ParseErrorKind::WrongFieldCount {
            found: 8,
            expected: 9
        }
    );
    assert_eq!(
        err_at(parse_scen("version 1\n0 a.map 4 4 0 0 1 1 1 1\n"), 2),
        ParseErrorKind::WrongFieldCount {
            found: 10,
            expected: 9
        }
    );
    assert_eq!(
        err_at(parse_scen("version 1\n\n0 a.map 4 4 -1 0 1 1 1\n"), 3),
        ParseErrorKind::BadNumber {
            field: "start x",
            text: "-1".into()
        }
    );
    assert_eq!(
        err_at(parse_scen("version 1\n0 a.map 4 4 0 0 1 1 nan\n"), 2),
        ParseErrorKind::BadNumber {
            field: "optimal length",
            text: "nan".into()
        }
    );
    assert_eq!(
        err_at(
            parse_scen("version 1\n0 a.map 4 4 0 0 1 99999999999 1\n"),
            2
        ),
        ParseErrorKind::BadNumber {
            field: "goal y",
            text: "99999999999".into()
        }
    );
    // Outside the map is the caller's business, not the parser's.
    let q = &parse_scen("version 1\n0 a.map 4 4 10 10 1 1 1\n")
        .unwrap()
        .queries[0];
    assert_eq!(q.start, (10, 10));
}

#[test]
fn scen_tolerances_and_no_path() {
    let text = "version 1\n0 m 9 9 0 0 1 1 3.82842712\n0 m 9 9 0 0 1 1 12\n\
                0 m 9 9 0 0 1 1 1.5e3\n0 m 9 9 0 0 1 1 0\n0 m 9 9 2 2 2 2 0.00000000\n\
                0 m 9 9 0 0 1 1 -1\n";
    let scen = parse_scen(text).unwrap();
    let tol: Vec<f64> = scen.queries.iter().map(|q| q.tolerance).collect();
    assert_eq!(tol, [1e-8, 1.0, 100.0, 1.0, 1e-8, 1.0]);
    assert_eq!(scen.queries[2].optimal, 1500.0);
    let no_path: Vec<bool> = scen.queries.iter().map(|q| q.expects_no_path()).collect();
    assert_eq!(no_path, [false, false, false, true, false, true]);
}

#[test]
fn read_scen_not_utf8() {
    let path = temp_file(
        "bad.scen",
        b"version 1\n0 m 1 1 0 0 0 0 0\n0 \xc3( 1 1 0 0 0 0 0\n",
    );
    let err = read_scen(&path).unwrap_err();
    assert_eq!((err.line, &err.kind), (3, &ParseErrorKind::NotUtf8));
    assert_eq!(err.file.as_deref(), Some(path.as_path()));
    std::fs::remove_file(&path).unwrap();
}

// ---------------------------------------------------------------- dynamic

const DYN: &str = "version 2\nheight 4\nwidth 5\ncost 1   octile\npatch sub dir/p.patch\ncommands\n\
                   Q 0 0 0 4 3 5.24264068712\nP 1 2 1 1\n\nQ\t1\t0\t0\t4\t3\t-1\n";

#[test]
fn dynamic_scenario() {
    let scen = parse_dynamic_scen(DYN).unwrap();
    assert_eq!((scen.height, scen.width), (4, 5));
    assert_eq!(scen.cost_model, "1 octile");
    assert_eq!(scen.patch_file, "sub dir/p.patch");
    assert_eq!(
        scen.patch_path(Path::new("/d/x.scen")),
        Path::new("/d/sub dir/p.patch")
    );
    assert_eq!((scen.query_count(), scen.paste_count()), (2, 1));
    assert_eq!(
        scen.commands[0],
        DynamicCommand::Query {
            bucket: 0,
            start: (0, 0),
            goal: (4, 3),
            optimal: 5.24264068712,
            tolerance: 1e-11,
            line: 7
        }
    );
    assert_eq!(
        scen.commands[1],
        DynamicCommand::Paste {
            bucket: 1,
            patch: 2,
            x: 1,
            y: 1,
            line: 8
        }
    );
    assert_eq!(scen.commands[2].line(), 10);
    assert!(matches!(
        scen.commands[2],
        DynamicCommand::Query { optimal: -1.0, .. }
    ));
    let grid = scen.initial_grid().unwrap();
    assert_eq!(grid.free_count(), 20);
    assert_eq!(
        parse_dynamic_scen(&DYN.replace('\n', "\r\n")).unwrap(),
        scen
    );
    assert_eq!(detect_scen_kind(DYN), ScenKind::Dynamic);
    assert_eq!(detect_scen_kind("version 1\n"), ScenKind::V1);
}

#[test]
fn dynamic_errors() {
    let without = |line: &str| DYN.replace(line, "");
    assert_eq!(
        err_at(parse_dynamic_scen(&without("cost 1   octile\n")), 5),
        ParseErrorKind::MissingHeader { expected: "cost" }
    );
    assert_eq!(
        err_at(parse_dynamic_scen("version 2\nheight 4\nwidth 5\n"), 4),
        ParseErrorKind::MissingHeader { expected: "cost" }
    );
    assert_eq!(
        err_at(parse_dynamic_scen("version 1\n"), 1),
        ParseErrorKind::BadVersion {
            text: "1".into(),
            expected: "2"
        }
    );
    assert_eq!(
        err_at(parse_dynamic_scen("height 4\n"), 1),
        ParseErrorKind::MissingHeader {
            expected: "version 2"
        }
    );
    assert_eq!(
        err_at(
            parse_dynamic_scen(&DYN.replace("width 5", "width 5\nheight 2")),
            4
        ),
        ParseErrorKind::DuplicateHeader { name: "height" }
    );
    assert!(matches!(
        err_at(parse_dynamic_scen(&DYN.replace("width 5", "width")), 3),
        ParseErrorKind::BadHeader { .. }
    ));
    assert!(matches!(
        err_at(parse_dynamic_scen(&DYN.replace("width 5", "width 0")), 3),
        ParseErrorKind::Grid(GridError::EmptyGrid { .. })
    ));
    assert!(matches!(
        err_at(
            parse_dynamic_scen(&DYN.replace("P 1 2 1 1", "X 1 2 1 1")),
            8
        ),
        ParseErrorKind::UnknownCommand { .. }
    ));
    assert_eq!(
        err_at(parse_dynamic_scen(&DYN.replace("P 1 2 1 1", "P 1 2 1")), 8),
        ParseErrorKind::WrongFieldCount {
            found: 4,
            expected: 5
        }
    );
    assert_eq!(
        err_at(
            parse_dynamic_scen(&DYN.replace("P 1 2 1 1", "P 1 2 -1 1")),
            8
        ),
        ParseErrorKind::BadNumber {
            field: "x",
            text: "-1".into()
        }
    );
    assert_eq!(
        err_at(parse_dynamic_scen(&DYN.replace("\t-1", "\t-1 0")), 10),
        ParseErrorKind::WrongFieldCount {
            found: 8,
            expected: 7
        }
    );
}

const PATCHES: &str = "type patch\npatches 2\npatch 0\nheight 2\nwidth 3\nmap\n@@.\n.T@\n\
                       patch 1\nheight 1\nwidth 1\nmap\n@\n";

#[test]
fn patches_and_pasting() {
    let set = parse_patches(PATCHES).unwrap();
    assert_eq!(set, parse_patches(&PATCHES.replace('\n', "\r\n")).unwrap());
    assert_eq!(set.patches.len(), 2);
    assert_eq!(
        set.patches[0].free,
        [false, false, true, true, false, false]
    );
    let changes = set.patches[0].changes_at(1, 2);
    assert_eq!(changes.len(), 6);
    assert_eq!(changes.changes.iter().filter(|c| c.free).count(), 2);

    let scen = parse_dynamic_scen(DYN).unwrap();
    let mut grid = scen.initial_grid().unwrap();
    let err = set.check_scenario(&scen).unwrap_err();
    assert_eq!(
        (err.line, err.kind),
        (8, ParseErrorKind::UnknownPatch { id: 2, count: 2 })
    );
    let changed = set.paste(0, 2, 2, &mut grid).unwrap();
    assert_eq!(changed.len(), 4);
    assert_eq!(grid.free_count(), 16);
    let err = set.paste(0, 3, 2, &mut grid).unwrap_err().at_line(8);
    assert_eq!(err.line, 8);
    assert!(matches!(
        err.kind,
        ParseErrorKind::PatchOutOfBounds {
            id: 0,
            x: 3,
            y: 2,
            ..
        }
    ));
    assert_eq!(grid.free_count(), 16);
}

#[test]
fn truncated_and_garbled_patch_files() {
    // Cut after every line: each prefix must fail cleanly (never panic), with a sensible error.
    let lines: Vec<&str> = PATCHES.lines().collect();
    for cut in 0..lines.len() {
        let text = lines[..cut].join("\n");
        assert!(
            parse_patches(&text).is_err(),
            "prefix of {cut} lines parsed"
        );
    }
    assert_eq!(
        err_at(parse_patches(&lines[..8].join("\n")), 9),
        ParseErrorKind::WrongPatchCount {
            found: 1,
            expected: 2
        }
    );
    assert_eq!(
        err_at(parse_patches(&lines[..7].join("\n")), 8),
        ParseErrorKind::WrongRowCount {
            found: 1,
            expected: 2
        }
    );
    assert_eq!(
        err_at(parse_patches(&lines[..4].join("\n")), 5),
        ParseErrorKind::MissingHeader { expected: "width" }
    );
    assert_eq!(
        err_at(parse_patches(&PATCHES.replace("patch 1", "patch 3")), 9),
        ParseErrorKind::BadPatchId {
            found: 3,
            expected: 1
        }
    );
    assert_eq!(
        err_at(parse_patches(&PATCHES.replace("patches 2", "patches 1")), 9),
        ParseErrorKind::UnexpectedLine {
            text: "patch 1".into()
        }
    );
    assert_eq!(
        err_at(parse_patches(&PATCHES.replace(".T@", ".T")), 8),
        ParseErrorKind::WrongRowLength {
            row: 1,
            found: 2,
            expected: 3
        }
    );
    assert_eq!(
        err_at(parse_patches(&PATCHES.replace("type patch\n", "")), 2),
        ParseErrorKind::MissingHeader {
            expected: "type patch"
        }
    );
    assert!(matches!(
        err_at(parse_patches("type octile\npatches 1\n"), 1),
        ParseErrorKind::BadHeader { .. }
    ));
    assert_eq!(
        err_at(
            parse_patches("type patch\npatches 1000000000\npatch 0\nheight 1\nwidth 1\nmap\n.\n"),
            8
        ),
        ParseErrorKind::WrongPatchCount {
            found: 1,
            expected: 1_000_000_000
        }
    );
    assert_eq!(
        parse_patches("type patch\npatches 0\n")
            .unwrap()
            .patches
            .len(),
        0
    );
}

#[test]
fn read_dynamic_files_not_utf8() {
    let path = temp_file("bad.patch", b"type patch\npatches 1\npatch 0\xfe\n");
    let err = read_patches(&path).unwrap_err();
    assert_eq!((err.line, &err.kind), (3, &ParseErrorKind::NotUtf8));
    std::fs::write(&path, b"\xffversion 2\n").unwrap();
    let err = read_dynamic_scen(&path).unwrap_err();
    assert_eq!((err.line, &err.kind), (1, &ParseErrorKind::NotUtf8));
    assert_eq!(err.file.as_deref(), Some(path.as_path()));
    std::fs::remove_file(&path).unwrap();
}

/// Garbage of many shapes: nothing may panic.
#[test]
fn no_panics_on_garbage() {
    let pieces = [
        "type octile",
        "type patch",
        "version 1",
        "version 2",
        "height 2",
        "width 2",
        "height 4294967295",
        "width 4294967295",
        "patches 3",
        "patch 0",
        "map",
        "commands",
        "cost 1 octile",
        "patch p",
        "..",
        "@",
        "é",
        "\u{feff}",
        "P 0 0 0 0",
        "Q 0 0 0 0 0 1e400",
        "0 m 1 1 0 0 0 0 1",
        "",
        " ",
        "\t",
        "\r",
        "😀😀",
    ];
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    for _ in 0..3000 {
        let mut text = String::new();
        for _ in 0..(seed % 12) {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            text.push_str(pieces[(seed % pieces.len() as u64) as usize]);
            text.push(if seed & 64 == 0 { '\n' } else { ' ' });
        }
        let _ = parse_map(&text);
        let _ = parse_scen(&text);
        let _ = parse_dynamic_scen(&text);
        let _ = parse_patches(&text);
        let _ = detect_scen_kind(&text);
        seed = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
    }
}

// ---------------------------------------------------------------- benchmark data

fn bench_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_BENCH_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../shared/benchmarks/movingai"
            ))
        });
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skipping: benchmark data not found at {}", dir.display());
        None
    }
}

fn files_with_suffix(dir: &Path, suffix: &str) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && p.to_string_lossy().ends_with(suffix))
        .collect();
    files.sort();
    files
}

#[test]
fn benchmark_maps_and_scenarios() {
    let Some(dir) = bench_dir() else { return };
    let mut maps: HashMap<String, (u32, u32)> = HashMap::new();
    for path in files_with_suffix(&dir, ".map") {
        let started = std::time::Instant::now();
        let grid = read_map(&path).unwrap_or_else(|e| panic!("{e}"));
        let elapsed = started.elapsed();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        println!("{name}: {}x{} in {elapsed:?}", grid.width(), grid.height());
        assert_eq!(
            parse_map(&write_map(&grid)).unwrap(),
            grid,
            "{name} round trip"
        );
        maps.insert(name, (grid.width(), grid.height()));
    }
    assert!(maps.len() >= 20, "only {} maps found", maps.len());
    assert_eq!(maps["ost100d.map"], (1024, 1025));
    assert_eq!(maps["arena2.map"], (281, 209));

    let mut scen_files = files_with_suffix(&dir, ".scen");
    scen_files.extend(files_with_suffix(&dir.join("alt_scen"), ".scen"));
    assert!(
        scen_files
            .iter()
            .any(|p| p.ends_with("room-64-64-8-even-1.scen"))
    );
    let mut checked = 0;
    for path in &scen_files {
        let text = std::fs::read_to_string(path).unwrap();
        assert_eq!(detect_scen_kind(&text), ScenKind::V1, "{}", path.display());
        let scen = read_scen(path).unwrap_or_else(|e| panic!("{e}"));
        assert!(!scen.queries.is_empty(), "{}", path.display());
        for q in &scen.queries {
            assert!(
                q.tolerance > 0.0 && q.tolerance <= 1.0,
                "{}:{}",
                path.display(),
                q.line
            );
            if let Some(&(w, h)) = maps.get(q.map_base_name()) {
                assert_eq!(
                    (q.map_width, q.map_height),
                    (w, h),
                    "{}:{}",
                    path.display(),
                    q.line
                );
                checked += 1;
            }
        }
    }
    println!(
        "{} scen files, {checked} queries checked against their map",
        scen_files.len()
    );
    assert!(checked > 0);

    // rmtst01 has two zero-length rows with start != goal: unreachable pairs.
    let rmtst = read_scen(&dir.join("rmtst01.map.scen")).unwrap();
    assert_eq!(
        rmtst.queries.iter().filter(|q| q.expects_no_path()).count(),
        2
    );
}

#[test]
fn benchmark_dynamic() {
    let Some(dir) = bench_dir() else { return };
    let scen_path = dir.join("dynamic/dao_arena2.scen");
    let text = std::fs::read_to_string(&scen_path).unwrap();
    assert_eq!(detect_scen_kind(&text), ScenKind::Dynamic);
    let scen = read_dynamic_scen(&scen_path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((scen.width, scen.height), (281, 209));
    assert_eq!(scen.cost_model, "1 octile");
    assert_eq!((scen.query_count(), scen.paste_count()), (2000, 439));
    let patches = read_patches(&scen.patch_path(&scen_path)).unwrap_or_else(|e| panic!("{e}"));
    assert!(!patches.patches.is_empty());
    patches
        .check_scenario(&scen)
        .unwrap_or_else(|e| panic!("{e}"));

    // Replay: every paste applies, and query endpoints are inside the map.
    let mut grid = scen.initial_grid().unwrap();
    for command in &scen.commands {
        match *command {
            DynamicCommand::Paste {
                patch, x, y, line, ..
            } => {
                patches
                    .paste(patch, x, y, &mut grid)
                    .map_err(|e| e.at_line(line))
                    .unwrap();
            }
            DynamicCommand::Query { start, goal, .. } => {
                for (x, y) in [start, goal] {
                    assert!(grid.cell(x, y).is_some());
                }
            }
        }
    }
}
