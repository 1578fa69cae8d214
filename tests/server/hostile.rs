//! A server no client can knock over: hostile requests cost what they
//! really do, limits hold under concurrency, deletes end everything they
//! should, faults stay inside their session, a flood of small commands is
//! slowed, never dropped. The fault and backpressure cases run the real
//! `clayd` binary.

use std::time::Duration;

use clay_proto::v1 as pb;
use clay_proto::v1::tool_command::Command as C;
use clay_server::config::{SessionConfig, TransportConfig};
use clay_server::{Limits, ServerConfig};
use tokio_stream::StreamExt;
use tonic::Code;

use crate::{
    Clayd, TestServer, apply, authed, box_shape, command, create, create_press, empty, export, info, params, point,
    press_down, scenario,
};

const LIMIT: Duration = Duration::from_secs(60);

/// Table: each hostile command is refused with a reason naming what is
/// wrong, and the session is unchanged.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn hostile_commands_are_refused_cheaply_and_change_nothing() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 64, 2).await;
    let id = s.session_id.clone();
    let before = export(&mut c, &id, &s.viewer_token).await;
    let sphere = |x: i64, y: i64, r: u32| {
        Some(pb::Shape { kind: Some(pb::shape::Kind::Sphere(pb::SphereShape { center: point(x, y, 0), radius: r })) })
    };
    let far = pb::Point { x: i64::MIN, y: i64::MIN, z: 0 };
    let cases: Vec<(&str, C)> = vec![
        ("stroke to i64::MIN", C::Move(pb::MoveTool { tool: 0, path: vec![far] })),
        ("stroke to i64::MAX", C::Move(pb::MoveTool { tool: 0, path: vec![pb::Point { x: i64::MAX, y: 0, z: 0 }] })),
        ("no such tool", C::UnitMove(pb::UnitMove { tool: 7, axis: 0, positive: true })),
        ("tool id past the limit", C::Remove(pb::RemoveTool { tool: 4000 })),
        ("sphere far outside", C::Place(pb::PlaceTool { tool: 3, shape: sphere(i64::MAX, i64::MIN, u32::MAX) })),
        (
            "box overflowing i64",
            C::Place(pb::PlaceTool { tool: 3, shape: box_shape([i64::MAX, 0, 0], [i64::MAX, 1, 1]) }),
        ),
        (
            "deposit overflowing u32",
            C::Deposit(pb::Deposit { shape: box_shape([0, 0, 0], [64, 64, 1]), amount: u32::MAX }),
        ),
        ("missing shape", C::Carve(pb::Carve { shape: None })),
        ("bad axis", C::UnitMove(pb::UnitMove { tool: 0, axis: 9, positive: true })),
    ];
    let commands: Vec<pb::ToolCommand> =
        cases.iter().enumerate().map(|(k, (_, cmd))| command(&id, k as u64, cmd.clone(), 0)).collect();
    let acks = apply(&mut c, &s, commands).await;
    for ((name, _), ack) in cases.iter().zip(&acks) {
        assert!(ack.refused && !ack.reason.is_empty(), "{name}: {ack:?}");
    }
    let after = export(&mut c, &id, &s.viewer_token).await;
    assert_eq!(after.mass(), before.mass(), "refused commands change nothing");
    assert_eq!(info(&mut c, &s).await.history_len, 0, "not even the history");
    // Huge shapes clipped to the lattice cost what the lattice holds.
    let big = C::Carve(pb::Carve { shape: box_shape([-(1 << 40), -(1 << 40), 0], [1 << 41, 1 << 41, 1]) });
    let acks = apply(&mut c, &s, vec![command(&id, 99, big, 0)]).await;
    assert!(!acks[0].refused, "{:?}", acks[0]);
    assert_eq!(acks[0].mass_delta, -(before.total_mass() as i64));
    server.shutdown().await;
}

/// A 306-byte kind of upload that claims a 10^6 × 10^6 array: refused
/// before anything is allocated (it used to abort the server).
#[tokio::test]
async fn an_upload_whose_header_lies_is_refused_before_allocating() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let header = "{'descr': '<u4', 'fortran_order': False, 'shape': (1000000, 1000000), }";
    let mut npy = b"\x93NUMPY\x01\x00".to_vec();
    let pad = 64 - (10 + header.len() + 1) % 64;
    let text = format!("{header}{}\n", " ".repeat(pad));
    npy.extend_from_slice(&(text.len() as u16).to_le_bytes());
    npy.extend_from_slice(text.as_bytes());
    npy.extend_from_slice(&[0u8; 16]);
    let npz = stored_zip("mass.npy", &npy);
    let r = create(&mut c, params(pb::Rule::Bingham, 100), 1, pb::create_session_request::Initial::Npz(npz)).await;
    let e = r.unwrap_err();
    assert!(matches!(e.code(), Code::ResourceExhausted | Code::InvalidArgument), "{e:?}");
    assert!(e.message().contains("mass"), "{}", e.message());
    // The server is still there.
    create_press(&mut c, 16, 1).await;
    server.shutdown().await;
}

