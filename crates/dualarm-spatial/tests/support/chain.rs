//! A synthetic chain built in code (no URDF, no venv): every joint kind,
//! axes aligned and not, random placements and inertias from a seed.
#![allow(dead_code)]

use dualarm_spatial::{Inertia, JointKind, JointSpec, Limits, Model, Se3};
use nalgebra::{Matrix3, Vector3};

/// splitmix64: a small deterministic generator for the tests.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn vector(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.uniform(lo, hi)).collect()
    }
    pub fn vec3(&mut self, lo: f64, hi: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(lo, hi), self.uniform(lo, hi), self.uniform(lo, hi))
    }
    pub fn placement(&mut self) -> Se3 {
        let rpy = [self.uniform(-3.0, 3.0), self.uniform(-1.5, 1.5), self.uniform(-3.0, 3.0)];
        let t = self.vec3(-0.3, 0.3);
        Se3::from_xyz_rpy([t.x, t.y, t.z], rpy)
    }
    /// A physically consistent body: positive principal moments obeying the triangle inequality.
    pub fn inertia(&mut self) -> Inertia {
        let m = self.uniform(0.5, 3.0);
        let (a, b) = (self.uniform(0.01, 0.1), self.uniform(0.01, 0.1));
        let c = self.uniform((a - b).abs() + 0.005, a + b);
        let r = self.placement().rotation;
        Inertia::from_com(m, self.vec3(-0.2, 0.2), r * Matrix3::from_diagonal(&Vector3::new(a, b, c)) * r.transpose())
    }
}

/// `n` joints cycling through revolute about z, prismatic along an
/// arbitrary axis, continuous about an arbitrary axis, revolute about −y.
pub fn synthetic(n: usize, seed: u64) -> Model {
    let mut rng = Rng(seed);
    let joints = (0..n)
        .map(|i| {
            let (kind, axis) = match i % 4 {
                0 => (JointKind::Revolute, Vector3::z()),
                1 => (JointKind::Prismatic, rng.vec3(-1.0, 1.0)),
                2 => (JointKind::Continuous, rng.vec3(-1.0, 1.0)),
                _ => (JointKind::Revolute, -Vector3::y()),
            };
            JointSpec {
                name: format!("j{i}"),
                kind,
                placement: rng.placement(),
                axis,
                limits: Limits { lower: -2.0, upper: 2.0, velocity: 3.0, effort: 50.0 },
                body_name: format!("body{i}"),
                inertia: rng.inertia(),
            }
        })
        .collect();
    let base = rng.placement();
    let tool = dualarm_spatial::Frame { name: "tool".into(), parent: Some(n - 1), placement: rng.placement() };
    let model = Model::new("synthetic", "base", base, Vector3::new(0.0, 0.0, -9.81), joints, vec![tool]).unwrap();
    let tip = model.frame_id("tool").unwrap();
    model.with_tip_frame(tip).unwrap()
}
