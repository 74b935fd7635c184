//! The Moving AI `.scen` format, version 1.
//!
//! ```text
//! version 1
//! <bucket> <map> <map width> <map height> <start x> <start y> <goal x> <goal y> <optimal length>
//! ...
//! ```

use std::path::Path;

use super::{LineReader, ParseError, ParseErrorKind, parse_num, read_text, snippet};

/// One query of a version 1 scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenQuery {
    /// The bucket (difficulty class) the query belongs to.
    pub bucket: u32,
    /// The map label exactly as written (a bare name or a path such as `maps/dao/arena.map`);
    /// see [`ScenQuery::map_base_name`].
    pub map_name: String,
    /// Width of the map the query was generated for.
    pub map_width: u32,
    /// Height of the map the query was generated for.
    pub map_height: u32,
    /// Start cell `(x, y)`. Not checked against the map (which the parser does not know).
    pub start: (u32, u32),
    /// Goal cell `(x, y)`. Not checked against the map.
    pub goal: (u32, u32),
    /// The stored optimal length (8-connected, diagonal √2, no corner cutting).
    pub optimal: f64,
    /// One unit in the last printed digit of the stored length: compare a computed length `l`
    /// with `(l - optimal).abs() <= tolerance`. See [`printed_tolerance`].
    pub tolerance: f64,
    /// 1-based line of the query in the file.
    pub line: usize,
}

impl ScenQuery {
    /// Whether the scenario says the goal is unreachable: a negative length, or length 0 with
    /// start ≠ goal (as two rows of `rmtst01.map.scen` have).
    pub fn expects_no_path(&self) -> bool {
        self.optimal < 0.0 || (self.optimal == 0.0 && self.start != self.goal)
    }

    /// The final path component of [`ScenQuery::map_name`] (`maps/dao/arena.map` →
    /// `arena.map`), for pairing a query with a map file by name.
    pub fn map_base_name(&self) -> &str {
        self.map_name
            .rsplit(['/', '\\'])
            .next()
            .unwrap_or(&self.map_name)
    }
}

/// A parsed version 1 scenario file.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Scenario {
    /// The queries in file order.
    pub queries: Vec<ScenQuery>,
}

/// One unit in the last printed digit of a decimal number: `"3.82842712"` → `1e-8`,
/// `"3892.6"` → `0.1`, `"12"` → `1`. With an exponent the unit is that of the last mantissa
/// digit scaled by the exponent: `"1.5e3"` → `100`, `"25E-3"` → `0.001`.
///
/// Returns `None` unless `text` is a plain decimal: optional sign, digits with at most one
/// `.` (at least one digit), optional `e`/`E` exponent with optional sign. `inf`, `NaN`, hex and
/// the like are rejected.
///
/// ```
/// use adfa_grid_maps::movingai::printed_tolerance;
/// assert_eq!(printed_tolerance("3.82842712"), Some(1e-8));
/// assert_eq!(printed_tolerance("3892.6"), Some(0.1));
/// assert_eq!(printed_tolerance("12"), Some(1.0));
/// assert_eq!(printed_tolerance("1.5e3"), Some(100.0));
/// assert_eq!(printed_tolerance("inf"), None);
/// ```
pub fn printed_tolerance(text: &str) -> Option<f64> {
    let b = text.as_bytes();
    let digits_from = |mut i: usize| {
        while b.get(i).is_some_and(u8::is_ascii_digit) {
            i += 1;
        }
        i
    };
    let mut i = usize::from(matches!(b.first(), Some(b'+' | b'-')));
    let int_end = digits_from(i);
    let int_digits = int_end - i;
    i = int_end;
    let mut frac_digits = 0;
    if b.get(i) == Some(&b'.') {
        let frac_end = digits_from(i + 1);
        frac_digits = frac_end - (i + 1);
        i = frac_end;
    }
    if int_digits + frac_digits == 0 {
        return None;
    }
    let mut exponent: i64 = 0;
    if matches!(b.get(i), Some(b'e' | b'E')) {
        i += 1;
        let negative = b.get(i) == Some(&b'-');
        if matches!(b.get(i), Some(b'+' | b'-')) {
            i += 1;
        }
        let exp_end = digits_from(i);
        if exp_end == i {
            return None;
        }
        exponent = text.get(i..exp_end)?.parse().ok()?;
        if negative {
            exponent = -exponent;
        }
        i = exp_end;
    }
    if i != b.len() {
        return None;
    }
    let frac_digits = i64::try_from(frac_digits).unwrap_or(i64::MAX);
    let power = exponent.saturating_sub(frac_digits).clamp(-400, 400) as i32;
    Some(if power >= 0 {
        10f64.powi(power)
    } else {
        1.0 / 10f64.powi(-power)
    })
}

