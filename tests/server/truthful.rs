//! What replicas tell their clients is what happened (issue 23), on a real
//! `nats-server` and real `clayd` processes:
//! - a refusal says "not applied" only where the log proves it: the
//!   nats-server behaviour that made an applied command look refused is
//!   pinned, the store settles an unanswered publish by the log, and
//!   clients without keys that trust the refusals through a NATS restart
//!   apply each command exactly once;
//! - a replica restarted on its own address serves its sessions at once;
//! - streams of a paused replica end naming the lost lease and the new
//!   holder, those of a draining one saying so;
//! - the history names each operation's command (its id and idempotency
//!   key), through undo, redo, a restart and a failover.
//!
//! Without `nats-server` these say so and pass, as `replicas.rs` does.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use clay_client::{Replicas, Route};
use clay_proto::v1 as pb;
use clay_proto::v1::clay_client::ClayClient;
use tokio_stream::StreamExt;
use tonic::transport::Channel;

use crate::replicas::{
    Nats, Seen, check, create_on, final_state, free_port, lazy, live, nats_or_skip, ops, policy, replica, route,
    routed, signal,
};
use crate::{Clayd, authed, record_8x8};

/// The nats-server behaviour the store's publish is built around, pinned
/// so that an upgrade that changes it is noticed: a message published
/// again with the same id and the same expected last subject sequence,
/// once the first has landed, is refused with `wrong last sequence` (error
/// code 10071), exactly as a writer fenced by another's message is, and
/// not acknowledged as a duplicate; what tells the two apart is the
/// subject's first message after the expected sequence. Without the
/// expectation, the id alone deduplicates.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn nats_refuses_a_landed_publish_sent_again_as_a_wrong_last_sequence() {
    use async_nats::jetstream::{self, ErrorCode, context::PublishErrorKind, message::PublishMessage, stream};
    let Some(bin) = nats_or_skip("double_publish") else { return };
    let nats = Nats::start(bin);
    let js = jetstream::new(async_nats::connect(nats.url()).await.unwrap());
    let config = stream::Config {
        name: "PIN".into(),
        subjects: vec!["pin.*".into()],
        duplicate_window: Duration::from_secs(120),
        ..Default::default()
    };
    let s = js.get_or_create_stream(config).await.unwrap();
    // Another subject's message first: stream and subject sequences differ.
    js.publish("pin.other", "x".into()).await.unwrap().await.unwrap();
    let msg = || PublishMessage::build().payload("op".into()).message_id("s.w.0").expected_last_subject_sequence(0);
    let first = js.send_publish("pin.s", msg()).await.unwrap().await.unwrap();
    assert_eq!((first.sequence, first.duplicate), (2, false));
    let code = |e: &jetstream::context::PublishError| {
        let source = std::error::Error::source(e).and_then(|s| s.downcast_ref::<jetstream::Error>());
        source.map(|s| s.error_code())
    };
    let again = js.send_publish("pin.s", msg()).await.unwrap().await.unwrap_err();
    assert_eq!(again.kind(), PublishErrorKind::WrongLastSequence, "{again:?}");
    assert_eq!(code(&again), Some(ErrorCode::STREAM_WRONG_LAST_SEQUENCE), "{again:?}");
    // A writer whose position another message took gets the same answer.
    let fenced = PublishMessage::build().payload("other".into()).message_id("s.v.0").expected_last_subject_sequence(0);
    let e = js.send_publish("pin.s", fenced).await.unwrap().await.unwrap_err();
    assert_eq!(
        (e.kind(), code(&e)),
        (PublishErrorKind::WrongLastSequence, Some(ErrorCode::STREAM_WRONG_LAST_SEQUENCE))
    );
    // The subject's first message after the expected sequence is the one
    // that landed, with its id: the store reads this to tell them apart.
    let next = s.raw_message_builder().sequence(1).next_by_subject("pin.s").send().await.unwrap();
    assert_eq!((next.sequence, next.payload.as_ref()), (first.sequence, &b"op"[..]));
    assert_eq!(next.headers.get(async_nats::header::NATS_MESSAGE_ID).unwrap().as_str(), "s.w.0");
    let plain = || PublishMessage::build().payload("op2".into()).message_id("s.w.9");
    let a = js.send_publish("pin.s", plain()).await.unwrap().await.unwrap();
    let b = js.send_publish("pin.s", plain()).await.unwrap().await.unwrap();
    assert!(b.duplicate && a.sequence == b.sequence, "{a:?} {b:?}");
}