/// A zip archive holding one stored (uncompressed) entry.
fn stored_zip(name: &str, data: &[u8]) -> Vec<u8> {
    let crc = crc32(data);
    let mut out = Vec::new();
    let local = |out: &mut Vec<u8>| {
        out.extend_from_slice(&[20, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
        out.extend_from_slice(&crc.to_le_bytes());
        out.extend_from_slice(&(data.len() as u32).to_le_bytes());
        out.extend_from_slice(&(data.len() as u32).to_le_bytes());
        out.extend_from_slice(&(name.len() as u16).to_le_bytes());
        out.extend_from_slice(&0u16.to_le_bytes());
    };
    out.extend_from_slice(b"PK\x03\x04");
    local(&mut out);
    out.extend_from_slice(name.as_bytes());
    out.extend_from_slice(data);
    let central = out.len();
    out.extend_from_slice(b"PK\x01\x02\x14\x00");
    local(&mut out);
    out.extend_from_slice(&[0u8; 12]);
    out.extend_from_slice(name.as_bytes());
    let end = out.len();
    out.extend_from_slice(b"PK\x05\x06\x00\x00\x00\x00\x01\x00\x01\x00");
    out.extend_from_slice(&((end - central) as u32).to_le_bytes());
    out.extend_from_slice(&(central as u32).to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out
}

fn crc32(data: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in data {
        crc ^= b as u32;
        for _ in 0..8 {
            crc = if crc & 1 == 1 { (crc >> 1) ^ 0xEDB8_8320 } else { crc >> 1 };
        }
    }
    !crc
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn admission_is_atomic_under_parallel_requests() {
    let limits = Limits { max_sessions: 8, max_viewers_per_session: 4, ..Limits::default() };
    let server = TestServer::start(ServerConfig { limits, ..ServerConfig::default() }).await;
    let c = server.client().await;
    let creates: Vec<_> = (0..64)
        .map(|_| {
            let mut c = c.clone();
            tokio::spawn(async move { create(&mut c, params(pb::Rule::Bingham, 100), 1, empty(&[16, 16])).await })
        })
        .collect();
    let mut made = Vec::new();
    for t in creates {
        match t.await.unwrap() {
            Ok(s) => made.push(s),
            Err(e) => assert_eq!(e.code(), Code::ResourceExhausted, "{e:?}"),
        }
    }
    assert_eq!(made.len(), 8, "64 parallel creates against a limit of 8 make exactly 8");
    let s = made[0].clone();
    let watches: Vec<_> = (0..16)
        .map(|_| {
            let mut c = c.clone();
            let req = pb::WatchRequest { session_id: s.session_id.clone(), max_fps: 10.0, ..Default::default() };
            let token = s.viewer_token.clone();
            tokio::spawn(async move { c.watch(authed(req, &token)).await.map(|r| r.into_inner()) })
        })
        .collect();
    let mut open = Vec::new();
    for t in watches {
        match t.await.unwrap() {
            Ok(stream) => open.push(stream),
            Err(e) => assert_eq!(e.code(), Code::ResourceExhausted, "{e:?}"),
        }
    }
    assert_eq!(open.len(), 4, "16 parallel watches against a limit of 4 open exactly 4");
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn deleting_a_session_ends_its_streams_and_frees_its_budget() {
    let limits = Limits { max_sessions: 1, ..Limits::default() };
    let server = TestServer::start(ServerConfig { limits, ..ServerConfig::default() }).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 32, 2).await;
    let id = s.session_id.clone();
    let (cmd_tx, cmd_rx) = tokio::sync::mpsc::channel(4);
    let mut acks = c
        .stroke(authed(tokio_stream::wrappers::ReceiverStream::new(cmd_rx), &s.owner_token))
        .await
        .unwrap()
        .into_inner();
    cmd_tx.send(press_down(&id, 1, 0)).await.unwrap();
    assert!(!acks.next().await.unwrap().unwrap().refused);
    let req = pb::WatchRequest { session_id: id.clone(), max_fps: 50.0, ..Default::default() };
    let mut frames = c.watch(authed(req, &s.viewer_token)).await.unwrap().into_inner();
    assert!(frames.next().await.unwrap().unwrap().keyframe);
    // A long run in flight, given up by its caller.
    let run = {
        let mut c = c.clone();
        let req = pb::RunUntilStableRequest { session_id: id.clone(), max_steps: 0 };
        let token = s.owner_token.clone();
        tokio::spawn(async move { c.run_until_stable(authed(req, &token)).await })
    };
    run.abort();
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: id.clone() }, &s.owner_token)).await.unwrap();
    // The viewer's stream ends with a status that says why.
    let end = loop {
        match tokio::time::timeout(LIMIT, frames.next()).await.unwrap() {
            Some(Ok(_)) => continue,
            Some(Err(e)) => break e,
            None => panic!("the stream ended without a status"),
        }
    };
    assert_eq!(end.code(), Code::NotFound, "{end:?}");
    assert!(end.message().contains("deleted"), "{}", end.message());
    // A command sent afterwards is not applied.
    let _ = cmd_tx.send(press_down(&id, 2, 0)).await;
    let next = tokio::time::timeout(LIMIT, acks.next()).await.unwrap();
    assert!(matches!(&next, Some(Err(e)) if e.code() == Code::NotFound), "{next:?}");
    // Its budget is free once delete returned: the one slot takes a new session.
    let again = create_press(&mut c, 16, 1).await;
    assert_eq!(info(&mut c, &again).await.step, 0);
    // And shutdown completes: no zombie actor.
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn reads_and_other_sessions_proceed_during_a_long_run() {
    let session = SessionConfig { max_run_steps: 5_000_000, ..SessionConfig::default() };
    let server = TestServer::start(ServerConfig { session, ..ServerConfig::default() }).await;
    let mut c = server.client().await;
    // The sorted rule on one tall column of clay runs for a long time.
    let long = create(&mut c, params(pb::Rule::Sorted, 1), 1, empty(&[512, 512])).await.unwrap();
    let deposit = C::Deposit(pb::Deposit { shape: box_shape([0, 0, 0], [512, 64, 1]), amount: 10_000 });
    apply(&mut c, &long, vec![command(&long.session_id, 1, deposit, 0)]).await;
    let waiting = {
        let mut c = c.clone();
        let req = pb::RunUntilStableRequest { session_id: long.session_id.clone(), max_steps: 0 };
        let token = long.owner_token.clone();
        tokio::spawn(async move { c.run_until_stable(authed(req, &token)).await })
    };
    let other = create_press(&mut c, 32, 1).await;
    // Reads of the busy session and work on another answer meanwhile.
    for k in 0..5 {
        let i = info(&mut c, &long).await;
        assert_eq!(i.state, pb::SessionState::Running as i32);
        let list =
            c.list_sessions(authed(pb::ListSessionsRequest::default(), &long.viewer_token)).await.unwrap().into_inner();
        assert_eq!(list.sessions.len(), 1);
        let ack = apply(&mut c, &other, vec![press_down(&other.session_id, k, 100_000)]).await;
        assert!(ack[0].stable, "{:?}", ack[0]);
    }
    assert_eq!(info(&mut c, &long).await.state, pb::SessionState::Running as i32, "the long run still runs");
    assert!(!waiting.is_finished());
    waiting.abort();
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: long.session_id.clone() }, &long.owner_token))
        .await
        .unwrap();
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn frames_and_exports_fit_the_message_limit() {
    let max = 1 << 20;
    let transport = TransportConfig { max_message_bytes: max, ..TransportConfig::default() };
    let server = TestServer::start(ServerConfig { transport, ..ServerConfig::default() }).await;
    let mut c = server.client().await.max_decoding_message_size(max);
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, scenario("press2d", 1024)).await.unwrap();
    let req = pb::WatchRequest { session_id: s.session_id.clone(), max_fps: 10.0, ..Default::default() };
    let mut frames = c.watch(authed(req, &s.viewer_token)).await.unwrap().into_inner();
    let mut grid = None;
    let mut parts = 0;
    loop {
        let f = frames.next().await.unwrap().unwrap();
        clay_server::frames::apply_frame(&mut grid, &f).unwrap();
        parts += 1;
        if !f.partial {
            break;
        }
    }
    assert!(parts >= 5, "a 5 MB keyframe in 1 MB messages: {parts}");
    let g = grid.unwrap();
    let state = export(&mut c, &s.session_id, &s.viewer_token).await;
    assert_eq!(g.mass, state.mass(), "the parts rebuild the whole frame");
    server.shutdown().await;
}

