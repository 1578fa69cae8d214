//! Appends: one writer task per session publishes its batches in order,
//! each message fenced by the subject's last sequence it expects, and a
//! publish without a clear answer is settled by reading the log (the
//! module notes of `jetstream`, "Invariants").

use std::collections::HashMap;
use std::sync::Arc;
use std::time::Duration;

use async_nats::jetstream::{self, stream};
use bytes::Bytes;
use parking_lot::Mutex;
use tokio::sync::oneshot;

use super::leases::Leases;
use super::record::OpsRecord;
use super::{Held, MAX_MESSAGE, subject};
use crate::data::LogEntry;
use crate::store::StoreError;

/// How long a refusal waits to learn who holds the session instead.
const HOLDER_LOOKUP: Duration = Duration::from_millis(500);

/// What the log says of a publish that got no clear answer.
enum Outcome {
    /// It is the subject's first message after the expected sequence: stored, here.
    Landed(u64),
    /// Another message is there: this one can never land.
    Another(u64),
    /// No message follows the expected sequence (yet).
    Nothing,
}

/// One append waiting for its session's writer.
pub(super) struct Write {
    pub(super) entries: Vec<LogEntry>,
    pub(super) reply: Reply,
}

/// Where a write's outcome goes.
type Reply = oneshot::Sender<Result<(), StoreError>>;

/// What an append needs; a clone goes to each session's writer task.
#[derive(Clone)]
pub(super) struct Appender {
    pub(super) js: jetstream::Context,
    pub(super) stream: stream::Stream,
    pub(super) leases: Arc<Leases>,
    pub(super) held: Arc<Mutex<HashMap<String, Held>>>,
}

/// Publishes `payload` on `id`'s subject expecting `last` there; the
/// new last sequence.
///
/// A try that gets no acknowledgement (a timeout, NATS away) is made
/// again with the same message id and expectation. Once one try has
/// landed, nats-server answers the next with `wrong last sequence`
/// (the expectation is checked before the duplicate window), exactly
/// as it answers a writer that was fenced: so the answer alone never
/// says what happened, and the log is read instead ([`outcome`]).
/// `Err(TakenOver)` only where the log proves that this message never
/// lands; `Err(Unconfirmed)` where it cannot tell; `Err(Nats)` for a
/// message past the server's `max_payload`, which was never sent.
pub(super) async fn publish(
    js: &jetstream::Context,
    stream: &stream::Stream,
    writer: &str,
    id: &str,
    last: u64,
    payload: Bytes,
    attempts: usize,
) -> Result<u64, StoreError> {
    let msg_id = format!("{id}.{writer}.{last}");
    let mut unclear = None;
    for _ in 0..attempts.max(1) {
        let msg = jetstream::message::PublishMessage::build()
            .payload(payload.clone())
            .message_id(msg_id.clone())
            .expected_last_subject_sequence(last);
        let sent = match js.send_publish(subject(id), msg).await {
            Ok(ack) => ack.await,
            Err(e) => Err(e),
        };
        match sent {
            Ok(ack) => return Ok(ack.sequence),
            Err(e) if e.kind() == jetstream::context::PublishErrorKind::WrongLastSequence => {
                unclear = None;
                break;
            }
            // Refused by the client before anything was sent: not stored
            // (unless an earlier try went out, to a server that took more).
            Err(e) if e.kind() == jetstream::context::PublishErrorKind::MaxPayloadExceeded && unclear.is_none() => {
                return Err(StoreError::nats(e));
            }
            Err(e) => unclear = Some(e),
        }
    }
    let outcome = outcome(stream, id, last, &msg_id, &payload).await;
    match (outcome, unclear) {
        (Ok(Outcome::Landed(seq)), _) => {
            tracing::info!(session = %id, seq, "a publish without an answer had landed: it counts");
            Ok(seq)
        }
        (Ok(Outcome::Another(seq)), _) => {
            tracing::warn!(session = %id, after = last, other = seq, "append fenced: the log moved on under another writer");
            Err(StoreError::TakenOver { id: id.to_string(), holder: None })
        }
        (Ok(Outcome::Nothing), Some(e)) | (Err(_), Some(e)) => Err(StoreError::unconfirmed(id, StoreError::nats(e))),
        // Refused as past `last`, yet nothing follows it: the subject
        // was purged meanwhile (a delete), and what it held is gone.
        (Ok(Outcome::Nothing), None) => Err(StoreError::unconfirmed(
            id,
            StoreError::nats(std::io::Error::other(format!("the subject is past {last}, with no message after it"))),
        )),
        (Err(e), None) => Err(StoreError::unconfirmed(id, e)),
    }
}

/// What the log says of a message published with `msg_id` expecting
/// `last`: it can only ever be the subject's first message after
/// `last`, so that message (read at the stream's leader) is it, or
/// proves it never lands, or there is none yet (a try may still be on
/// its way). One read: where NATS does not answer it, the caller says
/// it does not know, rather than keep its client waiting.
async fn outcome(
    stream: &stream::Stream,
    id: &str,
    last: u64,
    msg_id: &str,
    payload: &[u8],
) -> Result<Outcome, StoreError> {
    let next = stream.raw_message_builder().sequence(last + 1).next_by_subject(subject(id)).send().await;
    match next {
        Ok(m) => {
            let ours = m.headers.get(async_nats::header::NATS_MESSAGE_ID).map(|v| v.as_str()) == Some(msg_id)
                && m.payload.as_ref() == payload;
            Ok(if ours { Outcome::Landed(m.sequence) } else { Outcome::Another(m.sequence) })
        }
        Err(e) if e.kind() == stream::RawMessageErrorKind::NoMessageFound => Ok(Outcome::Nothing),
        Err(e) => Err(StoreError::nats(e)),
    }
}

