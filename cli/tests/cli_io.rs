//! The `adfa` binary under hostile output and input (issue 15, items 5, 7 and 8):
//!
//! - writing output never panics: a closed stdout pipe ends the command quietly (exit code of
//!   the command itself, nothing on stderr); a full disk (`/dev/full`) or an unwritable file is
//!   one line on stderr and exit 2; a closed stderr is never a panic;
//! - only regular files are read: a FIFO or a device is refused before it is opened (a FIFO
//!   used to block forever, `/dev/zero` was read for hundreds of megabytes), and a map is read
//!   no further than its header allows;
//! - messages never carry raw control characters (or bidi overrides) from file names, file
//!   contents or arguments: they are quoted escaped (`\u{1b}`).

use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

const GOOD_MAP: &str = "type octile\nheight 8\nwidth 8\nmap\n........\n........\n........\n...@....\n........\n........\n........\n........\n";
const GOOD_SCEN: &str =
    "version 1\n0\tgood.map\t8\t8\t0\t0\t7\t0\t7\n0\tgood.map\t8\t8\t0\t7\t7\t7\t7\n";
const GOOD_GRAPH: &str = r#"{"nodes": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0}], "edges": [{"from": 1, "to": 2}]}"#;

/// Width of the one-row corridor map whose `--json` plan prints a path of that many cells
/// (about 11 bytes each): far more than a pipe buffer (64 KiB), so a closed pipe is always hit.
const CORRIDOR: u32 = 20_000;

/// The `adfa` binary with backtraces on, so a panic would be loud.
fn adfa() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_adfa"));
    c.env("RUST_BACKTRACE", "1").stdin(Stdio::null());
    c
}

/// A fresh folder for one test (tests run in parallel) with the good fixtures in it.
fn fixtures(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_io")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("good.map"), GOOD_MAP).unwrap();
    std::fs::write(dir.join("good.scen"), GOOD_SCEN).unwrap();
    std::fs::write(dir.join("good.json"), GOOD_GRAPH).unwrap();
    let mut corridor = format!("type octile\nheight 1\nwidth {CORRIDOR}\nmap\n");
    corridor.push_str(&".".repeat(CORRIDOR as usize));
    corridor.push('\n');
    std::fs::write(dir.join("corridor.map"), corridor).unwrap();
    dir
}

/// `dir/name` as a string argument.
fn arg(dir: &Path, name: &str) -> String {
    dir.join(name).to_str().unwrap().to_string()
}

/// Arguments of a `--json` plan along the corridor (a long output).
fn corridor_plan(dir: &Path) -> Vec<String> {
    let goal = format!("{},0", CORRIDOR - 1);
    [
        "plan",
        "--map",
        &arg(dir, "corridor.map"),
        "--start",
        "0,0",
        "--goal",
        &goal,
        "--json",
    ]
    .map(String::from)
    .to_vec()
}

fn has_panic_text(s: &str) -> bool {
    ["panicked", "RUST_BACKTRACE", "stack backtrace", "thread '"]
        .iter()
        .any(|p| s.contains(p))
}

/// Waits for `child`, at most 30 s: a hang detector (a regression must fail, not hang the
/// suite), not a timing assertion. Kills the child and fails past that.
fn wait_bounded(child: &mut Child, what: &str) -> ExitStatus {
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait for adfa") {
            return status;
        }
        if start.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what}: adfa still running after 30 s (blocked?); killed");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Runs `args` with stdout going to `stdout`; returns (exit code, stdout, stderr), with the
/// 30 s hang detector.
fn run_with(args: &[String], stdout: Stdio, what: &str) -> (Option<i32>, Vec<u8>, String) {
    let mut child = adfa()
        .args(args)
        .stdout(stdout)
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn adfa");
    // Read both pipes on threads so a full pipe never blocks the child.
    let mut out = child.stdout.take();
    let mut err = child.stderr.take().unwrap();
    let out_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        if let Some(o) = out.as_mut() {
            let _ = o.read_to_end(&mut v);
        }
        v
    });
    let err_reader = std::thread::spawn(move || {
        let mut v = Vec::new();
        let _ = err.read_to_end(&mut v);
        v
    });
    let status = wait_bounded(&mut child, what);
    let out = out_reader.join().unwrap();
    let err = String::from_utf8_lossy(&err_reader.join().unwrap()).into_owned();
    (status.code(), out, err)
}

