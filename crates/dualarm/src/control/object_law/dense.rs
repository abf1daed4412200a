//! Small dense symmetric systems on the stack (at most [`MAX`] unknowns), for
//! the object laws' information matrices: no heap, so the control step does
//! not allocate. Row-major `n×n` in the first `n²` entries of the slices.

/// The largest system: the object's 2 parameters and both arms' 6.
pub const MAX: usize = 14;

/// Solves `(A + ridge I) x = b` for a symmetric positive semi-definite `A`
/// (`n×n` row-major in `a`) by Cholesky factorisation, in place in `b`
/// (any number of right-hand sides: `b` holds `n` rows of `k` columns,
/// row-major). A pivot that is not positive after the ridge (a direction with
/// no information) is treated as infinite: that unknown is set to 0 and the
/// others are solved without it. Returns the number of such directions.
pub fn solve_spd(a: &[f64], n: usize, ridge: f64, b: &mut [f64], k: usize) -> usize {
    debug_assert!(n <= MAX && a.len() >= n * n && b.len() >= n * k);
    let mut l = [0.0f64; MAX * MAX];
    let mut dropped = [false; MAX];
    let mut count = 0;
    for i in 0..n {
        for j in 0..=i {
            let mut s = a[i * n + j] + if i == j { ridge } else { 0.0 };
            for m in 0..j {
                s -= l[i * MAX + m] * l[j * MAX + m];
            }
            if i == j {
                // the tolerance: rounding of the sums above, relative to the diagonal
                if dropped[i] || s <= 1e-13 * (a[i * n + i].abs() + ridge) || !s.is_finite() {
                    dropped[i] = true;
                    count += 1;
                    l[i * MAX + i] = 1.0;
                } else {
                    l[i * MAX + i] = s.sqrt();
                }
            } else if dropped[j] {
                l[i * MAX + j] = 0.0;
            } else {
                l[i * MAX + j] = s / l[j * MAX + j];
            }
        }
    }
    for c in 0..k {
        // L y = b, then Lᵀ x = y, skipping dropped unknowns
        for i in 0..n {
            if dropped[i] {
                b[i * k + c] = 0.0;
                continue;
            }
            let mut s = b[i * k + c];
            for m in 0..i {
                s -= l[i * MAX + m] * b[m * k + c];
            }
            b[i * k + c] = s / l[i * MAX + i];
        }
        for i in (0..n).rev() {
            if dropped[i] {
                continue;
            }
            let mut s = b[i * k + c];
            for m in i + 1..n {
                s -= l[m * MAX + i] * b[m * k + c];
            }
            b[i * k + c] = s / l[i * MAX + i];
        }
    }
    count
}

/// The smaller eigenvalue of the symmetric 2×2 `[[a, b], [b, c]]`.
pub fn min_eigenvalue_2x2(a: f64, b: f64, c: f64) -> f64 {
    let m = 0.5 * (a + c);
    let d = (0.25 * (a - c) * (a - c) + b * b).sqrt();
    m - d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_positive_definite_system_and_drops_an_empty_direction() {
        // A = [[4, 2, 0], [2, 3, 0], [0, 0, 0]]: the third unknown has no information
        let a = [4.0, 2.0, 0.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0];
        let mut b = [2.0, 1.0, 5.0];
        assert_eq!(solve_spd(&a, 3, 0.0, &mut b, 1), 1);
        // [[4, 2], [2, 3]] x = (2, 1): x = (0.5, 0)
        assert!((b[0] - 0.5).abs() < 1e-15 && b[1].abs() < 1e-15 && b[2] == 0.0, "{b:?}");
        // two right-hand sides at once, with a ridge
        let a = [2.0, 1.0, 1.0, 2.0];
        let mut b = [1.0, 0.0, 0.0, 1.0];
        assert_eq!(solve_spd(&a, 2, 1.0, &mut b, 2), 0);
        // (A + I)⁻¹ = [[3, 1], [1, 3]]⁻¹ = [[3, −1], [−1, 3]] / 8
        let want = [3.0 / 8.0, -1.0 / 8.0, -1.0 / 8.0, 3.0 / 8.0];
        for i in 0..4 {
            assert!((b[i] - want[i]).abs() < 1e-15, "{i}: {}", b[i]);
        }
    }

    #[test]
    fn min_eigenvalue_of_a_2x2() {
        // [[2, 1], [1, 2]]: eigenvalues 1 and 3
        assert!((min_eigenvalue_2x2(2.0, 1.0, 2.0) - 1.0).abs() < 1e-15);
        assert_eq!(min_eigenvalue_2x2(5.0, 0.0, 0.0), 0.0);
    }
}
