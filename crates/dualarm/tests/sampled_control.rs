//! The sampled-data loop (`controller.rate`), sensors, drives and the
//! update-law options (docs/model.md, *Sampled control and sensors*).

use dualarm::actuators::{ActuatorSpec, PerJoint};
use dualarm::control::update_law::AdaptationSpec;
use dualarm::record::{Recorder, Sample, Summary};
use dualarm::sensors::{measurement_kinematics, PoseSource, SensorSpec, Sensors, VelocitySource};
use dualarm::sim::sampled::Observation;
use dualarm::Scenario;
use nalgebra::Vector3;

fn run(sc: &Scenario) -> (Vec<Sample>, Summary) {
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps);
    ex.run(&mut rec).unwrap();
    let s = ex.summarise(&rec.samples);
    (rec.samples, s)
}

fn bits(samples: &[Sample]) -> Vec<u64> {
    samples.iter().flat_map(|s| s.0.iter().map(|v| v.to_bits())).collect()
}

#[test]
fn options_set_to_their_off_values_leave_the_continuous_run_bit_for_bit() {
    let reference = Scenario::default();
    let ex = reference.build().unwrap();
    assert!(ex.digital.is_none());
    assert_eq!(ex.dt, 1e-3, "the rigid grasp's chosen step is the reference 1 ms");
    let (a, sa) = run(&reference);
    let mut off = Scenario::default();
    off.sim.dt = Some(1e-3);
    off.sim.seed = Some(0);
    off.controller.adaptation = AdaptationSpec { sigma: Some(0.0), e_modification: Some(0.0), ..Default::default() };
    let (b, sb) = run(&off);
    assert_eq!(a.len(), 3001, "t = 0, 1 ms, ..., 3 s");
    assert!(bits(&a) == bits(&b), "an explicit sim.dt = 1e-3, seed and zero leakage changed the reference run");
    assert_eq!(sa.saturation_fraction(), None);
    assert_eq!((sa.max_abs_error, sa.max_abs_torque), (sb.max_abs_error, sb.max_abs_torque));
}

/// max over the instants t_k = k/2500 s of |z_a − z_b|, each record sampled every `stride_a`, `stride_b` rows.
fn difference(a: &[Sample], stride_a: usize, b: &[Sample], stride_b: usize) -> f64 {
    let n = (a.len() / stride_a).min(b.len() / stride_b);
    let mut d: f64 = 0.0;
    for k in 0..n {
        let (ra, rb) = (&a[k * stride_a], &b[k * stride_b]);
        assert!((ra.get("t") - rb.get("t")).abs() < 1e-12);
        for c in ["x", "y", "theta"] {
            d = d.max((ra.get(c) - rb.get(c)).abs());
        }
    }
    d
}

#[test]
fn sampled_control_converges_to_the_continuous_loop_at_first_order() {
    // ZOH on τ and forward Euler on (Ŵ, σ̂₀) are first-order in T: the gap to the
    // continuous-time loop should shrink 4x from 2.5 kHz to 10 kHz. The plant
    // step is 1e-4 s in every run, so only the control period changes.
    let mut sc = Scenario::default();
    sc.sim.dt = Some(1e-4);
    sc.sim.duration = 1.2;
    let (cont, _) = run(&sc);
    let mut gaps = Vec::new();
    for rate in [2500.0, 5000.0, 10000.0] {
        let mut s = sc.clone();
        s.controller.rate = Some(rate);
        let (samp, _) = run(&s);
        assert_eq!(samp.len(), (1.2 * rate).round() as usize + 1);
        gaps.push(difference(&cont, 4, &samp, (rate / 2500.0) as usize));
    }
    let order = (gaps[0] / gaps[2]).ln() / 4f64.ln();
    assert!(gaps[2] < 1e-4, "at 10 kHz the sampled loop tracks the continuous one: {gaps:?}");
    assert!(order >= 0.9, "observed order {order:.3} from gaps {gaps:?} (first order expected)");
    assert!(gaps[0] > gaps[1] && gaps[1] > gaps[2], "{gaps:?}");
}

