//! The grid of a comparison or a sweep, as its arguments write it: varied
//! keys and their values (`--vary` / `--grid KEY=V1,V2,...`), random keys
//! (`--random KEY=uniform(A,B)`), slices (`--shard K/N`), and the [`Plan`]
//! that numbers every run by an index: its settings are computed from the
//! index, so a grid is never held in memory whole and a run's values do not
//! depend on the order runs are taken in (nor on threads or shards). The random
//! values come from a counter-based generator keyed by `(seed, run index)`.

use crate::scenario::ConfigError;

/// One varied key and its values, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// Dotted key.
    pub key: String,
    /// Values, as given (TOML literals or strings).
    pub values: Vec<String>,
}

impl Vary {
    /// Parses `KEY=V1,V2,...`.
    pub fn parse(arg: &str) -> Result<Self, ConfigError> {
        let bad = |message: &str| ConfigError::Argument(format!("--vary `{arg}`: {message}"));
        let (key, list) = arg.split_once('=').ok_or_else(|| bad("expected KEY=V1,V2,... (e.g. --vary controller.kind=paper,eq14)"))?;
        crate::scenario::check_key(key.trim(), &format!("--vary {arg}"))?;
        let values: Vec<String> = split_top_level(list).into_iter().map(|v| v.trim().to_string()).collect();
        if values.iter().any(String::is_empty) {
            return Err(bad("an empty value; expected KEY=V1,V2,... with no empty entries"));
        }
        Ok(Self { key: key.trim().to_string(), values })
    }
}

/// Refuses a key given twice, or a key and a key inside it (`sim` and
/// `sim.dt`): the later would silently override the earlier, and the table
/// would label runs with values they did not get. `flag` names the option
/// in the message (`--vary`, or `--grid`/`--random` for sweeps).
pub fn refuse_repeated_keys(keys: &[String], flag: &str) -> Result<(), ConfigError> {
    let nested = |outer: &str, inner: &str| inner.strip_prefix(outer).is_some_and(|rest| rest.is_empty() || rest.starts_with(['.', '[']));
    for (i, a) in keys.iter().enumerate() {
        for b in &keys[..i] {
            if nested(a, b) || nested(b, a) {
                let what = if a == b { format!("key `{a}` is given twice") } else { format!("keys `{b}` and `{a}` overlap") };
                return Err(ConfigError::Argument(format!("{flag}: {what}; give each key once, with all its values (KEY=V1,V2,...)")));
            }
        }
    }
    Ok(())
}

/// Splits at commas outside brackets, braces and quotes.
fn split_top_level(s: &str) -> Vec<&str> {
    let (mut depth, mut quote, mut start, mut out) = (0i32, None, 0, Vec::new());
    for (i, c) in s.char_indices() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '[' | '{') => depth += 1,
            (None, ']' | '}') => depth -= 1,
            (None, ',') if depth == 0 => {
                out.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

/// Number of combinations of `varies` (the product of their value counts),
/// `None` when it overflows.
pub fn combination_count(varies: &[Vary]) -> Option<usize> {
    varies.iter().try_fold(1usize, |n, v| n.checked_mul(v.values.len()))
}

/// Combination `index` (< [`combination_count`]), the first key varying
/// slowest: a list of (key, value). Computed directly, so a grid is never
/// held in memory whole.
pub fn combination(varies: &[Vary], mut index: usize) -> Vec<(String, String)> {
    let mut out = vec![(String::new(), String::new()); varies.len()];
    for (slot, v) in out.iter_mut().zip(varies).rev() {
        let n = v.values.len();
        *slot = (v.key.clone(), v.values[index % n].clone());
        index /= n;
    }
    out
}

/// Every combination, the first key varying slowest, when there are at most
/// `max` of them.
pub fn combinations(varies: &[Vary], max: usize) -> Result<Vec<Vec<(String, String)>>, ConfigError> {
    let n = combination_count(varies).filter(|&n| n <= max).ok_or_else(|| {
        let counts: Vec<String> = varies.iter().map(|v| v.values.len().to_string()).collect();
        ConfigError::Argument(format!(
            "--vary: {} combinations ({} values); at most {max} runs: use a sweep (`dualarm sweep --grid`) for larger grids",
            counts.join(" x "),
            varies.iter().map(|v| v.key.as_str()).collect::<Vec<_>>().join(", ")
        ))
    })?;
    Ok((0..n).map(|i| combination(varies, i)).collect())
}

/// Longest folder name of a combination, in bytes (file systems allow 255).
pub const MAX_FOLDER_NAME: usize = 120;

/// The folder name of a combination: `kind=eq14_w0=6` (the keys' last
/// segments, or the whole keys when two last segments are the same). A name
/// longer than [`MAX_FOLDER_NAME`] is cut and ends with a hash of the whole
/// name, so it stays a valid folder name and distinct.
pub fn folder_name(combo: &[(String, String)]) -> String {
    let name = full_folder_name(combo);
    if name.len() <= MAX_FOLDER_NAME {
        return name;
    }
    // FNV-1a, 64 bits: stable across runs and platforms
    let hash = name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
    let keep = MAX_FOLDER_NAME - 17;
    let cut = (0..=keep).rev().find(|&i| name.is_char_boundary(i)).unwrap_or(0);
    format!("{}-{hash:016x}", &name[..cut])
}

fn full_folder_name(combo: &[(String, String)]) -> String {
    let last = |k: &str| k.rsplit('.').next().unwrap_or(k).to_string();
    let mut lasts: Vec<String> = combo.iter().map(|(k, _)| last(k)).collect();
    lasts.sort();
    lasts.dedup();
    let short = lasts.len() == combo.len();
    let part = |(k, v): &(String, String)| {
        let v: String = v.chars().filter(|c| !"[]{}\"' ".contains(*c)).collect();
        format!("{}={v}", if short { last(k) } else { k.clone() })
    };
    crate::folder::safe_name(&combo.iter().map(part).collect::<Vec<_>>().join("_"))
}

/// One `--random KEY=uniform(A,B)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Random {
    /// Dotted key.
    pub key: String,
    /// Lower bound A.
    pub low: f64,
    /// Upper bound B (> A).
    pub high: f64,
}

