//! One call's work shared with pool threads that join it only if they start in time.
//!
//! A rayon scope waits for every job spawned in it to run, even a helper whose thread was
//! asleep and wakes only after the calling thread has done all the work; and a calling thread
//! outside the pool waits on a condition variable, so that each call ends with a futex sleep and
//! wake. On the project machine a 10⁵-value kernel of about 20 µs a thread (`CCT_to_mired`) made
//! 2.5 context switches a call that way, its median 34 µs against its best of 24.
//!
//! Here each helper holds a ticket. A helper that starts claims its ticket and works; when the
//! work has run out the calling thread closes the tickets not yet claimed (their helpers return
//! at once, touching nothing of the call) and waits only for the claimed ones: spinning first, as
//! a helper is at most one item from finishing, then parked until the helper unparks it.

use std::any::Any;
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::Thread;
use std::time::{Duration, Instant};

/// A ticket's states: no helper has started; a helper is working; the caller closed it before
/// any helper started; the helper has finished.
const OPEN: u8 = 0;
const CLAIMED: u8 = 1;
const CLOSED: u8 = 2;
const FINISHED: u8 = 3;

/// How long the caller spins for a claimed helper before it parks: longer than an item of a
/// call short enough for a wake-up to matter (a few µs), short against an item of a long one.
const SPIN: Duration = Duration::from_micros(30);

/// One helper's part in a call.
struct Ticket {
    state: AtomicU8,
    /// The calling thread, unparked when the helper finishes.
    caller: Thread,
    /// A panic of the helper's work, raised again on the calling thread.
    panic: Mutex<Option<Box<dyn Any + Send>>>,
}

/// The call's work with its lifetime erased. A helper dereferences it only after claiming its
/// ticket, and `run_with_helpers` neither returns nor unwinds before every claimed ticket has
/// finished.
struct Work(*const (dyn Fn() + Sync + 'static));

// SAFETY: the work is `Sync`, so calling it from another thread is sound; the pointer is only
// dereferenced while the call is alive (see `Work`).
unsafe impl Send for Work {}

impl Ticket {
    /// The helper's job: the work, if the ticket is still open.
    fn run(&self, work: Work) {
        if self.state.compare_exchange(OPEN, CLAIMED, Ordering::Acquire, Ordering::Relaxed).is_err() {
            return;
        }
        // SAFETY: the ticket is claimed, so the call waits for it before its work is dropped.
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| unsafe { (*work.0)() }));
        if let Err(payload) = result {
            *self.panic.lock().unwrap_or_else(|e| e.into_inner()) = Some(payload);
        }
        // After this store the call may end: only the ticket (an Arc the job holds) is used.
        self.state.store(FINISHED, Ordering::Release);
        self.caller.unpark();
    }

    /// Closes the ticket if no helper has claimed it, else waits until its helper finishes.
    fn close_or_wait(&self) {
        match self.state.compare_exchange(OPEN, CLOSED, Ordering::Acquire, Ordering::Acquire) {
            Ok(_) | Err(CLOSED) | Err(FINISHED) => return,
            Err(_) => {}
        }
        let start = Instant::now();
        while self.state.load(Ordering::Acquire) != FINISHED {
            if start.elapsed() < SPIN {
                // (The clock read once every 64 spins.)
                for _ in 0..64 {
                    std::hint::spin_loop();
                }
            } else {
                // The helper unparks this thread when it finishes (a token: no lost wake-up).
                std::thread::park_timeout(Duration::from_millis(1));
            }
        }
    }
}

/// Closes or waits for every ticket, also when the caller's own work unwinds.
struct Join<'a>(&'a [Arc<Ticket>]);

impl Drop for Join<'_> {
    fn drop(&mut self) {
        for ticket in self.0 {
            ticket.close_or_wait();
        }
    }
}