fn observation(ex: &dualarm::Experiment) -> Observation {
    let np = ex.system.plant_dim();
    let mut stepper = ex.plant_stepper();
    stepper.observe(0.0, &ex.x0[..np], &nalgebra::Vector6::zeros()).unwrap()
}

#[test]
fn encoders_quantise_q_to_multiples_of_their_resolution() {
    let ex = Scenario::default().build().unwrap();
    let obs = observation(&ex);
    let spec = SensorSpec { encoder_counts: Some(4096), q_noise: Some(2e-3), ..Default::default() };
    let mut s = Sensors::new(&spec, 5, 1e-3).unwrap();
    let delta = std::f64::consts::TAU / 4096.0;
    assert_eq!(s.resolution(), delta);
    for _ in 0..1000 {
        let m = s.measure(&obs, &ex.nominal);
        for i in 0..2 {
            for j in 0..3 {
                let n = m.q[i][j] / delta;
                assert!((n - n.round()).abs() < 1e-9, "q = {} is not a multiple of 2 pi/4096", m.q[i][j]);
                // noise of 2e-3 rad (~1.3 counts): within 6 sigma plus half a count
                assert!((m.q[i][j] - obs.q[i][j]).abs() <= 6.0 * 2e-3 + 0.5 * delta);
            }
        }
    }
}

#[test]
fn q_noise_has_the_mean_and_standard_deviation_of_its_key() {
    let ex = Scenario::default().build().unwrap();
    let obs = observation(&ex);
    let sigma = 1e-3;
    let spec = SensorSpec { q_noise: Some(sigma), ..Default::default() };
    let mut s = Sensors::new(&spec, 11, 1e-3).unwrap();
    let n = 100_000;
    let mut sum = [0.0; 6];
    let mut sum2 = [0.0; 6];
    for _ in 0..n {
        let m = s.measure(&obs, &ex.nominal);
        for i in 0..2 {
            for j in 0..3 {
                let e = m.q[i][j] - obs.q[i][j];
                sum[3 * i + j] += e;
                sum2[3 * i + j] += e * e;
            }
        }
    }
    let nf = n as f64;
    for j in 0..6 {
        let mean = sum[j] / nf;
        let sd = (sum2[j] / nf - mean * mean).sqrt();
        // sampling accuracy: σ/√n for the mean, σ/√(2n) for the standard deviation; 5 of each
        assert!(mean.abs() < 5.0 * sigma / nf.sqrt(), "joint {j}: mean {mean:e}");
        assert!((sd - sigma).abs() < 5.0 * sigma / (2.0 * nf).sqrt(), "joint {j}: sd {sd:e}");
    }
}

#[test]
fn pose_from_kinematics_is_exact_on_the_rigid_grasp_without_noise() {
    let ex = Scenario::default().build().unwrap();
    let mut obs = observation(&ex);
    // a moving state: the rigid grasp's q̇ = A ż
    let z_dot = Vector3::new(0.1, -0.2, 0.3);
    let x = [obs.z.x, obs.z.y, obs.z.z, z_dot.x, z_dot.y, z_dot.z];
    let kin = dualarm::GraspKinematics::measured(&ex.system.plant, 0.0, &x).unwrap();
    obs.z_dot = kin.z_dot;
    obs.q_dot = kin.q_dot;
    let spec = SensorSpec { pose: PoseSource::Kinematics, ..Default::default() };
    let m = Sensors::new(&spec, 0, 1e-3).unwrap().measure(&obs, &ex.nominal);
    assert!((m.z - obs.z).norm() < 1e-12 && (m.z_dot - obs.z_dot).norm() < 1e-12, "{:?} vs {:?}", m, obs);
    let mut k = dualarm::model::GraspKinematics::default();
    measurement_kinematics(&ex.nominal, &m, 1e-3, &mut k).unwrap();
    assert!((k.q_dot[0] - obs.q_dot[0]).norm() < 1e-9);
}