/// The store's side, in process: a publish whose first try landed but
/// whose answer was lost (its message put in the log ahead of it, with the
/// id and bytes the store sends) is acknowledged, once, and the session
/// stays held; a publish whose position another writer's message took is
/// refused as fenced, and only that refusal says "not applied".
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unanswered_publish_is_settled_by_the_log() {
    use async_nats::jetstream::message::PublishMessage;
    use clay_core::{Dims, Lattice, Scene};
    use clay_server::data::{Landed, LogEntry};
    use clay_server::error::ServiceError;
    use clay_server::jetstream::record::Record;
    use clay_server::store::{Store, StoreError};
    let Some(bin) = nats_or_skip("unanswered_publish") else { return };
    let nats = Nats::start(bin);
    let a = store_on(&nats).await;
    let id = "settled000000000".to_string();
    let entry = |seq: u64| LogEntry {
        seq,
        step: seq * 2,
        op: clay_core::Operation::Carve { shape: clay_core::Shape::Box { min: [0, 0, 0], size: [1, 1, 1] } },
        landed: Landed { state: clay_server::session::RunState::Stable, run_steps: 2, quiet: true },
        key: Some(format!("k{seq}")),
        command_id: 100 + seq,
    };
    let (store, key) = (a.clone(), id.clone());
    tokio::task::spawn_blocking(move || {
        let record = record_8x8(&key);
        store.create(&record, &Scene::new(Lattice::new(Dims::new2(8, 8).unwrap())), 0).unwrap();
        store.append(&key, vec![entry(1)]).unwrap();
    })
    .await
    .unwrap();
    let js = async_nats::jetstream::new(async_nats::connect(nats.url()).await.unwrap());
    let stream = js.get_stream("CLAY_OPS").await.unwrap();
    let subject = format!("clay.ops.{id}");
    let last = stream.get_last_raw_message_by_subject(&subject).await.unwrap().sequence;
    // The message the store's next append sends, landed ahead of it.
    let payload = Record::Ops(vec![entry(2)]).encode();
    let landed = PublishMessage::build()
        .payload(payload.clone().into())
        .message_id(format!("{id}.{}.{last}", a.leases().instance()))
        .expected_last_subject_sequence(last);
    let ahead = js.send_publish(subject.clone(), landed).await.unwrap().await.unwrap().sequence;
    let (store, key) = (a.clone(), id.clone());
    let appended = tokio::task::spawn_blocking(move || store.append(&key, vec![entry(2)])).await.unwrap();
    assert!(appended.is_ok(), "the log holds it: acknowledged ({appended:?})");
    assert!(a.leases().holds(&id), "and the session is still held here");
    let after = stream.get_last_raw_message_by_subject(&subject).await.unwrap();
    assert_eq!((after.sequence, after.payload.as_ref()), (ahead, payload.as_slice()), "logged once");
    // Another writer's message where the store's next one must go.
    let intruder = PublishMessage::build()
        .payload(Record::Claim("another".into()).encode().into())
        .expected_last_subject_sequence(ahead);
    js.send_publish(subject.clone(), intruder).await.unwrap().await.unwrap();
    let (store, key) = (a.clone(), id.clone());
    let refused = tokio::task::spawn_blocking(move || store.append(&key, vec![entry(3)])).await.unwrap().unwrap_err();
    assert!(matches!(refused, StoreError::TakenOver { .. }), "{refused:?}");
    assert!(!a.leases().holds(&id), "a fenced session is dropped here");
    let said = ServiceError::from(refused).to_string();
    assert!(said.starts_with("not stored, not applied: "), "{said}");
    let logged = stream.get_last_raw_message_by_subject(&subject).await.unwrap();
    assert!(Record::decode(&logged.payload).unwrap() == Record::Claim("another".into()), "entry 3 never landed");
}

