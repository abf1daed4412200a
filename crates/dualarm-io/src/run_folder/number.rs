//! Numbers as `timeseries.csv` prints them (docs/outputs.md).
//!
//! **Values** ([`write_f64`]): the shortest decimal that reads back as the
//! same `f64` (Schubfach/Żmij, the `zmij` crate), plain for
//! 1e-5 ≤ |v| < 1e16 and in exponent form otherwise (`2.0354531299164366e-7`,
//! `1e+16`), with a whole number written without its `.0` (`0`, `-0`, `3000`).
//! NaN and the infinities are spelled `NaN`, `inf` and `-inf`, as Rust's
//! `Display` spells them and as Python's `float()` and Rust's `str::parse` read
//! them.
//!
//! **Time** ([`StepTime`]): sample k of a run is taken at `t_k = k ⊗ Δt`, the
//! step count times the step rounded to an `f64` (`9 ⊗ 0.001 =
//! 0.009000000000000001`). The `t` column prints instead the exact decimal
//! product of k and the shortest decimal of Δt (`9 × 0.001 = 0.009`), the time
//! the user's `sim.dt` (or the control period) names. It reads back as the
//! `f64` nearest that decimal, which is `t_k` or its neighbour, one unit in
//! the last place away; a time that is not such a step (a loop of one's own,
//! a `Run.from_columns`) is printed as any other value.

/// Appends `v` in the form of the module docs.
#[inline]
pub fn write_f64(out: &mut Vec<u8>, v: f64) {
    // the values a run repeats most (an unused column, a flag), without the formatter
    if v == 0.0 {
        out.extend_from_slice(if v.is_sign_negative() { b"-0" } else { b"0" });
        return;
    }
    if v == 1.0 {
        out.push(b'1');
        return;
    }
    if !v.is_finite() {
        out.extend_from_slice(if v.is_nan() {
            b"NaN"
        } else if v > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
        return;
    }
    let mut buf = zmij::Buffer::new();
    let s = buf.format_finite(v).as_bytes();
    out.extend_from_slice(s.strip_suffix(b".0").unwrap_or(s));
}

/// The decimal `digits × 10^exp10` of a step, and the `f64` step it was read from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepTime {
    /// Δt, s: the time between samples k and k + 1 before recording
    /// (`sim.dt`, or the control period with `controller.rate`).
    step: f64,
    /// Δt's shortest decimal is `digits × 10^exp10`.
    digits: u64,
    exp10: i32,
}

/// The largest step count printed as a decimal product (more: as a plain value).
const MAX_COUNT: f64 = 9_007_199_254_740_992.0; // 2^53

impl StepTime {
    /// The clock of a run stepping by `step` s; None when the step is not a
    /// positive finite number (every time is then printed as a plain value).
    pub fn new(step: f64) -> Option<Self> {
        if !(step.is_finite() && step > 0.0) {
            return None;
        }
        let mut buf = zmij::Buffer::new();
        let (digits, exp10) = parse_decimal(buf.format_finite(step))?;
        Some(Self { step, digits, exp10 })
    }

    /// The step count k with `k ⊗ Δt == t` exactly, if there is one.
    #[inline]
    pub fn count(&self, t: f64) -> Option<u64> {
        let k = (t / self.step).round();
        ((0.0..MAX_COUNT).contains(&k) && k * self.step == t).then_some(k as u64)
    }

    /// Appends `t`: the decimal `k × Δt` when `t = k ⊗ Δt`, else [`write_f64`].
    #[inline]
    pub fn write(&self, out: &mut Vec<u8>, t: f64) {
        match self.count(t) {
            // k < 2^53 and digits < 10^17 < 2^57: the product fits 110 bits
            Some(k) => write_decimal(out, u128::from(k) * u128::from(self.digits), self.exp10),
            None => write_f64(out, t),
        }
    }
}

