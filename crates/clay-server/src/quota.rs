//! Quotas per creator: who created a session (the create key's name, else
//! the client certificate's subject, else the peer's address) may hold so
//! many sessions and cells (counted by `crate::admission`), and create and
//! command at so many a second (here: GCRA, by the `governor` crate).
//!
//! A refusal says what was exceeded and, for a rate, when a retry passes
//! ([`Exceeded::retry_after`], sent as `grpc-retry-pushback-ms`). Stroke
//! streams are not refused: they are paced ([`Rates::pace_commands`]), so
//! an artist over the rate sees slower acknowledgements, not an error.

use std::num::NonZeroU32;
use std::sync::Arc;
use std::time::Duration;

use governor::clock::{Clock, DefaultClock};
use governor::{DefaultKeyedRateLimiter, Quota, RateLimiter};

pub use crate::config::QuotaConfig;

/// Who a session is charged to: `key:NAME`, `cert:SUBJECT` or `addr:IP`.
pub type Creator = Arc<str>;

/// The creator of sessions that predate creators (stored by an older
/// clayd), and of those made in code without a caller.
pub const UNKNOWN_CREATOR: &str = "unknown";

/// What a quota refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Limit {
    Sessions,
    Cells,
    CreateRate,
    CommandRate,
}

impl Limit {
    /// The flag that sets it.
    pub fn flag(&self) -> &'static str {
        match self {
            Limit::Sessions => "--quota-sessions",
            Limit::Cells => "--quota-cells",
            Limit::CreateRate => "--quota-creates-per-minute",
            Limit::CommandRate => "--quota-commands-per-second",
        }
    }

    /// Its name as a metric label.
    pub fn label(&self) -> &'static str {
        match self {
            Limit::Sessions => "sessions",
            Limit::Cells => "cells",
            Limit::CreateRate => "create_rate",
            Limit::CommandRate => "command_rate",
        }
    }
}

/// A quota's refusal.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("over the quota of {creator} ({}): {detail}", limit.flag())]
pub struct Exceeded {
    pub creator: Creator,
    pub limit: Limit,
    pub detail: String,
    /// When a retry can pass; `None` where waiting does not help.
    pub retry_after: Option<Duration>,
}

impl Exceeded {
    /// The QuotaFailure's subject: the quota and whose it is.
    pub fn subject(&self) -> String {
        format!("{}:{}", self.limit.label(), self.creator)
    }
}

/// A refusal, counted (`ServiceError::Quota` carries it to the caller).
pub fn refuse(e: Exceeded) -> Exceeded {
    metrics::counter!("clay_quota_refusals_total", "quota" => e.limit.label(), "creator" => label(&e.creator))
        .increment(1);
    // At debug: a flood is thousands a second, and a log line each would
    // be its costliest part (`clay_quota_refusals_total` counts them).
    tracing::debug!(creator = %e.creator, quota = e.limit.label(), retry_after_ms = e.retry_after.map(|d| d.as_millis() as u64), "over quota");
    e
}

/// A creator as a metric label: keys and certificate subjects are the
/// operator's and few; peer addresses are anyone's and would make a series
/// per address, so they are all `anonymous`.
pub fn label(creator: &str) -> String {
    if creator.starts_with("addr:") { "anonymous".into() } else { creator.to_owned() }
}

type Limiter = DefaultKeyedRateLimiter<Creator>;

/// The rate quotas' state, per creator.
pub struct Rates {
    creates: Option<(Limiter, u32)>,
    commands: Option<(Limiter, u32)>,
    clock: DefaultClock,
}

impl std::fmt::Debug for Rates {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Rates").finish_non_exhaustive()
    }
}

fn limiter(quota: Option<Quota>, burst: u32) -> Option<(Limiter, u32)> {
    quota.map(|q| (RateLimiter::keyed(q), burst))
}

impl Rates {
    pub fn new(config: &QuotaConfig) -> Rates {
        let creates = NonZeroU32::new(config.creates_per_minute);
        let commands = NonZeroU32::new(config.commands_per_second);
        Rates {
            creates: limiter(creates.map(Quota::per_minute), config.creates_per_minute),
            commands: limiter(commands.map(Quota::per_second), config.commands_per_second),
            clock: DefaultClock::default(),
        }
    }

