//! One joint's motion: its placement at `q` and its motion subspace `S`
//! (Featherstone 2008, §4.2 and Table 4.1; Pinocchio's `JointModelRevolute*`,
//! `JointModelPrismatic*`). For an axis along a coordinate axis of the joint
//! frame the rotation is written out (one `sin_cos`, 12 products).

use nalgebra::{Matrix3, Vector3};

use crate::model::{AxisKind, Joint, JointKind};
use crate::motion::Motion;
use crate::se3::Se3;
use crate::small::{add, mul, mul_vec, scale};

/// `R · Rot(e_k, θ)` where `(s, c) = (sin θ, cos θ)`: columns `k+1`, `k+2` of `R` turned.
#[inline(always)]
fn rotate_columns(r: &Matrix3<f64>, k: usize, s: f64, c: f64) -> Matrix3<f64> {
    // columns of R: a = R e_x, b = R e_y, d = R e_z
    let a = Vector3::new(r.m11, r.m21, r.m31);
    let b = Vector3::new(r.m12, r.m22, r.m32);
    let d = Vector3::new(r.m13, r.m23, r.m33);
    let turn = |u: &Vector3<f64>, w: &Vector3<f64>| {
        (Vector3::new(u.x * c + w.x * s, u.y * c + w.y * s, u.z * c + w.z * s), Vector3::new(w.x * c - u.x * s, w.y * c - u.y * s, w.z * c - u.z * s))
    };
    let (x, y, z) = match k {
        0 => {
            let (b2, d2) = turn(&b, &d);
            (a, b2, d2)
        }
        1 => {
            let (d2, a2) = turn(&d, &a);
            (a2, b, d2)
        }
        _ => {
            let (a2, b2) = turn(&a, &b);
            (a2, b2, d)
        }
    };
    Matrix3::new(x.x, y.x, z.x, x.y, y.y, z.y, x.z, y.z, z.z)
}

/// Rodrigues' formula, `Rot(a, θ) = 1 + s [a] + (1 − c) [a]²` for a unit `a`.
#[inline]
fn axis_angle(a: &Vector3<f64>, s: f64, c: f64) -> Matrix3<f64> {
    let t = 1.0 - c;
    let (x, y, z) = (a.x, a.y, a.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

/// The placement of joint `joint`'s frame (and its body) in the previous
/// body's frame at position `q`: `placement · exp(S q)`.
#[inline(always)]
pub fn joint_placement(joint: &Joint, q: f64) -> Se3 {
    let m = &joint.placement;
    match joint.kind {
        JointKind::Revolute | JointKind::Continuous => {
            let rotation = match joint.axis_kind {
                AxisKind::Aligned(k, sign) => {
                    let (s, c) = (sign * q).sin_cos();
                    rotate_columns(&m.rotation, k, s, c)
                }
                AxisKind::Unaligned => {
                    let (s, c) = q.sin_cos();
                    mul(&m.rotation, &axis_angle(&joint.axis, s, c))
                }
            };
            Se3 { rotation, translation: m.translation }
        }
        JointKind::Prismatic => Se3 { rotation: m.rotation, translation: add(&m.translation, &mul_vec(&m.rotation, &scale(&joint.axis, q))) },
    }
}

/// The motion subspace `S` (a unit twist in the joint's frame): `(0, a)` for
/// a revolute joint, `(a, 0)` for a prismatic one.
#[inline]
pub fn motion_subspace(joint: &Joint) -> Motion {
    if joint.kind.is_rotational() {
        Motion { linear: Vector3::zeros(), angular: joint.axis }
    } else {
        Motion { linear: joint.axis, angular: Vector3::zeros() }
    }
}