/// Real binary: an injected panic marks one session failed; the server and
/// the other sessions go on.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_fault_stays_inside_its_session() {
    let clayd = Clayd::spawn(&["--fault-injection"]).await;
    let mut c = clayd.client().await;
    let healthy = create_press(&mut c, 32, 2).await;
    for fault in ["actor-panic", "worker-panic@5"] {
        let mut req = tonic::Request::new(pb::CreateSessionRequest {
            params: params(pb::Rule::Bingham, 100),
            threads: 2,
            initial: Some(scenario("press2d", 32)),
        });
        req.metadata_mut().insert("x-clay-fault", fault.parse().unwrap());
        let bad = c.create_session(req).await.unwrap().into_inner();
        let watch = pb::WatchRequest { session_id: bad.session_id.clone(), max_fps: 50.0, ..Default::default() };
        let mut frames = c.watch(authed(watch, &bad.viewer_token)).await.unwrap().into_inner();
        let cmds: Vec<pb::ToolCommand> = (0..8).map(|k| press_down(&bad.session_id, k, 100_000)).collect();
        let req = pb::ApplyStrokesRequest { session_id: bad.session_id.clone(), commands: cmds };
        let e = c.apply_strokes(authed(req, &bad.owner_token)).await.unwrap_err();
        assert_eq!(e.code(), Code::Internal, "{fault}: {e:?}");
        assert!(e.message().contains("failed"), "{}", e.message());
        let end = loop {
            match tokio::time::timeout(LIMIT, frames.next()).await.unwrap() {
                Some(Ok(_)) => continue,
                Some(Err(e)) => break e,
                None => panic!("ended without a status"),
            }
        };
        assert_eq!(end.code(), Code::Internal, "{fault}: {end:?}");
        let list =
            c.list_sessions(authed(pb::ListSessionsRequest::default(), &bad.viewer_token)).await.unwrap().into_inner();
        assert_eq!(list.sessions[0].state, pb::SessionState::Failed as i32);
        // The other session goes on.
        let ack = apply(&mut c, &healthy, vec![press_down(&healthy.session_id, 1, 100_000)]).await;
        assert!(!ack[0].refused && ack[0].stable, "{:?}", ack[0]);
    }
}