    fn check(&self, which: &Option<(Limiter, u32)>, limit: Limit, who: &Creator, n: u32) -> Result<(), Exceeded> {
        let Some((limiter, burst)) = which else { return Ok(()) };
        let Some(n) = NonZeroU32::new(n) else { return Ok(()) };
        let unit = if limit == Limit::CreateRate { "a minute" } else { "a second" };
        match limiter.check_key_n(who, n) {
            Ok(Ok(())) => Ok(()),
            Ok(Err(not_until)) => Err(refuse(Exceeded {
                creator: who.clone(),
                detail: format!("{burst} {unit}, in bursts of up to {burst}"),
                limit,
                retry_after: Some(not_until.wait_time_from(self.clock.now())),
            })),
            Err(_) => Err(refuse(Exceeded {
                creator: who.clone(),
                detail: format!("{n} at once is more than the burst of {burst}: send fewer at a time"),
                limit,
                retry_after: None,
            })),
        }
    }

    /// A create (or fork) by `who`, if its rate allows one now.
    pub fn create(&self, who: &Creator) -> Result<(), Exceeded> {
        self.check(&self.creates, Limit::CreateRate, who, 1)
    }

    /// `n` commands in sessions `who` created, if the rate allows them now
    /// (a unary call: refused, with the wait).
    pub fn commands(&self, who: &Creator, n: usize) -> Result<(), Exceeded> {
        self.check(&self.commands, Limit::CommandRate, who, u32::try_from(n).unwrap_or(u32::MAX))
    }

    /// Waits until `n` commands in sessions `who` created are within the
    /// rate (a stream: paced), taking them in bursts.
    pub async fn pace_commands(&self, who: &Creator, n: usize) {
        let Some((limiter, burst)) = &self.commands else { return };
        let mut left = n;
        while left > 0 {
            let take = left.min(*burst as usize);
            let cells = NonZeroU32::new(take as u32).expect("0 < take <= burst");
            // Cannot fail: `take` is within the burst.
            let _ = limiter.until_key_n_ready(who, cells).await;
            left -= take;
        }
    }

    /// Drops the state of creators whose rates have recovered in full (a
    /// creator not seen for a while costs nothing).
    pub fn forget_idle(&self) {
        for (limiter, _) in [&self.creates, &self.commands].into_iter().flatten() {
            limiter.retain_recent();
            limiter.shrink_to_fit();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rate_refuses_past_its_burst_with_the_wait_and_other_creators_go_on() {
        let rates = Rates::new(&QuotaConfig { creates_per_minute: 3, ..QuotaConfig::default() });
        let (a, b): (Creator, Creator) = ("key:a".into(), "key:b".into());
        for _ in 0..3 {
            rates.create(&a).unwrap();
        }
        let Err(e) = rates.create(&a) else { panic!("the fourth create passed") };
        assert_eq!(e.limit, Limit::CreateRate);
        let wait = e.retry_after.unwrap();
        assert!(wait > Duration::from_secs(15) && wait <= Duration::from_secs(20), "one in 20 s: {wait:?}");
        assert!(e.to_string().contains("--quota-creates-per-minute"), "{e}");
        rates.create(&b).unwrap();
        rates.commands(&a, 1_000_000).unwrap();
    }

    #[test]
    fn a_batch_past_the_burst_is_refused_without_a_wait() {
        let rates = Rates::new(&QuotaConfig { commands_per_second: 10, ..QuotaConfig::default() });
        let who: Creator = "addr:1.2.3.4".into();
        let Err(e) = rates.commands(&who, 11) else { panic!() };
        assert_eq!((e.limit, e.retry_after), (Limit::CommandRate, None));
        rates.commands(&who, 10).unwrap();
        assert!(matches!(rates.commands(&who, 1), Err(Exceeded { retry_after: Some(_), .. })));
        assert_eq!(label(&who), "anonymous");
    }

    #[tokio::test]
    async fn pacing_waits_for_the_rate() {
        let rates = Rates::new(&QuotaConfig { commands_per_second: 100, ..QuotaConfig::default() });
        let who: Creator = "key:a".into();
        let t0 = std::time::Instant::now();
        // 100 at once, then 50 more at 100 a second: about half a second.
        rates.pace_commands(&who, 150).await;
        let took = t0.elapsed();
        assert!(took >= Duration::from_millis(400), "{took:?}");
    }
}
