//! The grasp in 3-D (docs/spatial-cooperation.md#the-grasp): two grasp
//! frames fixed on the object, at `r_i = R b_i` from its centre (world axes).
//!
//! * Twist map: grasp i moves with `ν_i = W_i ν`, `W_i = [[1, −[r_i]], [0, 1]]`
//!   (`ν = (ṗ, ω)` of the object's centre, world axes).
//! * Grasp matrix (the paper's E in 3-D): the wrenches `w_i = (f_i, n_i)`
//!   that the grasps apply at their frames (world axes) sum to
//!   `F = G w = Σ W_iᵀ w_i = (Σ f_i, Σ n_i + r_i × f_i)` about the centre;
//!   `G = [W_1ᵀ  W_2ᵀ]` is 6×12.
//! * Its pseudo-inverse `G⁺ = Gᵀ (G Gᵀ)⁻¹` gives the least-norm grasp
//!   wrenches of a resultant (the paper's `E⁺`); `null(G)`, six-dimensional,
//!   holds the internal wrenches, which move nothing (Lemma 1 in 3-D:
//!   with `A_i = J_i^# W_i`, `Aᵀ J_Bᵀ = G`, so `J_Bᵀ w` with `G w = 0` adds
//!   no net wrench).
//! * Two internal wrenches matter for pads: the **squeeze**, forces `±s d̂`
//!   along the unit line `d̂` from grasp 1 to grasp 2 (pressing both), and the
//!   **twist**, moments `±t d̂` about it.

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

use crate::dense::SemiDefinite6;

/// The twist map `W_i` of a grasp at `r` from the centre.
pub fn twist_map(r: &Vector3<f64>) -> Matrix6<f64> {
    let mut w = Matrix6::identity();
    let k = dualarm_spatial::se3::skew(r);
    w.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-k));
    w
}

/// `W ν`: the twist of the point at `r`, `(ṗ + ω × r, ω)`.
pub fn move_twist(r: &Vector3<f64>, nu: &Vector6<f64>) -> Vector6<f64> {
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let v = Vector3::new(nu[0], nu[1], nu[2]) + w.cross(r);
    Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// `W⁻¹ ν_i`: the centre's twist from a grasp's, `(ṗ_i − ω × r, ω)`.
pub fn twist_at_centre(r: &Vector3<f64>, nu_i: &Vector6<f64>) -> Vector6<f64> {
    move_twist(&(-r), nu_i)
}

/// `Wᵀ w`: a wrench at the grasp moved to the centre, `(f, n + r × f)`.
pub fn wrench_at_centre(r: &Vector3<f64>, w: &Vector6<f64>) -> Vector6<f64> {
    let f = Vector3::new(w[0], w[1], w[2]);
    let n = Vector3::new(w[3], w[4], w[5]) + r.cross(&f);
    Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z)
}

/// `Ẇ ν_r` for the object turning at `ω`: `(ω_r × (ω × r), 0)`.
pub fn twist_map_dot_times(r: &Vector3<f64>, omega: &Vector3<f64>, nu_r: &Vector6<f64>) -> Vector6<f64> {
    let w_r = Vector3::new(nu_r[3], nu_r[4], nu_r[5]);
    let v = w_r.cross(&omega.cross(r));
    Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0)
}

/// The grasp matrix `G = [W_1ᵀ W_2ᵀ]` (6×12).
pub fn grasp_matrix(r: &[Vector3<f64>; 2]) -> SMatrix<f64, 6, 12> {
    let mut g = SMatrix::<f64, 6, 12>::zeros();
    for i in 0..2 {
        g.fixed_view_mut::<6, 6>(0, 6 * i).copy_from(&twist_map(&r[i]).transpose());
    }
    g
}

/// The least-norm grasp wrenches `G⁺ F` that give the resultant `F` (module docs).
pub fn distribute(r: &[Vector3<f64>; 2], resultant: &Vector6<f64>) -> [Vector6<f64>; 2] {
    // G Gᵀ = Σ W_iᵀ W_i = [[2·1, Σ [r_i]ᵀ... ]]: formed from the two maps
    let mut ggt = Matrix6::zeros();
    for ri in r {
        let w = twist_map(ri);
        ggt += w.transpose() * w;
    }
    let y = SemiDefinite6::new(&ggt).solve(resultant);
    // G⁺ F = Gᵀ y: w_i = W_i y
    [twist_map(&r[0]) * y, twist_map(&r[1]) * y]
}

/// The squeeze and twist directions: `d̂`, the unit line from grasp 1 to grasp 2.
pub fn grasp_line(r: &[Vector3<f64>; 2]) -> Vector3<f64> {
    (r[1] - r[0]).normalize()
}

/// The internal wrench of squeeze `s` (N) and twist `t` (N m) along `d̂` (module docs).
pub fn squeeze_and_twist(d: &Vector3<f64>, s: f64, t: f64) -> [Vector6<f64>; 2] {
    let (f, n) = (d * s, d * t);
    [Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z), Vector6::new(-f.x, -f.y, -f.z, -n.x, -n.y, -n.z)]
}

/// A grasp frame's rotation relative to the world from the object's: `R B_i`.
pub fn grasp_rotation(r_object: &Matrix3<f64>, b_rotation: &Matrix3<f64>) -> Matrix3<f64> {
    r_object * b_rotation
}

#[cfg(test)]
mod tests {
    use super::*;

    fn offsets() -> [Vector3<f64>; 2] {
        [Vector3::new(-0.15, 0.02, 0.01), Vector3::new(0.16, -0.01, 0.03)]
    }

    #[test]
    fn the_pseudo_inverse_gives_the_resultant_and_internal_wrenches_give_none() {
        let r = offsets();
        let g = grasp_matrix(&r);
        let f = Vector6::new(1.0, -2.0, 19.6, 0.3, -0.2, 0.1);
        let w = distribute(&r, &f);
        let mut stacked = SMatrix::<f64, 12, 1>::zeros();
        stacked.fixed_rows_mut::<6>(0).copy_from(&w[0]);
        stacked.fixed_rows_mut::<6>(6).copy_from(&w[1]);
        assert!((g * stacked - f).norm() < 1e-13);
        // least norm: orthogonal to the null space of G (the squeeze, for one)
        let d = grasp_line(&r);
        let [a, b] = squeeze_and_twist(&d, 3.0, -0.7);
        let mut y = SMatrix::<f64, 12, 1>::zeros();
        y.fixed_rows_mut::<6>(0).copy_from(&a);
        y.fixed_rows_mut::<6>(6).copy_from(&b);
        assert!((g * y).norm() < 1e-14);
        assert!(stacked.dot(&y).abs() < 1e-12);
        // W and Wᵀ agree with the products they stand for
        let nu = Vector6::new(0.1, 0.2, -0.3, 1.0, -0.5, 0.25);
        assert!((twist_map(&r[0]) * nu - move_twist(&r[0], &nu)).norm() < 1e-15);
        assert!((twist_map(&r[1]).transpose() * w[1] - wrench_at_centre(&r[1], &w[1])).norm() < 1e-14);
        assert!((twist_at_centre(&r[0], &move_twist(&r[0], &nu)) - nu).norm() < 1e-15);
    }
}