fn run(args: &[String], what: &str) -> (Option<i32>, Vec<u8>, String) {
    run_with(args, Stdio::piped(), what)
}

fn strings(args: &[&str]) -> Vec<String> {
    args.iter().map(|s| s.to_string()).collect()
}

/// Exit 2 and exactly one stderr line `adfa: …` containing every one of `expect`.
fn assert_one_line_exit_2(what: &str, code: Option<i32>, stderr: &str, expect: &[&str]) {
    let line = stderr.strip_suffix('\n').unwrap_or(stderr);
    assert!(!has_panic_text(stderr), "{what}: panic: {stderr}");
    assert_eq!(code, Some(2), "{what}: exit code; stderr: {stderr}");
    assert!(
        stderr.ends_with('\n') && !line.contains('\n') && line.starts_with("adfa: "),
        "{what}: stderr is not one `adfa: ` line: {stderr:?}"
    );
    for e in expect {
        assert!(
            line.contains(e),
            "{what}: stderr does not mention {e:?}: {line}"
        );
    }
}

// ------------------------------------------------------------------------------ item 5: output

#[test]
fn closed_stdout_pipe_ends_quietly() {
    let dir = fixtures("closed_pipe");
    // Like `adfa plan ... --json | true`: the reader is gone before anything is written.
    let mut child = adfa()
        .args(corridor_plan(&dir))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let status = wait_bounded(&mut child, "| true");
    assert!(!has_panic_text(&stderr), "| true: {stderr}");
    assert_eq!(stderr, "", "| true: nothing on stderr");
    assert_eq!(status.code(), Some(0), "| true: exit code");

    // Like `| head -c 10`: ten bytes read, then the reader is gone.
    let mut child = adfa()
        .args(corridor_plan(&dir))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 10];
    out.read_exact(&mut first).unwrap();
    assert_eq!(&first, b"{\"found\":t");
    drop(out);
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let status = wait_bounded(&mut child, "| head -c 10");
    assert_eq!(stderr, "", "| head -c 10: nothing on stderr");
    assert_eq!(status.code(), Some(0), "| head -c 10: exit code");
}

#[test]
fn closed_stdout_and_stderr_pipes_never_panic() {
    let dir = fixtures("closed_both");
    let mut child = adfa()
        .args(corridor_plan(&dir))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    drop(child.stderr.take());
    let status = wait_bounded(&mut child, "both closed");
    assert_eq!(status.code(), Some(0), "both pipes closed: exit code");
}

#[test]
fn closed_stderr_pipe_never_panics() {
    let dir = fixtures("closed_stderr");
    let cases: [(&str, Vec<String>, i32); 3] = [
        // A bad input whose one line cannot be written: still exit 2, not a panic (101).
        (
            "bad input",
            strings(&[
                "plan",
                "--map",
                &arg(&dir, "missing.map"),
                "--start",
                "0,0",
                "--goal",
                "1,1",
            ]),
            2,
        ),
        ("help on missing subcommand", strings(&[]), 2),
        // Output to a full disk and nowhere to say so: exit 2.
        (
            "/dev/full",
            strings(&[
                "plan",
                "--map",
                &arg(&dir, "good.map"),
                "--start",
                "0,0",
                "--goal",
                "7,7",
            ]),
            2,
        ),
    ];
    for (what, args, want) in cases {
        let stdout = if what == "/dev/full" {
            Stdio::from(std::fs::File::create("/dev/full").unwrap())
        } else {
            Stdio::null()
        };
        let mut child = adfa()
            .args(args)
            .stdout(stdout)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        drop(child.stderr.take());
        let status = wait_bounded(&mut child, what);
        assert_eq!(status.code(), Some(want), "{what} with stderr closed");
    }
}

