//! The held object: a rigid body whose frame sits at its centre, and the
//! wrench that moves it, linear in its ten inertial parameters π
//! (docs/spatial-cooperation.md#the-object).
//!
//! With the object's pose `(R, p)`, its twist `ν = (ṗ, ω)` and its
//! acceleration `(p̈, ω̇)` (world axes, at the frame's origin), the body-frame
//! twist is `v_b = (Rᵀ ṗ, Rᵀ ω)` and the spatial acceleration
//! `a_b = (Rᵀ p̈ − ω_b × v_b, Rᵀ ω̇)` (the classical acceleration minus the
//! transport term). The wrench the grasps must apply, about the frame's
//! origin, is `f_b = Y_b(v_b, a_b − (Rᵀ g, 0)) π` (the body regressor of
//! `dualarm-spatial`, Atkeson et al. 1986), in world axes `(R f, R n)`.

use dualarm_spatial::{body_regressor, Motion};
use nalgebra::{Matrix3, SMatrix, Vector3, Vector6};

use crate::inertial::Params;

/// The object's regressor in world axes, `F = Y(ν, a) π` (module docs): 6×10.
pub fn world_regressor(r: &Matrix3<f64>, twist: &Vector6<f64>, accel: &Vector6<f64>, gravity: &Vector3<f64>) -> SMatrix<f64, 6, 10> {
    let rt = r.transpose();
    let v = rt * twist.fixed_rows::<3>(0);
    let w = rt * twist.fixed_rows::<3>(3);
    let a_lin = rt * (accel.fixed_rows::<3>(0) - gravity) - w.cross(&v);
    let a_ang = rt * accel.fixed_rows::<3>(3);
    let yb = body_regressor(&Motion::new(v, w), &Motion::new(a_lin, a_ang));
    let mut y = SMatrix::<f64, 6, 10>::zeros();
    for k in 0..10 {
        let f = r * Vector3::new(yb[(0, k)], yb[(1, k)], yb[(2, k)]);
        let n = r * Vector3::new(yb[(3, k)], yb[(4, k)], yb[(5, k)]);
        y.set_column(k, &Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z));
    }
    y
}

/// The wrench `Y(ν, a) π` on the object about its frame's origin, world axes (N, N m).
pub fn wrench(p: &Params, r: &Matrix3<f64>, twist: &Vector6<f64>, accel: &Vector6<f64>, gravity: &Vector3<f64>) -> Vector6<f64> {
    world_regressor(r, twist, accel, gravity) * nalgebra::SVector::<f64, 10>::from_column_slice(p)
}

/// The spatial inertia about the frame's origin in world axes, `[[m 1, −[R h]], [[R h], R I Rᵀ]]`:
/// the acceleration part of [`wrench`] (`H_o (p̈, ω̇)` without the velocity and gravity terms).
pub fn world_inertia(p: &Params, r: &Matrix3<f64>) -> nalgebra::Matrix6<f64> {
    let i = dualarm_spatial::Inertia::from_dynamic_parameters(p);
    let rotated = dualarm_spatial::Inertia { mass: i.mass, first_moment: r * i.first_moment, rotational: r * i.rotational * r.transpose() };
    rotated.matrix()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inertial::uniform_box;

    #[test]
    fn a_box_at_rest_needs_its_weight_and_a_spinning_one_its_gyroscopic_moment() {
        let p = uniform_box(2.0, [0.3, 0.2, 0.1]);
        let g = Vector3::new(0.0, 0.0, -9.81);
        let r = crate::so3::exp(&Vector3::new(0.3, -0.2, 0.5));
        let w = wrench(&p, &r, &Vector6::zeros(), &Vector6::zeros(), &g);
        assert!((w - Vector6::new(0.0, 0.0, 2.0 * 9.81, 0.0, 0.0, 0.0)).norm() < 1e-12);
        // ω × I ω in world axes
        let omega = Vector3::new(1.0, 2.0, -0.5);
        let i_w = r * Matrix3::from_diagonal(&Vector3::new(p[4], p[6], p[9])) * r.transpose();
        let twist = Vector6::new(0.4, 0.0, 0.1, omega.x, omega.y, omega.z);
        let w = wrench(&p, &r, &twist, &Vector6::zeros(), &Vector3::zeros());
        let expect = omega.cross(&(i_w * omega));
        assert!((w.fixed_rows::<3>(3) - expect).norm() < 1e-12, "{w:?}");
        assert!(w.fixed_rows::<3>(0).norm() < 1e-12);
        // the acceleration part is the world inertia
        let acc = Vector6::new(0.1, -0.3, 0.2, 0.5, -1.0, 2.0);
        let w = wrench(&p, &r, &Vector6::zeros(), &acc, &Vector3::zeros());
        assert!((w - world_inertia(&p, &r) * acc).norm() < 1e-12);
    }
}
