//! The grasp matrix of two 6-D grasps and its pseudo-inverse
//! (docs/spatial-cooperation.md#the-grasp): in the plane it is the paper's E
//! (eq. 4) and gives its E⁺ (eq. 7) and internal force; G⁺ is a right
//! inverse; internal wrenches (null G) produce no net wrench (Lemma 1 in 3-D).

use dualarm::grasp::Grasp;
use dualarm::linalg::SinCos;
use dualarm_coop::grasp::{distribute, grasp_line, grasp_matrix, squeeze_and_twist, twist_map, wrench_at_centre};
use nalgebra::{SMatrix, Vector3, Vector6};

/// A small deterministic generator (xorshift) for the sampled cases.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn vector(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(-scale, scale), self.uniform(-scale, scale), self.uniform(-scale, scale))
    }
}

fn stack(w: &[Vector6<f64>; 2]) -> SMatrix<f64, 12, 1> {
    let mut s = SMatrix::<f64, 12, 1>::zeros();
    s.fixed_rows_mut::<6>(0).copy_from(&w[0]);
    s.fixed_rows_mut::<6>(6).copy_from(&w[1]);
    s
}

/// The planar contact forces `(f_1, λ_1, f_2, λ_2)` as 3-D grasp wrenches
/// (forces in the plane, no moments): the force of contact i on the object is
/// `−(−1)^i f_i u − λ_i n` (docs/model.md#the-grasp-maps).
fn planar_to_spatial(theta: f64) -> SMatrix<f64, 12, 4> {
    let (s, c) = theta.sin_cos();
    let (u, n) = (Vector3::new(c, s, 0.0), Vector3::new(-s, c, 0.0));
    let mut t = SMatrix::<f64, 12, 4>::zeros();
    t.fixed_view_mut::<3, 1>(0, 0).copy_from(&u);
    t.fixed_view_mut::<3, 1>(0, 1).copy_from(&(-n));
    t.fixed_view_mut::<3, 1>(6, 2).copy_from(&(-u));
    t.fixed_view_mut::<3, 1>(6, 3).copy_from(&(-n));
    t
}

/// The planar rows (f_x, f_y, n_z) of a 6-D wrench.
fn planar_rows() -> SMatrix<f64, 3, 6> {
    let mut p = SMatrix::<f64, 3, 6>::zeros();
    p[(0, 0)] = 1.0;
    p[(1, 1)] = 1.0;
    p[(2, 5)] = 1.0;
    p
}

#[test]
fn in_the_plane_the_grasp_matrix_is_the_papers_e_and_its_pseudo_inverse_e_plus() {
    let mut rng = Rng(0x5eed_1234_abcd_ef01);
    for _ in 0..200 {
        let (half, y1, y2, theta) = (rng.uniform(0.05, 0.5), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-3.0, 3.0));
        let planar = Grasp::new(half, [y1, y2], [0.0, std::f64::consts::PI]);
        let sc = SinCos::of(theta);
        let r2 = planar.contact_offset(0, sc);
        let r = [Vector3::new(r2.x, r2.y, 0.0), {
            let b = planar.contact_offset(1, sc);
            Vector3::new(b.x, b.y, 0.0)
        }];
        let (p, t) = (planar_rows(), planar_to_spatial(theta));
        let e = p * grasp_matrix(&r) * t;
        let e_paper = planar.grasp_matrix(sc);
        assert!((e - e_paper).abs().max() < 1e-15, "{e} vs {e_paper}");
        // E⁺ of the reduced G (the least-norm planar forces) is the paper's E⁺
        let e_pinv = e.transpose() * (e * e.transpose()).try_inverse().unwrap();
        assert!((e_pinv - planar.grasp_matrix_pinv(sc)).abs().max() < 1e-12);
        // the paper's internal force is the 3-D squeeze along the grasp line
        let f_int = t * planar.internal_force();
        let d = grasp_line(&r);
        let s = f_int.fixed_rows::<3>(0).dot(&d);
        let sq = stack(&squeeze_and_twist(&d, s, 0.0));
        assert!((f_int - sq).norm() < 1e-14, "{f_int} vs {sq}");
        // and the paper's E⁺ distribution is a valid 3-D one
        let fz = Vector3::new(rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), rng.uniform(-5.0, 5.0));
        let w = t * (planar.grasp_matrix_pinv(sc) * fz);
        let net = grasp_matrix(&r) * w;
        assert!((p * net - fz).norm() < 1e-12 && net[2].abs() + net[3].abs() + net[4].abs() < 1e-15);
    }
}

#[test]
fn the_pseudo_inverse_is_a_least_norm_right_inverse_and_internal_wrenches_move_nothing() {
    let mut rng = Rng(0x0dd_ba11);
    for _ in 0..500 {
        let r = [rng.vector(0.3), rng.vector(0.3)];
        if (r[1] - r[0]).norm() < 1e-2 {
            continue;
        }
        let g = grasp_matrix(&r);
        // G = [W_1ᵀ W_2ᵀ] moves each grasp's wrench to the centre
        let w = [Vector6::from_fn(|_, _| rng.uniform(-10.0, 10.0)), Vector6::from_fn(|_, _| rng.uniform(-10.0, 10.0))];
        let moved = wrench_at_centre(&r[0], &w[0]) + wrench_at_centre(&r[1], &w[1]);
        assert!((g * stack(&w) - moved).norm() < 1e-12);
        // rank 6: the internal space is 12 − 6 = 6-dimensional
        let sv = g.svd(false, false).singular_values;
        assert!(sv.min() > 1e-3, "{sv}");
        let f = Vector6::from_fn(|_, _| rng.uniform(-30.0, 30.0));
        let dist = stack(&distribute(&r, &f));
        assert!((g * dist - f).norm() < 1e-11 * (1.0 + f.norm()));
        // least norm: G⁺ F ⟂ null(G); the projector 1 − G⁺G maps any wrench pair into null(G)
        let gp = {
            let mut m = SMatrix::<f64, 12, 6>::zeros();
            for k in 0..6 {
                m.set_column(k, &stack(&distribute(&r, &Vector6::ith(k, 1.0))));
            }
            m
        };
        let internal = stack(&w) - gp * (g * stack(&w));
        assert!((g * internal).norm() < 1e-11, "an internal wrench gives a net wrench {}", g * internal);
        assert!(dist.dot(&internal).abs() < 1e-9 * (1.0 + dist.norm() * internal.norm()));
        // the squeeze and the twist about the grasp line are internal
        let d = grasp_line(&r);
        let sq = stack(&squeeze_and_twist(&d, rng.uniform(0.0, 50.0), rng.uniform(-1.0, 1.0)));
        assert!((g * sq).norm() < 1e-12);
        // twist maps and the grasp matrix are duals: (W ν)·w = ν·(Wᵀ w)
        let nu = Vector6::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let power = (twist_map(&r[0]) * nu).dot(&w[0]) + (twist_map(&r[1]) * nu).dot(&w[1]);
        assert!((power - nu.dot(&moved)).abs() < 1e-11);
    }
}
