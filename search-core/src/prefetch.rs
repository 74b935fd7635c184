//! [`prefetch`]: a cache hint, for spaces and engines that know what they read next.

/// Asks the processor to start loading the cache line that holds `value`, so that a read
/// of it a little later does not wait for memory. Only a hint: it changes no value, and it
/// does nothing on targets without a stable prefetch instruction (everything but x86-64).
///
/// The engine calls it for the search state of the nodes next to the one it will expand
/// next (see [`DenseSpace::prefetch_successors`](crate::DenseSpace::prefetch_successors)).
///
/// ```
/// let costs = vec![1u32; 1000];
/// adfa_search_core::prefetch(&costs[512]);
/// assert_eq!(costs[512], 1);
/// ```
#[inline(always)]
pub fn prefetch<T>(value: &T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch reads nothing into the program and cannot fault; the pointer comes
    // from a reference, so it is valid anyway.
    unsafe {
        use core::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>((value as *const T).cast::<i8>());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = value;
}