#[test]
fn full_disk_on_stdout_is_one_line_and_exit_2() {
    let dir = fixtures("dev_full");
    let map = arg(&dir, "good.map");
    let scen = arg(&dir, "good.scen");
    let out = arg(&dir, "demo");
    let cases: Vec<(&str, Vec<String>)> = vec![
        (
            "plan text",
            strings(&["plan", "--map", &map, "--start", "0,0", "--goal", "7,7"]),
        ),
        (
            "plan json",
            strings(&[
                "plan", "--map", &map, "--start", "0,0", "--goal", "7,7", "--json",
            ]),
        ),
        (
            "plan graph",
            strings(&[
                "plan",
                "--graph",
                &arg(&dir, "good.json"),
                "--start-node",
                "1",
                "--goal-node",
                "2",
            ]),
        ),
        ("help", strings(&["--help"])),
        ("plan help", strings(&["plan", "--help"])),
        ("version", strings(&["--version"])),
        ("scen text", strings(&["scen", &scen])),
        ("scen json", strings(&["scen", &scen, "--json"])),
        (
            "replay",
            strings(&["replay", &scen, "--queries", "1", "--algo", "astar,da"]),
        ),
        (
            "demo json",
            strings(&["demo", "--runs", "1", "--json", "--out", &out]),
        ),
    ];
    for (what, args) in cases {
        let full = std::fs::File::create("/dev/full").unwrap();
        let (code, _, stderr) = run_with(&args, Stdio::from(full), what);
        assert_one_line_exit_2(
            what,
            code,
            &stderr,
            &["cannot write output", "No space left on device"],
        );
    }
}

#[test]
fn full_disk_on_an_output_file_is_one_line_and_exit_2() {
    let dir = fixtures("svg_full");
    let map = arg(&dir, "good.map");
    let (code, stdout, stderr) = run(
        &strings(&[
            "plan",
            "--map",
            &map,
            "--start",
            "0,0",
            "--goal",
            "7,7",
            "--svg",
            "/dev/full",
        ]),
        "--svg /dev/full",
    );
    assert_one_line_exit_2(
        "--svg /dev/full",
        code,
        &stderr,
        &["/dev/full", "No space left"],
    );
    assert!(stdout.is_empty(), "no result printed after a failed write");

    // A write that fails at the end (the target is a folder) leaves neither the file nor a
    // temporary file behind.
    std::fs::create_dir(dir.join("taken.svg")).unwrap();
    let (code, _, stderr) = run(
        &strings(&[
            "plan",
            "--map",
            &map,
            "--start",
            "0,0",
            "--goal",
            "7,7",
            "--svg",
            &arg(&dir, "taken.svg"),
        ]),
        "--svg folder",
    );
    assert_one_line_exit_2("--svg folder", code, &stderr, &["taken.svg"]);
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "corridor.map",
            "good.json",
            "good.map",
            "good.scen",
            "taken.svg"
        ]
    );

    // A good write replaces the file whole.
    let svg = dir.join("plan.svg");
    std::fs::write(&svg, "old").unwrap();
    let (code, _, stderr) = run(
        &strings(&[
            "plan",
            "--map",
            &map,
            "--start",
            "0,0",
            "--goal",
            "7,7",
            "--svg",
            svg.to_str().unwrap(),
        ]),
        "--svg file",
    );
    assert_eq!(code, Some(0), "{stderr}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
        "{text}"
    );
}

// ------------------------------------------------------------------------------ item 7: files

