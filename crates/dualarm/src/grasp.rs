//! Grasp geometry (docs/model.md#the-grasp-maps, the paper's eqs. 1, 4, 5, 7).
//!
//! Contact i sits at `r_i = (−1)^i (L/2) u + Y_i n` from the object's centre,
//! `u = (cos θ, sin θ)`, `n = (−sin θ, cos θ)`; arm 1 (index 0) on the left
//! face. The force on the object from contact i is `−(−1)^i f_i u − λ_i n`, so
//! `f_i > 0` presses into the object. Every map of θ takes its sine and cosine
//! ([`SinCos`], computed once per state: `SinCos::of(θ)`).

use nalgebra::{Matrix3, Matrix3x4, Matrix4x3, SMatrix, Vector2, Vector3};

use crate::linalg::SinCos;

/// `(−1)^i` for arm index `idx` = i − 1 (−1 for the left arm, +1 for the right).
#[inline]
pub fn side_sign(idx: usize) -> f64 {
    if idx == 0 {
        -1.0
    } else {
        1.0
    }
}

/// Where the tips hold the object: contact offsets `Y_i` along n, m, and the
/// tip angles `α_i` relative to the object, rad (`φ_i = θ + α_i`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grasp {
    /// Half the face-to-face width, L/2, m.
    pub half_width: f64,
    /// `Y_i`, m: offset of contact i along the object's n axis.
    pub offsets: [f64; 2],
    /// `α_i`, rad: 0 for arm 1 and π for arm 2 when the last links point into the object.
    pub tip_angles: [f64; 2],
    /// Each `α_i` with its sine and cosine, computed once by [`Grasp::new`];
    /// used only while `tip_angles[i]` still equals the α it was computed from.
    tip_rotations: [(f64, SinCos); 2],
}

impl Grasp {
    /// The grasp with half-width L/2, offsets `Y_i` and tip angles `α_i`.
    pub fn new(half_width: f64, offsets: [f64; 2], tip_angles: [f64; 2]) -> Self {
        Self { half_width, offsets, tip_angles, tip_rotations: tip_angles.map(|a| (a, SinCos::of(a))) }
    }

    /// sin and cos of the tip's absolute angle `φ_i = θ + α_i` from θ's, by the
    /// addition formulas with α_i's sine and cosine computed once (eq. 1's tip orientation).
    #[inline]
    pub fn tip_angle(&self, idx: usize, theta: SinCos) -> SinCos {
        let (alpha, rot) = self.tip_rotations[idx];
        let rot = if alpha == self.tip_angles[idx] { rot } else { SinCos::of(self.tip_angles[idx]) };
        SinCos { sin: theta.sin * rot.cos + theta.cos * rot.sin, cos: theta.cos * rot.cos - theta.sin * rot.sin }
    }

    /// Contact offset `r_i(θ)` from the object's centre, world frame, m (eq. 1),
    /// for θ with sine and cosine `theta`.
    #[inline]
    pub fn contact_offset(&self, idx: usize, theta: SinCos) -> Vector2<f64> {
        let (s, c) = (theta.sin, theta.cos);
        let u = Vector2::new(c, s);
        let n = Vector2::new(-s, c);
        side_sign(idx) * self.half_width * u + self.offsets[idx] * n
    }

    /// Tip pose `(x, y, φ)` of arm `idx` when the object is at `z = (x, y, θ)`
    /// (θ's sine and cosine `theta`).
    #[inline]
    pub fn tip_pose(&self, idx: usize, z: &Vector3<f64>, theta: SinCos) -> Vector3<f64> {
        let r = self.contact_offset(idx, theta);
        Vector3::new(z.x + r.x, z.y + r.y, z.z + self.tip_angles[idx])
    }

    /// `G_i = [[1, 0, −r_iy], [0, 1, r_ix], [0, 0, 1]]`: the tip twist is `G_i ż`,
    /// and `G_iᵀ w_i` is contact i's wrench about the object's centre.
    #[inline]
    pub fn contact_map(&self, idx: usize, theta: SinCos) -> Matrix3<f64> {
        let r = self.contact_offset(idx, theta);
        Matrix3::new(1.0, 0.0, -r.y, 0.0, 1.0, r.x, 0.0, 0.0, 1.0)
    }

