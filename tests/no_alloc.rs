//! Zero heap allocations per tick for a compiled behavior, counted by a
//! global allocator while Listing 2 (through `playful!`) ticks over a sweep
//! of world states, NaN included.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator, only counting calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: same contract as `GlobalAlloc::alloc`.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as `GlobalAlloc::dealloc`.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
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
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for w in &worlds {
        let step = behavior.tick(w);
        transitions += usize::from(step.started != listing2::Commands::NONE);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(
        after - before,
        0,
        "ticking allocated {} times",
        after - before
    );
    // The sweep did exercise the behavior.
    assert!(transitions > 20, "{transitions} ticks started a command");
}