/// Runs `work` on this thread and on up to `helpers` threads of `pool`, each running it once if
/// it starts before this thread's run has ended; returns when this thread's run has and every
/// helper that started has finished. `work` shares its items out itself (each run takes items
/// until none is left). A panic in a helper's run is raised again here.
pub(super) fn run_with_helpers(pool: &rayon::ThreadPool, helpers: usize, work: &(dyn Fn() + Sync)) {
    let caller = std::thread::current();
    let tickets: Vec<Arc<Ticket>> = (0..helpers)
        .map(|_| Arc::new(Ticket { state: AtomicU8::new(OPEN), caller: caller.clone(), panic: Mutex::new(None) }))
        .collect();
    let join = Join(&tickets);
    // SAFETY: only the lifetime changes; `join` keeps the protocol of `Work` (it closes or waits
    // for every ticket before this function returns or unwinds).
    let erased = unsafe { std::mem::transmute::<&(dyn Fn() + Sync), &'static (dyn Fn() + Sync)>(work) };
    for ticket in &tickets {
        let (ticket, job) = (ticket.clone(), Work(erased));
        pool.spawn(move || ticket.run(job));
    }
    work();
    drop(join);
    for ticket in &tickets {
        if let Some(payload) = ticket.panic.lock().unwrap_or_else(|e| e.into_inner()).take() {
            std::panic::resume_unwind(payload);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicUsize;

    fn pool(threads: usize) -> rayon::ThreadPool {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
    }

    #[test]
    fn every_item_runs_once_whether_or_not_the_helpers_start() {
        let pool = pool(3);
        for items in [0usize, 1, 5, 200] {
            for _ in 0..200 {
                let next = AtomicUsize::new(0);
                let ran: Vec<AtomicUsize> = (0..items).map(|_| AtomicUsize::new(0)).collect();
                let work = || loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= items {
                        break;
                    }
                    ran[k].fetch_add(1, Ordering::Relaxed);
                };
                run_with_helpers(&pool, 2, &work);
                assert!(ran.iter().all(|r| r.load(Ordering::Relaxed) == 1), "{items} items");
            }
        }
    }

    /// Waits (up to 10 s, for a loaded machine) until `counter` reaches `n`.
    fn wait_for(counter: &AtomicUsize, n: usize) {
        let start = Instant::now();
        while counter.load(Ordering::SeqCst) < n && start.elapsed() < Duration::from_secs(10) {
            std::thread::sleep(Duration::from_micros(200));
        }
    }

    #[test]
    fn a_started_helper_is_waited_for() {
        // This thread takes the first item and waits until the helper has taken the second, a
        // slow one: the call returns only after that item has finished.
        let pool = pool(2);
        for _ in 0..20 {
            let taken = AtomicUsize::new(0);
            let finished = AtomicUsize::new(0);
            let work = || {
                if taken.fetch_add(1, Ordering::SeqCst) == 0 {
                    wait_for(&taken, 2);
                } else {
                    std::thread::sleep(Duration::from_millis(2));
                    finished.fetch_add(1, Ordering::SeqCst);
                }
            };
            run_with_helpers(&pool, 1, &work);
            assert_eq!(taken.load(Ordering::SeqCst), 2, "the helper ran");
            assert_eq!(finished.load(Ordering::SeqCst), 1, "its slow item finished before the call returned");
        }
    }

    #[test]
    fn a_helpers_panic_reaches_the_caller_and_the_pool_survives() {
        let pool = pool(2);
        let started = AtomicUsize::new(0);
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let work = || {
                if started.fetch_add(1, Ordering::SeqCst) == 0 {
                    wait_for(&started, 2);
                } else {
                    panic!("helper item failed");
                }
            };
            run_with_helpers(&pool, 1, &work);
        }));
        let payload = caught.expect_err("the helper's panic is raised on the caller");
        assert_eq!(payload.downcast_ref::<&str>(), Some(&"helper item failed"));
        // The pool still runs work afterwards.
        let count = AtomicUsize::new(0);
        run_with_helpers(&pool, 1, &|| {
            count.fetch_add(1, Ordering::SeqCst);
        });
        assert!(count.load(Ordering::SeqCst) >= 1);
    }
}
