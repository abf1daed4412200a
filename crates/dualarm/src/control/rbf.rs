//! The radial-basis-function network of eqs. (20)–(22): `Δf̂ = Ŵᵀ h(x)`,
//! `h_j(x) = exp(−‖x − c_j‖² / (2 b²))`, with the update `dŴ/dt = Γ h ξᵀ`
//! (eq. 27 with its sign mended, docs/model.md#the-network).
//!
//! The centres lie on the diagonal of the input space, `c_j = v_j (1, …, 1)`,
//! with `v_j` evenly spaced on `[v_min, v_max]` (docs/model.md#the-network). Then the
//! exponent is quadratic in j and `h_{j+1} = h_j ρ_j`, `ρ_{j+1} = ρ_j exp(−n Δ²/b²)`:
//! two `exp` calls per evaluation instead of m. [`RbfNetwork::activations_direct`]
//! is the plain formula, kept to test the recurrence.

use nalgebra::Vector6;

use crate::error::{positive, ParamError};

/// Input dimension n: x = (e, ė) ∈ R⁶.
pub const INPUTS: usize = 6;
/// Output dimension: one torque per joint.
pub const OUTPUTS: usize = 6;

/// A validated RBF network shape and learning rate (no weights: Ŵ is state).
#[derive(Debug, Clone, PartialEq)]
pub struct RbfNetwork {
    nodes: usize,
    v_min: f64,
    spacing: f64,
    width: f64,
    rate: f64,
    /// exp(−n Δ² / b²): the constant ratio of successive ratios.
    rho_step: f64,
}

impl RbfNetwork {
    /// `nodes` m ≥ 1 centres on `[v_min, v_max]` (m = 1: at `v_min`), width
    /// `b > 0`, learning rate `Γ > 0` (reference: 50, −2, 2, 10, 2).
    pub fn new(nodes: usize, v_min: f64, v_max: f64, width: f64, rate: f64) -> Result<Self, ParamError> {
        if nodes == 0 {
            return Err(ParamError::new("controller.rbf.nodes", nodes, "at least 1 node"));
        }
        crate::error::finite("controller.rbf.centre_min", v_min, "")?;
        crate::error::finite("controller.rbf.centre_max", v_max, "")?;
        if v_max < v_min {
            return Err(ParamError::new("controller.rbf.centre_max", v_max, format!("a value >= centre_min = {v_min}")));
        }
        positive("controller.rbf.width", width, "")?;
        positive("controller.rbf.rate", rate, "")?;
        let spacing = if nodes > 1 { (v_max - v_min) / (nodes - 1) as f64 } else { 0.0 };
        let rho_step = (-(INPUTS as f64) * spacing * spacing / (width * width)).exp();
        Ok(Self { nodes, v_min, spacing, width, rate, rho_step })
    }

    /// m, the number of hidden nodes.
    pub fn nodes(&self) -> usize {
        self.nodes
    }
    /// Γ.
    pub fn rate(&self) -> f64 {
        self.rate
    }
    /// Number of weights, m × 6 (Ŵ is m×6, stored row-major: `w[j * 6 + k]`).
    pub fn weight_count(&self) -> usize {
        self.nodes * OUTPUTS
    }
    /// v_j, the position of centre j along the diagonal.
    pub fn centre(&self, j: usize) -> f64 {
        self.v_min + j as f64 * self.spacing
    }

    /// `h(x)` by the plain formula of eq. (20): m calls to `exp`.
    pub fn activations_direct(&self, x: &Vector6<f64>, h: &mut [f64]) {
        let inv = 1.0 / (2.0 * self.width * self.width);
        for (j, hj) in h.iter_mut().enumerate().take(self.nodes) {
            let c = self.centre(j);
            let d2: f64 = x.iter().map(|xi| (xi - c) * (xi - c)).sum();
            *hj = (-d2 * inv).exp();
        }
    }

