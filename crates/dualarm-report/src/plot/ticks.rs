//! Axis ticks: round steps (1, 2, 5 × 10^k), one power of ten per axis moved
//! into the axis name ("e_x [10⁻³ m]"), and as many decimals as the step
//! needs, so the labels of one axis are distinct and in one format.

/// The ticks of one axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Ticks {
    /// The tick positions, in data units, increasing.
    pub values: Vec<f64>,
    /// Their labels, after dividing by 10^exponent.
    pub labels: Vec<String>,
    /// The power of ten shared by the axis (0: none).
    pub exponent: i32,
    /// Decimals of every label.
    pub decimals: usize,
}

/// A round step near `span / target`: 1, 2 or 5 × 10^k.
pub fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let k = raw.log10().floor();
    let base = 10f64.powf(k);
    let m = raw / base;
    let f = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    // f × 10^k written as a decimal and read back: no float noise in the step
    format!("{:.0e}", f * base).parse().unwrap_or(f * base)
}

/// The axis' power of ten: 0 when the largest tick is in [0.01, 10⁴), else
/// the multiple of 3 at or below its order of magnitude (engineering form).
fn exponent_of(largest: f64) -> i32 {
    if largest == 0.0 || (1e-2..1e4).contains(&largest) {
        0
    } else {
        (largest.log10().floor() as i32).div_euclid(3) * 3
    }
}

/// Ticks of the range `[lo, hi]` (lo < hi), about `target` of them.
pub fn ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let step = nice_step(hi - lo, target);
    let k0 = (lo / step).ceil() as i64;
    let k1 = (hi / step).floor() as i64;
    let eps = 1e-9 * step;
    let ks: Vec<i64> = (k0 - 1..=k1.max(k0) + 1).filter(|&k| (lo - eps..=hi + eps).contains(&(k as f64 * step))).collect();
    let values: Vec<f64> = ks.iter().map(|&k| (k as f64 * step).clamp(lo, hi)).collect();
    let largest = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let exponent = exponent_of(largest);
    let scaled_step = step / 10f64.powi(exponent);
    let mut decimals = (-(scaled_step.log10() + 1e-6).floor()).max(0.0) as usize;
    loop {
        let labels: Vec<String> = ks.iter().map(|&k| label(k as f64 * step, exponent, decimals)).collect();
        let mut sorted = labels.clone();
        sorted.dedup();
        if sorted.len() == labels.len() || decimals >= 15 {
            return Ticks { values, labels, exponent, decimals };
        }
        decimals += 1;
    }
}

/// `v / 10^exponent` with `decimals` decimals, without a minus sign on zero.
pub fn label(v: f64, exponent: i32, decimals: usize) -> String {
    let s = format!("{:.decimals$}", v / 10f64.powi(exponent));
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// `10⁻³`: ten to the power `e` in superscript digits.
pub fn power_of_ten(e: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if e < 0 {
        s.push('⁻');
    }
    for d in e.unsigned_abs().to_string().chars() {
        s.push(SUP[d.to_digit(10).unwrap_or(0) as usize]);
    }
    s
}

/// The axis name with the shared power of ten put before its unit:
/// "e_x [m]" → "e_x [10⁻³ m]", "ratio [-]" → "ratio [10³]", "x" → "x [×10³]".
pub fn with_exponent(name: &str, exponent: i32) -> String {
    if exponent == 0 {
        return name.to_string();
    }
    let p = power_of_ten(exponent);
    match (name.rfind('['), name.ends_with(']')) {
        (Some(i), true) => {
            let unit = &name[i + 1..name.len() - 1];
            if unit.trim() == "-" || unit.trim().is_empty() {
                format!("{}[{p}]", &name[..i])
            } else {
                format!("{}[{p} {unit}]", &name[..i])
            }
        }
        _ => format!("{name} [×{p}]"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distinct(t: &Ticks) -> bool {
        let mut l = t.labels.clone();
        l.sort();
        l.dedup();
        l.len() == t.labels.len()
    }

    #[test]
    fn labels_are_distinct_with_one_exponent() {
        let ranges =
            [(0.0014, 0.00145), (-1.4e-20, 7.1e-3), (0.0, 3.0), (-45.0, 12.0), (1.2e-10, 1.9e-10), (0.999_999, 1.000_001), (-5e5, 5e6), (2.0, 2.0 + 1e-9)];
        for (lo, hi) in ranges {
            let t = ticks(lo, hi, 6);
            assert!(t.values.len() >= 2, "{lo}..{hi}: {t:?}");
            assert!(distinct(&t), "{lo}..{hi}: {t:?}");
            assert!(t.values.iter().all(|v| (lo..=hi).contains(v)), "{lo}..{hi}: {t:?}");
            // one format: the same number of decimals on every label
            for l in &t.labels {
                let d = l.split_once('.').map_or(0, |(_, f)| f.len());
                assert_eq!(d, t.decimals, "{lo}..{hi}: {l}");
                assert!(l.parse::<f64>().is_ok() && !l.contains('e'), "{l}");
            }
        }
        assert_eq!(ticks(-1.4e-20, 7.1e-3, 6).exponent, -3);
        assert_eq!(ticks(0.0, 3.0, 6).labels, ["0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0"]);
    }

    #[test]
    fn the_exponent_goes_before_the_unit() {
        assert_eq!(with_exponent("e_x [m]", -3), "e_x [10⁻³ m]");
        assert_eq!(with_exponent("|λ_i| / f_i [-]", 3), "|λ_i| / f_i [10³]");
        assert_eq!(with_exponent("mass", -12), "mass [×10⁻¹²]");
        assert_eq!(with_exponent("t [s]", 0), "t [s]");
        assert_eq!(label(-0.0001, 0, 2), "0.00");
    }
}
