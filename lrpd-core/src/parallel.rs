//! The learner's use of a second core: whether there is one, and maps
//! over independent jobs (one per resource) on two threads whose results
//! come back in the jobs' order, so that they are the one-thread results.

use std::sync::{Mutex, PoisonError};

/// Whether a second thread can run beside this one (two cores or more in
/// this process's affinity mask and quota).
pub(crate) fn two_cores() -> bool {
    std::thread::available_parallelism().map_or(1, |n| n.get()) > 1
}

/// `job(0), ..., job(n - 1)` in this order; with `parallel`, on this thread
/// and a worker, each taking the next job not yet taken (so a long job on
/// one thread does not hold back the others). A job's panic is the caller's.
pub(crate) fn map_jobs<T: Send>(
    n: usize,
    parallel: bool,
    job: impl Fn(usize) -> T + Sync,
) -> Vec<T> {
    map_items_with((0..n).collect(), parallel, &mut (), |_, i| job(i))
}

/// `job(state, item)` for each of `items`, the results in the items'
/// order; with `parallel`, on this thread (in `state`) and a worker (in a
/// clone of `state`, taken before any job runs), each taking the next item
/// not yet taken. A job's panic is the caller's.
pub(crate) fn map_items_with<S: Clone + Send, I: Send, T: Send>(
    items: Vec<I>,
    parallel: bool,
    state: &mut S,
    job: impl Fn(&mut S, I) -> T + Sync,
) -> Vec<T> {
    if !parallel || items.len() < 2 {
        return items.into_iter().map(|item| job(state, item)).collect();
    }
    // Each item is handed out once, by whichever thread asks first.
    let queue = Mutex::new(items.into_iter().enumerate());
    let run = |state: &mut S| {
        let mut done = Vec::new();
        loop {
            let next = queue.lock().unwrap_or_else(PoisonError::into_inner).next();
            let Some((i, item)) = next else {
                return done;
            };
            done.push((i, job(state, item)));
        }
    };
    let mut forked = state.clone();
    let (mut all, theirs) = std::thread::scope(|scope| {
        let worker = scope.spawn(|| run(&mut forked));
        let mine = run(state);
        let theirs = match worker.join() {
            Ok(v) => v,
            Err(panic) => std::panic::resume_unwind(panic),
        };
        (mine, theirs)
    });
    all.extend(theirs);
    all.sort_by_key(|(i, _)| *i);
    all.into_iter().map(|(_, v)| v).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_back_in_order() {
        for parallel in [false, true] {
            for n in [0, 1, 2, 7] {
                let out = map_jobs(n, parallel, |i| i * i);
                assert_eq!(out, (0..n).map(|i| i * i).collect::<Vec<_>>());
                let mut state = 10;
                let items: Vec<String> = (0..n).map(|i| i.to_string()).collect();
                let out = map_items_with(items.clone(), parallel, &mut state, |s, item| {
                    *s += 1;
                    format!("{item}!")
                });
                let want: Vec<String> = items.iter().map(|i| format!("{i}!")).collect();
                assert_eq!(out, want);
            }
        }
    }
}