    /// `h(x)` (eq. 20) into `h[..m]`, by the recurrence along the diagonal.
    /// The recurrence runs in `LANES` interleaved chains (`h_{j+L} = h_j P_j`,
    /// `P_j = ρ_j^L ρ_step^{L(L−1)/2}`, `P_{j+L} = P_j ρ_step^{L²}`), which keeps
    /// the multiplications independent and the rounding chains short.
    pub fn activations(&self, x: &Vector6<f64>, h: &mut [f64]) {
        let inv = 1.0 / (2.0 * self.width * self.width);
        let n = INPUTS as f64;
        let sum: f64 = x.iter().sum();
        let norm2 = x.norm_squared();
        let v0 = self.v_min;
        let e0 = -(norm2 - 2.0 * v0 * sum + n * v0 * v0) * inv;
        let d = self.spacing;
        let d0 = (2.0 * d * sum - n * (2.0 * v0 * d + d * d)) * inv;
        if !(e0 > -600.0 && d0.abs() < 600.0) {
            // far from every centre, or not finite: the plain formula is safe
            self.activations_direct(x, h);
            return;
        }
        let h = &mut h[..self.nodes];
        // the first LANES activations and ratios by the scalar recurrence
        let mut hj = e0.exp();
        let mut ratio = d0.exp();
        let mut lane_h = [0.0; LANES];
        let mut lane_p = [1.0; LANES];
        for l in 0..LANES {
            lane_h[l] = hj;
            for p in lane_p.iter_mut().take(l + 1) {
                *p *= ratio;
            }
            hj *= ratio;
            ratio *= self.rho_step;
        }
        // so far lane_p[l] = ρ_l … ρ_{L−1}; P_l also needs ρ_L … ρ_{L+l−1}
        for (l, p) in lane_p.iter_mut().enumerate().skip(1) {
            let mut r = ratio;
            for _ in 0..l {
                *p *= r;
                r *= self.rho_step;
            }
        }
        let step = self.rho_step.powi((LANES * LANES) as i32);
        let mut chunks = h.chunks_exact_mut(LANES);
        for chunk in &mut chunks {
            chunk.copy_from_slice(&lane_h);
            for l in 0..LANES {
                lane_h[l] *= lane_p[l];
                lane_p[l] *= step;
            }
        }
        let rest = chunks.into_remainder();
        let k = rest.len();
        rest.copy_from_slice(&lane_h[..k]);
    }

    /// `Ŵᵀ h` (eq. 22), a torque per joint. The sum over the m nodes runs in
    /// two interleaved partial sums (even and odd nodes), so that the
    /// additions need not wait on each other, then `s_even + s_odd`.
    pub fn output(&self, w_hat: &[f64], h: &[f64]) -> Vector6<f64> {
        let (mut even, mut odd) = ([0.0; OUTPUTS], [0.0; OUTPUTS]);
        let mut pairs = w_hat[..self.nodes * OUTPUTS].chunks_exact(2 * OUTPUTS);
        let mut hs = h[..self.nodes].chunks_exact(2);
        for (rows, hp) in (&mut pairs).zip(&mut hs) {
            let (a, b) = rows.split_at(OUTPUTS);
            for k in 0..OUTPUTS {
                even[k] += a[k] * hp[0];
                odd[k] += b[k] * hp[1];
            }
        }
        if let (Some(&hj), row) = (hs.remainder().first(), pairs.remainder()) {
            for k in 0..OUTPUTS {
                even[k] += row[k] * hj;
            }
        }
        Vector6::from_fn(|k, _| even[k] + odd[k])
    }

    /// `dŴ/dt = Γ h ξᵀ` into `dw` (row-major like Ŵ).
    pub fn weight_rate(&self, h: &[f64], xi: &Vector6<f64>, dw: &mut [f64]) {
        let xi: [f64; OUTPUTS] = (*xi).into();
        for (row, hj) in dw.chunks_exact_mut(OUTPUTS).zip(&h[..self.nodes]) {
            let g = self.rate * hj;
            for (r, x) in row.iter_mut().zip(&xi) {
                *r = g * x;
            }
        }
    }

    /// The RK4 update of Ŵ over a step of `dt` from its four rank-one stage
    /// rates, `Ŵ ← Ŵ + dt/6 (K₁ + 2 (K₂ + K₃) + K₄)`, `K_k = Γ h_k ξ_kᵀ`
    /// (`h` holds the four stages' activations one after another, m each).
    /// Each entry of K_k is formed as [`RbfNetwork::weight_rate`] forms it and
    /// combined as RK4 combines its stages, so this rounds as RK4 over the
    /// full state would, given the same h_k and ξ_k.
    pub fn advance_rk4(&self, w_hat: &mut [f64], h: &[f64], xi: &[Vector6<f64>; 4], dt: f64) {
        let m = self.nodes;
        let h6 = dt / 6.0;
        let xi: [[f64; OUTPUTS]; 4] = [xi[0].into(), xi[1].into(), xi[2].into(), xi[3].into()];
        let (h1, rest) = h.split_at(m);
        let (h2, rest) = rest.split_at(m);
        let (h3, h4) = rest.split_at(m);
        for ((((row, a), b), c), d) in w_hat.chunks_exact_mut(OUTPUTS).zip(h1).zip(h2).zip(h3).zip(&h4[..m]) {
            let g = [self.rate * a, self.rate * b, self.rate * c, self.rate * d];
            for k in 0..OUTPUTS {
                let (k1, k2, k3, k4) = (g[0] * xi[0][k], g[1] * xi[1][k], g[2] * xi[2][k], g[3] * xi[3][k]);
                row[k] += h6 * (k1 + 2.0 * (k2 + k3) + k4);
            }
        }
    }

