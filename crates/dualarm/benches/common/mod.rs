//! Shared set-up of the benchmarks: the reference scenario, a state on its
//! path, and the clock the benchmarks are timed by.
#![allow(dead_code)] // each benchmark uses a part

use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::Criterion;
use dualarm::experiment::Experiment;
use dualarm::sim::rk4::Rk4;
use dualarm::Scenario;

/// Time of the benchmarked state, s: mid-path, where errors, rates and the
/// adapted weights are all non-trivial.
pub const T_STATE: f64 = 1.0;

/// The reference experiment and its closed-loop state at [`T_STATE`], reached
/// by integrating from the start (RK4, dt = 1 ms).
pub fn reference_state() -> (Experiment, Vec<f64>) {
    let ex = Scenario::default().build().expect("the reference scenario builds");
    let mut sys = ex.system.clone();
    let mut x = ex.x0.clone();
    let mut rk = Rk4::new(x.len());
    let steps = (T_STATE / ex.dt).round() as usize;
    for k in 0..steps {
        rk.step(&mut sys, k as f64 * ex.dt, &mut x, ex.dt).expect("the reference run does not fail");
    }
    (ex, x)
}

/// One whole run of (a copy of) `ex`, every sample kept in memory, then its
/// summary: what the run benchmarks time.
pub fn run_recorded(ex: &Experiment) -> dualarm::record::Summary {
    let mut ex = ex.clone();
    let mut rec = dualarm::record::Recorder::with_capacity(ex.steps + 1);
    ex.run(&mut rec).expect("the benchmarked run does not fail");
    dualarm::record::Summary::of(&rec.samples)
}

/// The pad-plant reference: the reference scenario on `plant.kind = "friction"`
/// with `controller.squeeze = "auto"`, 3 s.
pub fn pad_scenario() -> Scenario {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.controller.squeeze = dualarm::control::squeeze::Squeeze::Auto;
    sc.sim.dt = Some(1e-4);
    sc
}

/// The benchmarks' clock: the benchmark thread's CPU time
/// (`CLOCK_THREAD_CPUTIME_ID`), so that the colleagues' builds sharing this
/// machine's two cores do not count as our time; `DUALARM_BENCH_CLOCK=wall`
/// selects wall-clock time (criterion's default).
pub struct Clock {
    wall: bool,
}

#[repr(C)]
struct Timespec {
    tv_sec: i64,
    tv_nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
}

/// Linux's `CLOCK_THREAD_CPUTIME_ID`.
const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

fn thread_cpu_ns() -> u64 {
    let mut ts = Timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    let rc = unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

static WALL: WallTime = WallTime;

impl Measurement for Clock {
    type Intermediate = (std::time::Instant, u64);
    type Value = std::time::Duration;

    fn start(&self) -> Self::Intermediate {
        (std::time::Instant::now(), if self.wall { 0 } else { thread_cpu_ns() })
    }
    fn end(&self, (t0, c0): Self::Intermediate) -> Self::Value {
        if self.wall {
            t0.elapsed()
        } else {
            std::time::Duration::from_nanos(thread_cpu_ns() - c0)
        }
    }
    fn add(&self, a: &Self::Value, b: &Self::Value) -> Self::Value {
        *a + *b
    }
    fn zero(&self) -> Self::Value {
        std::time::Duration::ZERO
    }
    fn to_f64(&self, v: &Self::Value) -> f64 {
        v.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        WALL.formatter()
    }
}

/// Criterion timed by [`Clock`].
pub fn criterion() -> Criterion<Clock> {
    let wall = std::env::var("DUALARM_BENCH_CLOCK").is_ok_and(|v| v == "wall");
    Criterion::default().with_measurement(Clock { wall })
}
