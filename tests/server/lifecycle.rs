//! Sessions as virtual actors (README, "Sessions at scale"):
//! idle ones hibernate and wake bit for bit, the least recently used make
//! room, abandoned ones expire. Real servers on the embedded store (and on
//! JetStream, replicas.rs), with the lifecycle's clock injected: a 30-day
//! expiry is tested by moving the clock, never by sleeping.

use std::sync::Arc;
use std::time::Duration;

use clay_proto::v1 as pb;
use clay_proto::v1::clay_client::ClayClient;
use clay_server::clock::{Clock, Manual};
use clay_server::config::{LifecycleConfig, Storage};
use clay_server::{Limits, ServerConfig};
use tokio_stream::StreamExt;
use tonic::transport::Channel;

use crate::durable::rest;
use crate::{TestServer, apply, authed, create, export, info, params, press_down, same_state, scenario};

type Client = ClayClient<Channel>;

const ADMIN: &str = "lifecycle-admin";
const DAY: Duration = Duration::from_secs(86_400);

/// A server on `dir` whose lifecycle runs by `clock` only (its own timer
/// is an hour: every sweep in these tests follows a move of the clock).
fn config(dir: &std::path::Path, clock: Clock, limits: Limits) -> ServerConfig {
    ServerConfig {
        storage: Storage::Dir(dir.to_path_buf()),
        lifecycle: LifecycleConfig {
            idle: Duration::from_secs(300),
            ttl: 30 * DAY,
            sweep_every: Duration::from_secs(3600),
            clock,
        },
        admin_token: Some(ADMIN.into()),
        limits,
        ..ServerConfig::default()
    }
}

/// A replica on the NATS at `url`, its lifecycle run by `clock` as in
/// [`config`] (leases of 30 s: a hibernation lets go, not a lease's end).
fn replica_config(url: &str, clock: Clock) -> ServerConfig {
    use clay_server::jetstream::JetStreamConfig;
    ServerConfig {
        storage: Storage::JetStream(JetStreamConfig {
            lease_ttl: Duration::from_secs(30),
            ..JetStreamConfig::new(url)
        }),
        ..config(std::path::Path::new("/nonexistent"), clock, Limits::default())
    }
}

fn manual_clock() -> (Clock, Arc<Manual>) {
    Clock::manual(Clock::system().now_ms())
}

/// Every session as the admin lists it, all pages.
async fn listed(c: &mut Client) -> Vec<pb::SessionInfo> {
    let mut out = Vec::new();
    let mut token = String::new();
    for _ in 0..1000 {
        let req = pb::ListSessionsRequest { page_size: 2, page_token: token.clone() };
        let page = c.list_sessions(authed(req, ADMIN)).await.unwrap().into_inner();
        assert!(page.sessions.len() <= 2, "a page holds page_size at most");
        out.extend(page.sessions);
        if page.next_page_token.is_empty() {
            return out;
        }
        token = page.next_page_token;
    }
    panic!("the listing never ended");
}

async fn listed_one(c: &mut Client, id: &str) -> Option<pb::SessionInfo> {
    listed(c).await.into_iter().find(|s| s.session_id == id)
}