#[test]
fn filtered_velocity_and_delay() {
    let ex = Scenario::default().build().unwrap();
    let mut obs = observation(&ex);
    let spec = SensorSpec { velocity: VelocitySource::Filtered, velocity_cutoff: Some(50.0), delay: 3, ..Default::default() };
    let mut s = Sensors::new(&spec, 0, 1e-3).unwrap();
    let q0 = obs.q[0].x;
    let mut out = Vec::new();
    for k in 0..200 {
        obs.q[0].x = q0 + 0.5 * k as f64 * 1e-3; // a ramp of 0.5 rad/s
        out.push(s.measure(&obs, &ex.nominal));
    }
    // delayed by 3 samples (the first sample held until then)
    assert_eq!(out[2].q[0].x, q0);
    assert_eq!(out[10].q[0].x, q0 + 0.5 * 7.0 * 1e-3);
    // the low-pass settles on the ramp's rate: y_k = 0.5 (1 − (1 − α)^(k−1)) after the first difference
    let alpha = 1.0 - (-std::f64::consts::TAU * 50.0 * 1e-3f64).exp();
    let k = 199 - 3;
    let want = 0.5 * (1.0 - (1.0 - alpha).powi(k));
    assert!((out[199].q_dot[0].x - want).abs() < 1e-9, "{} vs {want}", out[199].q_dot[0].x);
}

#[test]
fn saturated_torques_stay_at_their_limit_and_the_fraction_is_counted() {
    let mut sc = Scenario::default();
    sc.controller.rate = Some(1000.0);
    sc.actuators = Some(ActuatorSpec { torque_limit: Some(PerJoint::All(150.0)), ..Default::default() });
    let (samples, summary) = run(&sc);
    let fraction = summary.saturation_fraction().expect("a torque limit gives saturation fractions");
    let mut any = false;
    for j in 0..6 {
        let col = format!("tau{}", j + 1);
        let count = samples.iter().filter(|s| s.get(&col).abs() == 150.0).count();
        assert!(samples.iter().all(|s| s.get(&col).abs() <= 150.0), "joint {j} exceeds its limit");
        assert_eq!(fraction[j], count as f64 / samples.len() as f64, "joint {j}");
        any |= count > 0;
    }
    assert!(any, "the reference run asks for 526 N m: a 150 N m limit must bite ({fraction:?})");
}

/// Encoders only: the pose from the kinematics of noisy joints, the velocity filtered.
fn noisy_hold(duration: f64) -> Scenario {
    let mut sc = Scenario::default();
    sc.controller.rate = Some(1000.0);
    sc.controller.rbf.w0 = 0.0;
    sc.sim.duration = duration;
    sc.sim.seed = Some(7);
    sc.sensors = Some(SensorSpec {
        q_noise: Some(1e-3),
        velocity: VelocitySource::Filtered,
        velocity_cutoff: Some(50.0),
        pose: PoseSource::Kinematics,
        ..Default::default()
    });
    sc
}

#[test]
fn projection_keeps_w_hat_in_its_ball_in_a_run_that_drifts_without_it() {
    let sc = noisy_hold(15.0);
    let (free, _) = run(&sc);
    let w_max = free.iter().map(|s| s.get("w_hat_norm")).fold(0.0, f64::max);
    let m_max = free.iter().map(|s| s.get("m_hat")).fold(0.0, f64::max);
    let bound = 10.0;
    assert!(w_max > 3.0 * bound && m_max > 10.0, "the noisy run should drift: max ||W^|| = {w_max}, max M^ = {m_max}");
    let mut projected = sc.clone();
    projected.controller.adaptation = AdaptationSpec { w_bound: Some(bound), ..Default::default() };
    let (kept, _) = run(&projected);
    assert_eq!(kept.len(), free.len());
    for s in &kept {
        assert!(s.get("w_hat_norm") <= bound * (1.0 + 1e-12), "||W^|| = {} at t = {}", s.get("w_hat_norm"), s.get("t"));
    }
    assert!(kept.iter().any(|s| s.get("w_hat_norm") > 0.99 * bound), "the bound should be reached");
    // σ̂₀'s box: (M^, J^) stay physical and bounded
    let mut boxed = sc.clone();
    boxed.controller.adaptation = AdaptationSpec { sigma0_min: Some([0.2, 0.01]), sigma0_max: Some([3.0, 0.2]), ..Default::default() };
    let (kept, _) = run(&boxed);
    for s in &kept {
        assert!((0.2..=3.0).contains(&s.get("m_hat")) && (0.01..=0.2).contains(&s.get("j_hat")), "sigma0_hat = ({}, {})", s.get("m_hat"), s.get("j_hat"));
    }
    assert!(kept.iter().any(|s| s.get("m_hat") == 3.0), "the upper face should be reached");
}

