//! [`AnytimeDriver`]: the state ARA* and restarting weighted A* share — the kept engine, the
//! configuration and the scratch of one run — with one constructor for both.

use super::{AnytimeConfig, AnytimeSearch, Improvement};
use crate::{
    Cost, DenseSpace, Engine, Goal, Heuristic, PathSearch, SearchError, SearchOutcome, SearchQuery,
};
use core::marker::PhantomData;

/// Marks the driver that reuses each iteration's search ([`AraStar`](crate::AraStar)).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Repairing;

/// Marks the driver that restarts at every ε
/// ([`RestartingWeighted`](crate::RestartingWeighted)).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Restarting;

/// An anytime driver: one engine kept across queries, a schedule and deadline policy, and the
/// buffers of one run. The mode `M` says how the ε iterations relate: [`Repairing`] (ARA*,
/// [`AraStar`](crate::AraStar)) or [`Restarting`]
/// ([`RestartingWeighted`](crate::RestartingWeighted)).
#[derive(Debug)]
pub struct AnytimeDriver<N, C: Cost, M> {
    /// The kept engine (reused across queries).
    pub engine: Engine<N, C>,
    /// Schedule and deadline policy.
    pub config: AnytimeConfig,
    /// The validated ε steps of the current run.
    pub(super) steps: Vec<f64>,
    /// The path of the iteration just finished, before it is compared with the best one.
    pub(super) candidate: Vec<N>,
    /// The improvements of the current run.
    pub(super) improvements: Vec<Improvement<C>>,
    mode: PhantomData<M>,
}

impl<N: Copy + core::fmt::Debug, C: Cost, M> Default for AnytimeDriver<N, C, M> {
    fn default() -> Self {
        AnytimeDriver::new(AnytimeConfig::default())
    }
}

impl<N: Copy + core::fmt::Debug, C: Cost, M> AnytimeDriver<N, C, M> {
    /// A driver with `config`.
    pub fn new(config: AnytimeConfig) -> Self {
        AnytimeDriver {
            engine: Engine::new(),
            config,
            steps: Vec::new(),
            candidate: Vec::new(),
            improvements: Vec::new(),
            mode: PhantomData,
        }
    }
}

impl<N, C: Cost, M> AnytimeDriver<N, C, M> {
    /// The improvements of the last search, in order.
    pub fn improvements(&self) -> &[Improvement<C>] {
        &self.improvements
    }
}

impl<S: DenseSpace, M> PathSearch<S> for AnytimeDriver<S::Node, S::Cost, M>
where
    Self: AnytimeSearch<S>,
{
    /// The whole anytime run under the query's budget; the outcome's bound is the proven one.
    fn search_path<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        self.search_anytime(space, query, path, |_, _| {})
            .map(Into::into)
    }
}
