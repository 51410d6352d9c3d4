//! How much a scene may expand to: the budget the loader counts against as
//! it reads, through every `<input>` include, so that a small file that
//! includes another many times over (an "include bomb") is refused before
//! anything large is allocated.
//!
//! The defaults are generous (ten million model instances, far more than a
//! course scene or a benchmark grid holds); `cena --max-instances N` raises
//! or lowers them for one run. Each distinct included file is read and
//! parsed once, and what it expands to is counted arithmetically, so a
//! scene that would expand to 10⁸ groups is refused after reading a few
//! kilobytes.

use std::sync::RwLock;

/// The budget a scene is loaded under. Counts are of what the scene
/// expands to with every include spliced in as often as it is named.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Model instances (`<model>` elements, each time its group is included).
    pub max_instances: u64,
    /// Groups (`<group>` elements, likewise).
    pub max_groups: u64,
    /// Lights of the scene.
    pub max_lights: u64,
    /// Catmull-Rom `<point>`s of every timed `<translate>` together.
    pub max_curve_points: u64,
    /// `<point>`s of one timed `<translate>`.
    pub max_points_per_curve: u64,
    /// Bytes of scene files read: the scene and each distinct include, once.
    pub max_bytes: u64,
}

/// The default number of model instances a scene may expand to.
pub const DEFAULT_MAX_INSTANCES: u64 = 10_000_000;

impl Limits {
    /// The built-in budget: 10 million instances, 20 million groups, 100,000
    /// lights, 50 million curve points (1 million in one curve) and 2 GiB of
    /// scene files.
    pub const DEFAULT: Limits = Limits {
        max_instances: DEFAULT_MAX_INSTANCES,
        max_groups: 2 * DEFAULT_MAX_INSTANCES,
        max_lights: 100_000,
        max_curve_points: 50_000_000,
        max_points_per_curve: 1_000_000,
        max_bytes: 2 << 30,
    };

    /// The default budget with `n` instances; the group budget follows (two
    /// groups an instance, at least the default's), the others stay.
    pub fn with_max_instances(n: u64) -> Limits {
        Limits {
            max_instances: n,
            max_groups: n.saturating_mul(2).max(Limits::DEFAULT.max_groups),
            ..Limits::DEFAULT
        }
    }

    /// The budget [`crate::load`] and the other loaders without an explicit
    /// budget use: [`Limits::DEFAULT`] unless [`Limits::set_process_default`]
    /// changed it.
    pub fn process_default() -> Limits {
        match PROCESS_DEFAULT.read() {
            Ok(l) => *l,
            Err(poisoned) => *poisoned.into_inner(),
        }
    }

    /// Sets the budget every later load in this process uses unless given
    /// one (the `cena` binary calls it once from `--max-instances`, so the
    /// viewer's hot reload and every command share it).
    pub fn set_process_default(limits: Limits) {
        match PROCESS_DEFAULT.write() {
            Ok(mut l) => *l = limits,
            Err(poisoned) => *poisoned.into_inner() = limits,
        }
    }
}

impl Default for Limits {
    fn default() -> Self {
        Limits::DEFAULT
    }
}

static PROCESS_DEFAULT: RwLock<Limits> = RwLock::new(Limits::DEFAULT);

/// Where loading a scene spent its time, and what it read and built, for
/// `-v` (`cena` prints it with the other stages: evaluate, upload).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LoadStats {
    /// Reading the scene file and decoding its text.
    pub read: std::time::Duration,
    /// Parsing every file (the scene's and each distinct include's, read
    /// and parsed once) into its groups, counting against the budget.
    pub parse: std::time::Duration,
    /// Building the scene's node arena from the files' groups, the 2021
    /// colour state and the animation tables.
    pub build: std::time::Duration,
    /// Distinct scene files read (the scene and its includes).
    pub files: usize,
    /// Bytes of those files.
    pub bytes: u64,
    /// Nodes (groups) of the built scene, every inclusion of a file
    /// counted.
    pub groups: u64,
    /// Model instances of the built scene (the models of all its nodes),
    /// counted likewise.
    pub instances: u64,
}

/// What a scene (or one file with its includes) expands to.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct Counts {
    pub groups: u64,
    pub instances: u64,
    pub curve_points: u64,
}

impl Counts {
    pub fn add(&mut self, other: Counts) {
        self.groups = self.groups.saturating_add(other.groups);
        self.instances = self.instances.saturating_add(other.instances);
        self.curve_points = self.curve_points.saturating_add(other.curve_points);
    }

    pub fn minus(self, start: Counts) -> Counts {
        Counts {
            groups: self.groups - start.groups,
            instances: self.instances - start.instances,
            curve_points: self.curve_points - start.curve_points,
        }
    }

    /// The first count over its budget: (what, the budget, the count).
    pub fn over(&self, limits: &Limits) -> Option<(&'static str, u64, u64)> {
        if self.instances > limits.max_instances {
            return Some(("model instances", limits.max_instances, self.instances));
        }
        if self.groups > limits.max_groups {
            return Some(("groups", limits.max_groups, self.groups));
        }
        if self.curve_points > limits.max_curve_points {
            return Some(("curve points", limits.max_curve_points, self.curve_points));
        }
        None
    }
}

/// `12345678` as `12,345,678`, for counts in messages.
pub(crate) fn thousands(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thousands_groups_digits() {
        assert_eq!(thousands(0), "0");
        assert_eq!(thousands(999), "999");
        assert_eq!(thousands(1000), "1,000");
        assert_eq!(thousands(10_000_000), "10,000,000");
    }

    #[test]
    fn raising_instances_raises_groups() {
        let l = Limits::with_max_instances(30_000_000);
        assert_eq!(l.max_groups, 60_000_000);
        assert_eq!(
            Limits::with_max_instances(5).max_groups,
            Limits::DEFAULT.max_groups
        );
    }
}
