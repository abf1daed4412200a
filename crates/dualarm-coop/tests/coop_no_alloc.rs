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

#[test]
fn the_controlled_step_does_not_allocate() {
    let (model, chain, mut x) = support::chain();
    let posture = support::posture(&x);
    let controller = CoopController::new(model, Gains::default(), [&posture[0], &posture[1]]);
    let mut run = CoopLoop::new(chain, Some((controller, support::path(2.0))));
    run.step(0.0, &mut x, 1e-3).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let mut t = 1e-3;
    for _ in 0..200 {
        run.step(t, &mut x, 1e-3).unwrap();
        t += 1e-3;
    }
    let n = ALLOCATIONS.load(Ordering::Relaxed) - before;
    assert_eq!(n, 0, "{n} allocations in 200 steps");
}
