//! The map_server YAML: parsing (as Nav2's `loadMapYaml` reads it) and writing.

use yaml_rust2::{Yaml, YamlLoader};

use super::error::{RosMapError, RosMapErrorKind};
use super::{MapMeta, MapMode, Origin};

fn bad_value(key: &'static str, message: impl Into<String>) -> RosMapError {
    RosMapError::new(RosMapErrorKind::BadValue {
        key,
        message: message.into(),
    })
}

/// A number: a YAML integer or float, or a quoted string holding one (yaml-cpp, which ROS
/// uses, converts any scalar).
fn number(v: &Yaml, key: &'static str) -> Result<f64, RosMapError> {
    let x = match v {
        Yaml::Integer(i) => *i as f64,
        Yaml::Real(s) | Yaml::String(s) => s
            .trim()
            .parse::<f64>()
            .map_err(|_| bad_value(key, format!("'{s}' is not a number")))?,
        other => {
            return Err(bad_value(
                key,
                format!("expected a number, got {}", kind(other)),
            ));
        }
    };
    if !x.is_finite() {
        return Err(bad_value(key, format!("{x} is not a finite number")));
    }
    Ok(x)
}

fn kind(v: &Yaml) -> &'static str {
    match v {
        Yaml::Real(_) => "a float",
        Yaml::Integer(_) => "an integer",
        Yaml::String(_) => "a string",
        Yaml::Boolean(_) => "a boolean",
        Yaml::Array(_) => "a list",
        Yaml::Hash(_) => "a mapping",
        Yaml::Alias(_) => "an alias",
        Yaml::Null => "null",
        Yaml::BadValue => "nothing",
    }
}

fn get<'a>(doc: &'a Yaml, key: &'static str) -> Result<&'a Yaml, RosMapError> {
    match &doc[key] {
        Yaml::BadValue => Err(RosMapError::new(RosMapErrorKind::MissingKey(key))),
        v => Ok(v),
    }
}

/// Parses the text of a map_server YAML file.
///
/// Keys as Nav2 requires them: `image` (a non-empty string), `resolution` (> 0), `origin`
/// (three numbers), `negate` (an integer, non-zero = true, or a boolean), `occupied_thresh`
/// and `free_thresh` (`0 <= free < occupied <= 1`, which Nav2 itself does not check), and the
/// optional `mode` (`trinary` by default, `scale`, `raw`). Other keys are ignored.
///
/// # Errors
/// [`RosMapErrorKind::Yaml`], [`RosMapErrorKind::NotAMapping`],
/// [`RosMapErrorKind::MissingKey`], [`RosMapErrorKind::BadValue`] and
/// [`RosMapErrorKind::Thresholds`]; no file is attached.
///
/// ```
/// use adfa_grid_maps::ros::{MapMode, parse_yaml};
/// let meta = parse_yaml(
///     "image: m.pgm\nresolution: 0.05\norigin: [-1, 2.5, 0.0]\nnegate: 0\n\
///      occupied_thresh: 0.65\nfree_thresh: 0.196\n",
/// )
/// .unwrap();
/// assert_eq!(meta.image, "m.pgm");
/// assert_eq!(meta.mode, MapMode::Trinary);
/// assert_eq!((meta.origin.x, meta.origin.y), (-1.0, 2.5));
/// assert!(parse_yaml("image: m.pgm\n").is_err());
/// ```
pub fn parse_yaml(text: &str) -> Result<MapMeta, RosMapError> {
    let docs = YamlLoader::load_from_str(text)
        .map_err(|e| RosMapError::new(RosMapErrorKind::Yaml(e.to_string())))?;
    let doc = match docs.first() {
        Some(d @ Yaml::Hash(_)) => d,
        _ => return Err(RosMapError::new(RosMapErrorKind::NotAMapping)),
    };
    let image = match get(doc, "image")? {
        Yaml::String(s) => s.clone(),
        Yaml::Integer(i) => i.to_string(),
        Yaml::Real(s) => s.clone(),
        other => {
            return Err(bad_value(
                "image",
                format!("expected a file name, got {}", kind(other)),
            ));
        }
    };
    if image.is_empty() {
        return Err(bad_value("image", "the file name is empty"));
    }
    let resolution = number(get(doc, "resolution")?, "resolution")?;
    if resolution <= 0.0 {
        return Err(bad_value(
            "resolution",
            format!("must be > 0 metres per cell, got {resolution}"),
        ));
    }
    let origin = match get(doc, "origin")? {
        Yaml::Array(a) if a.len() == 3 => Origin {
            x: number(&a[0], "origin")?,
            y: number(&a[1], "origin")?,
            yaw: number(&a[2], "origin")?,
        },
        Yaml::Array(a) => {
            return Err(bad_value(
                "origin",
                format!("expected [x, y, yaw], got {} elements", a.len()),
            ));
        }
        other => {
            return Err(bad_value(
                "origin",
                format!("expected [x, y, yaw], got {}", kind(other)),
            ));
        }
    };
    let negate = match get(doc, "negate")? {
        Yaml::Integer(i) => *i != 0,
        Yaml::Boolean(b) => *b,
        Yaml::String(s) => match s.trim() {
            "true" | "True" | "TRUE" => true,
            "false" | "False" | "FALSE" => false,
            t => t
                .parse::<i64>()
                .map(|i| i != 0)
                .map_err(|_| bad_value("negate", format!("'{s}' is not 0, 1, true or false")))?,
        },
        other => {
            return Err(bad_value(
                "negate",
                format!("expected 0, 1, true or false, got {}", kind(other)),
            ));
        }
    };
    let occupied_thresh = number(get(doc, "occupied_thresh")?, "occupied_thresh")?;
    let free_thresh = number(get(doc, "free_thresh")?, "free_thresh")?;
    if !(0.0 <= free_thresh && free_thresh < occupied_thresh && occupied_thresh <= 1.0) {
        return Err(RosMapError::new(RosMapErrorKind::Thresholds {
            free: free_thresh,
            occupied: occupied_thresh,
        }));
    }
    let mode = match &doc["mode"] {
        Yaml::BadValue | Yaml::Null => MapMode::Trinary,
        Yaml::String(s) => match s.trim().to_ascii_lowercase().as_str() {
            "trinary" => MapMode::Trinary,
            "scale" => MapMode::Scale,
            "raw" => MapMode::Raw,
            _ => {
                return Err(bad_value(
                    "mode",
                    format!("'{s}' is not trinary, scale or raw"),
                ));
            }
        },
        other => {
            return Err(bad_value(
                "mode",
                format!("expected trinary, scale or raw, got {}", kind(other)),
            ));
        }
    };
    Ok(MapMeta {
        image,
        resolution,
        origin,
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// A YAML double-quoted string.
fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c if c.is_control() => out.push_str(&format!("\\u{:04x}", u32::from(c))),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The YAML text describing `meta` (what [`parse_yaml`] reads back).
pub fn write_yaml(meta: &MapMeta) -> String {
    let mode = match meta.mode {
        MapMode::Trinary => "trinary",
        MapMode::Scale => "scale",
        MapMode::Raw => "raw",
    };
    format!(
        "image: {}\nmode: {mode}\nresolution: {:?}\norigin: [{:?}, {:?}, {:?}]\nnegate: {}\noccupied_thresh: {:?}\nfree_thresh: {:?}\n",
        quoted(&meta.image),
        meta.resolution,
        meta.origin.x,
        meta.origin.y,
        meta.origin.yaw,
        u8::from(meta.negate),
        meta.occupied_thresh,
        meta.free_thresh,
    )
}
