//! How much of its time a thread got a core: the scheduler's own account
//! (`/proc/thread-self/schedstat`, Linux): nanoseconds on a CPU and
//! nanoseconds runnable but waiting in a run queue. The file is opened once
//! by the thread it describes and re-read at offset 0 (one `pread`, about a
//! microsecond), so a worker can afford it twice per chunk of a run.
//! Where the file does not exist the clock is absent and the pool keeps its
//! configured width.
//!
//! Also here: how many threads of the whole machine are runnable now
//! (`/proc/loadavg`), for the width a pool starts on.

use std::fs::File;
#[cfg(unix)]
use std::os::unix::fs::FileExt;

/// A reading of the calling thread's scheduler account.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Sched {
    /// Time on a CPU.
    pub on_cpu_ns: u64,
    /// Time runnable but not running (waiting for a core).
    pub queued_ns: u64,
}

impl Sched {
    /// What happened between `self` (earlier) and `later`.
    pub(crate) fn until(self, later: Sched) -> Sched {
        Sched {
            on_cpu_ns: later.on_cpu_ns.saturating_sub(self.on_cpu_ns),
            queued_ns: later.queued_ns.saturating_sub(self.queued_ns),
        }
    }
}

/// The calling thread's schedstat file, if the system has one.
pub(crate) struct ThreadClock {
    #[cfg_attr(not(unix), allow(dead_code))]
    file: Option<File>,
}

impl ThreadClock {
    /// Opens the account of the calling thread (`/proc/thread-self` is
    /// resolved now, so only this thread should read it).
    pub(crate) fn open() -> ThreadClock {
        ThreadClock { file: File::open("/proc/thread-self/schedstat").ok() }
    }

    /// The thread's account now; `None` without schedstat.
    pub(crate) fn read(&self) -> Option<Sched> {
        #[cfg(unix)]
        {
            let mut buf = [0u8; 96];
            let n = self.file.as_ref()?.read_at(&mut buf, 0).ok()?;
            parse(&buf[..n])
        }
        #[cfg(not(unix))]
        None
    }
}

/// Threads of the whole machine runnable now (on a CPU or waiting for
/// one), the caller included: the fourth field of `/proc/loadavg`,
/// `"<running>/<threads>"` (Linux). `None` where there is no such file.
pub(crate) fn runnable_threads() -> Option<usize> {
    parse_loadavg(&std::fs::read("/proc/loadavg").ok()?)
}

/// Runnable threads of the machine other than the caller, the least of a
/// few readings taken at once (a thread that runs for microseconds, such
/// as a kernel worker, is seen in one of several). `None` where the
/// machine does not say.
pub(crate) fn other_runnable_threads() -> Option<usize> {
    let mut running = usize::MAX;
    for _ in 0..3 {
        running = running.min(runnable_threads()?);
    }
    Some(running.saturating_sub(1))
}

/// `"0.62 1.16 1.45 3/456 12345\n"` → 3.
fn parse_loadavg(text: &[u8]) -> Option<usize> {
    let field = std::str::from_utf8(text).ok()?.split_ascii_whitespace().nth(3)?;
    field.split_once('/')?.0.parse().ok()
}

/// `"<on cpu ns> <queued ns> <timeslices>\n"`.
fn parse(text: &[u8]) -> Option<Sched> {
    let text = std::str::from_utf8(text).ok()?;
    let mut fields = text.split_ascii_whitespace().map(|f| f.parse::<u64>());
    Some(Sched { on_cpu_ns: fields.next()?.ok()?, queued_ns: fields.next()?.ok()? })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_schedstat_line() {
        assert_eq!(parse(b"123 45 6\n"), Some(Sched { on_cpu_ns: 123, queued_ns: 45 }));
        assert_eq!(parse(b"123"), None);
        assert_eq!(parse(b"x 1 2"), None);
    }

    #[test]
    fn parses_the_runnable_threads_of_loadavg() {
        assert_eq!(parse_loadavg(b"0.62 1.16 1.45 3/456 12345\n"), Some(3));
        assert_eq!(parse_loadavg(b"0.62 1.16 1.45 3"), None);
        assert_eq!(parse_loadavg(b"0.62 1.16"), None);
        #[cfg(target_os = "linux")]
        assert!(runnable_threads().is_some_and(|n| n >= 1), "this thread runs");
    }

    #[test]
    #[cfg(target_os = "linux")]
    fn the_clock_advances_with_work() {
        let clock = ThreadClock::open();
        let Some(a) = clock.read() else { return };
        // Bounded: even on a crowded machine 5 s of trying gets 1 ms of CPU.
        let t0 = std::time::Instant::now();
        let mut x = 0u64;
        let mut b = a;
        while a.until(b).on_cpu_ns < 1_000_000 && t0.elapsed() < std::time::Duration::from_secs(5) {
            for _ in 0..10_000 {
                x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(7));
            }
            b = clock.read().expect("read twice");
        }
        assert!(a.until(b).on_cpu_ns >= 1_000_000, "{a:?} → {b:?}");
    }
}
