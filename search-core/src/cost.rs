//! Path costs: the [`Cost`] trait over integers and floats.

use core::fmt::{Debug, Display};
use core::ops::{Add, Sub};
use num_traits::{Bounded, Zero};

/// A path or edge cost.
///
/// Implemented for `u16`, `u32`, `u64`, `usize`, `i32`, `i64`, `f32` and `f64`. The engine only
/// ever adds non-negative edge costs, so integer sums saturate instead of wrapping and floats
/// are ordered through a total-order `u64` [`Cost::key`].
///
/// Edge costs that are NaN or negative are rejected by the engine with
/// [`SearchError::InvalidEdgeCost`](crate::SearchError::InvalidEdgeCost), never a panic.
///
/// ```
/// use adfa_search_core::Cost;
/// assert!(2.5f64.key() < 3.0f64.key());
/// assert!(!f64::NAN.is_valid_edge());
/// assert_eq!(u32::MAX.add_saturating(1), u32::MAX);
/// assert_eq!(14u32.weighted(1.5), 21);
/// ```
pub trait Cost:
    Copy
    + PartialOrd
    + Debug
    + Display
    + Zero
    + Bounded
    + Add<Output = Self>
    + Sub<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// A totally ordered `u64` image of the cost, used as the priority-queue key:
    /// `a.key() < b.key()` iff `a < b` for valid costs (floats: IEEE total order).
    fn key(self) -> u64;

    /// Low bits of [`Cost::key`] that the engine's bucket queue ignores: open entries whose
    /// keys agree above these bits share a bucket. 0 (the default) gives every value its own
    /// bucket (integers); floats keep 12 bits of mantissa, so a bucket spans about 1/4096 of
    /// the value. Only speed depends on it, never the order of expansions.
    const BUCKET_SHIFT: u32 = 0;

    /// A 32-bit image of the cost for breaking ties between equal priorities: monotone
    /// (`a ≤ b` ⇒ `a.tie_key() ≤ b.tie_key()`) but possibly coarser than the cost.
    fn tie_key(self) -> u32;

    /// Whether this value is acceptable as an edge cost: not NaN and not negative.
    fn is_valid_edge(self) -> bool;

    /// `self + other`, saturating at [`Bounded::max_value`] for integers.
    fn add_saturating(self, other: Self) -> Self;

    /// `self × w` for a heuristic weight `w ≥ 1`, rounded down for integers.
    fn weighted(self, w: f64) -> Self;

    /// `self × k` for a whole count (used by grid heuristics), saturating for integers.
    fn times(self, k: u32) -> Self;

    /// This cost as an `f64` (for reports, ratios and bounds).
    fn to_f64(self) -> f64;

    /// The cost nearest to `v`, or `None` when `v` is NaN, negative or out of range.
    fn from_f64(v: f64) -> Option<Self>;
}

/// One integer cost type; `$x` names the value in the three expressions that differ
/// between unsigned and signed types.
macro_rules! impl_cost_integer {
    (@one $t:ty, $x:ident, key: $key:expr, tie: $tie:expr, valid: $valid:expr) => {
        impl Cost for $t {
            #[inline(always)]
            fn key(self) -> u64 { let $x = self; $key }
            #[inline(always)]
            fn tie_key(self) -> u32 { let $x = self; $tie }
            #[inline(always)]
            fn is_valid_edge(self) -> bool { let $x = self; $valid }
            #[inline(always)]
            fn add_saturating(self, other: Self) -> Self { self.saturating_add(other) }
            #[inline(always)]
            fn weighted(self, w: f64) -> Self {
                if w == 1.0 { self } else { (self as f64 * w) as $t }
            }
            #[inline(always)]
            fn times(self, k: u32) -> Self { self.saturating_mul(k as $t) }
            #[inline(always)]
            fn to_f64(self) -> f64 { self as f64 }
            fn from_f64(v: f64) -> Option<Self> {
                (v >= 0.0 && v <= <$t>::MAX as f64).then(|| v.round() as $t)
            }
        }
    };
    (unsigned: $($t:ty),*) => {$(
        impl_cost_integer!(@one $t, x,
            key: x as u64, tie: x.min(u32::MAX as $t) as u32, valid: { let _ = x; true });
    )*};
    (signed: $($t:ty),*) => {$(
        impl_cost_integer!(@one $t, x,
            key: (x as i64 as u64) ^ (1 << 63), tie: x.clamp(0, u32::MAX as $t) as u32,
            valid: x >= 0);
    )*};
}
impl_cost_integer!(unsigned: u16, u32, u64, usize);
impl_cost_integer!(signed: i32, i64);

macro_rules! impl_cost_float {
    ($($t:ty => $bits:ty, $sbits:ty, $shift:expr),*) => {$(
        impl Cost for $t {
            const BUCKET_SHIFT: u32 = $shift;
            #[inline(always)]
            fn key(self) -> u64 {
                // IEEE total order (as `total_cmp`), mapped to an unsigned integer.
                let b = self.to_bits() as $sbits;
                let flipped = b ^ ((((b >> (<$sbits>::BITS - 1)) as $bits) >> 1) as $sbits);
                ((flipped as $bits) ^ (1 << (<$bits>::BITS - 1))) as u64
            }
            #[inline(always)]
            fn tie_key(self) -> u32 {
                // Non-negative floats order like their bits; f32 precision suffices for ties.
                if self > 0.0 { (self as f32).to_bits() } else { 0 }
            }
            #[inline(always)]
            fn is_valid_edge(self) -> bool { self >= 0.0 }
            #[inline(always)]
            fn add_saturating(self, other: Self) -> Self { self + other }
            #[inline(always)]
            fn weighted(self, w: f64) -> Self { (self as f64 * w) as $t }
            #[inline(always)]
            fn times(self, k: u32) -> Self { self * k as $t }
            #[inline(always)]
            fn to_f64(self) -> f64 { self as f64 }
            fn from_f64(v: f64) -> Option<Self> {
                (v >= 0.0 && (v as $t).is_finite()).then_some(v as $t)
            }
        }
    )*};
}
impl_cost_float!(f64 => u64, i64, 40, f32 => u32, i32, 11);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_keys_follow_total_order() {
        let vals = [
            -3.0f64,
            -0.0,
            0.0,
            1e-300,
            0.5,
            1.0,
            2.0,
            1e300,
            f64::INFINITY,
        ];
        for w in vals.windows(2) {
            assert!(w[0].key() < w[1].key(), "{} vs {}", w[0], w[1]);
        }
        let vals32 = [-1.0f32, 0.0, 0.25, 7.0, f32::INFINITY];
        for w in vals32.windows(2) {
            assert!(w[0].key() < w[1].key());
        }
    }

    #[test]
    fn validity() {
        assert!(!f64::NAN.is_valid_edge());
        assert!(!(-1.0f64).is_valid_edge());
        assert!(0.0f64.is_valid_edge());
        assert!(!(-1i32).is_valid_edge());
        assert!(f64::from_f64(f64::NAN).is_none());
        assert!(u32::from_f64(-1.0).is_none());
        assert_eq!(u32::from_f64(14.4), Some(14));
    }
}
