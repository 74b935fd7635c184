//! ε schedules: the sequence of heuristic weights an anytime search runs through.

use crate::SearchError;
use core::fmt::Debug;
use core::str::FromStr;

/// Longest schedule a driver accepts (validation never loops forever on a user schedule).
pub const MAX_SCHEDULE_STEPS: usize = 1024;

/// The heuristic weights ε of an anytime search, step by step.
///
/// A valid schedule has at least one step, every ε is a finite number ≥ 1, each step is
/// strictly below the one before, and it has at most [`MAX_SCHEDULE_STEPS`] steps. Drivers
/// check this before searching and answer [`SearchError::InvalidSchedule`] otherwise. The
/// trait is object safe ([`AnytimeConfig`](crate::AnytimeConfig) keeps a shared `dyn`
/// schedule).
///
/// ```
/// use adfa_search_core::{EpsSchedule, PaperSchedule, EpsDecrement, EpsList};
/// assert_eq!(PaperSchedule.epsilon(0), Some(2.5));
/// assert_eq!(PaperSchedule.epsilon(2), Some(1.0));
/// assert_eq!(PaperSchedule.epsilon(3), None);
/// let d = EpsDecrement::new(3.0, 0.5, 1.0).unwrap();
/// assert_eq!((0..6).filter_map(|k| d.epsilon(k)).collect::<Vec<_>>(), [3.0, 2.5, 2.0, 1.5, 1.0]);
/// let l: EpsList = "2.5, 1.5, 1".parse().unwrap();
/// assert_eq!(l.steps(), &[2.5, 1.5, 1.0]);
/// ```
pub trait EpsSchedule: Debug + Send + Sync {
    /// The ε of step `step` (0-based), or `None` past the last step.
    fn epsilon(&self, step: usize) -> Option<f64>;
}

/// The paper's schedule (Fig. 6): 2.5 → 1.5 → 1.0.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct PaperSchedule;

impl EpsSchedule for PaperSchedule {
    fn epsilon(&self, step: usize) -> Option<f64> {
        [2.5, 1.5, 1.0].get(step).copied()
    }
}

/// A fixed decrement: `start, start − step, …`, clamped to and ending with `end`.
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct EpsDecrement {
    start: f64,
    step: f64,
    end: f64,
}

impl EpsDecrement {
    /// `start` down to `end` in steps of `step`.
    ///
    /// # Errors
    /// [`SearchError::InvalidSchedule`] unless `start ≥ end ≥ 1` are finite, `step > 0` is
    /// finite, and the schedule has at most [`MAX_SCHEDULE_STEPS`] steps.
    pub fn new(start: f64, step: f64, end: f64) -> Result<Self, SearchError> {
        let bad = |m: String| Err(SearchError::InvalidSchedule(m));
        if !(start.is_finite() && end.is_finite() && end >= 1.0 && start >= end) {
            return bad(format!(
                "need finite start >= end >= 1, got {start} and {end}"
            ));
        }
        if !(step.is_finite() && step > 0.0) {
            return bad(format!("decrement must be a finite number > 0, got {step}"));
        }
        let steps = ((start - end) / step).ceil() + 1.0;
        if steps > MAX_SCHEDULE_STEPS as f64 {
            return bad(format!(
                "{steps} steps exceed the limit of {MAX_SCHEDULE_STEPS}"
            ));
        }
        Ok(EpsDecrement { start, step, end })
    }

    /// The first ε.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The decrement.
    pub fn step(&self) -> f64 {
        self.step
    }

    /// The last ε.
    pub fn end(&self) -> f64 {
        self.end
    }
}

impl EpsSchedule for EpsDecrement {
    fn epsilon(&self, step: usize) -> Option<f64> {
        // Computed from the index, not by repeated subtraction: no drift.
        let e = self.start - self.step * step as f64;
        if step == 0 {
            Some(self.start)
        } else {
            let prev = self.start - self.step * (step - 1) as f64;
            if prev <= self.end + 1e-12 {
                None
            } else if e <= self.end + 1e-12 {
                Some(self.end)
            } else {
                Some(e)
            }
        }
    }
}

/// A user-supplied list of ε values, e.g. parsed from `"2.5,1.5,1"`.
#[derive(Clone, Debug, PartialEq)]
pub struct EpsList {
    steps: Vec<f64>,
}