/// Every command and flag that reads a user path, with `path` in that place.
fn readers(dir: &Path, path: &str) -> Vec<(String, Vec<String>)> {
    let good_map = arg(dir, "good.map");
    let good_scen = arg(dir, "good.scen");
    std::fs::write(
        dir.join("dyn.scen"),
        format!("version 2\nheight 8\nwidth 8\ncost 1 octile\npatch {path}\ncommands\n"),
    )
    .unwrap();
    let dyn_scen = arg(dir, "dyn.scen");
    vec![
        (
            "plan --map".into(),
            strings(&["plan", "--map", path, "--start", "0,0", "--goal", "1,1"]),
        ),
        (
            "plan --graph".into(),
            strings(&[
                "plan",
                "--graph",
                path,
                "--start-node",
                "1",
                "--goal-node",
                "2",
            ]),
        ),
        ("scen FILE".into(), strings(&["scen", path])),
        (
            "scen --map".into(),
            strings(&["scen", &good_scen, "--map", path]),
        ),
        ("scen v2 patch".into(), strings(&["scen", &dyn_scen])),
        ("replay FILE".into(), strings(&["replay", path])),
        (
            "replay --map".into(),
            strings(&["replay", &good_scen, "--map", path]),
        ),
        (
            "plan --map (good)".into(),
            strings(&[
                "plan", "--map", &good_map, "--start", "0,0", "--goal", "1,1",
            ]),
        ),
    ]
}

#[test]
fn a_fifo_is_refused_at_once_by_every_reader() {
    let dir = fixtures("fifo");
    let fifo = dir.join("pipe.map");
    let made = Command::new("mkfifo").arg(&fifo).status();
    match made {
        Ok(s) if s.success() => {}
        other => {
            println!("skipping: mkfifo unavailable ({other:?})");
            return;
        }
    }
    let path = fifo.to_str().unwrap().to_string();
    for (what, args) in readers(&dir, &path) {
        let (code, _, stderr) = run(&args, &what);
        if what.ends_with("(good)") {
            assert_eq!(code, Some(0), "{what}: {stderr}");
            continue;
        }
        assert_one_line_exit_2(
            &what,
            code,
            &stderr,
            &["pipe.map", "not a regular file", "FIFO"],
        );
    }
}

#[test]
fn dev_zero_is_refused_unread_by_every_reader() {
    let dir = fixtures("dev_zero");
    for (what, args) in readers(&dir, "/dev/zero") {
        let (code, _, stderr) = run(&args, &what);
        if what.ends_with("(good)") {
            assert_eq!(code, Some(0), "{what}: {stderr}");
            continue;
        }
        assert_one_line_exit_2(
            &what,
            code,
            &stderr,
            &["/dev/zero", "not a regular file", "character device"],
        );
    }
    // A folder is not a regular file either.
    let (code, _, stderr) = run(
        &strings(&[
            "plan",
            "--map",
            dir.to_str().unwrap(),
            "--start",
            "0,0",
            "--goal",
            "1,1",
        ]),
        "folder",
    );
    assert_one_line_exit_2(
        "folder",
        code,
        &stderr,
        &["not a regular file", "directory"],
    );
}

#[test]
fn a_map_is_read_no_further_than_its_header_allows() {
    let dir = fixtures("header_cap");
    // A 2 x 2 map followed by 4 MiB of junk: reading stops shortly after what a 2 x 2 map
    // can hold, and the error says so with the (small) number of bytes allowed.
    let mut text = b"type octile\nheight 2\nwidth 2\nmap\n..\n..\n".to_vec();
    text.extend(std::iter::repeat_n(b'.', 4 << 20));
    std::fs::write(dir.join("long.map"), &text).unwrap();
    let args = strings(&[
        "plan",
        "--map",
        &arg(&dir, "long.map"),
        "--start",
        "0,0",
        "--goal",
        "1,1",
    ]);
    let (code, _, stderr) = run(&args, "long map");
    assert_one_line_exit_2("long map", code, &stderr, &["long.map", "header allows"]);
    let allowed: u64 = stderr
        .split_ascii_whitespace()
        .find_map(|w| w.parse().ok())
        .unwrap_or(u64::MAX);
    assert!(
        allowed < 1 << 20,
        "allowed {allowed} bytes for a 2x2 map: {stderr}"
    );

    // Trailing blank lines and blanks at row ends within that allowance are still fine.
    let mut ok = b"type octile\nheight 2\nwidth 2\nmap\n.. \t\r\n..\r\n".to_vec();
    ok.extend(std::iter::repeat_n(b'\n', 1000));
    std::fs::write(dir.join("ok.map"), &ok).unwrap();
    let args = strings(&[
        "plan",
        "--map",
        &arg(&dir, "ok.map"),
        "--start",
        "0,0",
        "--goal",
        "1,1",
    ]);
    let (code, _, stderr) = run(&args, "ok map");
    assert_eq!(code, Some(0), "{stderr}");
}