/// Appends queued behind one another go out together, as few messages as
/// fit, and each is answered for what became of its own entries: on a
/// stream that takes two messages per subject (so the third is refused
/// for certain, however the writer groups the writes), a write whose
/// entries all landed is acknowledged, one cut across the refused message
/// is partly stored (said unknown, never "not applied"), and the one after
/// it is never said to be applied. Then a fenced message: nothing landed,
/// and every write queued with it is refused as not applied.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn queued_appends_share_messages_and_each_is_answered_for_its_own_entries() {
    use async_nats::jetstream::{message::PublishMessage, stream};
    use clay_core::{Dims, Lattice, Scene};
    use clay_server::data::{Landed, LogEntry};
    use clay_server::error::ServiceError;
    use clay_server::jetstream::MAX_MESSAGE;
    use clay_server::jetstream::record::Record;
    use clay_server::store::{Store, StoreError};
    let Some(bin) = nats_or_skip("queued_appends") else { return };
    let nats = Nats::start(bin);
    let js = async_nats::jetstream::new(async_nats::connect(nats.url()).await.unwrap());
    let stream = js
        .create_stream(stream::Config {
            name: "CLAY_OPS".into(),
            subjects: vec!["clay.ops.*".into()],
            max_messages_per_subject: 2,
            discard: stream::DiscardPolicy::New,
            discard_new_per_subject: true,
            duplicate_window: Duration::from_secs(120),
            ..Default::default()
        })
        .await
        .unwrap();
    let a = store_on(&nats).await;
    // Entries of about 170 bytes: a long key each.
    let entry = |seq: u64| LogEntry {
        seq,
        step: seq,
        op: clay_core::Operation::Carve { shape: clay_core::Shape::Box { min: [0, 0, 0], size: [1, 1, 1] } },
        landed: Landed { state: clay_server::session::RunState::Stable, run_steps: 0, quiet: true },
        key: Some(format!("{seq:0>120}")),
        command_id: seq,
    };
    let one = clay_server::codec::entry_bytes(&entry(1)).len();
    // Three messages' worth: `whole` fits the first, `cut` runs from the
    // first across the second into the third, `last` is in the third.
    let big = 2 * MAX_MESSAGE / one;
    let writes: Vec<Vec<LogEntry>> = vec![(1..=10).map(entry).collect(), (11..=10 + big as u64).map(entry).collect()];
    let after = 11 + big as u64;
    let writes = [writes, vec![(after..after + 10).map(entry).collect()]].concat();
    let (store, id) = (a.clone(), "grouped000000000".to_string());
    let answers = tokio::task::spawn_blocking(move || {
        store.create(&record_8x8(&id), &Scene::new(Lattice::new(Dims::new2(8, 8).unwrap())), 0).unwrap();
        let pending: Vec<_> = writes.into_iter().map(|w| store.append_async(&id, w)).collect();
        pending.into_iter().map(|rx| rx.blocking_recv().unwrap()).collect::<Vec<_>>()
    })
    .await
    .unwrap();
    assert!(answers[0].is_ok(), "all its entries landed: {:?}", answers[0]);
    let cut = answers[1].as_ref().unwrap_err();
    assert!(cut.is_unconfirmed(), "partly stored, so unknown: {cut:?}");
    let said = ServiceError::from(cut.clone()).to_string();
    assert!(!said.contains("not applied"), "{said}");
    // In the refused message (refused without a word on whether it may
    // land later: a try that timed out could), unknown too; or, where the
    // writer took the first write alone, after it and never sent.
    let last = answers[2].as_ref().unwrap_err();
    assert!(last.is_unconfirmed() || matches!(last, StoreError::NotHeld { .. }), "{last:?}");
    // What the log holds: two messages, every entry of the first write
    // and the start of the second, in order.
    let mut logged = Vec::new();
    let mut from = 1;
    while let Ok(m) =
        stream.raw_message_builder().sequence(from).next_by_subject("clay.ops.grouped000000000").send().await
    {
        from = m.sequence + 1;
        match Record::decode(&m.payload).unwrap() {
            Record::Ops(entries) => logged.extend(entries.into_iter().map(|e| e.seq)),
            other => panic!("{other:?}"),
        }
    }
    assert_eq!(from - 1, 2, "two messages landed");
    assert!(logged.len() > 10 && logged.len() < 10 + big, "{} entries", logged.len());
    assert_eq!(logged, (1..=logged.len() as u64).collect::<Vec<_>>(), "in order, none twice");

    // From here on, any number of messages a subject: a refusal is a fence.
    let mut unlimited = stream.clone().info().await.unwrap().config.clone();
    unlimited.max_messages_per_subject = -1;
    unlimited.discard_new_per_subject = false;
    js.update_stream(unlimited).await.unwrap();

    // A fenced group: another writer's message where the next must go.
    let (store, id) = (a.clone(), "fenced0000000000".to_string());
    tokio::task::spawn_blocking(move || {
        store.create(&record_8x8(&id), &Scene::new(Lattice::new(Dims::new2(8, 8).unwrap())), 0).unwrap();
    })
    .await
    .unwrap();
    let subject = "clay.ops.fenced0000000000";
    let intruder = PublishMessage::build()
        .payload(Record::Claim("another".into()).encode().into())
        .expected_last_subject_sequence(0);
    js.send_publish(subject, intruder).await.unwrap().await.unwrap();
    let (store, id) = (a.clone(), "fenced0000000000".to_string());
    let answers = tokio::task::spawn_blocking(move || {
        let pending: Vec<_> = (1..=3).map(|k| store.append_async(&id, vec![entry(k)])).collect();
        pending.into_iter().map(|rx| rx.blocking_recv().unwrap()).collect::<Vec<_>>()
    })
    .await
    .unwrap();
    for (k, answer) in answers.iter().enumerate() {
        let e = answer.as_ref().unwrap_err();
        assert!(matches!(e, StoreError::TakenOver { .. } | StoreError::NotHeld { .. }), "write {k}: {e:?}");
        let said = ServiceError::from(e.clone()).to_string();
        assert!(said.starts_with("not stored, not applied: "), "write {k}: {said}");
    }
    let end = stream.get_last_raw_message_by_subject(subject).await.unwrap();
    assert_eq!(Record::decode(&end.payload).unwrap(), Record::Claim("another".into()), "nothing landed after it");

    // Fenced between the two messages of one write: its first landed, so
    // it is partly stored (unknown), never "not applied"; the write after
    // it, in the fenced message, is not applied. Another connection sends
    // the intruder without pause, each expecting the position the first
    // message takes, so that one lands right after it, before the second
    // if it wins the race (a trial it loses proves nothing, and another is
    // made).
    let mut won = 0;
    for trial in 0..20 {
        let id = format!("race{trial:0>12}");
        let subject = format!("clay.ops.{id}");
        let (store, key) = (a.clone(), id.clone());
        tokio::task::spawn_blocking(move || {
            store.create(&record_8x8(&key), &Scene::new(Lattice::new(Dims::new2(8, 8).unwrap())), 0).unwrap();
        })
        .await
        .unwrap();
        let first_at = stream.clone().info().await.unwrap().state.last_sequence + 1;
        let stop = Arc::new(AtomicBool::new(false));
        let intruding = {
            let (js, subject, stop) = (js.clone(), subject.clone(), stop.clone());
            tokio::spawn(async move {
                let mut acks = Vec::new();
                // Below async-nats's 5 000 acks in flight, past which a
                // publish waits for one of these never awaited.
                while !stop.load(Ordering::Acquire) && acks.len() < 4_000 {
                    let m = PublishMessage::build()
                        .payload(Record::Claim("another".into()).encode().into())
                        .expected_last_subject_sequence(first_at);
                    acks.push(js.send_publish(subject.clone(), m).await.unwrap());
                    tokio::task::yield_now().await;
                }
                let mut landed = None;
                for ack in acks {
                    if let Ok(ack) = ack.await {
                        landed = Some(ack.sequence);
                    }
                }
                landed
            })
        };
        let (store, key) = (a.clone(), id.clone());
        let writes =
            vec![(1..=1 + big as u64 * 3 / 4).map(entry).collect::<Vec<_>>(), vec![entry(2 + big as u64 * 3 / 4)]];
        let answers = tokio::task::spawn_blocking(move || {
            let pending: Vec<_> = writes.into_iter().map(|w| store.append_async(&key, w)).collect();
            pending.into_iter().map(|rx| rx.blocking_recv().unwrap()).collect::<Vec<_>>()
        })
        .await
        .unwrap();
        stop.store(true, Ordering::Release);
        let intruder = intruding.await.unwrap();
        if intruder != Some(first_at + 1) {
            continue; // the intruder lost the race, or came before the first
        }
        won += 1;
        let cut = answers[0].as_ref().unwrap_err();
        assert!(cut.is_unconfirmed(), "trial {trial}: its first message landed: {cut:?}");
        let said = ServiceError::from(cut.clone()).to_string();
        assert!(!said.contains("not applied"), "trial {trial}: {said}");
        let fenced = answers[1].as_ref().unwrap_err();
        let said = ServiceError::from(fenced.clone()).to_string();
        assert!(said.starts_with("not stored, not applied: "), "trial {trial}: {said}");
        let end = stream.get_last_raw_message_by_subject(&subject).await.unwrap();
        assert_eq!(end.sequence, first_at + 1, "trial {trial}: nothing after the intruder");
    }
    eprintln!("queued appends: the intruder came between the messages of one write in {won} of 20 trials");
    assert!(won > 0, "the intruder never came between the two messages");
}

