//! Zero heap allocations per tick for a compiled behavior, counted by a
//! global allocator while Listing 2 (through `playful!`) ticks over a sweep
//! of world states, NaN included.
//!
//! The allocator counts per thread (a thread-local counter), so the other
//! tests of this file, which the harness runs on threads of their own at the
//! same time, cannot add to a measurement; the second test shows it.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

struct Counting;

thread_local! {
    /// Allocations (and reallocations) made by this thread so far.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// Counts one allocation on the calling thread. `try_with`: a thread being
/// torn down (its locals gone) still allocates, uncounted.
fn count() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

/// The calling thread's allocations so far.
fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

// SAFETY: forwards to the system allocator, only counting calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: same contract as `GlobalAlloc::alloc`.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as `GlobalAlloc::dealloc`.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: same contract as `GlobalAlloc::realloc`.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

playful_macro::playful! {
    mod listing2;
    library = pepper;
    file = "examples/scripts/listing2.pf";
}

struct Visitor(f64);

impl listing2::World for Visitor {
    fn d(&self) -> f64 {
        self.0
    }
}

#[test]
fn ticking_a_compiled_behavior_never_allocates() {
    let worlds: Vec<Visitor> = (0..2000)
        .map(|i| match i % 97 {
            0 => Visitor(f64::NAN),
            _ => Visitor(6.0 - f64::from(i % 600) * 0.01),
        })
        .collect();
    let mut behavior = listing2::Behavior::new();
    let mut transitions = 0usize;
    let before = allocations();
    for w in &worlds {
        let step = behavior.tick(w);
        transitions += usize::from(step.started != listing2::Commands::NONE);
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "ticking allocated {} times",
        after - before
    );
    // The sweep did exercise the behavior.
    assert!(transitions > 20, "{transitions} ticks started a command");
}

#[test]
fn allocations_are_counted_per_thread() {
    // This thread's own allocations are seen, one by one.
    let before = allocations();
    let boxes: Vec<Box<u64>> = (0..100).map(|i| black_box(Box::new(i))).collect();
    assert_eq!(allocations() - before, 101, "100 boxes and their vector");
    drop(black_box(boxes));
    // Another thread allocating all along is not: each thread sees only
    // its own (with a process-wide counter, the first test of this file
    // would fail whenever it ran beside this one).
    let worker = std::thread::spawn(|| {
        let before = allocations();
        for i in 0..10_000u32 {
            drop(black_box(vec![i; 4]));
        }
        allocations() - before
    });
    let mine = allocations();
    let theirs = worker.join().expect("the worker ran");
    assert_eq!(theirs, 10_000, "the worker counted its own allocations");
    assert!(
        allocations() - mine < 10,
        "the worker's allocations leaked into this thread's count"
    );
}
