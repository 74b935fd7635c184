//! The algorithm registry: one name per planner, shared by the library's [`GridPlanner`]
//! and every command of the CLI.
//!
//! [`GridPlanner`]: super::GridPlanner

use core::fmt;
use core::str::FromStr;

/// A planning algorithm of the [`GridPlanner`](super::GridPlanner), by the name the paper,
/// the literature and the CLI use.
///
/// The "F" variants (FA*, DFA*, ADFA*, `adstar-fa`) search over the planner's cost layer
/// (the paper's obstacle level, or inflation); the others search the map (dilated by the
/// body's inscribed radius when the planner has one) at plain move costs.
///
/// ```
/// use adfa::planner::Algorithm;
/// let dfa: Algorithm = "dfa".parse().unwrap();
/// assert_eq!(dfa, Algorithm::Dfa);
/// assert!(dfa.uses_layer() && dfa.is_incremental() && !dfa.is_anytime());
/// assert!("dfa*".parse::<Algorithm>().is_err());
/// ```
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum Algorithm {
    /// A* from scratch on every update (the reference).
    Astar,
    /// Dijkstra's algorithm (A* with a zero heuristic) from scratch on every update.
    Dijkstra,
    /// Weighted A* (f = g + w·h, cost ≤ w·optimal) from scratch on every update.
    Wastar,
    /// FA*: A* over the cost layer, from scratch on every update.
    Fa,
    /// DA*: the paper's splicing replanner (relay point, re-search, splice) over A*.
    Da,
    /// DFA*: DA* over the cost layer.
    Dfa,
    /// ARA*: anytime (ε falling along the schedule under the time limit), from scratch on
    /// every update.
    Ara,
    /// ADFA*: the paper's splicing over ARA*, over the cost layer, under the time limit.
    Adfa,
    /// D* Lite: incremental backward search (optimal after every update).
    DstarLite,
    /// AD* (Anytime Dynamic A*): anytime and incremental at once.
    Adstar,
    /// AD* over the cost layer: ADFA*'s aim done with AD*.
    AdstarFa,
}

impl Algorithm {
    /// Every algorithm, in the order of the CLI's tables.
    pub const ALL: [Algorithm; 11] = [
        Algorithm::Astar,
        Algorithm::Dijkstra,
        Algorithm::Wastar,
        Algorithm::Fa,
        Algorithm::Da,
        Algorithm::Dfa,
        Algorithm::Ara,
        Algorithm::Adfa,
        Algorithm::DstarLite,
        Algorithm::Adstar,
        Algorithm::AdstarFa,
    ];

    /// The name on the command line and in JSON reports.
    pub fn as_str(self) -> &'static str {
        match self {
            Algorithm::Astar => "astar",
            Algorithm::Dijkstra => "dijkstra",
            Algorithm::Wastar => "wastar",
            Algorithm::Fa => "fa",
            Algorithm::Da => "da",
            Algorithm::Dfa => "dfa",
            Algorithm::Ara => "ara",
            Algorithm::Adfa => "adfa",
            Algorithm::DstarLite => "dstar-lite",
            Algorithm::Adstar => "adstar",
            Algorithm::AdstarFa => "adstar-fa",
        }
    }

    /// One line on what the algorithm is (for `--help` texts).
    pub fn summary(self) -> &'static str {
        match self {
            Algorithm::Astar => "A* from scratch",
            Algorithm::Dijkstra => "Dijkstra (zero heuristic) from scratch",
            Algorithm::Wastar => "weighted A* (cost <= w x optimal) from scratch",
            Algorithm::Fa => "FA*: A* over the cost layer",
            Algorithm::Da => "DA*: the paper's splicing replanner over A*",
            Algorithm::Dfa => "DFA*: DA* over the cost layer",
            Algorithm::Ara => "ARA*: anytime, eps falling under the time limit",
            Algorithm::Adfa => "ADFA*: splicing over ARA*, over the cost layer",
            Algorithm::DstarLite => "D* Lite: incremental, optimal after every update",
            Algorithm::Adstar => "AD*: anytime and incremental",
            Algorithm::AdstarFa => "AD* over the cost layer",
        }
    }

    /// Whether it searches over the planner's cost layer.
    pub fn uses_layer(self) -> bool {
        matches!(
            self,
            Algorithm::Fa | Algorithm::Dfa | Algorithm::Adfa | Algorithm::AdstarFa
        )
    }

    /// Whether it reuses earlier work when the map changes (splicing, D* Lite, AD*).
    pub fn is_incremental(self) -> bool {
        matches!(
            self,
            Algorithm::Da
                | Algorithm::Dfa
                | Algorithm::Adfa
                | Algorithm::DstarLite
                | Algorithm::Adstar
                | Algorithm::AdstarFa
        )
    }

    /// Whether it is one of the paper's splicing replanners (DA*, DFA*, ADFA*): the ones the
    /// relay rule and the splice target apply to.
    pub fn is_splicing(self) -> bool {
        matches!(self, Algorithm::Da | Algorithm::Dfa | Algorithm::Adfa)
    }

    /// Whether it is anytime: ε falls along the schedule under the time limit, and each path
    /// carries a proven bound.
    pub fn is_anytime(self) -> bool {
        matches!(
            self,
            Algorithm::Ara | Algorithm::Adfa | Algorithm::Adstar | Algorithm::AdstarFa
        )
    }

    /// Every accepted name, comma-separated, in the order of [`Algorithm::ALL`].
    pub fn names() -> String {
        Algorithm::ALL.map(Algorithm::as_str).join(", ")
    }

    /// Parses a comma-separated list (`"astar,da"`), dropping repeats and empty parts.
    ///
    /// # Errors
    /// [`UnknownAlgorithm`] for a name not in [`Algorithm::ALL`].
    pub fn parse_list(list: &str) -> Result<Vec<Algorithm>, UnknownAlgorithm> {
        let mut out = Vec::new();
        for part in list.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let a: Algorithm = part.parse()?;
            if !out.contains(&a) {
                out.push(a);
            }
        }
        Ok(out)
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A name that is not in the registry.
#[derive(Clone, PartialEq, Eq, Debug, thiserror::Error)]
#[error("unknown algorithm `{name}` (choose from {names})", names = Algorithm::names())]
pub struct UnknownAlgorithm {
    /// The name given.
    pub name: String,
}

impl FromStr for Algorithm {
    type Err = UnknownAlgorithm;
    fn from_str(s: &str) -> Result<Self, UnknownAlgorithm> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.as_str() == s)
            .ok_or_else(|| UnknownAlgorithm {
                name: s.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_back_to_its_algorithm() {
        for a in Algorithm::ALL {
            assert_eq!(a.as_str().parse::<Algorithm>(), Ok(a));
            assert_eq!(a.to_string(), a.as_str());
        }
    }

    #[test]
    fn lists_drop_repeats_and_reject_unknown_names() {
        assert_eq!(
            Algorithm::parse_list("da, astar,da,,"),
            Ok(vec![Algorithm::Da, Algorithm::Astar])
        );
        let e = Algorithm::parse_list("astar,dstar").unwrap_err();
        assert_eq!(e.name, "dstar");
        assert!(e.to_string().contains("dstar-lite"));
    }
}
