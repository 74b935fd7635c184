//! Bad-input sweep of the `adfa` binary: every case in [`BAD`] must end with exit code 2,
//! exactly one line on stderr (`adfa: …`) that names the problem, nothing on stdout, and no
//! panic text. The cases in [`ACCEPTED`] are extreme but valid and must succeed (exit 0, the
//! expected text on stdout) — they keep the validation from simply refusing everything.
//!
//! Adding a case is one line: `bad!("name", "expected text", "arg", "arg", …)`. An argument
//! `@name` is the path of fixture file `name` (see [`FILES`]); `@@` is the fixture folder.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A CLI invocation and what its error line must contain.
struct Case {
    name: &'static str,
    expect: &'static str,
    args: &'static [&'static str],
}

macro_rules! bad {
    ($name:expr, $expect:expr, $($arg:expr),+ $(,)?) => {
        Case { name: $name, expect: $expect, args: &[$($arg),+] }
    };
}

macro_rules! ok {
    ($name:expr, $expect:expr, $($arg:expr),+ $(,)?) => {
        Case { name: $name, expect: $expect, args: &[$($arg),+] }
    };
}

const GOOD_MAP: &[u8] = b"type octile\nheight 8\nwidth 8\nmap\n........\n........\n........\n...@....\n........\n........\n........\n........\n";

