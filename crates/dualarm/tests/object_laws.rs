//! The learning object laws (`controller.object_law`; docs/model.md#the-object-laws-payload-identification,
//! docs/payload.md): they find the payload where the paper's law does not,
//! their projection keeps (M̂, Ĵ) physically consistent, and their excitation
//! certificate says when (M, J) can be told apart.

use dualarm::control::object_law::{ArmIdentification, ObjectLaw};
use dualarm::record::{Recorder, Sample};
use dualarm::scenario::NominalObject;
use dualarm::Scenario;

/// J per kg of the reference rectangle, (L² + h²)/12.
const J_PER_KG: f64 = (0.25 + 0.25) / 12.0;

fn run(sc: &Scenario) -> Vec<Sample> {
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps + 1);
    ex.run(&mut rec).unwrap();
    rec.samples
}

/// The paper's settings (deviation 0.3, Ŵ(0) = 6) with a payload of `mass`
/// (its inertia following), the controller's nominal object the reference's
/// 1 kg / 1.3 whatever the payload, and the object model learning by `law`.
fn payload(law: ObjectLaw, mass: f64) -> Scenario {
    let mut sc = Scenario::default();
    sc.model.object = NominalObject { mass: Some(1.0 / 1.3), inertia: Some(J_PER_KG / 1.3) };
    sc.object.mass = mass;
    sc.controller.object_law = law;
    // the path (2.059 s) and no more
    sc.sim.duration = 2.06;
    sc
}

#[test]
fn the_learning_laws_find_the_payload_within_5_percent_where_the_papers_law_does_not() {
    for mass in [0.5, 3.0] {
        let paper = run(&payload(ObjectLaw::Paper, mass));
        let m = paper.last().unwrap().get("m_hat");
        // measured: 1.34 kg for 0.5 kg, 1.43 kg for 3 kg
        assert!((m - mass).abs() > 0.05 * mass, "the paper's law should miss the {mass} kg payload, M^ = {m}");
        for law in [ObjectLaw::Composite, ObjectLaw::Memory, ObjectLaw::Drem] {
            let s = run(&payload(law, mass));
            let m = s.last().unwrap().get("m_hat");
            assert!((m - mass).abs() <= 0.05 * mass, "{law:?}, {mass} kg: M^ = {m} at the end of the path");
        }
    }
}

#[test]
fn drem_finds_the_inertia_too() {
    for mass in [0.5, 3.0] {
        let s = run(&payload(ObjectLaw::Drem, mass));
        let j = s.last().unwrap().get("j_hat");
        assert!((j / (mass * J_PER_KG) - 1.0).abs() <= 0.15, "{mass} kg: J^ = {j}, J = {}", mass * J_PER_KG);
    }
}

#[test]
fn projection_keeps_the_estimate_consistent_in_a_run_that_leaves_the_set_without_it() {
    // nominal arms 1/0.7 times the plant's, not identified: M^ is biased low
    // enough to go negative for a 0.5 kg payload
    let mut sc = payload(ObjectLaw::Drem, 0.5);
    sc.model.deviation = -0.3;
    sc.controller.identification.arms = Some(ArmIdentification::Nominal);
    let radius2 = (0.25 + 0.25) / 4.0;
    let mut free = sc.clone();
    free.controller.identification.projection = Some(false);
    let unprojected = run(&free);
    let min_m = unprojected.iter().map(|r| r.get("m_hat")).fold(f64::INFINITY, f64::min);
    assert!(min_m < 0.0, "without projection M^ leaves the set (its least value {min_m})");
    for r in run(&sc) {
        let (m, j) = (r.get("m_hat"), r.get("j_hat"));
        assert!(m > 0.0 && j > 0.0 && j <= radius2 * m * (1.0 + 1e-12), "t = {}: M^ = {m}, J^ = {j}", r.get("t"));
    }
}

#[test]
fn the_certificate_is_zero_without_motion_and_positive_on_the_path() {
    let mut still = payload(ObjectLaw::Composite, 1.0);
    still.trajectory.end = still.trajectory.start;
    // an exact model and no network bias: the object stays at rest
    still.model.deviation = 0.0;
    still.model.object = NominalObject::default();
    still.controller.rbf.w0 = 0.0;
    still.sim.duration = 1.0;
    let rows = run(&still);
    let most = rows.iter().map(|r| r.get("excitation")).fold(0.0, f64::max);
    let moved = run(&payload(ObjectLaw::Composite, 1.0)).last().unwrap().get("excitation");
    // measured: 1.9e-3 N² s on the path
    assert!(moved > 1e-4, "on the path: {moved}");
    assert!(most < 1e-12 * moved.max(1.0), "at rest (M is weighed by gravity, J is not excited): {most}");
}

#[test]
fn identifying_the_arms_link_by_link_leaves_mass_and_inertia_unidentifiable() {
    // docs/payload.md#what-the-torques-can-tell-apart: the grasp welds the object to
    // both last links, and with Y_1 = Y_2 = 0 the wrists and the centre are collinear
    let scale = run(&payload(ObjectLaw::Composite, 2.0)).last().unwrap().get("excitation");
    for arms in [ArmIdentification::Proximal, ArmIdentification::All] {
        let mut sc = payload(ObjectLaw::Composite, 2.0);
        sc.controller.identification.arms = Some(arms);
        let c = run(&sc).last().unwrap().get("excitation");
        assert!(c < 1e-9 * scale, "{arms:?}: certificate {c} against {scale} with the arms' scales");
    }
}