/// A JetStream store on `nats` as replica `a:1`, its lease long enough
/// never to run out in a test.
async fn store_on(nats: &Nats) -> Arc<clay_server::jetstream::JetStreamStore> {
    use clay_server::jetstream::{JetStreamConfig, JetStreamStore};
    let config = JetStreamConfig {
        url: nats.url(),
        advertise: "a:1".into(),
        lease_ttl: Duration::from_secs(60),
        replicas: 1,
        ack_timeout: Duration::from_secs(2),
        ..JetStreamConfig::new("")
    };
    Arc::new(tokio::task::spawn_blocking(move || JetStreamStore::connect(config)).await.unwrap().unwrap())
}

/// What one client without idempotency keys saw.
#[derive(Default)]
struct Trusting {
    /// When each call was sent and answered.
    calls: Vec<(Instant, Instant)>,
    seen: Seen,
    /// Refusals that said "not applied" (or named the holder), trusted:
    /// the command was sent again.
    not_applied: u64,
    /// Answers that did not say (a store that could not confirm): the
    /// history was asked.
    unclear: u64,
    /// Of those, commands the history showed had landed.
    landed_anyway: u64,
    /// Commands acknowledged as refused (a move off the lattice): applied
    /// never, not even into the history.
    refused: Vec<u64>,
}