/// Fixture files, written into a fresh folder before the cases run.
#[rustfmt::skip]
const FILES: &[(&str, &[u8])] = &[
    // ------------------------------------------------------------------ maps
    ("good.map", GOOD_MAP),
    ("room.map", b"type octile\nheight 20\nwidth 20\nmap\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n........@@@@........\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n"),
    ("empty.map", b""),
    ("blank.map", b"\n\n  \n"),
    ("header_only.map", b"type octile\nheight 4\n"),
    ("truncated.map", b"type octile\nheight 4\nwidth 4\nmap\n....\n....\n"),
    ("cut_row.map", b"type octile\nheight 2\nwidth 4\nmap\n....\n.."),
    ("long_row.map", b"type octile\nheight 2\nwidth 4\nmap\n.....\n....\n"),
    ("extra_rows.map", b"type octile\nheight 1\nwidth 2\nmap\n..\n..\n..\n"),
    ("huge.map", b"type octile\nheight 60000\nwidth 60000\nmap\n....\n"),
    ("unrepresentable.map", b"type octile\nheight 70000\nwidth 70000\nmap\n"),
    ("overflow.map", b"type octile\nheight 99999999999999999999\nwidth 4\nmap\n"),
    ("zero.map", b"type octile\nheight 0\nwidth 4\nmap\n"),
    ("negative.map", b"type octile\nheight -3\nwidth 4\nmap\n"),
    ("nan.map", b"type octile\nheight 2\nwidth NaN\nmap\n"),
    ("float.map", b"type octile\nheight 2.5\nwidth 2\nmap\n..\n..\n"),
    ("missing_width.map", b"type octile\nheight 1\nmap\n.\n"),
    ("duplicate_height.map", b"type octile\nheight 1\nheight 1\nwidth 1\nmap\n.\n"),
    ("bad_type.map", b"type tile\nheight 1\nwidth 1\nmap\n.\n"),
    ("unknown_key.map", b"type octile\nheigth 1\nwidth 1\nmap\n.\n"),
    ("unknown_char.map", b"type octile\nheight 1\nwidth 4\nmap\n..x.\n"),
    ("non_utf8.map", b"type octile\nheight 1\nwidth 2\nmap\n.\xff\n"),
    ("binary.map", b"\x00\x01\x02\x7f\xfe"),
    // ------------------------------------------------------------------ v1 scenarios
    ("good.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t7\t0\t7\n"),
    ("empty.scen", b""),
    ("fields.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\n"),
    ("extra_field.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t7\t7\t9.9\t1\n"),
    ("version3.scen", b"version 3\n"),
    ("no_version.scen", b"hello\n"),
    ("non_utf8.scen", b"version 1\n0\tgood\xff.map\t8\t8\t0\t0\t7\t7\t9.9\n"),
    ("nan_cost.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t7\t7\tNaN\n"),
    ("inf_cost.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t7\t7\t1e999\n"),
    ("negative_xy.scen", b"version 1\n0\tgood.map\t8\t8\t-1\t0\t7\t7\t9.9\n"),
    ("huge_xy.scen", b"version 1\n0\tgood.map\t8\t8\t4294967296\t0\t7\t7\t9.9\n"),
    ("outside.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t8\t7\t9.9\n"),
    ("start_blocked.scen", b"version 1\n0\tgood.map\t8\t8\t3\t3\t7\t7\t5.6\n"),
    ("goal_blocked.scen", b"version 1\n0\tgood.map\t8\t8\t0\t0\t3\t3\t4.2\n"),
    ("missing_map.scen", b"version 1\n0\tnowhere.map\t8\t8\t0\t0\t7\t7\t9.9\n"),
    ("size_mismatch.scen", b"version 1\n0\tgood.map\t9\t8\t0\t0\t7\t7\t9.9\n"),
    ("room.scen", b"version 1\n0\troom.map\t20\t20\t1\t1\t18\t18\t25.79898987\n0\troom.map\t20\t20\t1\t18\t18\t1\t25.79898987\n"),
    ("bad_map.scen", b"version 1\n0\ttruncated.map\t4\t4\t0\t0\t1\t1\t1.4\n"),
    // ------------------------------------------------------------------ dynamic (v2) scenarios
    ("dyn.patch", b"type patch\npatches 1\npatch 0\nheight 2\nwidth 2\nmap\n@@\n@@\n"),
    ("dyn_good.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nQ 0 0 0 7 7 9.89949493661\n"),
    ("dyn_huge.scen", b"version 2\nheight 60000\nwidth 60000\ncost 1 octile\npatch dyn.patch\ncommands\n"),
    ("dyn_zero.scen", b"version 2\nheight 0\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\n"),
    ("dyn_no_patch_header.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\ncommands\n"),
    ("dyn_missing_patch.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch nowhere.patch\ncommands\n"),
    ("dyn_unknown_cmd.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nX 0 0 0 0\n"),
    ("dyn_fields.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nQ 0 0 0 7\n"),
    ("dyn_patch_id.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nP 0 9 0 0\n"),
    ("dyn_paste_outside.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nP 0 0 7 7\n"),
    ("dyn_negative.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nP 0 0 -1 0\n"),
    ("dyn_nan.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nQ 0 0 0 7 7 nan\n"),
    ("dyn_outside.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nQ 0 0 0 9 7 9.9\n"),
    ("dyn_start_blocked.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nP 0 0 0 0\nQ 0 1 1 7 7 8.4\n"),
    ("dyn_non_utf8.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch d\xc3\x28.patch\ncommands\n"),
    ("dyn_bad_patch.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch truncated.patch\ncommands\n"),
    ("truncated.patch", b"type patch\npatches 2\npatch 0\nheight 2\nwidth 2\nmap\n@@\n"),
    ("dyn_huge_patch.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch huge.patch\ncommands\n"),
    ("huge.patch", b"type patch\npatches 1\npatch 0\nheight 60000\nwidth 60000\nmap\n"),
    ("dyn_binary_patch.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch binary.patch\ncommands\n"),
    ("binary.patch", b"type patch\npatches 1\npatch 0\nheight 1\nwidth 2\nmap\n\xff\xfe\n"),
    // ------------------------------------------------------------------ JSON graphs
    ("good.json", br#"{"nodes": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0}], "edges": [{"from": 1, "to": 2}]}"#),
    ("empty.json", b""),
    ("truncated.json", br#"{"nodes": [{"id": 1, "x": 0"#),
    ("not_json.json", b"type octile\n"),
    ("non_utf8.json", b"{\"nodes\": [{\"id\": 1}], \"name\": \"\xff\"}"),
    ("nan.json", br#"{"nodes": [{"id": 1}, {"id": 2}], "edges": [{"from": 1, "to": 2, "cost": NaN}]}"#),
    ("negative_cost.json", br#"{"nodes": [{"id": 1}, {"id": 2}], "edges": [{"from": 1, "to": 2, "cost": -1}]}"#),
    ("huge_cost.json", br#"{"nodes": [{"id": 1}, {"id": 2}], "edges": [{"from": 1, "to": 2, "cost": 1e999}]}"#),
    ("overflow_cost.json", br#"{"nodes": [{"id": 1}, {"id": 2}, {"id": 3}], "edges": [{"from": 1, "to": 2, "cost": 1e308}, {"from": 2, "to": 3, "cost": 1e308}]}"#),
    ("huge_xy.json", br#"{"nodes": [{"id": 1, "x": -1e300, "y": 0}, {"id": 2, "x": 1e300, "y": 0}], "edges": [{"from": 1, "to": 2, "cost": 1}]}"#),
    ("negative_id.json", br#"{"nodes": [{"id": -1}]}"#),
    ("duplicate_id.json", br#"{"nodes": [{"id": 1}, {"id": 1}]}"#),
    ("unknown_node.json", br#"{"nodes": [{"id": 1}], "edges": [{"from": 1, "to": 5, "cost": 1}]}"#),
    ("missing_cost.json", br#"{"nodes": [{"id": 1}, {"id": 2}], "edges": [{"from": 1, "to": 2}]}"#),
    ("half_xy.json", br#"{"nodes": [{"id": 1, "x": 0}]}"#),
    ("unknown_field.json", br#"{"nodes": [{"id": 1}], "colour": "red"}"#),
    ("deep.json", b"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["),
];

/// Bad inputs: exit 2, one line naming the problem.
#[rustfmt::skip]
const BAD: &[Case] = &[
    // --- map files
    bad!("map: missing file", "cannot read", "plan", "--map", "@nowhere.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: a directory", "cannot read", "plan", "--map", "@@", "--start", "0,0", "--goal", "1,1"),
    bad!("map: empty file", "missing `type octile`", "plan", "--map", "@empty.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: blank lines only", "missing `type octile`", "plan", "--map", "@blank.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: truncated header", "missing `width`", "plan", "--map", "@header_only.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: truncated rows", "found 2 rows, expected 4", "plan", "--map", "@truncated.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: truncated last row", "row 1 has 2 cells", "plan", "--map", "@cut_row.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: row too long", "row 0 has 5 cells, expected 4", "plan", "--map", "@long_row.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: more rows than the header", "found 3 rows, expected 1", "plan", "--map", "@extra_rows.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: oversized header (memory cap)", "exceeds the limit", "plan", "--map", "@huge.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: unrepresentable size", "exceeds the limit", "plan", "--map", "@unrepresentable.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: height overflows u32", "bad height", "plan", "--map", "@overflow.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: zero height", "zero side", "plan", "--map", "@zero.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: negative height", "bad height", "plan", "--map", "@negative.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: NaN width", "bad width", "plan", "--map", "@nan.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: fractional height", "bad height", "plan", "--map", "@float.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: missing width header", "missing `width`", "plan", "--map", "@missing_width.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: duplicate header", "duplicate `height`", "plan", "--map", "@duplicate_height.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: wrong type", "expected `type octile`", "plan", "--map", "@bad_type.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: misspelt header", "heigth", "plan", "--map", "@unknown_key.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: unknown cell character", "unknown cell character 'x'", "plan", "--map", "@unknown_char.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: non-UTF-8 bytes", "not valid UTF-8", "plan", "--map", "@non_utf8.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: binary garbage", "not valid UTF-8", "plan", "--map", "@binary.map", "--start", "0,0", "--goal", "1,1"),
    bad!("map: over --max-cells", "exceeds the limit of 99 cells", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "1,1", "--max-cells", "99"),
    // --- coordinates
    bad!("plan: start outside", "outside the 8x8 map", "plan", "--map", "@good.map", "--start", "8,0", "--goal", "1,1"),
    bad!("plan: goal outside", "outside the 8x8 map", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "1,99"),
    bad!("plan: negative start", "must not be negative", "plan", "--map", "@good.map", "--start", "-1,0", "--goal", "1,1"),
    bad!("plan: negative goal", "must not be negative", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "1,-5"),
    bad!("plan: huge coordinate", "not a whole number", "plan", "--map", "@good.map", "--start", "99999999999999999999,0", "--goal", "1,1"),
    bad!("plan: NaN coordinate", "not a whole number", "plan", "--map", "@good.map", "--start", "NaN,0", "--goal", "1,1"),
    bad!("plan: fractional coordinate", "not a whole number", "plan", "--map", "@good.map", "--start", "0.5,0", "--goal", "1,1"),
    bad!("plan: one coordinate", "not of the form X,Y", "plan", "--map", "@good.map", "--start", "3", "--goal", "1,1"),
    bad!("plan: three coordinates", "not a whole number", "plan", "--map", "@good.map", "--start", "1,2,3", "--goal", "1,1"),
    bad!("plan: start on an obstacle", "start cell (3, 3) is blocked", "plan", "--map", "@good.map", "--start", "3,3", "--goal", "1,1"),
    bad!("plan: goal on an obstacle", "goal cell (3, 3) is blocked", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "3,3"),
    bad!("plan: missing --start", "--start", "plan", "--map", "@good.map", "--goal", "1,1"),
    // --- numeric flags of plan
    bad!("plan: eps NaN", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--algo", "wastar", "--eps", "NaN"),
    bad!("plan: eps negative", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--algo", "wastar", "--eps", "-2"),
    bad!("plan: eps below 1", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--eps", "0.5"),
    bad!("plan: eps zero", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--eps", "0"),
    bad!("plan: eps inf", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--eps", "inf"),
    bad!("plan: eps huge", "epsilon", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--eps", "1e308"),
    bad!("plan: eps not a number", "not a number", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--eps", "fast"),
    bad!("plan: connectivity 6", "connectivity must be 4 or 8", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--connectivity", "6"),
    bad!("plan: connectivity negative", "connectivity must be 4 or 8", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--connectivity", "-8"),
    bad!("plan: connectivity NaN", "connectivity must be 4 or 8", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--connectivity", "NaN"),
    bad!("plan: resolution zero", "expected a finite number > 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0"),
    bad!("plan: resolution negative", "expected a finite number > 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "-0.1"),
    bad!("plan: resolution NaN", "expected a finite number > 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "NaN"),
    bad!("plan: resolution inf", "expected a finite number > 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "inf"),
    bad!("plan: resolution tiny (body too many cells)", "cells across", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "1e-300"),
    bad!("plan: f0 negative", "expected a number from 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f0", "-1"),
    bad!("plan: f0 NaN", "expected a number from 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f0", "NaN"),
    bad!("plan: f0 huge", "expected a number from 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f0", "1e308"),
    bad!("plan: f1 inf", "expected a number from 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f1", "inf"),
    bad!("plan: f1 negative", "expected a number from 0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f1", "-0.5"),
    bad!("plan: rings too many", "rings", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--rings", "65"),
    bad!("plan: rings negative", "rings", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--rings", "-1"),
    bad!("plan: rings huge", "rings", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--rings", "1e10"),
    bad!("plan: max-cells zero", "max-cells", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--max-cells", "0"),
    bad!("plan: max-cells negative", "max-cells", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--max-cells", "-5"),
    bad!("plan: max-cells NaN", "max-cells", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--max-cells", "NaN"),
    bad!("plan: max-cells huge", "max-cells", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--max-cells", "1e30"),
    // --- footprints
    bad!("footprint: zero length", "length", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0x0.2", "--resolution", "0.1"),
    bad!("footprint: zero width", "width", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0", "--resolution", "0.1"),
    bad!("footprint: negative", "length", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "-1x0.2", "--resolution", "0.1"),
    bad!("footprint: NaN", "length", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "NaNx0.2", "--resolution", "0.1"),
    bad!("footprint: inf", "length", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "infx0.2", "--resolution", "0.1"),
    bad!("footprint: absurd (larger than the map)", "does not fit", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "100x50", "--resolution", "1"),
    bad!("footprint: absurd (too many cells)", "cells across", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "1e308x1", "--resolution", "0.1"),
    bad!("footprint: malformed", "footprint", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "wide", "--resolution", "0.1"),
    bad!("footprint: one number", "footprint", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3", "--resolution", "0.1"),
    bad!("footprint: without resolution", "--resolution", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2"),
    bad!("footprint: start in collision", "start (0,0)", "plan", "--map", "@room.map", "--start", "0,0", "--goal", "18,18", "--footprint", "0.6x0.4", "--resolution", "0.1"),
    bad!("footprint: start near an obstacle (dilated)", "inscribed radius", "plan", "--map", "@room.map", "--start", "9,9", "--goal", "18,18", "--footprint", "0.6x0.4", "--resolution", "0.1", "--body", "dilated"),
    bad!("footprint: lattice start in collision", "every heading", "plan", "--map", "@room.map", "--start", "9,9", "--goal", "18,18", "--footprint", "0.6x0.4", "--resolution", "0.1", "--lattice"),
    bad!("footprint: lattice over --max-cells", "poses", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--max-cells", "1000"),
    bad!("footprint: 4-connected", "8-connected", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--connectivity", "4"),
    bad!("plan: svg into a missing folder", "cannot write", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--svg", "@nowhere/x.svg"),
    // --- JSON graphs
    bad!("graph: missing file", "cannot read", "plan", "--graph", "@nowhere.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: empty file", "EOF", "plan", "--graph", "@empty.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: truncated", "EOF", "plan", "--graph", "@truncated.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: not JSON", "malformed graph JSON", "plan", "--graph", "@not_json.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: non-UTF-8 bytes", "UTF-8", "plan", "--graph", "@non_utf8.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: NaN cost", "malformed graph JSON", "plan", "--graph", "@nan.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: negative cost", "invalid cost -1", "plan", "--graph", "@negative_cost.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: cost beyond f64", "graph", "plan", "--graph", "@huge_cost.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: costs overflow when summed", "too large", "plan", "--graph", "@overflow_cost.json", "--start-node", "1", "--goal-node", "3"),
    bad!("graph: huge coordinates", "magnitude", "plan", "--graph", "@huge_xy.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: negative id", "malformed graph JSON", "plan", "--graph", "@negative_id.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: duplicate id", "duplicate node id 1", "plan", "--graph", "@duplicate_id.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: edge to unknown node", "unknown node id 5", "plan", "--graph", "@unknown_node.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: edge without cost or positions", "no cost", "plan", "--graph", "@missing_cost.json", "--start-node", "1", "--goal-node", "2"),
    bad!("graph: x without y", "invalid coordinates", "plan", "--graph", "@half_xy.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: unknown field", "unknown field `colour`", "plan", "--graph", "@unknown_field.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: deeply nested", "malformed graph JSON", "plan", "--graph", "@deep.json", "--start-node", "1", "--goal-node", "1"),
    bad!("graph: start node absent", "start node 7", "plan", "--graph", "@good.json", "--start-node", "7", "--goal-node", "2"),
    bad!("graph: negative node id", "--start-node", "plan", "--graph", "@good.json", "--start-node", "-1", "--goal-node", "2"),
    bad!("graph: huge node id", "--goal-node", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "99999999999999999999"),
    bad!("graph: NaN node id", "--goal-node", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "NaN"),
    bad!("graph: over --max-cells", "graph too large", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--max-cells", "8"),
    bad!("graph: without goal node", "--goal-node", "plan", "--graph", "@good.json", "--start-node", "1"),
    // --- v1 scenario files
    bad!("scen: missing file", "cannot read", "scen", "@nowhere.scen"),
    bad!("scen: empty file", "missing `version 1`", "scen", "@empty.scen"),
    bad!("scen: truncated line", "found 6 fields, expected 9", "scen", "@fields.scen"),
    bad!("scen: extra field", "found 10 fields, expected 9", "scen", "@extra_field.scen"),
    bad!("scen: version 3", "unsupported version", "scen", "@version3.scen"),
    bad!("scen: no version line", "missing `version 1`", "scen", "@no_version.scen"),
    bad!("scen: non-UTF-8 bytes", "not valid UTF-8", "scen", "@non_utf8.scen"),
    bad!("scen: NaN length", "bad optimal length", "scen", "@nan_cost.scen"),
    bad!("scen: infinite length", "bad optimal length", "scen", "@inf_cost.scen"),
    bad!("scen: negative coordinate", "bad start x", "scen", "@negative_xy.scen"),
    bad!("scen: coordinate beyond u32", "bad start x", "scen", "@huge_xy.scen"),
    bad!("scen: goal outside the map", "outside the 8x8 map", "scen", "@outside.scen"),
    bad!("scen: start on an obstacle", "start cell (3, 3) is blocked", "scen", "@start_blocked.scen"),
    bad!("scen: goal on an obstacle", "goal cell (3, 3) is blocked", "scen", "@goal_blocked.scen"),
    bad!("scen: map not found", "not found", "scen", "@missing_map.scen"),
    bad!("scen: map size mismatch", "9x8 map", "scen", "@size_mismatch.scen"),
    bad!("scen: malformed map", "found 2 rows, expected 4", "scen", "@bad_map.scen"),
    bad!("scen: --map missing", "not found", "scen", "@good.scen", "--map", "@nowhere.map"),
    bad!("scen: map over --max-cells", "exceeds the limit", "scen", "@good.scen", "--max-cells", "50"),
    bad!("scen: no files", "required", "scen"),
    // --- dynamic scenario files
    bad!("dynamic: map over the memory cap", "exceeds the limit", "scen", "@dyn_huge.scen"),
    bad!("dynamic: map over --max-cells", "exceeds the limit of 99 cells", "scen", "@dyn_good.scen", "--max-cells", "99"),
    bad!("dynamic: zero height", "zero side", "scen", "@dyn_zero.scen"),
    bad!("dynamic: missing patch header", "missing `patch`", "scen", "@dyn_no_patch_header.scen"),
    bad!("dynamic: patch file missing", "cannot read", "scen", "@dyn_missing_patch.scen"),
    bad!("dynamic: unknown command", "unknown command", "scen", "@dyn_unknown_cmd.scen"),
    bad!("dynamic: truncated query", "found 5 fields, expected 7", "scen", "@dyn_fields.scen"),
    bad!("dynamic: unknown patch id", "patch 9 does not exist", "scen", "@dyn_patch_id.scen"),
    bad!("dynamic: paste outside the map", "does not fit", "scen", "@dyn_paste_outside.scen"),
    bad!("dynamic: negative paste position", "bad x", "scen", "@dyn_negative.scen"),
    bad!("dynamic: NaN cost", "bad cost", "scen", "@dyn_nan.scen"),
    bad!("dynamic: query outside the map", "outside the 8x8 map", "scen", "@dyn_outside.scen"),
    bad!("dynamic: start on a pasted obstacle", "start cell (1, 1) is blocked", "scen", "@dyn_start_blocked.scen"),
    bad!("dynamic: non-UTF-8 bytes", "not valid UTF-8", "scen", "@dyn_non_utf8.scen"),
    bad!("dynamic: truncated patch file", "found 1 rows, expected 2", "scen", "@dyn_bad_patch.scen"),
    bad!("dynamic: patch over the memory cap", "exceeds the limit", "scen", "@dyn_huge_patch.scen"),
    bad!("dynamic: non-UTF-8 patch", "not valid UTF-8", "scen", "@dyn_binary_patch.scen"),
    // --- numeric flags of scen
    bad!("scen: every zero", "--every", "scen", "@good.scen", "--every", "0"),
    bad!("scen: every negative", "--every", "scen", "@good.scen", "--every", "-3"),
    bad!("scen: every NaN", "--every", "scen", "@good.scen", "--every", "NaN"),
    bad!("scen: every huge", "--every", "scen", "@good.scen", "--every", "1e30"),
    bad!("scen: eps NaN", "epsilon", "scen", "@good.scen", "--algo", "wastar", "--eps", "NaN"),
    bad!("scen: eps negative", "epsilon", "scen", "@good.scen", "--algo", "wastar", "--eps", "-1"),
    bad!("scen: eps huge", "epsilon", "scen", "@good.scen", "--algo", "wastar", "--eps", "1e300"),
    bad!("scen: jobs zero", "threads", "scen", "@good.scen", "--jobs", "0"),
    bad!("scen: jobs negative", "threads", "scen", "@good.scen", "--jobs", "-2"),
    bad!("scen: jobs NaN", "threads", "scen", "@good.scen", "--jobs", "NaN"),
    bad!("scen: jobs absurd", "threads", "scen", "@good.scen", "--jobs", "100000"),
    bad!("scen: unknown algorithm", "--algo", "scen", "@good.scen", "--algo", "magic"),
    // --- anytime options of plan (ara, adfa)
    bad!("anytime: deadline negative", "--time-limit", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "-5ms"),
    bad!("anytime: deadline NaN", "--time-limit", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "NaNs"),
    bad!("anytime: deadline huge", "one year", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "1e300s"),
    bad!("anytime: deadline without unit", "not a duration", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "20"),
    bad!("anytime: schedule with NaN", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--eps-schedule", "2,NaN,1"),
    bad!("anytime: schedule negative", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--eps-schedule", "-2,1"),
    bad!("anytime: schedule huge", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--eps-schedule", "1e308,1"),
    bad!("anytime: schedule empty", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--eps-schedule", ""),
    // --- replay
    bad!("replay: missing file", "cannot read", "replay", "@nowhere.scen"),
    bad!("replay: empty scen", "missing `version 1`", "replay", "@empty.scen"),
    bad!("replay: dynamic scen", "version-1", "replay", "@dyn_good.scen"),
    bad!("replay: map over --max-cells", "exceeds the limit", "replay", "@room.scen", "--max-cells", "100"),
    bad!("replay: deadline negative", "--time-limit", "replay", "@room.scen", "--algo", "ara", "--time-limit", "-1ms"),
    bad!("replay: queries 0", "--queries", "replay", "@room.scen", "--queries", "0"),
    bad!("replay: queries huge", "--queries", "replay", "@room.scen", "--queries", "1e12"),
    bad!("replay: step 0", "--step", "replay", "@room.scen", "--step", "0"),
    bad!("replay: step negative", "--step", "replay", "@room.scen", "--step", "-2"),
    bad!("replay: sensor NaN", "--sensor", "replay", "@room.scen", "--sensor", "NaN"),
    bad!("replay: seed negative", "--seed", "replay", "@room.scen", "--seed", "-1"),
    bad!("replay: blobs huge", "--blobs", "replay", "@room.scen", "--blobs", "99999"),
    bad!("replay: blob radius huge", "--blob-radius", "replay", "@room.scen", "--blob-radius", "65"),
    bad!("replay: vanish NaN", "--vanish", "replay", "@room.scen", "--vanish", "NaN"),
    bad!("replay: vanish negative", "--vanish", "replay", "@room.scen", "--vanish", "-0.5"),
    bad!("replay: vanish above 1", "--vanish", "replay", "@room.scen", "--vanish", "2"),
    bad!("replay: radius NaN", "--radius", "replay", "@room.scen", "--radius", "NaN"),
    bad!("replay: radius negative", "--radius", "replay", "@room.scen", "--radius", "-1"),
    bad!("replay: radius huge", "--radius", "replay", "@room.scen", "--radius", "1e308"),
    bad!("replay: max ticks 0", "max_ticks", "replay", "@room.scen", "--max-ticks", "0"),
    bad!("replay: unknown algorithm", "unknown algorithm", "replay", "@room.scen", "--algo", "nope"),
    bad!("replay: footprint without lattice", "--lattice", "replay", "@room.scen", "--footprint", "0.3x0.2", "--resolution", "0.1"),
    bad!("replay: footprint larger than the map", "footprint", "replay", "@room.scen", "--footprint", "30x30", "--resolution", "1", "--lattice"),
    bad!("replay: footprint with jobs", "--jobs", "replay", "@room.scen", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--jobs", "2"),
    bad!("replay: schedule huge", "--eps-schedule", "replay", "@room.scen", "--algo", "ara", "--eps-schedule", "1e308,1"),
    // --- command line
    bad!("cli: unknown command", "unrecognized subcommand", "fly"),
    bad!("cli: unknown flag", "--warp", "plan", "--warp"),
];

/// Extreme but valid inputs: exit 0 and this text on stdout.
#[rustfmt::skip]
const ACCEPTED: &[Case] = &[
    // A zero deadline is valid input (anytime issue): no solution in time, or the first one.
    ok!("anytime: deadline 0", "deadline", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "0"),
    ok!("anytime: deadline 0ms with at least one", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "adfa", "--time-limit", "0ms", "--at-least-one"),
    ok!("replay: deadline 0 (a first solution is always kept)", "replay:", "replay", "@room.scen", "--algo", "ara", "--time-limit", "0"),
    ok!("plan: good map", "found: cost", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7"),
    ok!("plan: eps at its maximum", "found: cost", "plan", "--map", "@good.map", "--start", "0,0", "--goal", "7,7", "--algo", "wastar", "--eps", "1e9"),
    ok!("plan: start = goal", "found: cost 0", "plan", "--map", "@good.map", "--start", "2,2", "--goal", "2,2"),
    ok!("plan: f0 and f1 at their maximum", "found: cost", "plan", "--map", "@room.map", "--start", "4,4", "--goal", "15,15", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f0", "1e12", "--f1", "1e12", "--lattice"),
    ok!("plan: zero levels", "found: cost", "plan", "--map", "@room.map", "--start", "2,2", "--goal", "17,17", "--footprint", "0.3x0.2", "--resolution", "0.1", "--f0", "0", "--f1", "0", "--rings", "0"),
    ok!("footprint: tiny", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "1e-300x1e-300", "--resolution", "1", "--lattice"),
    ok!("footprint: huge resolution", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "1e300"),
    ok!("graph: good", "found: cost 1", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2"),
    ok!("anytime: shortest deadline, first solution", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "1us", "--at-least-one"),
    ok!("replay: on the lattice", "replay on the lattice", "replay", "@room.scen", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--algo", "astar,da,dstar-lite"),
    ok!("replay: one query", "replay: 1 queries", "replay", "@room.scen", "--queries", "1", "--algo", "astar,ara", "--time-limit", "1us"),
    ok!("scen: good v1", "0 mismatches", "scen", "@good.scen", "--jobs", "1024"),
    ok!("scen: good dynamic", "0 mismatches", "scen", "@dyn_good.scen", "--every", "18446744073709551615"),
];

/// A fixture folder `name` (one per test: they run in parallel), written afresh.
fn fixtures(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in FILES {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    dir
}

fn expand(arg: &str, dir: &Path) -> String {
    if arg == "@@" {
        dir.display().to_string()
    } else if let Some(name) = arg.strip_prefix('@') {
        dir.join(name).display().to_string()
    } else {
        arg.to_string()
    }
}

/// Runs a case; returns (exit code, stdout, stderr).
fn run(case: &Case, dir: &Path) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(case.args.iter().map(|a| expand(a, dir)))
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("run adfa");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn has_panic_text(s: &str) -> bool {
    ["panicked", "RUST_BACKTRACE", "stack backtrace", "thread '"]
        .iter()
        .any(|p| s.contains(p))
}

#[test]
fn every_bad_input_exits_2_with_one_line_naming_the_problem() {
    let dir = fixtures("cli_bad_input");
    let mut failures = Vec::new();
    for case in BAD {
        let (code, stdout, stderr) = run(case, &dir);
        let line = stderr.trim_end_matches('\n');
        let mut problems = Vec::new();
        if code != Some(2) {
            problems.push(format!("exit code {code:?}"));
        }
        if line.is_empty() || line.contains('\n') || !stderr.ends_with('\n') {
            problems.push("stderr is not exactly one line".to_string());
        }
        if !line.starts_with("adfa: ") {
            problems.push("stderr does not start with `adfa: `".to_string());
        }
        if !line.contains(case.expect) {
            problems.push(format!("stderr does not mention {:?}", case.expect));
        }
        if has_panic_text(&stderr) {
            problems.push("panic text".to_string());
        }
        if !stdout.is_empty() {
            problems.push(format!("stdout not empty: {stdout:?}"));
        }
        let verdict = if problems.is_empty() { "ok  " } else { "FAIL" };
        println!("{verdict} {:<45} {line}", case.name);
        if !problems.is_empty() {
            failures.push(format!(
                "{}: {} (stderr: {stderr:?})",
                case.name,
                problems.join(", ")
            ));
        }
    }
    println!("{} bad-input cases, {} failed", BAD.len(), failures.len());
    assert!(failures.is_empty(), "failures:\n{}", failures.join("\n"));
}

#[test]
fn extreme_but_valid_inputs_succeed() {
    let dir = fixtures("cli_bad_input_ok");
    let mut failures = Vec::new();
    for case in ACCEPTED {
        let (code, stdout, stderr) = run(case, &dir);
        let ok = code == Some(0) && stderr.is_empty() && stdout.contains(case.expect);
        println!("{} {}", if ok { "ok  " } else { "FAIL" }, case.name);
        if !ok {
            failures.push(format!(
                "{}: exit {code:?}, stdout {stdout:?}, stderr {stderr:?}",
                case.name
            ));
        }
    }
    assert!(failures.is_empty(), "failures:\n{}", failures.join("\n"));
}

#[test]
fn case_names_are_unique() {
    let mut names: Vec<&str> = BAD.iter().chain(ACCEPTED).map(|c| c.name).collect();
    names.sort_unstable();
    let before = names.len();
    names.dedup();
    assert_eq!(before, names.len(), "duplicate case names");
}