/// Parses a length field: a finite decimal and its [`printed_tolerance`].
pub(crate) fn parse_length(
    field: &'static str,
    text: &str,
    line: usize,
) -> Result<(f64, f64), ParseError> {
    let bad = || {
        ParseError::new(
            line,
            ParseErrorKind::BadNumber {
                field,
                text: snippet(text),
            },
        )
    };
    let tolerance = printed_tolerance(text).ok_or_else(bad)?;
    let value: f64 = text.parse().map_err(|_| bad())?;
    if !value.is_finite() {
        return Err(bad());
    }
    Ok((value, tolerance))
}

/// Whether `text` is a version number equal to `version` (`"1"`, `"1.0"`, `"1.00"` for 1).
pub(crate) fn version_is(text: &str, version: f64) -> bool {
    printed_tolerance(text).is_some() && text.parse::<f64>() == Ok(version)
}

const QUERY_FIELDS: usize = 9;

fn parse_query(n: usize, line: &str) -> Result<ScenQuery, ParseError> {
    let mut fields = [""; QUERY_FIELDS];
    let mut found = 0;
    for token in line.split_ascii_whitespace() {
        if let Some(slot) = fields.get_mut(found) {
            *slot = token;
        }
        found += 1;
    }
    if found != QUERY_FIELDS {
        return Err(ParseError::new(
            n,
            ParseErrorKind::WrongFieldCount {
                found,
                expected: QUERY_FIELDS,
            },
        ));
    }
    let [bucket, map, width, height, sx, sy, gx, gy, length] = fields;
    let (optimal, tolerance) = parse_length("optimal length", length, n)?;
    Ok(ScenQuery {
        bucket: parse_num("bucket", bucket, n)?,
        map_name: map.to_string(),
        map_width: parse_num("map width", width, n)?,
        map_height: parse_num("map height", height, n)?,
        start: (parse_num("start x", sx, n)?, parse_num("start y", sy, n)?),
        goal: (parse_num("goal x", gx, n)?, parse_num("goal y", gy, n)?),
        optimal,
        tolerance,
        line: n,
    })
}

/// Parses a version 1 `.scen` file.
///
/// The first non-blank line must be `version 1` (`version 1.0` is the same). A file without a
/// version line is accepted too when its first non-blank line has the 9 fields of a query (some
/// older tools omit the header); otherwise [`ParseErrorKind::MissingHeader`] is reported.
/// Fields are separated by any run of spaces or tabs; blank lines are skipped.
///
/// Coordinates are not checked against the map size: the caller knows the map.
///
/// # Errors
/// [`ParseErrorKind::MissingHeader`], [`ParseErrorKind::BadVersion`] (including `version 2`,
/// which is the dynamic format: see [`super::detect_scen_kind`]),
/// [`ParseErrorKind::WrongFieldCount`] or [`ParseErrorKind::BadNumber`] (also for negative
/// coordinates and non-finite lengths), with the line number.
///
/// ```
/// use adfa_grid_maps::movingai::parse_scen;
/// let scen = parse_scen("version 1.0\r\n3 maps/dao/arena.map 49 49 1 11 1 12 1\r\n").unwrap();
/// let q = &scen.queries[0];
/// assert_eq!((q.bucket, q.start, q.goal, q.optimal, q.line), (3, (1, 11), (1, 12), 1.0, 2));
/// assert_eq!(q.map_base_name(), "arena.map");
/// ```
pub fn parse_scen(text: &str) -> Result<Scenario, ParseError> {
    let mut lines = LineReader::new(text);
    let Some((n, first)) = lines.next_nonblank() else {
        return Err(ParseError::new(
            lines.eof_line(),
            ParseErrorKind::MissingHeader {
                expected: "version 1",
            },
        ));
    };
    let mut queries = Vec::new();
    let mut tokens = first.split_ascii_whitespace();
    if tokens.next() == Some("version") {
        let version = tokens.next();
        let ok = version.is_some_and(|v| version_is(v, 1.0)) && tokens.next().is_none();
        if !ok {
            let text = first
                .trim_ascii()
                .strip_prefix("version")
                .unwrap_or_default();
            return Err(ParseError::new(
                n,
                ParseErrorKind::BadVersion {
                    text: snippet(text),
                    expected: "1",
                },
            ));
        }
    } else if first.split_ascii_whitespace().count() == QUERY_FIELDS {
        queries.push(parse_query(n, first)?);
    } else {
        return Err(ParseError::new(
            n,
            ParseErrorKind::MissingHeader {
                expected: "version 1",
            },
        ));
    }
    while let Some((n, line)) = lines.next_nonblank() {
        queries.push(parse_query(n, line)?);
    }
    Ok(Scenario { queries })
}