impl Appender {
    /// `id` is not held here: the refusal names who holds it.
    pub(super) async fn not_held(&self, id: &str) -> StoreError {
        StoreError::NotHeld { id: id.to_string(), holder: self.holder_elsewhere(id).await }
    }

    /// Who holds `id`'s lease now if not this replica, asked briefly: a
    /// refusal that waits on a NATS that is away names nobody.
    pub(super) async fn holder_elsewhere(&self, id: &str) -> Option<String> {
        let asked = tokio::time::timeout(HOLDER_LOOKUP, self.leases.holder_of(id)).await;
        asked.ok().and_then(|r| r.ok()).flatten().filter(|h| h.as_str() != self.leases.holder())
    }

    /// The outcome of a publish on `id`'s subject: its sequence, or the
    /// session dropped (fenced, or whether it landed is unknown, so that it
    /// is reloaded from the log before it is served again). A fenced one
    /// names who holds the session now, if the lease says.
    pub(super) async fn published(&self, id: &str, outcome: Result<u64, StoreError>) -> Result<u64, StoreError> {
        let e = match outcome {
            Ok(seq) => return Ok(seq),
            Err(StoreError::TakenOver { id, .. }) => {
                let holder = self.holder_elsewhere(&id).await;
                StoreError::TakenOver { id, holder }
            }
            Err(e) => e,
        };
        self.leases.lose(id);
        self.held.lock().remove(id);
        Err(e)
    }

    /// Publishes `writes` (queued one after another) in as few messages as
    /// fit [`MAX_MESSAGE`], in order, and answers each: acknowledged once
    /// every message holding its entries landed. After a failed message,
    /// a write with entries in an earlier one is partly stored (unknown
    /// to its client), one that begins in it shares its fate, and one
    /// after it was never sent (the session is dropped here).
    pub(super) async fn append(&self, id: &str, writes: Vec<Write>) {
        let held = self.held.lock().get(id).map(|h| h.last).filter(|_| self.leases.holds(id));
        let Some(mut last) = held else {
            let refused = self.not_held(id).await;
            for w in writes {
                let _ = w.reply.send(Err(refused.clone()));
            }
            return;
        };
        // Each write's entries encoded once, into messages of at most
        // MAX_MESSAGE bytes; a write spans messages [first, last].
        let mut messages: Vec<OpsRecord> = Vec::new();
        let mut spans: Vec<(usize, usize, Reply)> = Vec::new();
        let mut open = OpsRecord::default();
        for w in writes {
            // An entry always lands in the open message, the next to push.
            let mut first = None;
            for e in &w.entries {
                open = match open.push(e, MAX_MESSAGE) {
                    Ok(r) => r,
                    Err((full, next)) => {
                        messages.push(full);
                        next
                    }
                };
                first.get_or_insert(messages.len());
            }
            // (`append_async` answers an empty write itself.)
            let first = first.unwrap_or(messages.len());
            spans.push((first, messages.len(), w.reply));
        }
        if !open.is_empty() {
            messages.push(open);
        }
        let mut spans = spans.into_iter().peekable();
        for (i, message) in messages.into_iter().enumerate() {
            let (first, lastop) = message.seqs().expect("a message holds an entry");
            let published =
                publish(&self.js, &self.stream, self.leases.instance(), id, last, message.finish().into(), 3).await;
            match self.published(id, published).await {
                Ok(seq) => {
                    last = seq;
                    if let Some(h) = self.held.lock().get_mut(id) {
                        h.last = seq;
                        h.recent.retain(|r| r.1 < first);
                        h.recent.push((seq, first, lastop));
                        // What an undo left to redo is gone, with its snapshots.
                        let base = h.meta.snapshots[0].seq;
                        h.meta.snapshots.retain(|r| r.seq == base || r.seq < first);
                        h.undone = None;
                    }
                    while let Some((_, _, reply)) = spans.next_if(|s| s.1 == i) {
                        let _ = reply.send(Ok(()));
                    }
                }
                Err(e) => {
                    let holder = match &e {
                        StoreError::TakenOver { holder, .. } => holder.clone(),
                        _ => None,
                    };
                    for (begins, _, reply) in spans {
                        let answer = match begins.cmp(&i) {
                            // Its first messages landed: the next holder replays them.
                            std::cmp::Ordering::Less => StoreError::unconfirmed(id, e.clone()),
                            std::cmp::Ordering::Equal => e.clone(),
                            std::cmp::Ordering::Greater => {
                                StoreError::NotHeld { id: id.to_string(), holder: holder.clone() }
                            }
                        };
                        let _ = reply.send(Err(answer));
                    }
                    return;
                }
            }
        }
    }
}