/// Waits (bounded: 30 s, for a sweep of every second on a loaded test
/// machine; 5 s once ran out with the whole suite beside it) until `id`'s
/// listing (`None`: not listed) is `done`, as the sweep that a clock move
/// woke makes it.
async fn until_listed(
    c: &mut Client,
    id: &str,
    what: &str,
    done: impl Fn(&Option<pb::SessionInfo>) -> bool,
) -> Option<pb::SessionInfo> {
    for _ in 0..3000 {
        let l = listed_one(c, id).await;
        if done(&l) {
            return l;
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    panic!("session {id} never {what}");
}

async fn until_resident(c: &mut Client, id: &str, resident: bool) -> pb::SessionInfo {
    let what = format!("became resident={resident}");
    until_listed(c, id, &what, |l| l.as_ref().is_some_and(|s| s.resident == resident)).await.expect("listed")
}

async fn until_gone(c: &mut Client, id: &str) {
    until_listed(c, id, "expired", |l| l.is_none()).await;
}

/// GetSession of `s` on `c`, sent again (bounded) while it is refused with
/// `meanwhile` — a state that a moment ends.
async fn info_once_not(c: &mut Client, s: &pb::CreateSessionResponse, meanwhile: tonic::Code) -> pb::SessionInfo {
    for _ in 0..500 {
        let req = pb::GetSessionRequest { session_id: s.session_id.clone() };
        match c.get_session(authed(req, &s.viewer_token)).await {
            Ok(r) => return r.into_inner(),
            Err(e) if e.code() == meanwhile => tokio::time::sleep(Duration::from_millis(10)).await,
            Err(e) => panic!("{e:?}"),
        }
    }
    panic!("session {} still refused with {meanwhile:?}", s.session_id);
}

async fn press(c: &mut Client, s: &pb::CreateSessionResponse, keys: &[&str]) -> Vec<pb::Ack> {
    let cmds = keys
        .iter()
        .enumerate()
        .map(|(k, key)| pb::ToolCommand {
            idempotency_key: key.to_string(),
            ..press_down(&s.session_id, k as u64, 100_000)
        })
        .collect();
    apply(c, s, cmds).await
}

async fn undo_or_redo(c: &mut Client, s: &pb::CreateSessionResponse, undo: bool) -> pb::SessionInfo {
    let id = s.session_id.clone();
    if undo {
        c.undo(authed(pb::UndoRequest { session_id: id, count: 1 }, &s.owner_token)).await.unwrap().into_inner()
    } else {
        c.redo(authed(pb::RedoRequest { session_id: id, count: 1 }, &s.owner_token)).await.unwrap().into_inner()
    }
}

/// What must come back from hibernation as it was (and what the listing
/// of a hibernated session shows).
fn standing(i: &pb::SessionInfo) -> (u64, i32, u64, u64, u64, u64) {
    (i.step, i.state, i.history_len, i.undo_len, i.redo_len, i.total_mass)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_idle_session_hibernates_and_wakes_bit_for_bit_with_its_history_and_keys() {
    let dir = tempfile::tempdir().unwrap();
    let (clock, hand) = manual_clock();
    let server = TestServer::start(config(dir.path(), clock, Limits::default())).await;
    let mut c = server.client().await;
    // `a` hibernates; its twin `b` is watched all along, so stays resident.
    let a = create(&mut c, params(pb::Rule::Prorata, 100), 2, scenario("press2d", 64)).await.unwrap();
    let b = create(&mut c, params(pb::Rule::Prorata, 100), 2, scenario("press2d", 64)).await.unwrap();
    let watch = pb::WatchRequest { session_id: b.session_id.clone(), max_fps: 5.0, slice: None, downsample: 0 };
    let mut frames = c.watch(authed(watch, &b.viewer_token)).await.unwrap().into_inner();
    frames.next().await.unwrap().unwrap();
    for s in [&a, &b] {
        let acks = press(&mut c, s, &["k0", "k1", "k2"]).await;
        assert!(acks.iter().all(|a| !a.refused && !a.duplicate), "{acks:?}");
        rest(&mut c, &s.session_id, &s.owner_token).await;
        undo_or_redo(&mut c, s, true).await;
        rest(&mut c, &s.session_id, &s.owner_token).await;
    }
    let before = info(&mut c, &a).await;
    assert!(before.resident && before.last_used_unix_ms > 0, "{before:?}");
    assert_eq!((before.undo_len, before.redo_len), (2, 1));

    // Five minutes and a second unused: `a` leaves memory, watched `b` stays.
    hand.advance(Duration::from_secs(301));
    let asleep = until_resident(&mut c, &a.session_id, false).await;
    assert!(listed_one(&mut c, &b.session_id).await.unwrap().resident, "a watched session stays resident");
    assert_eq!(standing(&asleep), standing(&before), "listed as it hibernated: {asleep:?}");

    // A stranger wakes nothing.
    let stranger = pb::GetSessionRequest { session_id: a.session_id.clone() };
    let e = c.get_session(authed(stranger, &b.owner_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated, "{e:?}");
    assert!(!listed_one(&mut c, &a.session_id).await.unwrap().resident, "a refused call wakes nothing");

    // The next call brings it back as it was: step, run, tools, undo/redo
    // reach, the same cells as its twin, and its idempotency keys.
    let woke = info(&mut c, &a).await;
    assert!(woke.resident);
    assert_eq!((standing(&woke), &woke.tools, woke.run_steps), (standing(&before), &before.tools, before.run_steps));
    assert!(same_state(
        &export(&mut c, &a.session_id, &a.viewer_token).await,
        &export(&mut c, &b.session_id, &b.viewer_token).await
    ));
    let again = press(&mut c, &a, &["k0", "k1"]).await;
    assert!(again.iter().all(|a| a.duplicate), "the keys came back with it: {again:?}");
    for s in [&a, &b] {
        undo_or_redo(&mut c, s, false).await;
    }
    let (ra, rb) =
        (rest(&mut c, &a.session_id, &a.owner_token).await, rest(&mut c, &b.session_id, &b.owner_token).await);
    assert_eq!(ra.step, rb.step, "redo after the wake goes on as its twin's");
    let b_cells = export(&mut c, &b.session_id, &b.viewer_token).await;
    assert!(same_state(&export(&mut c, &a.session_id, &a.viewer_token).await, &b_cells));
    let a_now = info(&mut c, &a).await;

    // A restarted server registers it without loading it; the first call
    // brings it back, still as it was.
    drop(frames);
    server.shutdown().await;
    let (clock, _hand) = manual_clock();
    let server = TestServer::start(config(dir.path(), clock, Limits::default())).await;
    let mut c = server.client().await;
    let listed = listed_one(&mut c, &a.session_id).await.expect("still stored");
    assert!(!listed.resident, "not loaded at start: {listed:?}");
    assert!(listed.last_used_unix_ms >= a_now.last_used_unix_ms, "its last use was kept: {listed:?}");
    assert_eq!(standing(&info(&mut c, &a).await), standing(&a_now));
    assert!(same_state(&export(&mut c, &a.session_id, &a.viewer_token).await, &b_cells));
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn abandoned_sessions_expire_and_used_ones_stay() {
    let dir = tempfile::tempdir().unwrap();
    let (clock, hand) = manual_clock();
    let server = TestServer::start(config(dir.path(), clock, Limits::default())).await;
    let mut c = server.client().await;
    let gone = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    let kept = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    hand.advance(29 * DAY);
    until_resident(&mut c, &gone.session_id, false).await;
    until_resident(&mut c, &kept.session_id, false).await;
    // Used on day 29: its 30 days start again.
    info(&mut c, &kept).await;
    hand.advance(2 * DAY);
    until_gone(&mut c, &gone.session_id).await;
    let req = pb::GetSessionRequest { session_id: gone.session_id.clone() };
    assert_eq!(c.get_session(authed(req, &gone.owner_token)).await.unwrap_err().code(), tonic::Code::NotFound);
    let k = until_resident(&mut c, &kept.session_id, false).await;
    assert!(!k.resident);
    server.shutdown().await;

    // The expiry is in the store: a restart does not bring it back. And the
    // kept one's last use (day 29) survived the restart: the server's first
    // sweep, before it serves, would have expired it by its creation time.
    let (clock, _hand) = Clock::manual(Clock::system().now_ms() + 31 * DAY.as_millis() as u64);
    let server = TestServer::start(config(dir.path(), clock, Limits::default())).await;
    let mut c = server.client().await;
    let ids: Vec<String> = listed(&mut c).await.into_iter().map(|s| s.session_id).collect();
    assert_eq!(ids, vec![kept.session_id.clone()]);
    assert_eq!(info(&mut c, &kept).await.session_id, kept.session_id);
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_least_recently_used_resting_sessions_make_room_and_used_ones_do_not() {
    let dir = tempfile::tempdir().unwrap();
    let (clock, hand) = manual_clock();
    let limits = Limits { max_sessions: 3, ..Limits::default() };
    let server = TestServer::start(config(dir.path(), clock, limits)).await;
    let mut c = server.client().await;
    let mut s = Vec::new();
    for _ in 0..3 {
        s.push(create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap());
        hand.advance(Duration::from_secs(1));
    }
    // Used in the order 1, 2, 0: session 1 is the least recently used.
    for k in [1, 2, 0] {
        info(&mut c, &s[k]).await;
        hand.advance(Duration::from_secs(1));
    }
    let fourth = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    let resident: Vec<bool> = {
        let all = listed(&mut c).await;
        s.iter().map(|x| all.iter().find(|l| l.session_id == x.session_id).unwrap().resident).collect()
    };
    assert_eq!(resident, vec![true, false, true], "the least recently used hibernated, the others stayed");
    // Every resident one watched: nothing can hibernate, so a create is
    // refused, and so is waking the hibernated one; it stays stored.
    let mut streams = Vec::new();
    for x in [&s[0], &s[2], &fourth] {
        let w = pb::WatchRequest { session_id: x.session_id.clone(), max_fps: 5.0, slice: None, downsample: 0 };
        let mut st = c.watch(authed(w, &x.viewer_token)).await.unwrap().into_inner();
        st.next().await.unwrap().unwrap();
        streams.push(st);
    }
    let e = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    let req = pb::GetSessionRequest { session_id: s[1].session_id.clone() };
    let e = c.get_session(authed(req, &s[1].viewer_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(!listed_one(&mut c, &s[1].session_id).await.unwrap().resident);
    // One viewer leaves: its session makes room for the wake.
    streams.pop();
    // The stream's end reaches the server a moment later.
    let woke = info_once_not(&mut c, &s[1], tonic::Code::ResourceExhausted).await;
    assert!(woke.resident, "woke once a viewer left");
    assert!(!listed_one(&mut c, &fourth.session_id).await.unwrap().resident, "the unwatched one made room");
    drop(streams);
    server.shutdown().await;
}

/// On replicas, hibernating releases the lease: the session wakes on
/// whichever replica the next call reaches, as it was.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_session_hibernated_on_one_replica_wakes_on_another() {
    use crate::replicas::{Nats, nats_or_skip};
    let Some(bin) = nats_or_skip("hibernate on a replica") else { return };
    let nats = Nats::start(bin);
    let replica = |clock: Clock| replica_config(&nats.url(), clock);
    let (clock_a, hand_a) = manual_clock();
    let (clock_b, _hand_b) = manual_clock();
    let a = TestServer::start(replica(clock_a)).await;
    let b = TestServer::start(replica(clock_b)).await;
    let (mut ca, mut cb) = (a.client().await, b.client().await);
    let s = create(&mut ca, params(pb::Rule::Prorata, 100), 2, scenario("press2d", 48)).await.unwrap();
    assert!(press(&mut ca, &s, &["j0", "j1"]).await.iter().all(|a| !a.refused));
    rest(&mut ca, &s.session_id, &s.owner_token).await;
    let before = info(&mut ca, &s).await;
    let cells = export(&mut ca, &s.session_id, &s.viewer_token).await;
    // Its lease lasts 30 s, but A hibernates it (and lets it go) at once.
    hand_a.advance(Duration::from_secs(301));
    // Still held by A until its sweep has run; then B takes it over.
    let woke = info_once_not(&mut cb, &s, tonic::Code::Unavailable).await;
    assert_eq!(standing(&woke), standing(&before));
    assert!(same_state(&export(&mut cb, &s.session_id, &s.viewer_token).await, &cells), "bit for bit, on B");
    assert!(press(&mut cb, &s, &["j1"]).await[0].duplicate, "its keys came along");
    // A now sends callers to B.
    let req = pb::GetSessionRequest { session_id: s.session_id.clone() };
    let e = ca.get_session(authed(req, &s.viewer_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unavailable, "{e:?}");
    assert_eq!(e.metadata().get("x-clay-holder").and_then(|v| v.to_str().ok()), Some(b.addr.to_string().as_str()));
    // A replica started now registers nothing of its own: the store lists
    // the session once, held by B.
    let (clock_c, _hand_c) = manual_clock();
    let third = TestServer::start(replica(clock_c)).await;
    let all = listed(&mut third.client().await).await;
    assert_eq!(all.iter().filter(|l| l.session_id == s.session_id).count(), 1, "{all:?}");
    assert_eq!(all[0].holder, b.addr.to_string());
    third.shutdown().await;
    a.shutdown().await;
    b.shutdown().await;
}

/// Many sessions on one `clayd` (`CLAY_SCALE_SESSIONS`, default 10 000,
/// press2d of side `CLAY_SCALE_SIDE`, default 64, two threads each): at most
/// `--max-sessions` of them resident, and the threads a fixed few however
/// many are resident or stored; every one of them answers (each call wakes one and hibernates
/// another); the listing pages through all. Prints the figures the
/// closing notes quote (create rate, wake latency, RSS, store size).
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn ten_thousand_sessions_on_one_replica_hold_few_threads_and_all_answer() {
    use crate::Clayd;
    let n: usize = std::env::var("CLAY_SCALE_SESSIONS").ok().and_then(|v| v.parse().ok()).unwrap_or(10_000);
    let side: u32 = std::env::var("CLAY_SCALE_SIDE").ok().and_then(|v| v.parse().ok()).unwrap_or(64);
    // `CLAY_SCALE_RESIDENT`: `--max-sessions` (default 64).
    let resident_max: usize = std::env::var("CLAY_SCALE_RESIDENT").ok().and_then(|v| v.parse().ok()).unwrap_or(64);
    const PARALLEL: usize = 8;
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let max = resident_max.to_string();
    let stored = (n + 10).to_string();
    let args = ["--data-dir", data, "--max-sessions", &max, "--max-stored-sessions", &stored, "--admin-token", ADMIN];
    let clayd = Clayd::spawn(&args).await;
    let threads_at_start = clayd.proc_status("Threads:");
    // Creates, PARALLEL at a time.
    let t0 = std::time::Instant::now();
    let (tx, mut rx) = tokio::sync::mpsc::channel(n.max(1));
    let mut tasks = Vec::new();
    for w in 0..PARALLEL {
        let (mut c, tx) = (clayd.client().await, tx.clone());
        tasks.push(tokio::spawn(async move {
            for _ in (w..n).step_by(PARALLEL) {
                let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, scenario("press2d", side)).await.unwrap();
                // At rest before the next: a running session is in use, and
                // only resting ones make room.
                rest(&mut c, &s.session_id, &s.owner_token).await;
                tx.send(s).await.unwrap();
            }
        }));
    }
    drop(tx);
    for t in tasks {
        t.await.unwrap();
    }
    let create_seconds = t0.elapsed().as_secs_f64();
    let mut sessions = Vec::with_capacity(n);
    while let Some(s) = rx.recv().await {
        sessions.push(s);
    }
    assert_eq!(sessions.len(), n);
    let threads_after_creates = clayd.proc_status("Threads:");
    // Every session answers, each call waking it.
    let t1 = std::time::Instant::now();
    let sessions = Arc::new(sessions);
    let mut tasks = Vec::new();
    for w in 0..PARALLEL {
        let (mut c, sessions) = (clayd.client().await, sessions.clone());
        tasks.push(tokio::spawn(async move {
            let mut waits = Vec::new();
            for k in (w..sessions.len()).step_by(PARALLEL) {
                let t = std::time::Instant::now();
                let req = pb::GetSessionRequest { session_id: sessions[k].session_id.clone() };
                let i = match c.get_session(authed(req, &sessions[k].viewer_token)).await {
                    Ok(i) => i.into_inner(),
                    Err(e) => return Err(format!("session {k}: {e:?}")),
                };
                waits.push(t.elapsed().as_secs_f64());
                assert_eq!(
                    (i.session_id.as_str(), i.state),
                    (sessions[k].session_id.as_str(), pb::SessionState::Stable as i32)
                );
            }
            Ok(waits)
        }));
    }
    let mut waits = Vec::new();
    for t in tasks {
        match t.await.unwrap() {
            Ok(w) => waits.extend(w),
            Err(e) => panic!("{e}\n{}", clayd.logged("no resting session").join("\n")),
        }
    }
    let answer_seconds = t1.elapsed().as_secs_f64();
    waits.sort_by(f64::total_cmp);
    let q = |p: f64| waits[((waits.len() - 1) as f64 * p) as usize] * 1e3;
    let threads = clayd.proc_status("Threads:");
    let rss_mib = clayd.proc_status("VmRSS:") as f64 / 1024.0;
    // The listing pages through every one of them.
    let mut c = clayd.client().await;
    let (mut listed, mut token, mut resident) = (0, String::new(), 0);
    loop {
        let req = pb::ListSessionsRequest { page_size: 1000, page_token: token.clone() };
        let page = c.list_sessions(authed(req, ADMIN)).await.unwrap().into_inner();
        listed += page.sessions.len();
        resident += page.sessions.iter().filter(|s| s.resident).count();
        if page.next_page_token.is_empty() {
            break;
        }
        token = page.next_page_token;
    }
    let store_mib = dir_bytes(dir.path()) as f64 / (1 << 20) as f64;
    eprintln!(
        "{n} sessions of {side}²: created in {create_seconds:.1} s ({:.0}/s); all answered in {answer_seconds:.1} s, \
         GetSession waking each p50 {:.1} ms p99 {:.1} ms; threads {threads_at_start} at start, \
         {threads_after_creates} after the creates, {threads} after; RSS {rss_mib:.0} MiB; \
         {resident} resident; store {store_mib:.0} MiB",
        n as f64 / create_seconds,
        q(0.5),
        q(0.99),
    );
    assert_eq!(listed, n, "the listing pages through every session");
    assert!(resident <= resident_max, "{resident} resident, past --max-sessions");
    // No thread per session, resident or not (an actor at rest is a task;
    // its engine borrows the server's workers for each chunk): the
    // runtime's, the store's, the blocking pool's (a busy phase each at
    // most) and the workers' (one per core, ending 10 s after their last
    // chunk), whatever the number stored.
    let cores = std::thread::available_parallelism().unwrap().get();
    let bound = threads_at_start as usize + 2 * PARALLEL + 8 + cores;
    assert!(clayd.threads_named("clay-worker-") <= cores, "more engine workers than --worker-threads");
    // Blocking-pool threads left idle by the bursts go within a second or
    // two (clayd keeps them alive for one).
    let mut settled = threads;
    for _ in 0..100 {
        if settled as usize <= bound {
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
        settled = clayd.proc_status("Threads:");
    }
    eprintln!("threads at rest: {settled}");
    assert!(settled as usize <= bound, "{settled} threads at rest, bound {bound}");
    // `CLAY_SCALE_SETTLE_SECONDS`: then the figures once the workers and
    // the blocking pool's threads have ended, and the CPU used in ten
    // seconds of rest.
    if let Some(settle) = std::env::var("CLAY_SCALE_SETTLE_SECONDS").ok().and_then(|v| v.parse().ok()) {
        tokio::time::sleep(Duration::from_secs(settle)).await;
        let cpu = || clayd.cpu_ticks();
        let before = cpu();
        tokio::time::sleep(Duration::from_secs(10)).await;
        eprintln!(
            "after {settle} s at rest: {} threads, {} clay-worker, {} ticks of CPU in the next 10 s, RSS {} MiB",
            clayd.proc_status("Threads:"),
            clayd.threads_named("clay-worker-"),
            cpu() - before,
            clayd.proc_status("VmRSS:") / 1024
        );
    }
}

fn dir_bytes(p: &std::path::Path) -> u64 {
    std::fs::read_dir(p)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let m = e.metadata().unwrap();
            if m.is_dir() { dir_bytes(&e.path()) } else { m.len() }
        })
        .sum()
}

/// `--max-history-bytes`: a flood of long no-op strokes (4096 points there
/// and back) keeps within the bound in memory, the older ones folded into
/// the base as past `--max-history`; what is kept can still be undone.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_flood_of_long_strokes_keeps_the_history_within_its_bytes() {
    use crate::{box_shape, command};
    use clay_proto::v1::tool_command::Command as C;
    const ONE: usize = 4096 * 24; // a stroke's path, about
    let mut config = ServerConfig::default();
    config.session.max_history_bytes = 8 * ONE;
    let server = TestServer::start(config).await;
    let mut c = server.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[32, 32])).await.unwrap();
    let place = C::Place(pb::PlaceTool { tool: 0, shape: box_shape([10, 10, 0], [2, 2, 1]) });
    assert!(!apply(&mut c, &s, vec![command(&s.session_id, 1, place, 0)]).await[0].refused);
    let pt = |x| pb::Point { x, y: 10, z: 0 };
    let there_and_back: Vec<pb::Point> = (0..4096).map(|k| pt(if k % 2 == 0 { 11 } else { 10 })).collect();
    for batch in 0..10 {
        let cmds = (0..10)
            .map(|k| {
                let stroke = C::Move(pb::MoveTool { tool: 0, path: there_and_back.clone() });
                command(&s.session_id, 2 + batch * 10 + k, stroke, 0)
            })
            .collect();
        assert!(apply(&mut c, &s, cmds).await.iter().all(|a| !a.refused));
        let i = info(&mut c, &s).await;
        // Between half the bound and the bound, once past it.
        assert!(i.undo_len <= 8, "{} strokes kept, past the bound of 8: {i:?}", i.undo_len);
        assert!(batch == 0 || i.undo_len >= 3, "{i:?}");
    }
    let i = info(&mut c, &s).await;
    assert_eq!(i.history_len, 101, "every one is in the history's length");
    // All that is kept can be undone; no further.
    let req = pb::UndoRequest { session_id: s.session_id.clone(), count: i.undo_len };
    let undone = c.undo(authed(req, &s.owner_token)).await.unwrap().into_inner();
    assert_eq!(undone.undo_len, 0);
    let req = pb::UndoRequest { session_id: s.session_id.clone(), count: 1 };
    assert_eq!(c.undo(authed(req, &s.owner_token)).await.unwrap_err().code(), tonic::Code::FailedPrecondition);
    server.shutdown().await;
}

/// The lifecycle's gauges, counters and wake histogram on `/metrics`, and
/// its log lines, from the real binary.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hibernations_and_wakes_are_counted_and_logged() {
    use crate::Clayd;
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let dir = tempfile::tempdir().unwrap();
    let port = crate::replicas::free_port();
    let metrics = format!("127.0.0.1:{port}");
    let args = ["--data-dir", dir.path().to_str().unwrap(), "--max-sessions", "1", "--metrics-addr", &metrics];
    let clayd = Clayd::spawn(&args).await;
    let mut c = clayd.client().await;
    let mut made = Vec::new();
    for _ in 0..2 {
        let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
        rest(&mut c, &s.session_id, &s.owner_token).await;
        made.push(s);
    }
    // The first made room for the second; calling it again wakes it and
    // hibernates the second.
    info(&mut c, &made[0]).await;
    let scrape = || async {
        let mut tcp = tokio::net::TcpStream::connect(&metrics).await.unwrap();
        tcp.write_all(b"GET /metrics HTTP/1.1\r\nHost: clayd\r\nConnection: close\r\n\r\n").await.unwrap();
        let mut text = String::new();
        tcp.read_to_string(&mut text).await.unwrap();
        text
    };
    let value = |text: &str, name: &str| -> f64 {
        let line = text.lines().find(|l| l.starts_with(name) && l[name.len()..].starts_with(' '));
        line.unwrap_or_else(|| panic!("no `{name}` in\n{text}")).rsplit(' ').next().unwrap().parse().unwrap()
    };
    let text = scrape().await;
    assert_eq!(value(&text, "clay_sessions_resident"), 1.0);
    assert_eq!(value(&text, "clay_sessions_hibernated"), 1.0);
    assert_eq!(value(&text, "clay_sessions_stored"), 2.0);
    assert_eq!(value(&text, "clay_hibernations_total"), 2.0);
    assert!(text.contains("clay_wake_seconds"), "the wake histogram: {text}");
    assert_eq!(clayd.logged("session hibernated").len(), 2);
    let woke = clayd.logged("session woke");
    assert!(woke.len() == 1 && woke[0].contains(&made[0].session_id), "{woke:?}");
}

/// Fair queuing: with one worker permit and eight sessions in long runs, a
/// short command of a ninth session is acknowledged while all eight are
/// still running — it waited its turn behind their phases, not behind
/// their runs.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_short_command_is_not_starved_by_long_runs() {
    use crate::{box_shape, command};
    use clay_proto::v1::tool_command::Command as C;
    let mut config = ServerConfig::default();
    config.session.busy_sessions = 1;
    let server = TestServer::start(config).await;
    let mut c = server.client().await;
    let mut long = Vec::new();
    for _ in 0..8 {
        let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[256, 256])).await.unwrap();
        // A heap poured on, acknowledged at once: its run spreads it for
        // tens of thousands of steps.
        let heap = C::Deposit(pb::Deposit { shape: box_shape([124, 124, 0], [8, 8, 1]), amount: 500_000 });
        assert!(!apply(&mut c, &s, vec![command(&s.session_id, 1, heap, 0)]).await[0].refused);
        long.push(s);
    }
    let short = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 16)).await.unwrap();
    let acks = apply(&mut c, &short, vec![press_down(&short.session_id, 1, 100_000)]).await;
    assert!(!acks[0].refused, "{acks:?}");
    for s in &long {
        let i = info(&mut c, s).await;
        assert_eq!(i.state, pb::SessionState::Running as i32, "a long run ended before the short command: {i:?}");
    }
    server.shutdown().await;
}