    /// `Ŵ ← Ŵ + Σ_k weights[k] Γ h_k ξ_kᵀ` from four rank-one stage rates
    /// (`h` as in [`RbfNetwork::advance_rk4`]; a zero weight skips its stage).
    pub fn advance_combination(&self, w_hat: &mut [f64], h: &[f64], xi: &[Vector6<f64>; 4], weights: &[f64; 4]) {
        let m = self.nodes;
        for (k, (&wk, xi)) in weights.iter().zip(xi).enumerate() {
            if wk == 0.0 {
                continue;
            }
            let g = wk * self.rate;
            let xi: [f64; OUTPUTS] = (*xi).into();
            for (row, hj) in w_hat.chunks_exact_mut(OUTPUTS).zip(&h[k * m..(k + 1) * m]) {
                let c = g * hj;
                for (r, x) in row.iter_mut().zip(&xi) {
                    *r += c * x;
                }
            }
        }
    }

    /// `h · h'`, the dot product of two activation vectors (m each), in four
    /// independent partial sums.
    pub fn activation_dot(&self, h: &[f64], h2: &[f64]) -> f64 {
        let mut s = [0.0; 4];
        let mut a = h[..self.nodes].chunks_exact(4);
        let mut b = h2[..self.nodes].chunks_exact(4);
        for (x, y) in (&mut a).zip(&mut b) {
            for l in 0..4 {
                s[l] += x[l] * y[l];
            }
        }
        let tail: f64 = a.remainder().iter().zip(b.remainder()).map(|(x, y)| x * y).sum();
        (s[0] + s[1]) + (s[2] + s[3]) + tail
    }

    /// The Frobenius norm ‖Ŵ‖, summed in [`OUTPUTS`] independent partial sums
    /// (one per column of Ŵ) so the additions need not wait on each other.
    pub fn weight_norm(w_hat: &[f64]) -> f64 {
        let mut s = [0.0; OUTPUTS];
        let mut rows = w_hat.chunks_exact(OUTPUTS);
        for row in &mut rows {
            for (s, w) in s.iter_mut().zip(row) {
                *s += w * w;
            }
        }
        let tail: f64 = rows.remainder().iter().map(|w| w * w).sum();
        (s.iter().sum::<f64>() + tail).sqrt()
    }
}

/// Number of interleaved chains of the activation recurrence.
const LANES: usize = 4;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weight_norm_is_the_frobenius_norm() {
        for n in [0, 1, 5, 6, 7, 300, 302] {
            let w: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() * 3.0).collect();
            let want = w.iter().map(|v| v * v).sum::<f64>().sqrt();
            assert!((RbfNetwork::weight_norm(&w) - want).abs() <= 1e-14 * want.max(1.0), "n={n}");
        }
    }

    #[test]
    fn output_is_the_plain_sum_over_the_nodes() {
        for m in [1, 2, 3, 4, 5, 7, 8, 50, 51] {
            let net = RbfNetwork::new(m, -2.0, 2.0, 10.0, 2.0).unwrap();
            let w: Vec<f64> = (0..m * OUTPUTS).map(|i| (i as f64 * 0.37).sin() * 3.0).collect();
            let h: Vec<f64> = (0..m).map(|j| (j as f64 * 0.11).cos()).collect();
            let y = net.output(&w, &h);
            for k in 0..OUTPUTS {
                let want: f64 = (0..m).map(|j| w[j * OUTPUTS + k] * h[j]).sum();
                let scale: f64 = (0..m).map(|j| (w[j * OUTPUTS + k] * h[j]).abs()).sum();
                assert!((y[k] - want).abs() <= 1e-14 * scale, "m={m} k={k}: {} vs {want}", y[k]);
            }
        }
    }

    #[test]
    fn recurrence_matches_direct_formula() {
        let net = RbfNetwork::new(50, -2.0, 2.0, 10.0, 2.0).unwrap();
        let mut a = vec![0.0; 50];
        let mut b = vec![0.0; 50];
        for x in [Vector6::zeros(), Vector6::new(0.01, -0.002, 0.3, 1.0, -2.0, 0.5), Vector6::repeat(3.0), Vector6::repeat(-40.0)] {
            net.activations(&x, &mut a);
            net.activations_direct(&x, &mut b);
            for j in 0..50 {
                assert!((a[j] - b[j]).abs() <= 1e-13 * b[j].max(1e-300) + 1e-300, "j={j}: {} vs {}", a[j], b[j]);
            }
        }
        for m in [1, 2, 3, 4, 5, 9] {
            let net = RbfNetwork::new(m, -1.5, 2.5, 3.0, 1.0).unwrap();
            let x = Vector6::new(0.1, -0.2, 0.3, 0.05, 0.0, -0.1);
            net.activations(&x, &mut a[..m]);
            net.activations_direct(&x, &mut b[..m]);
            for j in 0..m {
                assert!((a[j] - b[j]).abs() <= 1e-13 * b[j], "m={m} j={j}: {} vs {}", a[j], b[j]);
            }
        }
        let narrow = RbfNetwork::new(7, -1.0, 3.0, 0.4, 1.0).unwrap();
        let x = Vector6::new(0.5, 0.7, 0.1, 0.9, 0.2, 0.4);
        narrow.activations(&x, &mut a[..7]);
        narrow.activations_direct(&x, &mut b[..7]);
        for j in 0..7 {
            assert!((a[j] - b[j]).abs() <= 1e-12 * b[j] + 1e-300);
        }
    }
}
