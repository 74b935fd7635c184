//! How much memory this process may use: the operating-system probing behind the CLI's
//! default `--max-cells` and the worker count of `adfa scen` (the library crates do no
//! probing of their own).
//!
//! The limit is the smallest of the cgroup memory limit (v2 `memory.max`, v1
//! `memory.limit_in_bytes`), the address-space limit (`RLIMIT_AS`, read from
//! `/proc/self/limits`) and physical memory (`MemTotal`). What is still free is that limit
//! less what is in use against it (cgroup `memory.current` / `memory.usage_in_bytes`, the
//! process's `VmSize`, physical `MemAvailable`). Everything is read from `/proc` and
//! `/sys/fs/cgroup`; what cannot be read counts as unlimited.

use std::path::PathBuf;

/// One memory constraint: its limit and what is in use against it (bytes).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Constraint {
    /// The limit.
    pub limit: u64,
    /// In use now (0 when unknown).
    pub used: u64,
}

impl Constraint {
    /// What is left under this constraint.
    pub fn free(&self) -> u64 {
        self.limit.saturating_sub(self.used)
    }
}

/// The memory constraints of this process, as far as they can be read.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct MemoryInfo {
    /// Physical memory: `MemTotal`, in use `MemTotal − MemAvailable`.
    pub physical: Option<Constraint>,
    /// The cgroup's memory limit and usage.
    pub cgroup: Option<Constraint>,
    /// The address-space limit (`RLIMIT_AS`) and this process's `VmSize`.
    pub address_space: Option<Constraint>,
}

impl MemoryInfo {
    /// Reads the constraints now.
    pub fn probe() -> Self {
        MemoryInfo {
            physical: physical(),
            cgroup: cgroup(),
            address_space: address_space(),
        }
    }

    /// The smallest limit, if any is known.
    pub fn limit(&self) -> Option<u64> {
        self.all().map(|c| c.limit).min()
    }

    /// The least memory still free under any constraint, if any is known.
    pub fn free(&self) -> Option<u64> {
        self.all().map(|c| c.free()).min()
    }

    fn all(&self) -> impl Iterator<Item = Constraint> {
        [self.physical, self.cgroup, self.address_space]
            .into_iter()
            .flatten()
    }
}

/// Reads a `key: value kB` line of a `/proc` status-like file, in bytes.
fn kib_field(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let mut fields = line[key.len()..].split_ascii_whitespace();
    let value: u64 = fields.next()?.parse().ok()?;
    match fields.next() {
        Some("kB") => value.checked_mul(1024),
        _ => None,
    }
}

fn physical() -> Option<Constraint> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let total = kib_field(&text, "MemTotal:")?;
    let available = kib_field(&text, "MemAvailable:").unwrap_or(total);
    Some(Constraint {
        limit: total,
        used: total.saturating_sub(available),
    })
}

/// A cgroup limit file: a number, or `max` / an absurd value for none.
fn limit_file(path: PathBuf) -> Option<u64> {
    let text = std::fs::read_to_string(path).ok()?;
    let v: u64 = text.trim().parse().ok()?;
    // cgroup v1 reports "unlimited" as a page-rounded i64::MAX.
    (v < (1 << 60)).then_some(v)
}

fn number_file(path: PathBuf) -> u64 {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|t| t.trim().parse().ok())
        .unwrap_or(0)
}

fn cgroup() -> Option<Constraint> {
    let own = std::fs::read_to_string("/proc/self/cgroup").unwrap_or_default();
    let root = PathBuf::from("/sys/fs/cgroup");
    let mut found: Vec<Constraint> = Vec::new();
    for line in own.lines() {
        let mut parts = line.splitn(3, ':');
        let (_, controllers, path) = match (parts.next(), parts.next(), parts.next()) {
            (Some(a), Some(b), Some(c)) => (a, b, c.trim_start_matches('/')),
            _ => continue,
        };
        if controllers.is_empty() {
            // cgroup v2 (unified hierarchy).
            for base in [root.join(path), root.join("unified").join(path)] {
                if let Some(limit) = limit_file(base.join("memory.max")) {
                    let used = number_file(base.join("memory.current"));
                    found.push(Constraint { limit, used });
                }
            }
        } else if controllers.split(',').any(|c| c == "memory") {
            for base in [root.join("memory").join(path), root.join("memory")] {
                if let Some(limit) = limit_file(base.join("memory.limit_in_bytes")) {
                    let used = number_file(base.join("memory.usage_in_bytes"));
                    found.push(Constraint { limit, used });
                    break;
                }
            }
        }
    }
    found.into_iter().min_by_key(Constraint::free)
}

fn address_space() -> Option<Constraint> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = limits
        .lines()
        .find(|l| l.starts_with("Max address space"))?;
    let soft = line["Max address space".len()..]
        .split_ascii_whitespace()
        .next()?;
    let limit: u64 = soft.parse().ok()?; // "unlimited" does not parse: no constraint
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    Some(Constraint {
        limit,
        used: kib_field(&status, "VmSize:").unwrap_or(0),
    })
}

/// Share of the free memory a run plans to use (the rest is slack for what the estimate
/// does not count: allocator overhead, stacks, output).
pub const SAFETY_NUMERATOR: u64 = 3;
/// See [`SAFETY_NUMERATOR`].
pub const SAFETY_DENOMINATOR: u64 = 4;

/// The default memory budget of a run (bytes): three quarters of what is free under the
/// tightest constraint, or `None` when nothing can be read.
pub fn default_budget() -> Option<u64> {
    MemoryInfo::probe()
        .free()
        .map(|f| f / SAFETY_DENOMINATOR * SAFETY_NUMERATOR)
}

/// The default `--max-cells`: a quarter of the tightest memory limit at
/// 32 bytes (`adfa_grid_maps::limits::BYTES_PER_CELL`) per cell (at least 2²⁰ cells), or the map crate's
/// fallback when no limit can be read.
pub fn default_limits() -> adfa_grid_maps::Limits {
    match MemoryInfo::probe().limit() {
        Some(bytes) => {
            let l = adfa_grid_maps::Limits::for_memory(bytes / 4);
            adfa_grid_maps::Limits::new(l.max_cells.max(1 << 20))
        }
        None => adfa_grid_maps::Limits::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_parse() {
        let t = "MemTotal:       24683520 kB\nMemAvailable:    1000 kB\n";
        assert_eq!(kib_field(t, "MemTotal:"), Some(24683520 * 1024));
        assert_eq!(kib_field(t, "MemAvailable:"), Some(1000 * 1024));
        assert_eq!(kib_field(t, "Nope:"), None);
        let c = Constraint {
            limit: 10,
            used: 15,
        };
        assert_eq!(c.free(), 0);
        let info = MemoryInfo::probe();
        if let (Some(l), Some(f)) = (info.limit(), info.free()) {
            assert!(f <= l);
        }
    }
}