/// The engine's workers are the server's (`--worker-threads 2`): sessions
/// of four threads each, running at once, borrow them chunk by chunk and
/// never hold more than there are, and each rests at the step and with the
/// bits of a one-thread session given the same commands. (Whether a chunk
/// splits at all is the busy-cores policy's call, on a host this test
/// keeps busy; the engine's `crew` tests force the splits.)
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_borrow_the_servers_engine_workers_and_keep_their_bits() {
    use crate::Clayd;
    let clayd = Clayd::spawn(&["--worker-threads", "2"]).await;
    let mut c = clayd.client().await;
    // Forty presses of the plate, acknowledged at once: the session runs
    // on after them.
    let start = |c: &mut Client, threads| {
        let mut c = c.clone();
        async move {
            let s = create(&mut c, params(pb::Rule::Bingham, 100), threads, scenario("press2d", 256)).await.unwrap();
            let presses = (1..=40).map(|k| press_down(&s.session_id, k, 0)).collect();
            assert!(apply(&mut c, &s, presses).await.iter().all(|a| !a.refused));
            s
        }
    };
    let twin = start(&mut c, 1).await;
    let mut sessions = Vec::new();
    for _ in 0..3 {
        sessions.push(start(&mut c, 4).await);
    }
    // While they run: never more worker threads than the crew has.
    let mut most = 0;
    let rests: Vec<_> = sessions
        .iter()
        .map(|s| {
            let (mut c, s) = (c.clone(), s.clone());
            tokio::spawn(async move { rest(&mut c, &s.session_id, &s.owner_token).await })
        })
        .collect();
    while rests.iter().any(|r| !r.is_finished()) {
        most = most.max(clayd.threads_named("clay-worker-"));
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    assert!(most <= 2, "{most} worker threads, past --worker-threads 2");
    let want_rest = rest(&mut c, &twin.session_id, &twin.owner_token).await;
    let want = export(&mut c, &twin.session_id, &twin.viewer_token).await;
    for (s, r) in sessions.iter().zip(rests) {
        let got_rest = r.await.unwrap();
        assert_eq!((got_rest.step, got_rest.stable), (want_rest.step, want_rest.stable), "the same resting step");
        assert!(same_state(&export(&mut c, &s.session_id, &s.viewer_token).await, &want), "bit for bit");
        assert_eq!(info(&mut c, s).await.threads, 4, "a session keeps the threads it asked for");
    }
}

/// `--max-resident-bytes`, set to hold three 64² sessions and a half: a
/// fourth makes the least recently used one hibernate; a history that
/// grows past the budget (a long stroke) makes the next least recently
/// used go at the next sweep; without a store, a create past the budget is
/// refused, naming it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn resident_bytes_keep_within_their_budget_least_recently_used_first() {
    use crate::{box_shape, command};
    use clay_proto::v1::tool_command::Command as C;
    use clay_server::admission::resident_estimate;
    let per = resident_estimate(64 * 64);
    let limits = Limits { max_resident_bytes: 3 * per + per / 2, ..Limits::default() };
    let dir = tempfile::tempdir().unwrap();
    let (clock, hand) = manual_clock();
    let server = TestServer::start(config(dir.path(), clock, limits.clone())).await;
    let mut c = server.client().await;
    let mut s = Vec::new();
    for _ in 0..3 {
        s.push(create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[64, 64])).await.unwrap());
        hand.advance(Duration::from_secs(1));
    }
    for k in [1, 2, 0] {
        info(&mut c, &s[k]).await;
        hand.advance(Duration::from_secs(1));
    }
    let fourth = create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[64, 64])).await.unwrap();
    let resident = |all: &[pb::SessionInfo], x: &pb::CreateSessionResponse| {
        all.iter().find(|l| l.session_id == x.session_id).expect("listed").resident
    };
    let all = listed(&mut c).await;
    let now: Vec<bool> = s.iter().map(|x| resident(&all, x)).collect();
    assert_eq!(now, vec![true, false, true], "the least recently used made room");
    // About 100 KB of path in the fourth's history: past the budget.
    let place = C::Place(pb::PlaceTool { tool: 0, shape: box_shape([10, 10, 0], [2, 2, 1]) });
    let pt = |x| pb::Point { x, y: 10, z: 0 };
    let stroke =
        C::Move(pb::MoveTool { tool: 0, path: (0..4096).map(|k| pt(if k % 2 == 0 { 11 } else { 10 })).collect() });
    let cmds = vec![command(&fourth.session_id, 1, place, 0), command(&fourth.session_id, 2, stroke, 0)];
    assert!(apply(&mut c, &fourth, cmds).await.iter().all(|a| !a.refused));
    rest(&mut c, &fourth.session_id, &fourth.owner_token).await;
    // Each move of the clock wakes a sweep (bounded: the meter follows the
    // acks by a moment).
    let mut after = Vec::new();
    for _ in 0..200 {
        hand.advance(Duration::from_millis(10));
        tokio::time::sleep(Duration::from_millis(10)).await;
        let all = listed(&mut c).await;
        after = s.iter().chain([&fourth]).map(|x| resident(&all, x)).collect();
        if !after[2] {
            break;
        }
    }
    assert_eq!(after, vec![true, false, false, true], "the next least recently used went; the used one stayed");
    server.shutdown().await;

    // Without a store nothing can hibernate: the fourth is refused.
    let server = TestServer::start(ServerConfig { limits, ..ServerConfig::default() }).await;
    let mut c = server.client().await;
    for _ in 0..3 {
        create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[64, 64])).await.unwrap();
    }
    let e = create(&mut c, params(pb::Rule::Bingham, 100), 1, crate::empty(&[64, 64])).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::ResourceExhausted, "{e:?}");
    assert!(e.message().contains("--max-resident-bytes"), "{e:?}");
    server.shutdown().await;
}