#[test]
fn noise_reproduces_with_its_seed_and_changes_with_another() {
    let sc = noisy_hold(0.5);
    let (a, _) = run(&sc);
    let (b, _) = run(&sc);
    assert!(bits(&a) == bits(&b), "the same seed gave different samples");
    let mut other = sc.clone();
    other.sim.seed = Some(8);
    let (c, _) = run(&other);
    assert!(bits(&a) != bits(&c), "another seed gave the same samples");
}

#[test]
fn the_plant_stepper_and_discrete_controller_reproduce_the_sampled_loop() {
    // what a front end with its own loop does (Python's Sim.step): the public
    // parts stepped by hand give the sampled loop's samples, bit for bit
    let mut sc = Scenario::default();
    sc.controller.rate = Some(500.0);
    sc.sim.duration = 0.5;
    let (samples, _) = run(&sc);
    let ex = sc.build().unwrap();
    let np = ex.system.plant_dim();
    let mut stepper = ex.plant_stepper();
    let mut ctrl = ex.discrete_controller();
    let mut x = ex.x0[..np].to_vec();
    let t_period = ex.control_period();
    assert_eq!((stepper.substeps(), t_period), (2, 0.002));
    let mut obs = stepper.observe(0.0, &x, &nalgebra::Vector6::zeros()).unwrap();
    for (k, s) in samples.iter().enumerate() {
        let t = k as f64 * t_period;
        let m = dualarm::sensors::Measurement { q: obs.q, q_dot: obs.q_dot, z: obs.z, z_dot: obs.z_dot };
        assert_eq!(m.z.x, s.get("x"));
        let kin = dualarm::GraspKinematics::measured(&ex.system.plant, t, &x).unwrap();
        let w_before = dualarm::control::rbf::RbfNetwork::weight_norm(ctrl.w_hat());
        assert_eq!(w_before, s.get("w_hat_norm"));
        assert_eq!(ctrl.sigma0_hat().unwrap().x, s.get("m_hat"));
        let out = ctrl.step(t, &kin);
        assert_eq!(out.tau[0], s.get("tau1"));
        obs = stepper.step(t, &mut x, &out.tau).unwrap();
    }
    // the state is settable: Ŵ back to zero
    let zeros = vec![0.0; ctrl.w_hat().len()];
    ctrl.set_w_hat(&zeros).unwrap();
    assert_eq!(dualarm::control::rbf::RbfNetwork::weight_norm(ctrl.w_hat()), 0.0);
    assert!(ctrl.set_w_hat(&[1.0]).is_err());
}

#[test]
fn sampled_keys_are_validated_with_the_key_named() {
    let err = |f: &dyn Fn(&mut Scenario)| {
        let mut sc = Scenario::default();
        f(&mut sc);
        sc.build().err().map(|e| e.to_string()).unwrap_or_default()
    };
    assert!(err(&|s| s.controller.rate = Some(0.0)).starts_with("controller.rate = 0"));
    assert!(err(&|s| {
        s.controller.rate = Some(1000.0);
        s.sim.dt = Some(3e-4)
    })
    .contains("divides the control period"));
    assert!(err(&|s| s.sensors = Some(SensorSpec::default())).starts_with("sensors = (given): expected controller.rate"));
    assert!(err(&|s| {
        s.controller.rate = Some(1000.0);
        s.sensors = Some(SensorSpec { velocity: VelocitySource::Filtered, ..Default::default() })
    })
    .starts_with("sensors.velocity_cutoff"));
    assert!(err(&|s| s.controller.adaptation.freeze_on_saturation = true).starts_with("controller.adaptation.freeze_on_saturation"));
    assert!(err(&|s| s.model.object.mass = Some(-1.0)).starts_with("model.object.mass = -1"));
    assert!(err(&|s| s.model.arms.right.inertias = Some([0.1, 0.0, 0.1])).starts_with("model.arms.right.inertias[1]"));
}

