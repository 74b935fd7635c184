//! SVG rendering (placeholder).
/// Placeholder.
pub struct SvgMap;
