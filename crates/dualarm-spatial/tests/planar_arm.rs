//! A planar 3R arm written as a URDF (joint axes along z, links along x,
//! gravity 9.8 m/s² along −y: the plane z = 0 is the planar model's vertical
//! plane) gives the planar crate's model of the reference scenario's arm
//! (lengths 1.0, 0.8, 0.6 m; masses 1.5, 1.2, 1.0 kg; uniform rods, I = m l²/12):
//! its mass matrix, gravity torques and Coriolis torques to rounding.

mod support;

use dualarm::arm::{Arm, Link};
use dualarm_spatial::{crba, gravity, nonlinear_effects, Data, Model, UrdfOptions};
use nalgebra::{SVector, Vector2, Vector3};
use support::chain::Rng;

const LINKS: [(f64, f64); 3] = [(1.0, 1.5), (0.8, 1.2), (0.6, 1.0)];

fn urdf() -> String {
    let mut s = String::from("<robot name=\"planar3r\">\n  <link name=\"base\"/>\n");
    let mut x = 0.0;
    for (k, (l, m)) in LINKS.iter().enumerate() {
        let i = m * l * l / 12.0;
        s += &format!(
            "  <link name=\"link{k}\"><inertial><origin xyz=\"{:?} 0 0\"/><mass value=\"{m:?}\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"{i:?}\" iyz=\"0\" izz=\"{i:?}\"/></inertial></link>\n",
            l / 2.0
        );
        let parent = if k == 0 { "base".to_string() } else { format!("link{}", k - 1) };
        s += &format!(
            "  <joint name=\"q{k}\" type=\"continuous\"><parent link=\"{parent}\"/><child link=\"link{k}\"/><origin xyz=\"{x:?} 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n"
        );
        x = *l;
    }
    s + "</robot>\n"
}

fn rel(a: f64, scale: f64) -> f64 {
    a / scale.max(1e-300)
}

#[test]
fn planar_3r_urdf_gives_the_planar_models_mass_matrix_gravity_and_coriolis() {
    let options = UrdfOptions { gravity: Vector3::new(0.0, -9.8, 0.0), ..UrdfOptions::default() };
    let model = Model::from_urdf_str(&urdf(), "planar3r.urdf", &options).unwrap();
    let mut data = Data::new(&model);
    // without gravity the bias forces are the Coriolis and centrifugal torques alone
    let weightless = model.with_gravity(Vector3::zeros()).unwrap();
    let arm = Arm::<3>::new(Vector2::zeros(), LINKS.map(|(l, m)| Link::uniform_rod(l, m)), 9.8).unwrap();
    let mut rng = Rng(3);
    let mut worst = [0.0_f64; 3];
    for _ in 0..500 {
        let q = rng.vector(3, -3.2, 3.2);
        let v = rng.vector(3, -3.0, 3.0);
        let (qs, vs) = (SVector::<f64, 3>::from_column_slice(&q), SVector::<f64, 3>::from_column_slice(&v));
        let h = arm.mass_matrix(&qs);
        let m = crba(&model, &mut data, &q).clone();
        worst[0] = worst[0].max(rel((m - h).abs().max(), h.abs().max()));
        let g_planar = arm.gravity_torque(&qs);
        let g = gravity(&model, &mut data, &q).clone();
        let scale = g_planar.abs().max();
        worst[1] = worst[1].max(rel((0..3).map(|i| (g[i] - g_planar[i]).abs()).fold(0.0, f64::max), scale));
        let c_planar = arm.coriolis_torque(&qs, &vs);
        let c = nonlinear_effects(&weightless, &mut data, &q, &v).clone();
        let scale = c_planar.abs().max();
        worst[2] = worst[2].max(rel((0..3).map(|i| (c[i] - c_planar[i]).abs()).fold(0.0, f64::max), scale));
    }
    println!("planar 3R: max relative difference M {:.1e}, g {:.1e}, C q̇ {:.1e}", worst[0], worst[1], worst[2]);
    assert!(worst[0] < 1e-14, "M differs by {:e} relative", worst[0]);
    assert!(worst[1] < 1e-13, "g differs by {:e} relative", worst[1]);
    assert!(worst[2] < 1e-13, "C q̇ differs by {:e} relative", worst[2]);
}
