//! The closed loop's step (plant, controller, RK4, projection) performs no
//! heap allocation once built.

mod support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use dualarm_coop::closed_loop::CoopLoop;
use dualarm_coop::control::{CoopController, Gains};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations during 200 steps of `run` from `x`, after one step to warm up.
fn allocations_in_200_steps(run: &mut CoopLoop, x: &mut [f64]) -> usize {
    run.step(0.0, x, 1e-3).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let mut t = 1e-3;
    for _ in 0..200 {
        run.step(t, x, 1e-3).unwrap();
        t += 1e-3;
    }
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

// one test (the counter is global: a test running beside it would count too)
#[test]
fn the_controlled_step_does_not_allocate_with_a_fixed_or_an_adapted_object_model() {
    for object_rate in [0.0, 100.0] {
        let (model, chain, mut x) = support::chain();
        let posture = support::posture(&x);
        let controller = CoopController::new(model, Gains { object_rate, ..Gains::default() }, [&posture[0], &posture[1]]);
        if object_rate > 0.0 {
            x.extend_from_slice(&controller.initial_theta().unwrap());
        }
        let mut run = CoopLoop::new(chain, Some((controller, support::path(2.0))));
        assert_eq!(run.state_dim(), x.len());
        let n = allocations_in_200_steps(&mut run, &mut x);
        assert_eq!(n, 0, "{n} allocations in 200 steps (object_rate {object_rate})");
    }
}