/// `d × 10^e` from a finite, non-negative number as `zmij` prints it
/// (`0.001`, `1e-7`, `1.2345e+20`, `3.0`).
fn parse_decimal(s: &str) -> Option<(u64, i32)> {
    let (mantissa, exp) = match s.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().ok()?),
        None => (s, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let mut digits: u64 = 0;
    for c in int.bytes().chain(frac.bytes()) {
        digits = digits.checked_mul(10)?.checked_add(u64::from(c.checked_sub(b'0').filter(|d| *d < 10)?))?;
    }
    Some((digits, exp - frac.len() as i32))
}

/// Appends the decimal `n × 10^e` in the notation of [`write_f64`] (plain when
/// its leading digit's exponent lies in [−5, 16), a whole number without a point).
fn write_decimal(out: &mut Vec<u8>, mut n: u128, mut e: i32) {
    if n == 0 {
        out.push(b'0');
        return;
    }
    let mut tmp = [0u8; 40];
    let mut i = tmp.len();
    // u64 arithmetic while the number fits (nearly always: a u128 division is a library call)
    let mut small = u64::try_from(n).ok();
    if let Some(m) = small.as_mut() {
        while *m % 10 == 0 {
            *m /= 10;
            e += 1;
        }
        while *m > 0 {
            i -= 1;
            tmp[i] = b'0' + (*m % 10) as u8;
            *m /= 10;
        }
    } else {
        while n.is_multiple_of(10) {
            n /= 10;
            e += 1;
        }
        while n > 0 {
            i -= 1;
            tmp[i] = b'0' + (n % 10) as u8;
            n /= 10;
        }
    }
    let digits = &tmp[i..];
    let len = digits.len() as i32;
    let lead = len - 1 + e; // the decimal exponent of the leading digit
    if (-5..16).contains(&lead) {
        if e >= 0 {
            out.extend_from_slice(digits);
            out.resize(out.len() + e as usize, b'0');
        } else if lead >= 0 {
            let (whole, frac) = digits.split_at((lead + 1) as usize);
            out.extend_from_slice(whole);
            out.push(b'.');
            out.extend_from_slice(frac);
        } else {
            out.extend_from_slice(b"0.");
            out.resize(out.len() + (-lead - 1) as usize, b'0');
            out.extend_from_slice(digits);
        }
    } else {
        out.push(digits[0]);
        if digits.len() > 1 {
            out.push(b'.');
            out.extend_from_slice(&digits[1..]);
        }
        out.push(b'e');
        if lead >= 0 {
            out.push(b'+');
        }
        out.extend_from_slice(lead.to_string().as_bytes());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f64) -> String {
        let mut out = Vec::new();
        write_f64(&mut out, v);
        String::from_utf8(out).unwrap()
    }

    fn time(step: f64, t: f64) -> String {
        let mut out = Vec::new();
        StepTime::new(step).unwrap().write(&mut out, t);
        String::from_utf8(out).unwrap()
    }

    /// Reads back as the same bits (NaN as a NaN).
    fn round_trips(v: f64) -> bool {
        let back: f64 = text(v).parse().unwrap();
        back.to_bits() == v.to_bits() || (v.is_nan() && back.is_nan())
    }

    #[test]
    fn every_value_reads_back_as_the_same_f64() {
        let mut z = 0x2545_f491_4f6c_dd1du64;
        for _ in 0..1_000_000 {
            // every bit pattern equally likely: all exponents, subnormals, NaNs
            let v = f64::from_bits(dualarm::random::splitmix64(z));
            z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
            assert!(round_trips(v), "{v:e} printed {}", text(v));
        }
        for v in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            5e-324,
            -5e-324,
            2.2250738585072014e-308,
            2.225073858507201e-308,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            1e15,
            1e16,
            1e-5,
            9.999999999999999e-6,
        ] {
            assert!(round_trips(v), "{v:e} printed {}", text(v));
        }
        // a subnormal at every binary exponent
        for k in 0..52 {
            let v = f64::from_bits(1u64 << k);
            assert!(round_trips(v) && round_trips(-v), "2^{k} ulp: {}", text(v));
        }
    }

    #[test]
    fn spellings_are_those_the_readers_accept() {
        assert_eq!([text(f64::NAN), text(f64::INFINITY), text(f64::NEG_INFINITY)], ["NaN", "inf", "-inf"]);
        assert_eq!([text(0.0), text(-0.0), text(1.0), text(3000.0), text(-382.16396327592105)], ["0", "-0", "1", "3000", "-382.16396327592105"]);
        assert_eq!([text(2.0354531299164366e-7), text(1e16), text(1.5e-5)], ["2.0354531299164366e-7", "1e+16", "0.000015"]);
        assert!(text(-0.0).parse::<f64>().unwrap().is_sign_negative());
    }

    #[test]
    fn digits_are_as_few_as_display_s() {
        for z in 7..100_007u64 {
            let v = f64::from_bits(dualarm::random::splitmix64(z));
            if v.is_finite() {
                // as many significant digits as std's shortest form (the digits
                // themselves may differ where the value lies halfway between two)
                let digits = |s: &str| -> usize {
                    let m = s.split('e').next().unwrap();
                    m.chars().filter(char::is_ascii_digit).collect::<String>().trim_matches('0').len()
                };
                assert_eq!(digits(&text(v)), digits(&format!("{v:e}")), "{v:e}");
            }
        }
    }

    #[test]
    fn time_prints_the_step_count_times_the_step() {
        // an independent oracle: k/10^p rounded once reads back as the decimal k × 10^−p
        for (step, p) in [(1e-3, 1e3), (1e-4, 1e4), (5e-4, 1e4 / 5.0), (1e-5, 1e5), (0.5, 2.0)] {
            let clock = StepTime::new(step).unwrap();
            for k in 0..=40_000u64 {
                let t = k as f64 * step;
                assert_eq!(clock.count(t), Some(k));
                let want = format!("{}", k as f64 / p);
                assert_eq!(time(step, t), want, "k = {k}, step {step}");
            }
        }
        assert_eq!(time(1e-3, 9.0 * 1e-3), "0.009");
        assert_ne!(format!("{}", 9.0 * 1e-3), "0.009", "the case the decimal clock exists for");
        // not a step: printed as a plain value
        assert_eq!(time(1e-3, 0.0095), "0.0095");
        assert_eq!(time(1e-3, -1e-3), "-0.001");
        assert_eq!(time(1e-3, f64::NAN), "NaN");
        // a step without a short decimal: k times its shortest decimal, exactly
        let step = 1e-3 / 7.0;
        assert_eq!(StepTime::new(step).unwrap().digits, 14285714285714287);
        assert_eq!(time(step, 3.0 * step), "0.00042857142857142861");
        assert_eq!(time(step, 0.0), "0");
        // a product beyond u64 (exact: 1099511627776 × 14285714285714287 = 15707308968228572842229235712)
        assert_eq!(time(step, (1u64 << 40) as f64 * step), "157073089.68228572842229235712");
        // tiny and huge steps switch to the exponent form as values do
        assert_eq!(time(1e-300, 3e-300), "3e-300");
        assert_eq!(time(1e10, 2e16), "2e+16");
        assert_eq!(time(1e10, 3e15), "3000000000000000");
        assert!(StepTime::new(0.0).is_none() && StepTime::new(f64::NAN).is_none());
    }

    #[test]
    fn a_printed_time_reads_back_within_one_ulp_of_the_step() {
        for step in [1e-3, 1e-4, 1e-3 / 7.0, 2.5e-5, 0.1] {
            for k in (0..1_000_000u64).step_by(997) {
                let t = k as f64 * step;
                let back: f64 = time(step, t).parse().unwrap();
                let ulp = |v: f64, d: i64| f64::from_bits((v.to_bits() as i64 + d) as u64);
                assert!(back == t || back == ulp(t, 1) || back == ulp(t, -1), "k = {k}, step {step}: {t:e} printed {}", time(step, t));
            }
        }
    }
}
