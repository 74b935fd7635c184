//! The scen loader's map lookup (`adfa_cli::scenarios::resolve_map`): where the map named by a v1
//! scen's map column is. Input: the column text. A fixture folder holds `scen/room.map`,
//! `scen/sub/deep.map` and `up.map` (one folder up, for `alt_scen/` layouts). Checks: no
//! panic, one-line errors, and a found map is an existing file.
#![no_main]

use adfa_cli::scenarios::resolve_map;
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;
use std::sync::OnceLock;

fn fixture() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let root = std::env::temp_dir().join(format!("adfa-fuzz-scen-map-{}", std::process::id()));
        let dir = root.join("scen");
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        for p in [
            dir.join("room.map"),
            dir.join("sub/deep.map"),
            root.join("up.map"),
        ] {
            std::fs::write(p, b"type octile\nheight 1\nwidth 1\nmap\n.\n").unwrap();
        }
        dir
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(column) = std::str::from_utf8(data) else {
        return;
    };
    // Scen fields are tab-separated: a column never holds a tab or a line break.
    if column.contains(['\t', '\n', '\r']) {
        return;
    }
    match resolve_map(fixture(), column) {
        Ok(p) => assert!(p.is_file(), "{column:?} -> {}", p.display()),
        Err(e) => assert!(!e.to_string().contains('\n'), "{e}"),
    }
});
