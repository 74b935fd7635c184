//! Quoting text from input (file names, file contents, arguments) for messages.
//!
//! A message that repeats input must not carry its control characters: an escape sequence in
//! a file name or a map header would otherwise clear or recolour the terminal the message is
//! printed on, and a bidi override would make it read differently from what it says.
//! [`escaped`] writes every such character as a Rust-style escape (`\u{1b}`, `\t`), the way
//! `char::escape_debug` does, and leaves everything else as it is (quotes and backslashes
//! included, so ordinary text reads unchanged). Every message of this crate that repeats input
//! goes through it.
//!
//! ```
//! use adfa_grid_maps::quote::{escaped, path};
//! assert_eq!(escaped("a\u{1b}[2Jb"), "a\\u{1b}[2Jb");
//! assert_eq!(escaped("tab\there"), "tab\\there");
//! assert_eq!(escaped("plain 'text' \\ é"), "plain 'text' \\ é");
//! assert_eq!(escaped("\u{202e}gpj.exe"), "\\u{202e}gpj.exe");
//! assert_eq!(path("maps/\u{7}x.map".as_ref()), "maps/\\u{7}x.map");
//! ```

use std::borrow::Cow;
use std::fmt::Write as _;
use std::path::Path;

/// Whether `c` is written escaped by [`escaped`]: a control character (C0, DEL, C1), a bidi
/// formatting character (U+061C, U+200E/F, U+202A–U+202E, U+2066–U+2069) or a line or
/// paragraph separator (U+2028/9).
pub fn needs_escape(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061c}'
                | '\u{200e}'
                | '\u{200f}'
                | '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
                | '\u{2028}'
                | '\u{2029}'
        )
}

/// `text` with every character of [`needs_escape`] written as an escape: `\t`, `\n`, `\r`, or
/// `\u{…}` in hexadecimal. Borrowed when there is nothing to escape.
pub fn escaped(text: &str) -> Cow<'_, str> {
    if !text.chars().any(needs_escape) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        push_char(&mut out, c);
    }
    Cow::Owned(out)
}

/// `c` as [`escaped`] writes it.
pub fn escaped_char(c: char) -> String {
    let mut out = String::new();
    push_char(&mut out, c);
    out
}

/// A path for a message: its lossy UTF-8 form (as `Path::display` shows it), [`escaped`].
pub fn path(path: &Path) -> String {
    escaped(&path.to_string_lossy()).into_owned()
}

fn push_char(out: &mut String, c: char) {
    if !needs_escape(c) {
        out.push(c);
        return;
    }
    match c {
        '\t' => out.push_str("\\t"),
        '\n' => out.push_str("\\n"),
        '\r' => out.push_str("\\r"),
        _ => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_every_control_and_bidi_character_and_nothing_else() {
        for c in [
            '\0', '\u{7}', '\u{1b}', '\u{7f}', '\u{85}', '\u{9b}', '\u{202e}', '\u{2066}',
        ] {
            let e = escaped_char(c);
            assert!(e.starts_with("\\u{") && e.ends_with('}'), "{c:?} -> {e}");
            assert!(!e.chars().any(needs_escape));
        }
        assert_eq!(escaped("\u{9b}2J"), "\\u{9b}2J");
        assert_eq!(escaped("\r\n"), "\\r\\n");
        assert!(matches!(escaped("café ü → ok"), Cow::Borrowed(_)));
        // Escaping is idempotent: an escaped text has nothing left to escape.
        let once = escaped("x\u{1b}]0;title\u{7}y").into_owned();
        assert_eq!(escaped(&once), once.as_str());
    }
}