#[test]
fn per_body_nominal_model() {
    let mut sc = Scenario::default();
    sc.object.mass = 2.0;
    sc.model.object.mass = Some(1.0);
    sc.model.arms.left.masses = Some([1.0, 2.0, 3.0]);
    let ex = sc.build().unwrap();
    assert_eq!(ex.nominal.object.mass(), 1.0);
    assert_eq!(ex.nominal.object.inertia(), ex.model.object.inertia() / 1.3, "the inertia left out follows the deviation");
    assert_eq!(ex.nominal.arms[0].links()[2].mass, 3.0);
    assert_eq!(ex.nominal.arms[1].links()[2].mass, 1.0 / 1.3);
    let ctrl = ex.discrete_controller();
    assert_eq!(ctrl.sigma0_hat().unwrap().x, 1.0, "sigma0_hat(0) is the nominal object");
}

#[test]
fn the_pad_plant_chooses_its_own_step() {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    let ex = sc.build().unwrap();
    match ex.step.source {
        dualarm::sim::step::StepSource::PlantRule(Some(b)) => assert!(ex.dt <= 0.9 * b && ex.dt > 0.1 * b, "{} vs {b}", ex.dt),
        other => panic!("expected a step from the stability bound, got {other:?}"),
    }
    sc.controller.rate = Some(1000.0);
    let ex = sc.build().unwrap();
    assert!((ex.dt * ex.step.substeps as f64 - 1e-3).abs() < 1e-15 && ex.step.substeps > 1);
    sc.sim.dt = Some(1e-3);
    let e = sc.build().unwrap_err().to_string();
    assert!(e.starts_with("sim.dt = 0.001") && e.contains("stability bound"), "{e}");
}

#[test]
fn with_encoder_pose_a_drop_lets_the_run_go_on_with_the_arms_limp() {
    // The paper's F^d (no squeeze) drops the object on the pads within 0.11 s.
    // The controller then lets go, and the limp arms swing through a pose where
    // σ_min(J_i) < plant.sigma_min (about 0.17 s here). The pose measured from
    // the encoders must not end the run there, as the plant's own does not
    // (docs/holding.md, *The map at 1 kHz with encoder-derived pose*).
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.sim.dt = Some(1e-4);
    sc.sim.duration = 0.3;
    sc.controller.rate = Some(1000.0);
    sc.controller.rbf.w0 = 0.0;
    sc.sensors = Some(SensorSpec { encoder_counts: Some(1 << 17), pose: PoseSource::Kinematics, ..Default::default() });
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps);
    ex.run(&mut rec).expect("a dropped object does not end the run");
    let s = ex.summarise(&rec.samples);
    assert_eq!(rec.samples.len(), 301, "t = 0, 1 ms, ..., 0.3 s");
    let dropped = s.dropped_at.expect("the paper's F^d drops the object");
    let after: Vec<&Sample> = rec.samples.iter().filter(|r| r.get("t") > dropped).collect();
    assert!(after.iter().all(|r| r.get("held") == 0.0), "a drop is final");
    assert!(after.iter().all(|r| (1..=6).all(|j| r.get(&format!("tau{j}")) == 0.0)), "the controller lets go");
    let sigma = after.iter().map(|r| r.get("sigma_min1").min(r.get("sigma_min2"))).fold(f64::INFINITY, f64::min);
    assert!(sigma < sc.plant.sigma_min, "the limp arms pass near a singular pose (min sigma_min {sigma})");
}
