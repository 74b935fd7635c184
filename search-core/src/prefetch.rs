//! [`prefetch`]: a cache hint, for spaces and engines that know what they read next.

/// Asks the processor to start loading the cache line at `ptr`, so that a read of it a
/// little later does not wait for memory. Only a hint: it reads nothing into the program,
/// and any pointer is allowed (dangling, past the end, null: a prefetch never faults, which
/// is why this takes a raw pointer and is safe). It does nothing on targets without a stable
/// prefetch instruction (everything but x86-64).
///
/// The engine calls it for the search state of the nodes next to the one it will expand
/// next (see [`DenseSpace::prefetch_successors`](crate::DenseSpace::prefetch_successors)).
///
/// ```
/// let costs = vec![1u32; 1000];
/// adfa_search_core::prefetch(costs.as_ptr().wrapping_add(512));
/// adfa_search_core::prefetch(costs.as_ptr().wrapping_add(5000)); // harmless
/// assert_eq!(costs[512], 1);
/// ```
#[inline(always)]
pub fn prefetch<T>(ptr: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: PREFETCHT0 loads nothing into registers and never faults, whatever the address.
    unsafe {
        use core::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>(ptr.cast::<i8>());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = ptr;
}