impl Random {
    /// Parses `KEY=uniform(A,B)` with finite A < B.
    pub fn parse(arg: &str) -> Result<Self, ConfigError> {
        let bad = |m: &str| ConfigError::Argument(format!("--random {arg}: {m}"));
        let (key, dist) = arg.split_once('=').ok_or_else(|| bad("expected KEY=uniform(A,B)"))?;
        let key = key.trim();
        crate::scenario::check_key(key, &format!("--random {arg}"))?;
        let inner =
            dist.trim().strip_prefix("uniform(").and_then(|s| s.strip_suffix(')')).ok_or_else(|| bad("expected uniform(A,B), the only distribution"))?;
        let (a, b) = inner.split_once(',').ok_or_else(|| bad("expected uniform(A,B) with two numbers"))?;
        let num = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
        let (Some(low), Some(high)) = (num(a), num(b)) else { return Err(bad("A and B must be finite numbers")) };
        if low >= high {
            return Err(bad(&format!("A = {low} must be less than B = {high}")));
        }
        Ok(Self { key: key.to_string(), low, high })
    }
}

/// `--shard K/N`: the runs whose index is `K − 1` modulo N.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    /// K, 1-based.
    pub k: u64,
    /// N ≥ 1.
    pub n: u64,
}

impl Shard {
    /// Parses `K/N` with 1 ≤ K ≤ N.
    pub fn parse(arg: &str) -> Result<Self, ConfigError> {
        let bad = || ConfigError::Argument(format!("--shard {arg}: expected K/N with 1 <= K <= N, e.g. 2/8"));
        let (k, n) = arg.split_once('/').ok_or_else(bad)?;
        let (k, n): (u64, u64) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Self { k, n })
    }

    /// Whether run `index` belongs to this shard.
    pub fn owns(&self, index: usize) -> bool {
        index as u64 % self.n == self.k - 1
    }
}

// the counter-based generator lives in the library, shared with the simulation's noise streams
pub use dualarm::random::uniform01;

/// Most runs of one sweep: `results.csv` is joined from the journal in
/// memory (about 0.2 kB a row, so at most about 2 GB), and 10⁷ reference runs
/// are about a core-day of simulation. Larger studies are several sweeps.
pub const MAX_RUNS: usize = 10_000_000;

/// Every run of a sweep, by index. Nothing here is proportional to the
/// number of runs: a run's settings are computed from its index.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The grid keys.
    pub grid: Vec<Vary>,
    /// The random keys.
    pub random: Vec<Random>,
    /// Random draws per grid combination.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    combos: usize,
}

impl Plan {
    /// The plan of `grid` × `samples` draws of `random`; refused when it has
    /// more than [`MAX_RUNS`] runs.
    pub fn new(grid: Vec<Vary>, random: Vec<Random>, samples: usize, seed: u64) -> Result<Self, ConfigError> {
        let combos = combination_count(&grid);
        let runs = combos.and_then(|c| c.checked_mul(samples));
        match runs {
            Some(n) if n <= MAX_RUNS => Ok(Self { grid, random, samples, seed, combos: combos.unwrap_or(0) }),
            _ => {
                let counts: Vec<String> = grid.iter().map(|v| v.values.len().to_string()).collect();
                let grid_size = if counts.is_empty() { "1".to_string() } else { counts.join(" x ") };
                Err(ConfigError::Argument(format!(
                    "--samples {samples} x {grid_size} grid combinations is more than {MAX_RUNS} runs, the most one sweep holds; split the study into several sweeps"
                )))
            }
        }
    }

    /// Number of runs.
    pub fn len(&self) -> usize {
        self.combos * self.samples
    }

    /// Whether the plan has no run (a grid key with no value, or no draw).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of grid combinations.
    pub fn combination_count(&self) -> usize {
        self.combos
    }