impl EpsList {
    /// The list `steps`.
    ///
    /// # Errors
    /// [`SearchError::InvalidSchedule`] when it is empty, longer than [`MAX_SCHEDULE_STEPS`],
    /// holds a value that is not a finite number ≥ 1, or is not strictly decreasing.
    pub fn new(steps: Vec<f64>) -> Result<Self, SearchError> {
        if steps.len() > MAX_SCHEDULE_STEPS {
            return Err(SearchError::InvalidSchedule(format!(
                "{} steps exceed the limit of {MAX_SCHEDULE_STEPS}",
                steps.len()
            )));
        }
        let list = EpsList { steps };
        validate_into(&list, &mut Vec::new())?;
        Ok(list)
    }

    /// The paper's schedule as a list: 2.5, 1.5, 1.
    pub fn paper() -> Self {
        EpsList {
            steps: vec![2.5, 1.5, 1.0],
        }
    }

    /// The ε values.
    pub fn steps(&self) -> &[f64] {
        &self.steps
    }
}

impl EpsSchedule for EpsList {
    fn epsilon(&self, step: usize) -> Option<f64> {
        self.steps.get(step).copied()
    }
}

impl FromStr for EpsList {
    type Err = SearchError;

    /// Parses comma-separated numbers (`"2.5,1.5,1"`; spaces allowed).
    fn from_str(s: &str) -> Result<Self, SearchError> {
        let steps = s
            .split(',')
            .map(|t| {
                let t = t.trim();
                t.parse::<f64>().map_err(|_| {
                    SearchError::InvalidSchedule(format!("{t:?} is not a number (in {s:?})"))
                })
            })
            .collect::<Result<Vec<f64>, _>>()?;
        EpsList::new(steps)
    }
}

/// Checks `schedule` and writes its steps into `out` (cleared first; no allocation once warm).
pub(crate) fn validate_into<E: EpsSchedule + ?Sized>(
    schedule: &E,
    out: &mut Vec<f64>,
) -> Result<(), SearchError> {
    out.clear();
    let mut prev = f64::INFINITY;
    for k in 0..=MAX_SCHEDULE_STEPS {
        let Some(e) = schedule.epsilon(k) else { break };
        if k == MAX_SCHEDULE_STEPS {
            return Err(SearchError::InvalidSchedule(format!(
                "more than {MAX_SCHEDULE_STEPS} steps"
            )));
        }
        if !(e.is_finite() && e >= 1.0) {
            return Err(SearchError::InvalidSchedule(format!(
                "step {k}: epsilon {e} is not a finite number >= 1"
            )));
        }
        if e >= prev {
            return Err(SearchError::InvalidSchedule(format!(
                "step {k}: epsilon {e} is not below the previous {prev}"
            )));
        }
        prev = e;
        out.push(e);
    }
    if out.is_empty() {
        return Err(SearchError::InvalidSchedule("no steps".into()));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decrement_ends_exactly_at_end() {
        let d = EpsDecrement::new(2.5, 0.4, 1.0).unwrap();
        let mut v = Vec::new();
        validate_into(&d, &mut v).unwrap();
        assert_eq!(v.len(), 5);
        assert_eq!(*v.last().unwrap(), 1.0);
        assert!((v[3] - 1.3).abs() < 1e-12);
        let one = EpsDecrement::new(1.0, 0.5, 1.0).unwrap();
        validate_into(&one, &mut v).unwrap();
        assert_eq!(v, [1.0]);
        // Floating-point noise must not add a near-duplicate last step.
        let d = EpsDecrement::new(2.0, 0.1, 1.0).unwrap();
        validate_into(&d, &mut v).unwrap();
        assert_eq!(v.len(), 11);
    }

    #[test]
    fn rejects_bad_input() {
        for bad in ["", "2,2", "1,2", "0.5", "nan", "inf,1", "2.5,,1", "x"] {
            assert!(bad.parse::<EpsList>().is_err(), "{bad:?}");
        }
        assert!(EpsDecrement::new(2.0, 0.0, 1.0).is_err());
        assert!(EpsDecrement::new(2.0, -1.0, 1.0).is_err());
        assert!(EpsDecrement::new(2.0, f64::NAN, 1.0).is_err());
        assert!(EpsDecrement::new(0.5, 0.1, 0.2).is_err());
        assert!(EpsDecrement::new(1.0, 0.1, 2.0).is_err());
        assert!(EpsDecrement::new(1e9, 1e-9, 1.0).is_err());
        assert!(EpsList::new(vec![1.0; 2000]).is_err());
    }

    #[derive(Debug)]
    struct Endless;
    impl EpsSchedule for Endless {
        fn epsilon(&self, step: usize) -> Option<f64> {
            Some(1.0 + 1.0 / (step as f64 + 1.0))
        }
    }

    #[test]
    fn endless_schedule_is_an_error_not_a_hang() {
        assert!(matches!(
            validate_into(&Endless, &mut Vec::new()),
            Err(SearchError::InvalidSchedule(_))
        ));
    }
}
