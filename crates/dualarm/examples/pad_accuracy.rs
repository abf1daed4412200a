//! The integrators on the pad plant against RK4 at 1e-5 s, every 1 ms sample:
//! the table of docs/benchmarks.md (*ROSW: error-controlled Rosenbrock-W*).
//!
//! ```sh
//! cargo run --release -p dualarm --example pad_accuracy
//! ```
//!
//! Held run: `plant.kind = "friction"`, `controller.squeeze = "auto"`, 3 s;
//! dropped run: the same with `controller.rbf.w0 = 0`, 0.3 s. Prints the
//! largest |Δx|, |Δy| (m) and |Δθ| (rad) over all samples and before 50 ms.

use dualarm::experiment::Loop;
use dualarm::sim::Integrator;
use dualarm::Scenario;

/// The pose (x, y, θ) every `every`-th sample.
fn run(integrator: Integrator, dt: f64, w0: f64, duration: f64, every: usize) -> Vec<[f64; 3]> {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.controller.squeeze = dualarm::control::squeeze::Squeeze::Auto;
    sc.controller.rbf.w0 = w0;
    sc.sim.duration = duration;
    sc.sim.integrator = integrator;
    sc.sim.dt = Some(dt);
    let mut ex = sc.build().expect("the pad reference builds");
    let mut out = Vec::with_capacity(ex.steps / every + 2);
    let mut k = 0usize;
    let mut obs = |_t: f64, _x: &[f64], s: &Loop| {
        if k.is_multiple_of(every) {
            let z = s.outputs().expect("observed after an evaluation").kin.z;
            out.push([z[0], z[1], z[2]]);
        }
        k += 1;
    };
    ex.run(&mut obs).expect("the run completes");
    out
}

fn worst(a: &[[f64; 3]], b: &[[f64; 3]], n: usize) -> [f64; 3] {
    let mut m = [0.0f64; 3];
    for (p, q) in a.iter().zip(b).take(n) {
        for i in 0..3 {
            m[i] = m[i].max((p[i] - q[i]).abs());
        }
    }
    m
}

fn main() {
    let cases = [
        ("rosw 1e-3 s", Integrator::Rosw, 1e-3),
        ("rk4 1e-4 s", Integrator::Rk4, 1e-4),
        ("rk4 5e-5 s", Integrator::Rk4, 5e-5),
        ("rk4 2e-5 s", Integrator::Rk4, 2e-5),
        ("ros2 5e-4 s", Integrator::Ros2, 5e-4),
    ];
    for (run_name, w0, duration) in [("held (3 s)", 6.0, 3.0), ("dropped (rbf.w0 = 0, 0.3 s)", 0.0, 0.3)] {
        let reference = run(Integrator::Rk4, 1e-5, w0, duration, 100);
        println!("{run_name}: max |Δx| m, |Δy| m, |Δθ| rad against RK4 1e-5 s");
        for (name, integrator, dt) in cases {
            let got = run(integrator, dt, w0, duration, (1e-3 / dt).round() as usize);
            let all = worst(&got, &reference, got.len());
            let early = worst(&got, &reference, 50);
            println!("  {name:12} all samples {:.1e} {:.1e} {:.1e}   before 50 ms {:.1e} {:.1e} {:.1e}", all[0], all[1], all[2], early[0], early[1], early[2]);
        }
    }
}
