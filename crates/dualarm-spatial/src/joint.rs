//! One joint's motion: its placement at `q` and its motion subspace `S`
//! (Featherstone 2008, §4.2 and Table 4.1; Pinocchio's `JointModelRevolute*`,
//! `JointModelPrismatic*`). For an axis along a coordinate axis of the joint
//! frame the rotation is written out (one `sin_cos`, 12 products).

use nalgebra::{Matrix3, Vector3};

use crate::model::{AxisKind, Joint, JointKind};
use crate::motion::Motion;
use crate::se3::Se3;

/// `R · Rot(e_k, θ)` where `(s, c) = (sin θ, cos θ)`: columns `k+1`, `k+2` of `R` turned.
#[inline]
fn rotate_columns(r: &Matrix3<f64>, k: usize, s: f64, c: f64) -> Matrix3<f64> {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let ci = r.column(i).into_owned();
    let cj = r.column(j).into_owned();
    let mut out = *r;
    out.set_column(i, &(ci * c + cj * s));
    out.set_column(j, &(cj * c - ci * s));
    out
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
#[inline]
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
                    m.rotation * axis_angle(&joint.axis, s, c)
                }
            };
            Se3 { rotation, translation: m.translation }
        }
        JointKind::Prismatic => Se3 { rotation: m.rotation, translation: m.translation + m.rotation * (joint.axis * q) },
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
