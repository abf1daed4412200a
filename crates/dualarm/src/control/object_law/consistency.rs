//! Physical consistency of the planar object's parameters (M, J), kept by
//! projection (docs/model.md#physical-consistency).
//!
//! A planar rigid body of mass M whose mass lies inside its box (L × h,
//! centred on the centre of mass) has `0 < J ≤ M R²`, R² = (L² + h²)/4 the
//! box's half-diagonal squared: J = ∫ ρ |x|² ≤ R² ∫ ρ = M R² (the planar case
//! of the pseudo-inertia condition of P. M. Wensing, S. Kim and J.-J. E.
//! Slotine, "Linear matrix inequalities for physically consistent inertial
//! parameter identification", IEEE RA-L 3(1), 2018). The set
//!
//! ```text
//! K = { M ≥ M_min,  J ≥ J_min,  J ≤ R² M }     (M_min, J_min: 10⁻³ of the nominal)
//! ```
//!
//! is convex. The projections below are taken in the metric of the law that
//! calls them ([`Metric`]: a gradient law's own gain, or the information of a
//! least-squares one), so a projected law still descends its own cost
//! (Ioannou & Sun, *Robust Adaptive Control*, 1996, §4.4: the projection must
//! use the adaptation gain's metric); coordinates are relative to the nominal
//! values (M/M₀, J/J₀), so kilograms and kg m² weigh alike by default.

use nalgebra::{Matrix2, Vector2};

/// A symmetric positive-definite 2×2 metric on (M, J), in absolute units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metric(pub Matrix2<f64>);

impl Metric {
    /// The metric of relative errors, diag(1/M₀², 1/J₀²) (the default).
    pub fn relative(set: &ConsistentSet) -> Self {
        Metric(Matrix2::new(1.0 / (set.scale.x * set.scale.x), 0.0, 0.0, 1.0 / (set.scale.y * set.scale.y)))
    }

    /// In the relative coordinates x = σ/scale: D G D.
    fn relative_form(&self, scale: &Vector2<f64>) -> Matrix2<f64> {
        let d = Matrix2::from_diagonal(scale);
        d * self.0 * d
    }
}

/// The consistent set K of (M, J) for one object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConsistentSet {
    /// (M₀, J₀): the scales (the controller's nominal object).
    scale: Vector2<f64>,
    /// R², m²: J ≤ R² M.
    radius2: f64,
}

/// The lower bounds as a fraction of the nominal values.
pub const FLOOR: f64 = 1e-3;

impl ConsistentSet {
    /// The set for a nominal object `(M₀, J₀)` in a box of `width` × `height`.
    pub fn new(nominal: Vector2<f64>, width: f64, height: f64) -> Self {
        Self { scale: nominal, radius2: 0.25 * (width * width + height * height) }
    }

    /// The three half-planes `a · x ≤ b` in relative coordinates x = (M/M₀, J/J₀).
    fn planes(&self) -> [(Vector2<f64>, f64); 3] {
        let k = self.radius2 * self.scale.x / self.scale.y;
        [(Vector2::new(-1.0, 0.0), -FLOOR), (Vector2::new(0.0, -1.0), -FLOOR), (Vector2::new(-k, 1.0), 0.0)]
    }

    fn inside(&self, x: &Vector2<f64>, tol: f64) -> bool {
        self.planes().iter().all(|(a, b)| a.dot(x) <= b + tol)
    }

    /// Whether (M, J) lies in K.
    pub fn contains(&self, sigma: &Vector2<f64>) -> bool {
        self.inside(&sigma.component_div(&self.scale), 0.0)
    }

    /// The nearest point of K to `sigma` in the metric `metric`.
    pub fn project(&self, sigma: &Vector2<f64>, metric: &Metric) -> Vector2<f64> {
        let x = sigma.component_div(&self.scale);
        if self.inside(&x, 0.0) {
            return *sigma;
        }
        let g = metric.relative_form(&self.scale);
        let g_inv = g.try_inverse().unwrap_or_else(Matrix2::identity);
        let planes = self.planes();
        let mut best = Vector2::new(1.0, 1.0);
        let mut best_d = f64::INFINITY;
        let mut consider = |c: Vector2<f64>| {
            let e = c - x;
            let d = e.dot(&(g * e));
            if d < best_d && self.inside(&c, 1e-12) {
                best = c;
                best_d = d;
            }
        };
        for (a, b) in &planes {
            // the G-nearest point of the line a·c = b: c = x − G⁻¹a (a·x − b)/(aᵀG⁻¹a)
            let ga = g_inv * a;
            consider(x - ga * ((a.dot(&x) - b) / a.dot(&ga)));
        }
        for i in 0..3 {
            for j in i + 1..3 {
                let ((a, b), (c, d)) = (planes[i], planes[j]);
                let det = a.x * c.y - a.y * c.x;
                if det.abs() > 1e-15 {
                    consider(Vector2::new((b * c.y - a.y * d) / det, (a.x * d - b * c.x) / det));
                }
            }
        }
        best.component_mul(&self.scale)
    }

