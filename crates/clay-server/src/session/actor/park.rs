//! Waits within a busy phase, on the phase's own thread: the future is
//! polled here and the thread parks between polls, woken by whatever the
//! future waits on (a channel, a commit, turns).
//!
//! Why not `Handle::block_on` with `tokio::time::timeout`: the grace's
//! deadline would be a timer in the runtime's wheel, registered and
//! cancelled on every wait, which the runtime's driver then has to keep;
//! the parked thread can keep it itself (`park_timeout`). None of the
//! futures waited on here needs the runtime (tokio's channels and
//! semaphores take any waker), so a phase needs no handle at all.

use std::future::Future;
use std::pin::pin;
use std::sync::Arc;
use std::task::{Context, Poll, Wake, Waker};
use std::thread::Thread;
use std::time::{Duration, Instant};

/// Wakes the parked thread.
struct Unpark(Thread);

impl Wake for Unpark {
    fn wake(self: Arc<Self>) {
        self.0.unpark();
    }
    fn wake_by_ref(self: &Arc<Self>) {
        self.0.unpark();
    }
}

/// `f`'s output, waiting on this thread for as long as it takes.
pub(super) fn wait<F: Future>(f: F) -> F::Output {
    wait_until(f, None).expect("no deadline")
}

/// `f`'s output, or `None` once `limit` has passed without it.
pub(super) fn wait_for<F: Future>(f: F, limit: Duration) -> Option<F::Output> {
    wait_until(f, Some(Instant::now() + limit))
}

fn wait_until<F: Future>(f: F, deadline: Option<Instant>) -> Option<F::Output> {
    let waker = Waker::from(Arc::new(Unpark(std::thread::current())));
    let mut cx = Context::from_waker(&waker);
    let mut f = pin!(f);
    loop {
        if let Poll::Ready(out) = f.as_mut().poll(&mut cx) {
            return Some(out);
        }
        // A wake before the park leaves its token: the park returns at
        // once, and the loop polls again. A spurious return polls again.
        match deadline {
            None => std::thread::park(),
            Some(d) => {
                let now = Instant::now();
                if now >= d {
                    return None;
                }
                std::thread::park_timeout(d - now);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_sent_from_another_thread_wakes_the_wait() {
        let (tx, rx) = tokio::sync::oneshot::channel();
        let sender = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(20));
            tx.send(7u32).unwrap();
        });
        assert_eq!(wait_for(rx, Duration::from_secs(30)).map(Result::unwrap), Some(7));
        sender.join().unwrap();
    }

    #[test]
    fn nothing_within_the_limit_gives_none_after_it() {
        let (_tx, rx) = tokio::sync::oneshot::channel::<u32>();
        let t0 = Instant::now();
        assert!(wait_for(rx, Duration::from_millis(30)).is_none());
        assert!(t0.elapsed() >= Duration::from_millis(30));
    }

    #[test]
    fn turns_released_elsewhere_are_taken() {
        let sem = Arc::new(tokio::sync::Semaphore::new(0));
        let other = sem.clone();
        let giver = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(20));
            other.add_permits(2);
        });
        let permit = wait(sem.clone().acquire_many_owned(2)).unwrap();
        assert_eq!(permit.num_permits(), 2);
        giver.join().unwrap();
    }
}
