//! Spatial inertia of a rigid body in the form that is linear in its ten
//! inertial parameters: mass `m`, first moment `h = m c` and rotational
//! inertia `I` about the frame's origin (not about the centre of mass).
//!
//! `I = I_c − m [c]²` (parallel axes), and the spatial inertia matrix, linear
//! part first, is `[[m 1, −[h]], [[h], I]]` (Featherstone 2008 eq. 2.63 with
//! the halves swapped). The ten parameters in Pinocchio's order
//! (`Inertia::toDynamicParameters`) are
//! `π = (m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)`.

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::motion::{Force, Motion};
use crate::se3::{skew, Se3};
use crate::small::{add, add_mat, congruence, cross, dot, mul_vec, scale, sub};

/// Spatial inertia `(m, h, I)`: kg, kg m, kg m².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertia {
    /// `m`, kg.
    pub mass: f64,
    /// `h = m c`, the first moment of mass about the frame's origin, kg m.
    pub first_moment: Vector3<f64>,
    /// `I`, the rotational inertia about the frame's origin (symmetric), kg m².
    pub rotational: Matrix3<f64>,
}

impl Default for Inertia {
    fn default() -> Self {
        Self::zero()
    }
}

impl Inertia {
    /// No mass.
    pub fn zero() -> Self {
        Self { mass: 0.0, first_moment: Vector3::zeros(), rotational: Matrix3::zeros() }
    }

    /// From mass `m`, centre of mass `c` (m) and the inertia `I_c` about the
    /// centre of mass (kg m², axes of this frame): `I = I_c − m [c]²`
    /// (made exactly symmetric: the mean of it and its transpose).
    pub fn from_com(mass: f64, com: Vector3<f64>, inertia_at_com: Matrix3<f64>) -> Self {
        let sc = skew(&com);
        let i = inertia_at_com - sc * sc * mass;
        Self { mass, first_moment: com * mass, rotational: (i + i.transpose()) * 0.5 }
    }

    /// From the ten parameters in Pinocchio's order (module doc).
    pub fn from_dynamic_parameters(p: &[f64; 10]) -> Self {
        Self { mass: p[0], first_moment: Vector3::new(p[1], p[2], p[3]), rotational: Matrix3::new(p[4], p[5], p[7], p[5], p[6], p[8], p[7], p[8], p[9]) }
    }

    /// The ten parameters `(m, h_x, h_y, h_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz)`.
    pub fn dynamic_parameters(&self) -> [f64; 10] {
        let h = &self.first_moment;
        let i = &self.rotational;
        [self.mass, h.x, h.y, h.z, i[(0, 0)], i[(0, 1)], i[(1, 1)], i[(0, 2)], i[(1, 2)], i[(2, 2)]]
    }

    /// The centre of mass `c = h / m`, m (the origin when `m = 0`).
    pub fn com(&self) -> Vector3<f64> {
        if self.mass > 0.0 {
            self.first_moment / self.mass
        } else {
            Vector3::zeros()
        }
    }

    /// The rotational inertia about the centre of mass, `I_c = I + m [c]²`, kg m².
    pub fn inertia_at_com(&self) -> Matrix3<f64> {
        let sc = skew(&self.com());
        self.rotational + sc * sc * self.mass
    }

    /// Momentum `I m = (m v − h × ω, I ω + h × v)`: N s and N m s (or a
    /// force, N and N m, when `m` is an acceleration).
    #[inline]
    pub fn apply(&self, m: &Motion) -> Force {
        Force {
            linear: sub(&scale(&m.linear, self.mass), &cross(&self.first_moment, &m.angular)),
            angular: add(&mul_vec(&self.rotational, &m.angular), &cross(&self.first_moment, &m.linear)),
        }
    }

    /// The same body's inertia expressed in the parent frame of `placement`
    /// (`aMb`, self given in `b`): `h' = R h + m p`,
    /// `I' = R I Rᵀ − ([h̃][p] + [p][h̃] + m [p]²)` with `h̃ = R h`; since
    /// `[a][b] = b aᵀ − (a·b) 1`, the bracket is
    /// `p h̃ᵀ + h̃ pᵀ + m p pᵀ − (2 h̃·p + m p·p) 1`.
    #[inline(always)]
    pub fn transformed(&self, placement: &Se3) -> Inertia {
        let r = &placement.rotation;
        let p = &placement.translation;
        let m = self.mass;
        let h = mul_vec(r, &self.first_moment);
        let rot = congruence(r, &self.rotational);
        let d = 2.0 * dot(&h, p) + m * dot(p, p);
        // u = h̃ + m p / 2: p h̃ᵀ + h̃ pᵀ + m p pᵀ = p uᵀ + u pᵀ
        let u = add(&h, &scale(p, 0.5 * m));
        let s11 = 2.0 * p.x * u.x - d;
        let s22 = 2.0 * p.y * u.y - d;
        let s33 = 2.0 * p.z * u.z - d;
        let s12 = p.x * u.y + u.x * p.y;
        let s13 = p.x * u.z + u.x * p.z;
        let s23 = p.y * u.z + u.y * p.z;
        let shift = Matrix3::new(s11, s12, s13, s12, s22, s23, s13, s23, s33);
        Inertia { mass: m, first_moment: add(&h, &scale(p, m)), rotational: add_mat(&rot, &(-shift)) }
    }

    /// The 6×6 matrix `[[m 1, −[h]], [[h], I]]` (acts on `(v, ω)`).
    pub fn matrix(&self) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        let sh = skew(&self.first_moment);
        for i in 0..3 {
            x[(i, i)] = self.mass;
            for j in 0..3 {
                x[(i, 3 + j)] = -sh[(i, j)];
                x[(3 + i, j)] = sh[(i, j)];
                x[(3 + i, 3 + j)] = self.rotational[(i, j)];
            }
        }
        x
    }

    /// Kinetic energy `½ mᵀ I m` of the body moving with twist `m`, J.
    pub fn kinetic_energy(&self, m: &Motion) -> f64 {
        0.5 * m.dot(&self.apply(m))
    }
}

impl std::ops::Add for Inertia {
    type Output = Inertia;
    fn add(self, o: Inertia) -> Inertia {
        Inertia { mass: self.mass + o.mass, first_moment: self.first_moment + o.first_moment, rotational: self.rotational + o.rotational }
    }
}

impl std::ops::AddAssign for Inertia {
    #[inline]
    fn add_assign(&mut self, o: Inertia) {
        self.mass += o.mass;
        self.first_moment = add(&self.first_moment, &o.first_moment);
        self.rotational = add_mat(&self.rotational, &o.rotational);
    }
}