    /// The varied keys, grid first, as the columns of results.csv.
    pub fn keys(&self) -> Vec<String> {
        self.grid.iter().map(|v| v.key.clone()).chain(self.random.iter().map(|r| r.key.clone())).collect()
    }

    /// The `(key, value)` settings of run `index`: its grid combination
    /// (`index / samples`), then one draw per random key, the value written
    /// with Rust's shortest round-trip form (a TOML float).
    pub fn settings(&self, index: usize) -> Vec<(String, String)> {
        let mut out = combination(&self.grid, index / self.samples);
        let k = self.random.len() as u64;
        for (r, spec) in self.random.iter().enumerate() {
            let u = uniform01(self.seed, index as u64 * k + r as u64);
            let v = spec.low + (spec.high - spec.low) * u;
            out.push((spec.key.clone(), format!("{v:?}")));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_split_at_top_level_commas_only() {
        let v = Vary::parse("sim.initial_offset=[0.01,0,0],[0,0,0]").unwrap();
        assert_eq!(v.values, ["[0.01,0,0]", "[0,0,0]"]);
        let v = Vary::parse("name=\"a,b\",c").unwrap();
        assert_eq!(v.values, ["\"a,b\"", "c"]);
        assert!(Vary::parse("controller.kind").is_err());
        assert!(Vary::parse("controller.kind=paper,,eq14").is_err());
    }

    #[test]
    fn every_combination_once_first_key_slowest() {
        let v = [Vary::parse("sim.dt=1,2").unwrap(), Vary::parse("name=x,y,z").unwrap()];
        let c = combinations(&v, 6).unwrap();
        assert!(combinations(&v, 5).is_err());
        let pair = |k: &str, v: &str| (k.to_string(), v.to_string());
        assert_eq!(c.len(), 6);
        assert_eq!(c[0], [pair("sim.dt", "1"), pair("name", "x")]);
        assert_eq!(c[1], [pair("sim.dt", "1"), pair("name", "y")]);
        assert_eq!(c[5], [pair("sim.dt", "2"), pair("name", "z")]);
    }

    #[test]
    fn a_key_varied_twice_or_nested_is_refused() {
        let keys = |k: &[&str]| k.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let e = refuse_repeated_keys(&keys(&["object.mass", "sim.dt", "object.mass"]), "--vary").unwrap_err().to_string();
        assert!(e.contains("`object.mass` is given twice"), "{e}");
        assert!(refuse_repeated_keys(&keys(&["sim", "sim.dt"]), "--vary").is_err());
        assert!(refuse_repeated_keys(&keys(&["arms.left.links", "arms.left.links[1].mass"]), "--vary").is_err());
        refuse_repeated_keys(&keys(&["sim.dt", "sim.duration", "object.mass"]), "--vary").unwrap();
    }

    #[test]
    fn long_values_make_bounded_distinct_folder_names() {
        let a = folder_name(&[("name".into(), "x".repeat(5000))]);
        let b = folder_name(&[("name".into(), format!("{}y", "x".repeat(5000)))]);
        assert!(a.len() <= MAX_FOLDER_NAME && b.len() <= MAX_FOLDER_NAME, "{a}");
        assert_ne!(a, b);
        let c = folder_name(&[("name".into(), "é".repeat(200))]);
        assert!(c.len() <= MAX_FOLDER_NAME);
    }

    #[test]
    fn folder_names_use_short_keys_unless_ambiguous() {
        assert_eq!(folder_name(&[("controller.kind".into(), "eq14".into()), ("controller.rbf.w0".into(), "6".into())]), "kind=eq14_w0=6");
        assert_eq!(
            folder_name(&[("arms.left.base".into(), "[0,1]".into()), ("arms.right.base".into(), "[1,1]".into())]),
            "arms.left.base=0,1_arms.right.base=1,1"
        );
    }

    #[test]
    fn run_counts_are_bounded_before_anything_is_allocated() {
        let grid = vec![Vary::parse("controller.kind=paper,eq14").unwrap()];
        let e = Plan::new(grid.clone(), vec![], 10_000_000_000, 0).unwrap_err().to_string();
        assert!(e.contains("--samples 10000000000") && e.contains("10000000"), "{e}");
        assert!(Plan::new(grid.clone(), vec![], usize::MAX, 0).is_err());
        let p = Plan::new(grid, vec![], MAX_RUNS / 2, 0).unwrap();
        assert_eq!(p.len(), MAX_RUNS);
        assert_eq!(p.settings(MAX_RUNS - 1), [("controller.kind".to_string(), "eq14".to_string())]);
    }

    #[test]
    fn bad_arguments_name_the_problem() {
        assert!(Random::parse("model.deviation=uniform(0.3,0.1)").unwrap_err().to_string().contains("less than"));
        assert!(Random::parse("model.deviation=normal(0,1)").unwrap_err().to_string().contains("uniform(A,B)"));
        assert!(Shard::parse("3/2").is_err() && Shard::parse("0/2").is_err() && Shard::parse("x").is_err());
        assert_eq!(Shard::parse("2/3").unwrap(), Shard { k: 2, n: 3 });
    }
}