    /// The outward normals (in absolute units) of the faces of K that `sigma` lies on.
    pub fn active_normals(&self, sigma: &Vector2<f64>) -> impl Iterator<Item = Vector2<f64>> + '_ {
        let x = sigma.component_div(&self.scale);
        // a · x ≤ b in relative coordinates is (a ⊘ scale) · σ ≤ b in absolute ones
        self.planes().into_iter().filter(move |(a, b)| a.dot(&x) >= b - 1e-12).map(move |(a, _)| a.component_div(&self.scale))
    }

    /// The rate `rate` at `sigma` with its outward part removed on every
    /// active face, in the metric `metric` (the projection of a
    /// continuous-time law onto K's tangent cone).
    pub fn project_rate(&self, sigma: &Vector2<f64>, rate: &Vector2<f64>, metric: &Metric) -> Vector2<f64> {
        let x = sigma.component_div(&self.scale);
        let mut v = rate.component_div(&self.scale);
        let g_inv = metric.relative_form(&self.scale).try_inverse().unwrap_or_else(Matrix2::identity);
        let planes = self.planes();
        let active = planes.map(|(a, b)| a.dot(&x) >= b - 1e-12);
        for _ in 0..2 {
            for (i, (a, _)) in planes.iter().enumerate() {
                if active[i] && a.dot(&v) > 0.0 {
                    let ga = g_inv * a;
                    v -= ga * (a.dot(&v) / a.dot(&ga));
                }
            }
        }
        // two faces active and still pointing out of one: the vertex holds
        if planes.iter().enumerate().any(|(i, (a, _))| active[i] && a.dot(&v) > 1e-12 * v.norm()) {
            v = Vector2::zeros();
        }
        v.component_mul(&self.scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set() -> ConsistentSet {
        // the reference object: 1 kg, 0.5 × 0.5 m, J = 1/24 kg m²; R² = 0.125 m²
        ConsistentSet::new(Vector2::new(1.0, 1.0 / 24.0), 0.5, 0.5)
    }

    #[test]
    fn a_consistent_body_is_left_alone_and_the_box_bound_holds() {
        let k = set();
        let s = Vector2::new(2.0, 0.08);
        assert_eq!(k.project(&s, &Metric::relative(&k)), s);
        // J = M R² is the largest a body in its box can have
        assert!(k.contains(&Vector2::new(1.0, 0.125)));
        assert!(!k.contains(&Vector2::new(1.0, 0.126)));
    }

    #[test]
    fn projections_land_in_the_set_at_the_nearest_point_of_their_metric() {
        let k = set();
        let metrics = [Metric::relative(&k), Metric(Matrix2::new(40.0, 25.0, 25.0, 900.0)), Metric(Matrix2::new(1.0, 0.0, 0.0, 1e4))];
        for m in &metrics {
            for s in [Vector2::new(-0.5, 0.02), Vector2::new(1.0, -0.01), Vector2::new(-1.0, -1.0), Vector2::new(0.1, 0.5), Vector2::new(3.0, 1.0)] {
                let p = k.project(&s, m);
                assert!(k.inside(&p.component_div(&k.scale), 1e-12), "{s} -> {p}");
                // no point of a fine grid of K is nearer in the metric
                let dist = |c: Vector2<f64>| (c - s).dot(&(m.0 * (c - s)));
                let d = dist(p);
                for i in 0..60 {
                    for j in 0..60 {
                        let c = Vector2::new(i as f64 * 0.05, j as f64 * 0.005);
                        if k.contains(&c) {
                            assert!(dist(c) >= d * (1.0 - 1e-9) - 1e-15, "{s}: {c} is nearer than {p}");
                        }
                    }
                }
            }
        }
        // M below its floor: moved up to the floor, J kept (relative metric)
        let p = k.project(&Vector2::new(-0.5, 1e-4), &metrics[0]);
        assert!((p.x - FLOOR).abs() < 1e-15, "{p}");
    }

    #[test]
    fn the_rate_projection_keeps_inward_rates_and_stops_outward_ones() {
        let k = set();
        let rel = Metric::relative(&k);
        // at M = M_min pointing further down: stopped; pointing up: kept
        assert_eq!(k.project_rate(&Vector2::new(FLOOR, 0.01), &Vector2::new(-1.0, 0.0), &rel), Vector2::zeros());
        assert_eq!(k.project_rate(&Vector2::new(FLOOR, 0.0001), &Vector2::new(1.0, 0.0), &rel), Vector2::new(1.0, 0.0));
        // inside: unchanged
        assert_eq!(k.project_rate(&Vector2::new(1.0, 0.04), &Vector2::new(-3.0, 2.0), &rel), Vector2::new(-3.0, 2.0));
        // on J = R² M pushing J up: only the tangent part remains, in any metric
        let edge = Vector2::new(1.0, 0.125);
        for m in [rel, Metric(Matrix2::new(40.0, 25.0, 25.0, 900.0))] {
            let r = k.project_rate(&edge, &Vector2::new(0.0, 1.0), &m);
            assert!(r.y <= 0.125 * r.x + 1e-12, "{r}");
            // and the projected rate is no longer than the rate in the metric (a descent direction stays one)
            assert!(r.dot(&(m.0 * r)) <= m.0[(1, 1)] + 1e-12);
        }
    }
}