// ------------------------------------------------------------------------------ item 8: messages

/// Neither ESC nor a bidi override in `bytes`.
fn assert_no_controls(what: &str, bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    assert!(
        !bytes.contains(&0x1b) && !text.contains('\u{202e}') && !bytes.contains(&0x07),
        "{what}: raw control characters in {text:?}"
    );
}

#[test]
fn messages_never_carry_raw_control_characters() {
    let dir = fixtures("escapes");
    let esc = "\u{1b}[2J";
    let name = |n: &str| arg(&dir, &format!("e{esc}{n}"));
    // Contents with escape sequences.
    std::fs::write(
        dir.join("header.map"),
        format!("type octile\nheight 2\nwidth {esc}\nmap\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("bell.map"),
        "type \u{7}octile\nheight 1\nwidth 1\nmap\n.\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("mapname.scen"),
        format!("version 1\n0\tx{esc}.map\t8\t8\t0\t0\t7\t0\t7\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("patchname.scen"),
        format!("version 2\nheight 8\nwidth 8\ncost 1 octile\npatch p{esc}.patch\ncommands\n"),
    )
    .unwrap();
    std::fs::write(
        dir.join("field.json"),
        r#"{"nodes": [{"id": 1}], "e\u001b[2J": 1}"#,
    )
    .unwrap();
    std::fs::write(dir.join("version.scen"), format!("version {esc}\n")).unwrap();
    // Names with escape sequences (and a bidi override).
    std::fs::write(name(".map"), "not a map\n").unwrap();
    std::fs::write(dir.join("bidi\u{202e}pam.map"), "not a map\n").unwrap();
    std::fs::write(name(".scen"), GOOD_SCEN).unwrap();
    let start = ["--start", "0,0", "--goal", "1,1"];
    let plan_map = |m: String| {
        let mut v = strings(&["plan", "--map", &m]);
        v.extend(strings(&start));
        v
    };
    let bad: Vec<(&str, Vec<String>)> = vec![
        ("map header", plan_map(arg(&dir, "header.map"))),
        ("map type", plan_map(arg(&dir, "bell.map"))),
        ("map name", plan_map(name(".map"))),
        ("bidi map name", plan_map(arg(&dir, "bidi\u{202e}pam.map"))),
        ("missing map name", plan_map(name("-missing.map"))),
        (
            "scen map column",
            strings(&["scen", &arg(&dir, "mapname.scen")]),
        ),
        (
            "scen version",
            strings(&["scen", &arg(&dir, "version.scen")]),
        ),
        (
            "patch name",
            strings(&["scen", &arg(&dir, "patchname.scen")]),
        ),
        (
            "replay map column",
            strings(&["replay", &arg(&dir, "mapname.scen")]),
        ),
        (
            "json field",
            strings(&[
                "plan",
                "--graph",
                &arg(&dir, "field.json"),
                "--start-node",
                "1",
                "--goal-node",
                "1",
            ]),
        ),
        (
            "json name",
            strings(&[
                "plan",
                "--graph",
                &name(".json"),
                "--start-node",
                "1",
                "--goal-node",
                "1",
            ]),
        ),
        (
            "coordinate",
            strings(&[
                "plan",
                "--map",
                &arg(&dir, "good.map"),
                "--start",
                &format!("0,{esc}"),
                "--goal",
                "1,1",
            ]),
        ),
    ];
    for (what, args) in bad {
        let (code, stdout, stderr) = run(&args, what);
        assert_one_line_exit_2(what, code, &stderr, &[]);
        assert_no_controls(what, stderr.as_bytes());
        assert_no_controls(what, &stdout);
        if what != "coordinate" {
            // The offending text is still shown, quoted.
            assert!(
                stderr.contains("\\u{1b}")
                    || stderr.contains("\\u{7}")
                    || stderr.contains("\\u{202e}"),
                "{what}: the text is not shown escaped: {stderr}"
            );
        }
    }
    // A good scen file whose name has an escape sequence: its report line on stdout.
    let (code, stdout, stderr) = run(
        &strings(&["scen", &name(".scen"), "--map", &arg(&dir, "good.map")]),
        "scen name",
    );
    assert_eq!(code, Some(0), "{stderr}");
    assert_no_controls("scen name", &stdout);
    assert!(String::from_utf8_lossy(&stdout).contains("e\\u{1b}[2J.scen"));
}

/// A real full disk: a 4 KiB tmpfs mounted in a private mount namespace (`unshare -m`, which
/// needs root or user namespaces; the test is skipped with a note where it cannot mount).
/// Writing `--svg` and the demo's files there fails: one line each, exit 2, and no truncated
/// file is left behind (the files are written to a temporary name and renamed when whole).
#[test]
fn full_disk_while_writing_files_leaves_no_truncated_file() {
    let dir = fixtures("tmpfs");
    // A 90 x 90 map with a pillar in every third cell: an SVG of well over 4 KiB.
    let mut map = String::from("type octile\nheight 90\nwidth 90\nmap\n");
    for y in 0..90 {
        map.extend((0..90).map(|x| if x % 3 == 1 && y % 3 == 1 { '@' } else { '.' }));
        map.push('\n');
    }
    std::fs::write(dir.join("pillars.map"), map).unwrap();
    let (small, kept) = (dir.join("small"), dir.join("kept"));
    std::fs::create_dir(&small).unwrap();
    std::fs::create_dir(&kept).unwrap();
    let script = r#"mount -t tmpfs -o size=4k adfa-test "$1" || exit 99
"$2" plan --map "$3" --start 0,0 --goal 89,89 --svg "$1/out.svg"; echo "plan=$?"
"$2" demo --runs 1 --json --out "$1/demo" > /dev/null; echo "demo=$?"
cp -a "$1/." "$4/""#;
    let out = Command::new("unshare")
        .args(["-m", "sh", "-c", script, "sh"])
        .args([
            &small,
            Path::new(env!("CARGO_BIN_EXE_adfa")),
            &dir.join("pillars.map"),
            &kept,
        ])
        .stdin(Stdio::null())
        .output();
    let out = match out {
        Ok(o) if o.status.code() != Some(99) && o.status.success() => o,
        other => {
            println!("skipping: cannot mount a small tmpfs here ({other:?})");
            return;
        }
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stdout, "plan=2\ndemo=2\n", "stderr: {stderr}");
    assert!(!has_panic_text(&stderr), "{stderr}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 2, "one line per command: {stderr}");
    for l in &lines {
        assert!(
            l.starts_with("adfa: ") && l.contains("No space left"),
            "{l}"
        );
    }
    assert!(lines[0].contains("out.svg"), "{}", lines[0]);
    // What is left on the full disk: only whole files (the demo may have finished some).
    assert!(
        !kept.join("out.svg").exists(),
        "a truncated out.svg was left"
    );
    let mut left = Vec::new();
    for d in [kept.clone(), kept.join("demo")] {
        for e in std::fs::read_dir(&d).into_iter().flatten() {
            let p = e.unwrap().path();
            if p.is_file() {
                left.push(p);
            }
        }
    }
    for p in left {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        assert!(!name.ends_with(".tmp"), "temporary file left: {name}");
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(
            text.trim_end().ends_with("</svg>") || text.trim_end().ends_with("</html>"),
            "{name} is truncated"
        );
    }
}
