//! The 16 lattice headings and their motion primitives.

/// Forward motion primitive of each of the 16 headings, as (dx, dy) cells. Even headings are
/// the 8 grid directions (heading `2d` is direction `d` of the 8-connected grid: east, south-
/// east, south, ...); odd ones are the knight moves between them. Heading `h`'s angle is the
/// direction of its primitive, so every forward move translates the body along its own axis.
pub const PRIMITIVES: [(i32, i32); 16] = [
    (1, 0),
    (2, 1),
    (1, 1),
    (1, 2),
    (0, 1),
    (-1, 2),
    (-1, 1),
    (-2, 1),
    (-1, 0),
    (-2, -1),
    (-1, -1),
    (-1, -2),
    (0, -1),
    (1, -2),
    (1, -1),
    (2, -1),
];

/// Number of lattice headings.
pub const HEADINGS: usize = 16;

/// Angle of heading `h` (radians from +x towards +y), `h` taken modulo 16.
pub fn heading_angle(h: usize) -> f64 {
    let (dx, dy) = PRIMITIVES[h % HEADINGS];
    f64::from(dy).atan2(f64::from(dx))
}

/// Length of heading `h`'s forward primitive, in cells.
pub fn primitive_length(h: usize) -> f64 {
    let (dx, dy) = PRIMITIVES[h % HEADINGS];
    f64::from(dx).hypot(f64::from(dy))
}

/// The (positive) angle swept by turning from heading `t` to `t + 1`.
pub fn turn_span(t: usize) -> f64 {
    let mut d = heading_angle(t + 1) - heading_angle(t);
    while d <= 0.0 {
        d += std::f64::consts::TAU;
    }
    d
}
