//! Observers: expansion traces at zero cost when unused.

/// Receives search events. Every method has an empty default, and the engine is generic over
/// the observer, so the no-op observer `()` compiles away entirely.
///
/// ```
/// use adfa_search_core::Observer;
/// #[derive(Default)]
/// struct Trace(Vec<u32>);
/// impl Observer<u32, u32> for Trace {
///     fn on_expand(&mut self, node: u32, _g: u32) { self.0.push(node); }
/// }
/// ```
pub trait Observer<N, C> {
    /// `node` is expanded with cost-so-far `g`.
    #[inline(always)]
    fn on_expand(&mut self, _node: N, _g: C) {}
    /// `node` got a new best cost `g` through `parent` and entered the open list.
    #[inline(always)]
    fn on_generate(&mut self, _node: N, _parent: N, _g: C) {}
}

impl<N, C> Observer<N, C> for () {}

/// An observer that records the expansion order.
#[derive(Clone, Debug, Default)]
pub struct ExpansionTrace<N> {
    /// Expanded nodes, in order.
    pub expanded: Vec<N>,
}

impl<N, C> Observer<N, C> for ExpansionTrace<N> {
    fn on_expand(&mut self, node: N, _g: C) {
        self.expanded.push(node);
    }
}