/// Where command `id` is in the session's history (its step), if it is:
/// asked wherever the session is served, which after an unclear answer
/// is a replica that read the log (the one that lost it reloads it).
async fn step_of_command(at: &mut Route, s: &pb::CreateSessionResponse, id: u64) -> Option<u64> {
    let mut start_seq = 1;
    loop {
        let (r, _) = routed(at, Duration::from_secs(60), true, |mut c| {
            let req = pb::ListHistoryRequest {
                session_id: s.session_id.clone(),
                start_seq,
                limit: 1000,
                ..Default::default()
            };
            let req = authed(req, &s.viewer_token);
            async move { c.list_history(req).await.map(|r| r.into_inner()) }
        })
        .await;
        let page = r.unwrap();
        if let Some(e) = page.entries.iter().find(|e| e.command_id == id && !e.undone) {
            return Some(e.step);
        }
        if page.next_seq == 0 {
            return None;
        }
        start_seq = page.next_seq;
    }
}

/// Sends `cmds` one at a time, each once per answer (never on a timer): a
/// refusal that says it was not applied is believed and the command sent
/// again; any other failure sends the client to the history, which says
/// whether it landed, and it is sent again only if it did not.
async fn drive_trusting(
    at: &mut Route,
    s: &pb::CreateSessionResponse,
    cmds: Vec<pb::ToolCommand>,
    stop: &AtomicBool,
) -> Trusting {
    let mut t = Trusting::default();
    for cmd in cmds {
        if stop.load(Ordering::Acquire) {
            break;
        }
        t.seen.sent += 1;
        loop {
            let req = pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: vec![cmd.clone()] };
            let sent_at = Instant::now();
            let (r, _) = routed(at, Duration::ZERO, false, |mut c| {
                let req = authed(req.clone(), &s.owner_token);
                async move { c.apply_strokes(req).await.map(|r| r.into_inner()) }
            })
            .await;
            t.calls.push((sent_at, Instant::now()));
            match r {
                Ok(resp) => {
                    let ack = &resp.acks[0];
                    if ack.refused {
                        t.refused.push(cmd.command_id);
                    } else {
                        t.seen.acked.push((ack.step, cmd.clone()));
                    }
                    break;
                }
                Err(e)
                    if e.message().starts_with("not stored, not applied")
                        || e.metadata().get("x-clay-holder").is_some() =>
                {
                    assert!(!e.message().contains("may have been applied"), "{e:?}");
                    t.not_applied += 1;
                }
                Err(e) => {
                    assert_eq!(e.code(), tonic::Code::Unavailable, "{e:?}");
                    t.unclear += 1;
                    if let Some(step) = step_of_command(at, s, cmd.command_id).await {
                        t.landed_anyway += 1;
                        t.seen.acked.push((step, cmd.clone()));
                        break;
                    }
                }
            }
        }
    }
    t
}

/// The NATS-restart case of issue 23: clients without keys write while
/// nats-server is killed and restarted. Every refusal that said "not
/// applied" was believed and its command sent again, every unclear answer
/// checked against the history; afterwards each command is in the log
/// exactly once, every session is its replayed history bit for bit.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn through_a_nats_restart_clients_without_keys_that_trust_the_refusals_apply_each_command_once() {
    let Some(bin) = nats_or_skip("nats_restart_keyless") else { return };
    let mut nats = Nats::start(bin);
    let replicas = [replica(&nats, &[]).await, replica(&nats, &[]).await];
    let router = Replicas::new(live(&replicas)).unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    let mut clients = Vec::new();
    for k in 0..4u64 {
        // Each answer waited for, however long NATS keeps it.
        let mut at = Route::new(
            router.clone(),
            &replicas[k as usize % 2].addr,
            clay_client::RoutePolicy { attempt_timeout: None, ..policy() },
        );
        let s = create_on(&mut at).await;
        let stop = stop.clone();
        let cmds: Vec<pb::ToolCommand> = ops(&s.session_id, 0, 5000, k + 17)
            .into_iter()
            .map(|c| pb::ToolCommand { idempotency_key: String::new(), ..c })
            .collect();
        clients.push(tokio::spawn(async move {
            let t = drive_trusting(&mut at, &s, cmds, &stop).await;
            (s, t, at)
        }));
    }
    tokio::time::sleep(Duration::from_millis(800)).await;
    let killed = Instant::now();
    nats.kill();
    tokio::time::sleep(Duration::from_millis(1500)).await;
    nats.restart();
    tokio::time::sleep(Duration::from_millis(3000)).await;
    stop.store(true, Ordering::Release);
    let (mut not_applied, mut unclear, mut landed_anyway, mut acked, mut across) = (0, 0, 0, 0, 0);
    for c in clients {
        let (s, t, mut at) = c.await.unwrap();
        let (entries, step, lattice) = final_state(&mut at, &s).await;
        let mut times = vec![0u32; t.seen.sent];
        for e in &entries {
            let id = e.command_id as usize;
            assert!(id < times.len(), "command {id} was never sent");
            times[id] += 1;
        }
        let twice: Vec<usize> = (0..times.len()).filter(|&k| times[k] > 1).collect();
        assert!(twice.is_empty(), "commands {twice:?} landed twice: a refusal said 'not applied' of one that was");
        for &k in &t.refused {
            assert_eq!(times[k as usize], 0, "command {k} was refused, yet it is in the history");
        }
        let lost: Vec<usize> =
            (0..times.len()).filter(|&k| times[k] == 0 && !t.refused.contains(&(k as u64))).collect();
        assert!(lost.is_empty(), "commands {lost:?} never landed");
        check(&entries, step, &lattice, &[&t.seen], t.seen.sent);
        across += t.calls.iter().filter(|(sent, answered)| *sent <= killed && killed < *answered).count();
        not_applied += t.not_applied;
        unclear += t.unclear;
        landed_anyway += t.landed_anyway;
        acked += t.seen.acked.len();
    }
    // Calls were in flight as NATS went: each was answered truthfully
    // (most, held until NATS was back, acknowledged).
    assert!(across > 0, "no call was in flight when NATS was killed");
    let settled: usize = replicas.iter().map(|r| r.logged("a publish without an answer had landed").len()).sum();
    eprintln!(
        "NATS restart without keys: {acked} commands each landed once; {across} calls in flight at the kill; \
         {settled} publishes without an answer found landed (acknowledged); {not_applied} refusals said 'not \
         applied' (believed), {unclear} answers could not say ({landed_anyway} of those had landed)"
    );
}