/// Real binary: 100 000 small commands streamed as fast as the client can
/// are all applied and acknowledged in order, the connection stays up, and
/// the server's memory stays flat.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_flood_of_small_commands_is_slowed_not_dropped() {
    let clayd = Clayd::spawn(&["--max-history", "1000"]).await;
    let mut c = clayd.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, empty(&[64, 64])).await.unwrap();
    let id = s.session_id.clone();
    let place = C::Place(pb::PlaceTool { tool: 0, shape: box_shape([10, 10, 0], [2, 2, 1]) });
    assert!(!apply(&mut c, &s, vec![command(&id, 0, place, 0)]).await[0].refused);
    let n: u64 = 100_000;
    let id2 = id.clone();
    let outbound = tokio_stream::iter((1..=n).map(move |k| {
        let step = C::UnitMove(pb::UnitMove { tool: 0, axis: pb::Axis::X as i32, positive: k % 2 == 1 });
        command(&id2, k, step, 0)
    }));
    let mut acks = c.stroke(authed(outbound, &s.owner_token)).await.unwrap().into_inner();
    let mut next = 1;
    let mut rss_at_tenth = 0;
    while let Some(a) = tokio::time::timeout(LIMIT, acks.next()).await.unwrap() {
        let a = a.unwrap();
        assert_eq!(a.command_id, next, "in order");
        assert!(!a.refused, "{a:?}");
        if next == n / 10 {
            rss_at_tenth = clayd.peak_rss_kib();
        }
        next += 1;
    }
    assert_eq!(next, n + 1, "every command acknowledged");
    let peak = clayd.peak_rss_kib();
    assert!(peak < rss_at_tenth + 32 * 1024, "memory flat: {rss_at_tenth} KiB at 10%, {peak} KiB at the end");
    let end = info(&mut c, &s).await;
    assert_eq!(end.tools[0].position, point(10, 10, 0), "an even number of moves back and forth, all applied");
    assert_eq!(end.history_len, n + 1, "every operation recorded (memory stays flat: retention is 1000)");
}