    /// `Ġ_i`: with `ṙ_i = θ̇ (−r_iy, r_ix)`, `Ġ_i = [[0, 0, −θ̇ r_ix], [0, 0, −θ̇ r_iy], [0, 0, 0]]`.
    #[inline]
    pub fn contact_map_dot(&self, idx: usize, theta: SinCos, theta_dot: f64) -> Matrix3<f64> {
        let r = self.contact_offset(idx, theta);
        Matrix3::new(0.0, 0.0, -theta_dot * r.x, 0.0, 0.0, -theta_dot * r.y, 0.0, 0.0, 0.0)
    }

    /// The paper's grasp matrix E (3×4, eq. 4): `F_z = E F`, `F = (f1, λ1, f2, λ2)`.
    /// Columns f1: (cos θ, sin θ, −Y1); λ1: (sin θ, −cos θ, L/2);
    /// f2: (−cos θ, −sin θ, Y2); λ2: (sin θ, −cos θ, −L/2).
    #[inline]
    pub fn grasp_matrix(&self, theta: SinCos) -> Matrix3x4<f64> {
        let (s, c) = (theta.sin, theta.cos);
        let h = self.half_width;
        let [y1, y2] = self.offsets;
        Matrix3x4::new(c, s, -c, s, s, -c, -s, -c, -y1, h, y2, -h)
    }

    /// Minimum-norm distribution `F = E⁺ F_z`, with `E⁺ = Eᵀ (E Eᵀ)⁻¹` (eq. 7).
    pub fn grasp_matrix_pinv(&self, theta: SinCos) -> Matrix4x3<f64> {
        let e = self.grasp_matrix(theta);
        let eet = e * e.transpose();
        // E Eᵀ is 3×3 SPD whenever the contacts are distinct; the inverse exists.
        let inv = crate::linalg::inverse3(&eet).unwrap_or_else(Matrix3::zeros);
        e.transpose() * inv
    }

    /// A basis of the null space of E (internal forces that leave the object's
    /// resultant unchanged): equal and opposite normal forces, with the
    /// tangential forces that cancel their moment when Y1 ≠ Y2. Unit length;
    /// a positive multiple squeezes (f1, f2 > 0).
    /// It does not depend on θ.
    pub fn internal_force(&self) -> nalgebra::Vector4<f64> {
        // F = (1, t, 1, −t): the forces cancel for any t; the moment
        // −Y1 + t L/2 + Y2 + t L/2 vanishes for t = (Y1 − Y2) / L.
        let t = (self.offsets[0] - self.offsets[1]) / (2.0 * self.half_width);
        let v = nalgebra::Vector4::new(1.0, t, 1.0, -t);
        v / v.norm()
    }

    /// The paper's `J_Bᵀ` (6×4, eq. 5) from the tip Jacobians: column f1 =
    /// (J_01ᵀ u; 0), λ1 = (−J_01ᵀ n; 0), f2 = (0; −J_02ᵀ u), λ2 = (0; −J_02ᵀ n).
    pub fn force_jacobian_t(&self, theta: SinCos, j: &[Matrix3<f64>; 2]) -> SMatrix<f64, 6, 4> {
        let (s, c) = (theta.sin, theta.cos);
        let mut jb = SMatrix::<f64, 6, 4>::zeros();
        for k in 0..3 {
            let (j1x, j1y) = (j[0][(0, k)], j[0][(1, k)]);
            let (j2x, j2y) = (j[1][(0, k)], j[1][(1, k)]);
            jb[(k, 0)] = j1x * c + j1y * s;
            jb[(k, 1)] = -(-j1x * s + j1y * c);
            jb[(3 + k, 2)] = -(j2x * c + j2y * s);
            jb[(3 + k, 3)] = -(-j2x * s + j2y * c);
        }
        jb
    }
}