/// `cmds` with ids 1000 + k; even ones keyed `key-k`, odd ones without.
fn named(cmds: Vec<pb::ToolCommand>) -> Vec<pb::ToolCommand> {
    cmds.into_iter()
        .enumerate()
        .map(|(k, c)| pb::ToolCommand {
            command_id: 1000 + k as u64,
            idempotency_key: if k % 2 == 0 { format!("key-{k}") } else { String::new() },
            ..c
        })
        .collect()
}

async fn history(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse, key: &str) -> Vec<pb::HistoryEntry> {
    let req = pb::ListHistoryRequest {
        session_id: s.session_id.clone(),
        start_seq: 1,
        limit: 1000,
        idempotency_key: key.into(),
    };
    c.list_history(authed(req, &s.viewer_token)).await.unwrap().into_inner().entries
}

/// Each entry's identity: (seq, step, command id, key, undone).
fn identities(entries: &[pb::HistoryEntry]) -> Vec<(u64, u64, u64, String, bool)> {
    entries.iter().map(|e| (e.seq, e.step, e.command_id, e.idempotency_key.clone(), e.undone)).collect()
}

/// Every entry names the command it came from, as `named` sent it, in the
/// entry and in its command; `undone` are the seqs undone.
fn check_names(entries: &[pb::HistoryEntry], sent: &[pb::ToolCommand], undone: std::ops::Range<u64>, when: &str) {
    assert_eq!(entries.len(), sent.len(), "{when}");
    for (e, c) in entries.iter().zip(sent) {
        assert_eq!(
            (e.command_id, e.idempotency_key.as_str()),
            (c.command_id, c.idempotency_key.as_str()),
            "{when}: {e:?}"
        );
        let inner = e.command.as_ref().unwrap();
        assert_eq!((inner.command_id, inner.idempotency_key.as_str()), (c.command_id, c.idempotency_key.as_str()));
        assert_eq!(inner.command, c.command, "{when}: seq {}", e.seq);
        assert_eq!(e.undone, undone.contains(&e.seq), "{when}: seq {}", e.seq);
    }
}

