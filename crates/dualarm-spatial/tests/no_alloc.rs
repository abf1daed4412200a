//! No algorithm allocates once `Data` is built (a counting global allocator).

mod support;

use std::alloc::{GlobalAlloc, Layout, System as SystemAlloc};
use std::cell::Cell;

use dualarm_spatial::*;
use support::chain::{synthetic, Rng};

struct Counting;

thread_local! {
    // per thread: the test harness's own threads allocate while a test runs
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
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

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(Cell::get);
    f();
    ALLOCATIONS.with(Cell::get) - before
}

/// One algorithm call on the workspace.
type Call<'a> = &'a dyn Fn(&mut Data);

#[test]
fn no_algorithm_allocates_after_data_is_built() {
    let model = synthetic(7, 1);
    let mut data = Data::new(&model);
    let mut rng = Rng(2);
    let (q, v, a) = (rng.vector(7, -2.0, 2.0), rng.vector(7, -2.0, 2.0), rng.vector(7, -2.0, 2.0));
    let tip = model.tip_frame();
    let checks: [(&str, Call); 14] = [
        ("forward_kinematics", &|d| forward_kinematics(&model, d, &q)),
        ("forward_kinematics_motion", &|d| forward_kinematics_motion(&model, d, &q, &v, &a)),
        ("update_frame_placements", &|d| update_frame_placements(&model, d)),
        ("frame_velocity", &|d| {
            std::hint::black_box(frame_velocity(&model, d, tip, Reference::LocalWorldAligned));
        }),
        ("frame_classical_acceleration", &|d| {
            std::hint::black_box(frame_classical_acceleration(&model, d, tip));
        }),
        ("compute_joint_jacobians", &|d| {
            compute_joint_jacobians(&model, d, &q);
        }),
        ("frame_jacobian", &|d| {
            for r in [Reference::Local, Reference::World, Reference::LocalWorldAligned] {
                frame_jacobian(&model, d, &q, tip, r);
            }
        }),
        ("frame_jacobian_time_variation_times_v", &|d| {
            std::hint::black_box(frame_jacobian_time_variation_times_v(&model, d, &q, &v, tip, Reference::Local));
        }),
        ("rnea", &|d| {
            rnea(&model, d, &q, &v, &a);
        }),
        ("nonlinear_effects and gravity", &|d| {
            nonlinear_effects(&model, d, &q, &v);
            gravity(&model, d, &q);
        }),
        ("crba", &|d| {
            crba(&model, d, &q);
        }),
        ("aba", &|d| {
            aba(&model, d, &q, &v, &a);
        }),
        ("joint_torque_regressor", &|d| {
            joint_torque_regressor(&model, d, &q, &v, &a);
        }),
        ("energies", &|d| {
            std::hint::black_box(kinetic_energy(&model, d, &q, &v) + potential_energy(&model, d, &q));
        }),
    ];
    for (name, f) in checks {
        let n = allocations_during(|| {
            for _ in 0..10 {
                f(&mut data);
            }
        });
        assert_eq!(n, 0, "{name} allocated {n} times");
    }
    let n = allocations_during(|| {
        let y = body_regressor(&Motion::zero(), &Motion::zero());
        std::hint::black_box(y);
    });
    assert_eq!(n, 0, "body_regressor allocated {n} times");
}