/// `--session-ttl` on JetStream: a session nobody called for the TTL is
/// deleted by a replica that does not hold it, once no replica does; one
/// used on the other replica meanwhile (its last use written when it
/// hibernated there) stays; so does one whose last use was never written
/// (stored before the bucket): its clock starts when expiry first finds it.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn on_replicas_abandoned_sessions_expire_and_used_ones_stay() {
    use crate::replicas::{Nats, nats_or_skip};
    let Some(bin) = nats_or_skip("expiry on replicas") else { return };
    let nats = Nats::start(bin);
    let replica = |clock: Clock| replica_config(&nats.url(), clock);
    // A clock each (a move wakes one sweep), moved together.
    let ((clock_a, hand_a), (clock_b, hand_b)) = (manual_clock(), manual_clock());
    let advance = |by| {
        hand_a.advance(by);
        hand_b.advance(by);
    };
    let a = TestServer::start(replica(clock_a)).await;
    let b = TestServer::start(replica(clock_b)).await;
    let (mut ca, mut cb) = (a.client().await, b.client().await);
    let abandoned = create(&mut ca, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    let used = create(&mut ca, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    let unwritten = create(&mut ca, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 32)).await.unwrap();
    // "-": no replica holds it.
    let nobody_holds = |l: &Option<pb::SessionInfo>| l.as_ref().is_some_and(|s| s.holder == "-");
    // Both rest, then hibernate on A, letting go of their leases.
    for s in [&abandoned, &used, &unwritten] {
        rest(&mut ca, &s.session_id, &s.owner_token).await;
    }
    advance(Duration::from_secs(301));
    for s in [&abandoned, &used, &unwritten] {
        until_listed(&mut cb, &s.session_id, "let go by A", nobody_holds).await;
    }
    // As if stored by a clayd before the bucket: no last use written.
    let js = async_nats::jetstream::new(async_nats::connect(nats.url()).await.unwrap());
    let used_kv = js.get_key_value(clay_server::jetstream::USED_BUCKET).await.unwrap();
    used_kv.purge(&unwritten.session_id).await.unwrap();
    // Day 20: `used` is called on B, and hibernates there.
    advance(20 * DAY);
    assert!(press(&mut cb, &used, &["u0"]).await.iter().all(|a| !a.refused));
    rest(&mut cb, &used.session_id, &used.owner_token).await;
    advance(Duration::from_secs(301));
    until_listed(&mut ca, &used.session_id, "let go by B", nobody_holds).await;
    // Day 31: the abandoned one goes, from the directory itself.
    advance(11 * DAY);
    until_gone(&mut ca, &abandoned.session_id).await;
    let req = pb::GetSessionRequest { session_id: abandoned.session_id.clone() };
    let e = cb.get_session(authed(req, &abandoned.viewer_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::NotFound, "{e:?}");
    let kept = info(&mut ca, &used).await;
    assert_eq!(kept.history_len, 1, "the used one stayed, with its stroke: {kept:?}");
    // The unwritten one stays, its clock started by the scan (bounded: it
    // may come after the abandoned one in the scan's id order).
    for _ in 0..500 {
        if used_kv.get(&unwritten.session_id).await.unwrap().is_some() {
            break;
        }
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    assert!(used_kv.get(&unwritten.session_id).await.unwrap().is_some(), "its expiry clock started");
    assert!(listed_one(&mut ca, &unwritten.session_id).await.is_some(), "and it is still stored");
    a.shutdown().await;
    b.shutdown().await;
}