/// Restart on the same address (SIGKILL, then a new process on the port):
/// the first call is served, not refused naming the replica itself (the
/// lease names the address under the dead process's instance); the
/// history names every command (id and key) after undo and redo, the
/// restart, and a failover, and can be filtered by key.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn a_replica_restarted_on_its_address_serves_at_once_and_the_history_names_every_command() {
    let Some(bin) = nats_or_skip("restart_same_address") else { return };
    let nats = Nats::start(bin);
    let url = nats.url();
    // A lease much longer than a restart takes: a restarted replica that
    // waited it out (or named itself) would fail the first call.
    let args = ["--store", url.as_str(), "--lease-ms", "4000", "--snapshot-every", "3"];
    let addr = format!("127.0.0.1:{}", free_port());
    let mut a = Clayd::spawn_at(&addr, &args).await;
    let b = Clayd::spawn(&args).await;
    let router = Replicas::new(vec![a.addr.clone(), b.addr.clone()]).unwrap();
    let mut at = route(&router, &a.addr);
    let s = create_on(&mut at).await;
    let sent = named(ops(&s.session_id, 0, 8, 3));
    let mut c = lazy(&a.addr);
    let mut seen = Seen::default();
    for cmd in &sent {
        let req = pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: vec![cmd.clone()] };
        let ack = c.apply_strokes(authed(req, &s.owner_token)).await.unwrap().into_inner().acks.remove(0);
        assert!(!ack.refused && ack.command_id == cmd.command_id, "{ack:?}");
        seen.sent += 1;
        seen.acked.push((ack.step, cmd.clone()));
    }
    let undo = pb::UndoRequest { session_id: s.session_id.clone(), count: 3 };
    c.undo(authed(undo, &s.owner_token)).await.unwrap();
    let redo = pb::RedoRequest { session_id: s.session_id.clone(), count: 1 };
    c.redo(authed(redo, &s.owner_token)).await.unwrap();
    let before = history(&mut c, &s, "").await;
    check_names(&before, &sent, 7..9, "after undo and redo");
    // By key: the one operation sent with it, undone or not; none for a key never sent.
    let by_key = history(&mut c, &s, "key-2").await;
    assert_eq!(identities(&by_key), identities(&before[2..3]));
    let undone_by_key = history(&mut c, &s, "key-6").await;
    assert!(undone_by_key.len() == 1 && undone_by_key[0].undone && undone_by_key[0].command_id == 1006);
    assert!(history(&mut c, &s, "never-sent").await.is_empty());

    signal(&a, "-KILL");
    let _ = a.child.wait().await;
    let restarted = Clayd::spawn_at(&addr, &args).await;
    assert_eq!(restarted.addr, addr);
    let mut c = lazy(&restarted.addr);
    let info = c
        .get_session(authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.viewer_token))
        .await
        .expect("the first call after a restart on the same address is served");
    assert_eq!(info.into_inner().history_len, 6);
    assert!(!restarted.logged("taken from a former process at this address").is_empty());
    assert_eq!(identities(&history(&mut c, &s, "").await), identities(&before), "after the restart");

    // A failover: the restarted replica is killed, B takes the session over.
    signal(&restarted, "-KILL");
    router.set(vec![b.addr.clone()]);
    at.go_to(&b.addr);
    let (moved, _) = routed(&mut at, Duration::from_secs(30), true, |mut c| {
        let req = authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.viewer_token);
        async move { c.get_session(req).await.map(|r| r.into_inner()) }
    })
    .await;
    assert_eq!(moved.unwrap().redo_len, 2);
    let mut c = lazy(&b.addr);
    assert_eq!(identities(&history(&mut c, &s, "").await), identities(&before), "after the failover");
    let redo = pb::RedoRequest { session_id: s.session_id.clone(), count: 2 };
    c.redo(authed(redo, &s.owner_token)).await.unwrap();
    let after = history(&mut c, &s, "").await;
    check_names(&after, &sent, 0..0, "redone after the failover");
    let (entries, step, lattice) = final_state(&mut at, &s).await;
    check(&entries, step, &lattice, &[&seen], sent.len());
}

/// A client's open streams on `addr`: a Watch (its first frame read) and
/// a Stroke (one command acknowledged), with the sender of its commands.
struct Open {
    frames: tonic::Streaming<pb::Frame>,
    acks: tonic::Streaming<pb::Ack>,
    commands: tokio::sync::mpsc::Sender<pb::ToolCommand>,
    /// The first command, acknowledged at this step.
    first: Seen,
}

async fn open_streams(addr: &str, s: &pb::CreateSessionResponse, first: pb::ToolCommand) -> Open {
    let mut c = lazy(addr);
    let watch = pb::WatchRequest { session_id: s.session_id.clone(), max_fps: 30.0, slice: None, downsample: 0 };
    let mut frames = c.watch(authed(watch, &s.viewer_token)).await.unwrap().into_inner();
    assert!(frames.next().await.unwrap().is_ok());
    let (commands, rx) = tokio::sync::mpsc::channel(8);
    let mut acks =
        c.stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token)).await.unwrap().into_inner();
    commands.send(first.clone()).await.unwrap();
    let ack = acks.next().await.unwrap().unwrap();
    assert!(!ack.refused, "{ack:?}");
    let first = Seen { sent: 1, acked: vec![(ack.step, first)], ..Default::default() };
    Open { frames, acks, commands, first }
}

/// The status a stream ends with (bounded: a stream that never ends fails).
async fn end_of<T>(stream: &mut tonic::Streaming<T>, what: &str) -> tonic::Status {
    let ended = tokio::time::timeout(Duration::from_secs(20), async {
        loop {
            match stream.next().await {
                Some(Ok(_)) => continue,
                Some(Err(e)) => return e,
                None => panic!("{what}: a silent end, not a status"),
            }
        }
    });
    ended.await.unwrap_or_else(|_| panic!("{what} did not end"))
}