/// Reads and parses a version 1 `.scen` file.
///
/// # Errors
/// As [`parse_scen`], plus [`ParseErrorKind::Io`] and [`ParseErrorKind::NotUtf8`]; every error
/// carries `path`.
pub fn read_scen(path: &Path) -> Result<Scenario, ParseError> {
    let text = read_text(path)?;
    parse_scen(&text).map_err(|e| e.with_file(path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_cases() {
        let cases = [
            ("3.82842712", Some(1e-8)),
            ("3892.6", Some(0.1)),
            ("12", Some(1.0)),
            ("0", Some(1.0)),
            ("-1", Some(1.0)),
            ("+2.5", Some(0.1)),
            ("12.", Some(1.0)),
            (".5", Some(0.1)),
            ("1.5e3", Some(100.0)),
            ("15E+2", Some(100.0)),
            ("25e-3", Some(0.001)),
            ("1.25e-1", Some(0.001)),
            ("279.69848480984", Some(1e-11)),
            ("", None),
            (".", None),
            ("-", None),
            ("1e", None),
            ("1e+", None),
            ("1..2", None),
            ("1.2.3", None),
            ("inf", None),
            ("NaN", None),
            ("0x10", None),
            ("1 ", None),
            ("1e99999999999999999999", None),
        ];
        for (text, expected) in cases {
            assert_eq!(printed_tolerance(text), expected, "{text:?}");
        }
        // Absurd exponents are clamped, never panic.
        assert_eq!(printed_tolerance("1e-9999"), Some(0.0));
        assert_eq!(printed_tolerance("1e9999"), Some(f64::INFINITY));
    }

    #[test]
    fn length_rejects_non_finite() {
        assert!(parse_length("x", "1e999", 1).is_err());
        assert!(parse_length("x", "inf", 1).is_err());
        assert_eq!(parse_length("x", "2.5", 1).unwrap(), (2.5, 0.1));
    }

    #[test]
    fn version_variants() {
        assert!(version_is("1", 1.0));
        assert!(version_is("1.0", 1.0));
        assert!(version_is("1.00", 1.0));
        assert!(!version_is("1.1", 1.0));
        assert!(!version_is("inf", 1.0));
        assert!(version_is("2", 2.0));
    }

    #[test]
    fn no_path_and_base_name() {
        let mut q = parse_scen("version 1\n0 a/b\\c.map 5 5 1 1 2 2 0\n")
            .unwrap()
            .queries[0]
            .clone();
        assert_eq!(q.map_base_name(), "c.map");
        assert!(q.expects_no_path());
        q.goal = q.start;
        assert!(!q.expects_no_path());
        q.optimal = -1.0;
        assert!(q.expects_no_path());
    }

    #[test]
    fn missing_version_line_accepted_for_query_rows() {
        let s = parse_scen("\n0 m.map 4 4 0 0 1 1 1.41421\n").unwrap();
        assert_eq!(s.queries.len(), 1);
        assert_eq!(s.queries[0].line, 2);
        assert_eq!(s.queries[0].tolerance, 1e-5);
        let e = parse_scen("hello world\n").unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::MissingHeader {
                expected: "version 1"
            }
        );
        assert_eq!(e.line, 1);
        let e = parse_scen("").unwrap_err();
        assert_eq!(
            e.kind,
            ParseErrorKind::MissingHeader {
                expected: "version 1"
            }
        );
    }
}
