//! Decoding the map image: PGM/PPM (`P2`, `P3`, `P5`, `P6`, 8- or 16-bit) and PNG (every
//! colour type and depth, via the `png` crate).

use super::error::{RosMapError, RosMapErrorKind};
use crate::Limits;

/// A decoded image: `channels` samples per pixel (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA), each
/// from 0 to `max`, rows from the top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Columns.
    pub width: u32,
    /// Rows (row 0 is the top of the picture).
    pub height: u32,
    /// Samples per pixel: 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA.
    pub channels: u8,
    /// The largest sample value (255 for 8-bit images, up to 65535).
    pub max: u16,
    /// `width × height × channels` samples, row by row.
    pub samples: Vec<u16>,
}

impl Image {
    /// Whether the image has an alpha channel.
    pub fn has_alpha(&self) -> bool {
        self.channels == 2 || self.channels == 4
    }

    /// The samples of pixel (`x`, `y`), or an empty slice outside the image.
    pub fn pixel(&self, x: u32, y: u32) -> &[u16] {
        let c = usize::from(self.channels);
        let i = (y as usize * self.width as usize + x as usize) * c;
        self.samples.get(i..i + c).unwrap_or_default()
    }
}

fn bad(msg: impl Into<String>) -> RosMapError {
    RosMapError::new(RosMapErrorKind::BadImage(msg.into()))
}

/// Decodes a PGM/PPM or PNG image (told apart by their first bytes, as image libraries do),
/// refusing images whose padded cell count exceeds `limits` before allocating their pixels.
///
/// # Errors
/// [`RosMapErrorKind::UnsupportedImage`] for other formats (or PBM bitmaps),
/// [`RosMapErrorKind::BadImage`] for malformed data, [`RosMapErrorKind::Grid`] for an empty or
/// too large image.
pub fn decode_image(bytes: &[u8], limits: &Limits) -> Result<Image, RosMapError> {
    if bytes.starts_with(b"\x89PNG") {
        decode_png(bytes, limits)
    } else if bytes.first() == Some(&b'P') {
        decode_pnm(bytes, limits)
    } else {
        Err(RosMapError::new(RosMapErrorKind::UnsupportedImage(
            "not a PGM/PPM or PNG file (by its first bytes)".into(),
        )))
    }
}

/// Reads the header tokens of a PNM file: whitespace-separated, `#` comments to the end of
/// the line.
struct Tokens<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Tokens<'a> {
    fn skip_space(&mut self) {
        while let Some(&b) = self.bytes.get(self.pos) {
            if b == b'#' {
                while let Some(&c) = self.bytes.get(self.pos) {
                    if c == b'\n' || c == b'\r' {
                        break;
                    }
                    self.pos += 1;
                }
            } else if b.is_ascii_whitespace() {
                self.pos += 1;
            } else {
                break;
            }
        }
    }

    /// The next unsigned number, at most `max`.
    fn number(&mut self, what: &str, max: u32) -> Result<u32, RosMapError> {
        self.skip_space();
        let start = self.pos;
        let mut v: u64 = 0;
        while let Some(&b) = self.bytes.get(self.pos) {
            if !b.is_ascii_digit() {
                break;
            }
            v = v * 10 + u64::from(b - b'0');
            if v > u64::from(max) {
                return Err(bad(format!("{what} exceeds {max}")));
            }
            self.pos += 1;
        }
        if self.pos == start {
            return Err(match self.bytes.get(self.pos) {
                None => bad(format!("file ends before the {what}")),
                Some(_) => bad(format!("{what} is not a whole number")),
            });
        }
        Ok(v as u32)
    }
}

