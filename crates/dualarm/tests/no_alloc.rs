//! The control step and the whole stepping loop perform no heap allocation
//! after set-up (a counting global allocator).

use std::alloc::{GlobalAlloc, Layout, System as SystemAlloc};
use std::cell::Cell;

use dualarm::control::Controller;
use dualarm::plant::Plant;
use dualarm::record::Recorder;
use dualarm::sim::{rk4::Rk4, System};
use dualarm::Scenario;

struct Counting;

thread_local! {
    // per thread: the test harness's own threads allocate while a test runs
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // const-initialised and without a destructor: never allocates, valid at thread exit
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { SystemAlloc.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { SystemAlloc.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { SystemAlloc.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by the calling thread while `f` runs.
fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

#[test]
fn control_step_and_stepping_loop_do_not_allocate() {
    for kind in ["paper", "paper-no-nn", "eq14", "computed-torque", "passive"] {
        let mut sc = Scenario::default();
        sc.controller.kind = serde_plain(kind);
        let ex = sc.build().unwrap();
        let mut sys = ex.system.clone();
        let np = sys.plant_dim();
        let kin = dualarm::GraspKinematics::measured(&sys.plant, 0.0, &ex.x0[..np]).unwrap();
        let r = sys.trajectory.at(0.1);
        let mut dstate = vec![0.0; sys.controller.state_dim()];
        let xc = ex.x0[np..].to_vec();
        let n = allocations_during(|| {
            for k in 0..100 {
                let out = sys.controller.control(k as f64 * 1e-3, &kin, &r, &xc, &mut dstate);
                std::hint::black_box(out);
            }
        });
        assert_eq!(n, 0, "{kind}: the control step allocated {n} times");

        let mut rk = Rk4::new(sys.dim());
        let mut x = ex.x0.clone();
        // a passive fall leaves the workspace after ~0.75 s: stop it before
        let steps = if kind == "passive" { 500 } else { ex.steps };
        let mut rec = Recorder::with_capacity(steps);
        let n = allocations_during(|| {
            for k in 0..steps {
                rk.step_observed(&mut sys, k as f64 * ex.dt, &mut x, ex.dt, &mut rec).unwrap();
            }
        });
        assert_eq!(rec.samples.len(), steps);
        assert_eq!(n, 0, "{kind}: the stepping loop allocated {n} times");
    }
}

fn serde_plain<T: serde::de::DeserializeOwned>(s: &str) -> T {
    use serde::de::IntoDeserializer;
    let d: serde::de::value::StrDeserializer<serde::de::value::Error> = s.into_deserializer();
    T::deserialize(d).unwrap()
}

#[test]
fn sampled_loop_with_every_option_on_does_not_allocate() {
    use dualarm::actuators::{ActuatorSpec, PerJoint};
    use dualarm::control::update_law::AdaptationSpec;
    use dualarm::sensors::{PoseSource, SensorSpec, VelocitySource};
    for pose in [PoseSource::Kinematics, PoseSource::Tracker] {
        let mut sc = Scenario::default();
        sc.controller.rate = Some(1000.0);
        sc.sim.seed = Some(3);
        sc.sensors = Some(SensorSpec {
            encoder_counts: Some(1 << 16),
            q_noise: Some(1e-4),
            velocity: VelocitySource::Filtered,
            velocity_cutoff: Some(100.0),
            pose,
            tracker_noise: (pose == PoseSource::Tracker).then_some([1e-4, 1e-4, 1e-4]),
            tracker_latency: (pose == PoseSource::Tracker).then_some(2),
            delay: 1,
        });
        sc.actuators = Some(ActuatorSpec { torque_limit: Some(PerJoint::All(300.0)), rate_limit: Some(PerJoint::All(1e5)), time_constant: Some(2e-3) });
        sc.controller.adaptation = AdaptationSpec {
            sigma: Some(0.1),
            sigma_switch: Some(200.0),
            e_modification: Some(0.01),
            w_bound: Some(500.0),
            sigma0_min: Some([0.1, 0.001]),
            sigma0_max: Some([5.0, 1.0]),
            dead_zone: Some(1e-6),
            freeze_on_saturation: true,
        };
        let mut ex = sc.build().unwrap();
        let np = ex.system.plant_dim();
        let mut x = ex.x0[..np].to_vec();
        let steps = 1000;
        let mut rec = Recorder::with_capacity(steps + 1);
        let digital = ex.digital.as_mut().expect("a control rate gives the sampled loop");
        let n = allocations_during(|| digital.run(&mut x, steps, &mut rec).unwrap());
        assert_eq!(rec.samples.len(), steps + 1, "every period and the end");
        assert_eq!(n, 0, "{pose:?}: the sampled loop allocated {n} times");
        // the front-end parts: plant stepper and discrete controller
        let mut stepper = ex.plant_stepper();
        let mut ctrl = ex.discrete_controller();
        let mut x = ex.x0[..np].to_vec();
        let mut kin = dualarm::GraspKinematics::measured(&ex.system.plant, 0.0, &x).unwrap();
        let n = allocations_during(|| {
            for k in 0..100 {
                let t = k as f64 * 1e-3;
                ex.system.plant.measure(t, &x, &mut kin).unwrap();
                let out = ctrl.step(t, &kin);
                let obs = stepper.step(t, &mut x, &out.tau).unwrap();
                std::hint::black_box(obs);
            }
        });
        assert_eq!(n, 0, "{pose:?}: stepper and discrete controller allocated {n} times");
    }
}

#[test]
fn optimal_squeeze_control_step_and_pad_loop_do_not_allocate() {
    use dualarm::control::squeeze::Squeeze;
    use dualarm::scenario::PlantKind;
    for (w0, max_normal_force) in [(6.0, None), (0.0, Some(3.0))] {
        let mut sc = Scenario::default();
        sc.plant.kind = PlantKind::Friction;
        sc.sim.dt = Some(1e-4);
        sc.controller.squeeze = Squeeze::Optimal;
        sc.controller.rbf.w0 = w0;
        // a cap the load exceeds: the least-violating branch runs too
        // (3 N < the 4.9 N / 0.8 that half the weight needs)
        sc.controller.max_normal_force = max_normal_force;
        sc.controller.min_normal_force = Some(0.0);
        let ex = sc.build().unwrap();
        let mut sys = ex.system.clone();
        let np = sys.plant_dim();
        let kin = dualarm::GraspKinematics::measured(&sys.plant, 0.0, &ex.x0[..np]).unwrap();
        let r = sys.trajectory.at(0.1);
        let mut dstate = vec![0.0; sys.controller.state_dim()];
        let xc = ex.x0[np..].to_vec();
        let n = allocations_during(|| {
            for k in 0..100 {
                let out = sys.controller.control(k as f64 * 1e-3, &kin, &r, &xc, &mut dstate);
                std::hint::black_box(out);
            }
        });
        assert_eq!(n, 0, "optimal: the control step allocated {n} times");
        let mut rk = Rk4::new(sys.dim());
        let mut x = ex.x0.clone();
        let steps = 2000;
        let mut rec = Recorder::with_capacity(steps);
        let n = allocations_during(|| {
            for k in 0..steps {
                rk.step_observed(&mut sys, k as f64 * ex.dt, &mut x, ex.dt, &mut rec).unwrap();
            }
        });
        assert_eq!(rec.samples.len(), steps);
        if max_normal_force.is_some() {
            let flagged = rec.samples.iter().filter(|s| s.get("squeeze_violation") > 0.0).count();
            assert!(flagged > 0, "the capped run must take the least-violating branch");
        }
        assert_eq!(n, 0, "optimal: the pad loop allocated {n} times");
    }
}

#[test]
fn every_object_law_steps_without_allocating() {
    use dualarm::control::object_law::{ArmIdentification, IdentificationSpec, ObjectLaw, RegressorSource};
    use dualarm::control::squeeze::Squeeze;
    use dualarm::sensors::{PoseSource, SensorSpec, VelocitySource};
    for law in [ObjectLaw::Composite, ObjectLaw::Memory, ObjectLaw::Drem] {
        // continuous time, arms' scales identified, the planned regressor and the auto squeeze
        // (whose prediction uses the learnt payload)
        let mut sc = Scenario::default();
        sc.controller.object_law = law;
        sc.controller.squeeze = Squeeze::Auto;
        sc.controller.identification = IdentificationSpec { regressor: Some(RegressorSource::Planned), ..Default::default() };
        let ex = sc.build().unwrap();
        let mut sys = ex.system.clone();
        let np = sys.plant_dim();
        let kin = dualarm::GraspKinematics::measured(&sys.plant, 0.0, &ex.x0[..np]).unwrap();
        let r = sys.trajectory.at(0.1);
        let mut dstate = vec![0.0; sys.controller.state_dim()];
        let xc = ex.x0[np..].to_vec();
        let n = allocations_during(|| {
            for k in 0..100 {
                let out = sys.controller.control(k as f64 * 1e-3, &kin, &r, &xc, &mut dstate);
                std::hint::black_box(out);
            }
        });
        assert_eq!(n, 0, "{law:?}: the control step allocated {n} times");
        let mut rk = Rk4::new(sys.dim());
        let mut x = ex.x0.clone();
        let steps = 300;
        let mut rec = Recorder::with_capacity(steps);
        let n = allocations_during(|| {
            for k in 0..steps {
                rk.step_observed(&mut sys, k as f64 * ex.dt, &mut x, ex.dt, &mut rec).unwrap();
            }
        });
        assert_eq!(n, 0, "{law:?}: the stepping loop allocated {n} times");
        assert!(rec.samples.last().unwrap().get("excitation") > 0.0, "{law:?}: the path excites");

        // sampled at 1 kHz with encoders and the filtered velocity (the lagged regression),
        // every arm parameter free (the largest information matrix)
        let mut sc = Scenario::default();
        sc.controller.object_law = law;
        sc.controller.rate = Some(1000.0);
        sc.controller.identification = IdentificationSpec { arms: Some(ArmIdentification::All), ..Default::default() };
        sc.sensors = Some(SensorSpec {
            encoder_counts: Some(1 << 17),
            q_noise: None,
            velocity: VelocitySource::Filtered,
            velocity_cutoff: Some(30.0),
            pose: PoseSource::Kinematics,
            tracker_noise: None,
            tracker_latency: None,
            delay: 0,
        });
        let mut ex = sc.build().unwrap();
        let mut x = ex.x0[..np].to_vec();
        let steps = 300;
        let mut rec = Recorder::with_capacity(steps + 1);
        let digital = ex.digital.as_mut().expect("a control rate gives the sampled loop");
        let n = allocations_during(|| digital.run(&mut x, steps, &mut rec).unwrap());
        assert_eq!(rec.samples.len(), steps + 1);
        assert_eq!(n, 0, "{law:?}: the sampled loop allocated {n} times");
    }
}

#[test]
fn rosw_pad_loop_does_not_allocate() {
    use dualarm::control::squeeze::Squeeze;
    use dualarm::experiment::FactoredRosW;
    use dualarm::scenario::PlantKind;
    use dualarm::sim::rosenbrock_w::{RosenbrockW, Tableau};
    let mut sc = Scenario::default();
    sc.plant.kind = PlantKind::Friction;
    sc.controller.squeeze = Squeeze::Auto;
    sc.sim.integrator = dualarm::sim::Integrator::Rosw;
    // the squeeze's onset: rejected sub-steps and fresh Jacobians
    sc.sim.duration = 0.1;
    let ex = sc.build().unwrap();
    let steps = ex.steps;
    // the factored stepper (the paper's network law), then the plain method on the full state
    let mut sys = ex.system.clone();
    let mut w = FactoredRosW::new(&sys).expect("the reference controller's weights are rank one");
    let mut x = ex.x0.clone();
    let mut rec = Recorder::with_capacity(steps + 1);
    let n = allocations_during(|| w.simulate(&mut sys, &mut x, 0.0, ex.dt, steps, &mut rec).unwrap());
    assert_eq!(rec.samples.len(), steps + 1);
    assert_eq!(n, 0, "factored rosw: the pad loop allocated {n} times");
    let mut sys = ex.system.clone();
    let mut m = RosenbrockW::new(Tableau::ros34pw2(), sys.dim());
    let mut x = ex.x0.clone();
    let mut rec = Recorder::with_capacity(steps + 1);
    let n = allocations_during(|| m.simulate(&mut sys, &mut x, 0.0, ex.dt, steps, &mut rec).unwrap());
    assert_eq!(rec.samples.len(), steps + 1);
    assert_eq!(n, 0, "rosw: the pad loop allocated {n} times");
}