fn holder_of(e: &tonic::Status) -> Option<&str> {
    e.metadata().get("x-clay-holder").map(|v| v.to_str().unwrap())
}

/// SIGSTOP past the lease, then SIGCONT: the old holder's open Watch and
/// Stroke streams end with UNAVAILABLE naming what happened (the lease
/// lost, or a write refused because of it) and the new holder, in
/// `x-clay-holder` too, never "the server is shutting down"; a command
/// sent on the stale stream is not in the history.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn streams_of_a_paused_replica_end_naming_the_lost_lease_and_the_new_holder() {
    let Some(bin) = nats_or_skip("paused_streams") else { return };
    let nats = Nats::start(bin);
    let a = replica(&nats, &[]).await;
    let b = replica(&nats, &[]).await;
    let router = Replicas::new(vec![a.addr.clone(), b.addr.clone()]).unwrap();
    let mut at = route(&router, &a.addr);
    let s = create_on(&mut at).await;
    let cmds = ops(&s.session_id, 0, 8, 21);
    let mut open = open_streams(&a.addr, &s, cmds[0].clone()).await;
    signal(&a, "-STOP");
    let moved =
        crate::replicas::drive(&mut at, &s, cmds[1..4].to_vec(), &AtomicU64::new(0), true, &AtomicBool::new(false))
            .await;
    assert_eq!(at.current(), b.addr, "B took the session over");
    signal(&a, "-CONT");
    let watch_end = end_of(&mut open.frames, "the watch stream").await;
    let late = pb::ToolCommand { command_id: 777, idempotency_key: "late".into(), ..cmds[4].clone() };
    let _ = open.commands.send(late).await;
    let stroke_end = end_of(&mut open.acks, "the stroke stream").await;
    for (what, e) in [("watch", &watch_end), ("stroke", &stroke_end)] {
        assert_eq!(e.code(), tonic::Code::Unavailable, "{what}: {e:?}");
        assert!(!e.message().contains("shutting down"), "{what}: {e:?}");
        assert!(e.message().contains(&b.addr), "{what} names the new holder: {e:?}");
        assert_eq!(holder_of(e), Some(b.addr.as_str()), "{what}: {e:?}");
    }
    assert!(watch_end.message().contains("lost the lease"), "{watch_end:?}");
    let (entries, step, lattice) = final_state(&mut at, &s).await;
    assert!(entries.iter().all(|e| e.command_id != 777), "the stale stream's command was not applied");
    check(&entries, step, &lattice, &[&open.first, &moved], 4);
}

/// A drain (SIGTERM): the replica's open streams end at once, each with
/// UNAVAILABLE "the server is shutting down" (true: nobody holds the
/// session yet, so no holder is named), the Stroke stream after the acks
/// of what it took; the next call on another replica takes the session
/// over with everything acknowledged.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn streams_of_a_draining_replica_end_saying_so() {
    let Some(bin) = nats_or_skip("draining_streams") else { return };
    let nats = Nats::start(bin);
    let mut a = replica(&nats, &[]).await;
    let b = replica(&nats, &[]).await;
    let router = Replicas::new(vec![a.addr.clone(), b.addr.clone()]).unwrap();
    let mut at = route(&router, &a.addr);
    let s = create_on(&mut at).await;
    let cmds = ops(&s.session_id, 0, 2, 8);
    let mut open = open_streams(&a.addr, &s, cmds[0].clone()).await;
    crate::durable::sigterm(&a);
    // Both end by themselves, the Stroke stream though its client sends
    // nothing more (it would hold the drain until its timeout otherwise).
    let watch_end = end_of(&mut open.frames, "the watch stream").await;
    let stroke_end = end_of(&mut open.acks, "the stroke stream").await;
    for (what, e) in [("watch", &watch_end), ("stroke", &stroke_end)] {
        assert_eq!(e.code(), tonic::Code::Unavailable, "{what}: {e:?}");
        assert!(e.message().contains("shutting down"), "{what}: {e:?}");
        assert_eq!(holder_of(e), None, "{what}: {e:?}");
    }
    assert!(a.exited().await.success());
    let mut c = lazy(&b.addr);
    let got = c.get_session(authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.viewer_token)).await;
    assert_eq!(got.expect("released by the drain: taken over by the first call").into_inner().history_len, 1);
    let listed = history(&mut c, &s, "").await;
    assert_eq!(
        (listed[0].command_id, listed[0].idempotency_key.as_str(), listed[0].step),
        (cmds[0].command_id, cmds[0].idempotency_key.as_str(), open.first.acked[0].0)
    );
}