fn decode_pnm(bytes: &[u8], limits: &Limits) -> Result<Image, RosMapError> {
    let magic = bytes.get(..2).unwrap_or_default();
    let (channels, binary) = match magic {
        b"P2" => (1u8, false),
        b"P3" => (3, false),
        b"P5" => (1, true),
        b"P6" => (3, true),
        _ => {
            return Err(RosMapError::new(RosMapErrorKind::UnsupportedImage(
                format!(
                    "netpbm type '{}' (P2, P3, P5 and P6 are read)",
                    String::from_utf8_lossy(magic)
                ),
            )));
        }
    };
    let mut t = Tokens { bytes, pos: 2 };
    if !t
        .bytes
        .get(2)
        .is_some_and(|b| b.is_ascii_whitespace() || *b == b'#')
    {
        return Err(bad("no whitespace after the magic number"));
    }
    let width = t.number("width", u32::MAX)?;
    let height = t.number("height", u32::MAX)?;
    let max = t.number("maxval", 65_535)?;
    if max == 0 {
        return Err(bad("maxval is 0"));
    }
    limits.check_grid(width, height)?;
    let count = width as usize * height as usize * usize::from(channels);
    let mut samples = Vec::with_capacity(count);
    if binary {
        // Exactly one whitespace byte separates the header from the raster.
        if !t.bytes.get(t.pos).is_some_and(u8::is_ascii_whitespace) {
            return Err(bad("no whitespace after maxval"));
        }
        let data = &bytes[t.pos + 1..];
        let wide = max > 255;
        let need = count * if wide { 2 } else { 1 };
        if data.len() < need {
            return Err(bad(format!(
                "raster has {} bytes, a {width}x{height} image needs {need}",
                data.len()
            )));
        }
        if wide {
            samples.extend(
                data[..need]
                    .chunks_exact(2)
                    .map(|p| u16::from_be_bytes([p[0], p[1]])),
            );
        } else {
            samples.extend(data[..need].iter().map(|&b| u16::from(b)));
        }
    } else {
        for _ in 0..count {
            samples.push(t.number("sample", 65_535)? as u16);
        }
    }
    if let Some(v) = samples.iter().find(|&&v| u32::from(v) > max) {
        return Err(bad(format!("sample {v} exceeds maxval {max}")));
    }
    Ok(Image {
        width,
        height,
        channels,
        max: max as u16,
        samples,
    })
}

fn decode_png(bytes: &[u8], limits: &Limits) -> Result<Image, RosMapError> {
    let png_err = |e: png::DecodingError| bad(format!("PNG: {e}"));
    // Decoder buffers: at most 8 bytes (RGBA, 16 bits) per pixel of the largest allowed map.
    let budget = limits
        .max_cells
        .saturating_mul(8)
        .saturating_add(1 << 20)
        .min(usize::MAX as u64) as usize;
    let mut decoder =
        png::Decoder::new_with_limits(std::io::Cursor::new(bytes), png::Limits { bytes: budget });
    // Palette to RGB(A), low bit depths to 8 bits, tRNS to an alpha channel; 16 bits stay.
    decoder.set_transformations(png::Transformations::EXPAND);
    let mut reader = decoder.read_info().map_err(png_err)?;
    let (width, height) = reader.info().size();
    limits.check_grid(width, height)?;
    let (colour, depth) = reader.output_color_type();
    let channels: u8 = match colour {
        png::ColorType::Grayscale => 1,
        png::ColorType::GrayscaleAlpha => 2,
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        png::ColorType::Indexed => {
            return Err(bad("PNG palette was not expanded"));
        }
    };
    let wide = match depth {
        png::BitDepth::Eight => false,
        png::BitDepth::Sixteen => true,
        other => return Err(bad(format!("PNG bit depth {other:?} was not expanded"))),
    };
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| bad("PNG image too large"))?;
    let mut buf = vec![0u8; size];
    let info = reader.next_frame(&mut buf).map_err(png_err)?;
    let row_samples = width as usize * usize::from(channels);
    let mut samples = Vec::with_capacity(row_samples * height as usize);
    for y in 0..height as usize {
        let row = buf
            .get(y * info.line_size..)
            .ok_or_else(|| bad("PNG rows shorter than expected"))?;
        if wide {
            let row = row
                .get(..row_samples * 2)
                .ok_or_else(|| bad("PNG row too short"))?;
            samples.extend(
                row.chunks_exact(2)
                    .map(|p| u16::from_be_bytes([p[0], p[1]])),
            );
        } else {
            let row = row
                .get(..row_samples)
                .ok_or_else(|| bad("PNG row too short"))?;
            samples.extend(row.iter().map(|&b| u16::from(b)));
        }
    }
    Ok(Image {
        width,
        height,
        channels,
        max: if wide { 65_535 } else { 255 },
        samples,
    })
}
