//! [`SplitMix64`]: the workspace's one seeded generator (roadmap sampling, replay and demo
//! obstacles, test scenarios).
//!
//! Deterministic across platforms and crate versions, with no dependency, so a seed always
//! means the same roadmap, replay or map.

/// SplitMix64 (Steele, Lea & Flood 2014): 64 bits of state, passes BigCrush, any seed is
/// valid. Plenty for sampling roadmaps and placing obstacles; not for cryptography.
///
/// ```
/// use adfa_search_core::rng::SplitMix64;
/// let mut a = SplitMix64::new(7);
/// let mut b = SplitMix64::new(7);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let x = a.range(-1.0, 1.0);
/// assert!((-1.0..1.0).contains(&x));
/// assert!(a.below(10) < 10);
/// ```
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator with this seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The generator of one step of one run: the same `(seed, run, step)` always gives the
    /// same draws, whatever was drawn before (the replay seeds each tick of each query so,
    /// whichever algorithm is being replayed).
    pub fn for_tick(seed: u64, run: usize, step: u32) -> Self {
        let a = mix(seed ^ 0x005E_ED0F_A0FA_u64);
        let b = mix(a ^ (run as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        SplitMix64(mix(b ^ u64::from(step).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.0)
    }

    /// Uniform in `[0, 1)` (53 random bits).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// A uniform integer in `0..n` by multiply-shift (`0` when `n` is 0).
    pub fn below(&mut self, n: u64) -> u64 {
        if n == 0 {
            return 0;
        }
        ((u128::from(self.next_u64()) * u128::from(n)) >> 64) as u64
    }

    /// The next draw modulo `n` (`0` when `n` is 0): slightly biased for large `n`; the
    /// demo map and the replanning test scenarios were generated with it, so it stays.
    pub fn next_mod(&mut self, n: u64) -> u64 {
        self.next_u64() % n.max(1)
    }

    /// A uniform integer in `lo..=hi` (`lo` when `hi <= lo`).
    pub fn range_i64(&mut self, lo: i64, hi: i64) -> i64 {
        if hi <= lo {
            return lo;
        }
        lo + self.below((hi - lo) as u64 + 1) as i64
    }

    /// `true` with probability `p` (clamped to `[0, 1]`).
    pub fn chance(&mut self, p: f64) -> bool {
        self.next_f64() < p
    }
}

#[inline]
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_values_and_ranges() {
        // Reference value of SplitMix64 seeded with 0 (first output).
        assert_eq!(SplitMix64::new(0).next_u64(), 0xE220_A839_7B1D_CDAF);
        let mut a = SplitMix64::for_tick(7, 3, 11);
        let mut b = SplitMix64::for_tick(7, 3, 11);
        let mut c = SplitMix64::for_tick(7, 3, 12);
        let (x, y, z) = (a.next_u64(), b.next_u64(), c.next_u64());
        assert_eq!(x, y);
        assert_ne!(x, z);
        let mut r = SplitMix64::new(1);
        let mut seen = [0u32; 5];
        for _ in 0..5000 {
            seen[r.below(5) as usize] += 1;
            assert!((-2..=2).contains(&r.range_i64(-2, 2)));
            assert!(r.next_mod(3) < 3);
            let f = r.next_f64();
            assert!((0.0..1.0).contains(&f));
        }
        assert!(seen.iter().all(|&n| n > 800), "{seen:?}");
        assert_eq!((r.below(0), r.next_mod(0)), (0, 0));
        assert!(!r.chance(0.0));
        assert!(r.chance(1.0));
    }

    #[test]
    fn modulo_draws_are_the_raw_draws_reduced() {
        let (mut a, mut b) = (SplitMix64::new(9), SplitMix64::new(9));
        for n in 1..100 {
            assert_eq!(a.next_mod(n), b.next_u64() % n);
        }
    }
}
