//! Streaming RPCs: stroke streams, frames and deltas, stalled and vanished
//! clients, concurrent sessions, draining.

use std::time::Duration;

use clay_proto::v1 as pb;
use clay_server::ServerConfig;
use clay_server::config::TransportConfig;
use clay_server::frames::{Grid, apply_frame};
use tokio_stream::StreamExt;

use crate::{TestServer, authed, create_press, export, press_down, replay_press, same_state};

const LIMIT: Duration = Duration::from_secs(30);

fn watch_req(session: &str, fps: f64) -> pb::WatchRequest {
    pb::WatchRequest { session_id: session.into(), max_fps: fps, slice: None, downsample: 0 }
}

#[tokio::test]
async fn a_stroke_stream_acknowledges_in_order_and_matches_the_core() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 40, 2).await;
    let id = s.session_id.clone();
    let commands: Vec<pb::ToolCommand> = (0..8).map(|k| press_down(&id, k, 100_000)).collect();
    let outbound = tokio_stream::iter(commands);
    let mut acks = c.stroke(authed(outbound, &s.owner_token)).await.unwrap().into_inner();
    let mut got = Vec::new();
    while let Some(a) = tokio::time::timeout(LIMIT, acks.next()).await.unwrap() {
        got.push(a.unwrap());
    }
    assert_eq!(got.iter().map(|a| a.command_id).collect::<Vec<_>>(), (0..8).collect::<Vec<_>>());
    assert!(got.iter().all(|a| !a.refused && a.unit_moves == 1 && a.stable), "{got:?}");
    let state = export(&mut c, &id, &s.owner_token).await;
    let last = got.last().unwrap();
    let scene = replay_press(40, &got, last.step + last.settle_steps);
    assert!(same_state(&state, scene.lattice()));
    // Another session's id inside the same stream is refused.
    let other = create_press(&mut c, 16, 1).await;
    let mixed = tokio_stream::iter(vec![press_down(&id, 1, 0), press_down(&other.session_id, 2, 0)]);
    let mut replies = c.stroke(authed(mixed, &s.owner_token)).await.unwrap().into_inner();
    assert!(replies.next().await.unwrap().is_ok());
    assert_eq!(replies.next().await.unwrap().unwrap_err().code(), tonic::Code::InvalidArgument);
    server.shutdown().await;
}

#[tokio::test]
async fn frames_conserve_mass_and_deltas_rebuild_the_exported_state() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 64, 2).await;
    let id = s.session_id.clone();
    let total = s.info.unwrap().total_mass;
    let mut frames = c.watch(authed(watch_req(&id, 200.0), &s.viewer_token)).await.unwrap().into_inner();
    let first = tokio::time::timeout(LIMIT, frames.next()).await.unwrap().unwrap().unwrap();
    assert!(first.keyframe);
    let mut grid: Option<Grid> = None;
    apply_frame(&mut grid, &first).unwrap();
    let key_bytes: usize = first.tiles.iter().map(|t| t.mass.len() + t.obstacle.len()).sum();
    // Frames are read on their own task, in order, while this task presses.
    let (frame_tx, mut frame_rx) = tokio::sync::mpsc::unbounded_channel();
    tokio::spawn(async move {
        while let Some(Ok(f)) = frames.next().await {
            if frame_tx.send(f).is_err() {
                return;
            }
        }
    });
    for k in 0..12 {
        let cmd = vec![press_down(&id, k, 0)];
        c.apply_strokes(authed(pb::ApplyStrokesRequest { session_id: id.clone(), commands: cmd }, &s.owner_token))
            .await
            .unwrap();
    }
    let final_run = c
        .run_until_stable(authed(pb::RunUntilStableRequest { session_id: id.clone(), max_steps: 0 }, &s.owner_token))
        .await
        .unwrap()
        .into_inner();
    assert!(final_run.stable);
    // The session publishes its state after the run; its frame must come.
    let mut delta_bytes = Vec::new();
    loop {
        let f =
            tokio::time::timeout(LIMIT, frame_rx.recv()).await.expect("the final frame arrives").expect("stream open");
        assert!(!f.keyframe);
        assert_eq!(f.total_mass, total, "every frame conserves mass");
        apply_frame(&mut grid, &f).unwrap();
        let g = grid.as_ref().unwrap();
        assert_eq!(g.mass.iter().map(|&m| m as u64).sum::<u64>(), total, "the rebuilt grid holds all the clay");
        assert!(g.mass.iter().zip(&g.obstacle).all(|(&m, &o)| o == 0 || m == 0), "obstacles are empty");
        delta_bytes.push(f.tiles.iter().map(|t| t.mass.len() + t.obstacle.len()).sum::<usize>());
        assert!(f.step <= final_run.step);
        if f.stable && f.step == final_run.step {
            break;
        }
    }
    let state = export(&mut c, &id, &s.viewer_token).await;
    assert_eq!(grid.as_ref().unwrap().mass, state.mass(), "deltas applied to the keyframe give the exported state");
    let mean_delta = delta_bytes.iter().sum::<usize>() as f64 / delta_bytes.len() as f64;
    assert!(mean_delta < key_bytes as f64, "deltas ({mean_delta:.0} B) are smaller than a keyframe ({key_bytes} B)");
    server.shutdown().await;
}

#[tokio::test]
async fn a_stalled_viewer_stalls_neither_strokes_nor_other_viewers() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 96, 2).await;
    let id = s.session_id.clone();
    // A viewer that never reads.
    let _stalled = c.watch(authed(watch_req(&id, 1000.0), &s.viewer_token)).await.unwrap().into_inner();
    let mut live = c.watch(authed(watch_req(&id, 1000.0), &s.viewer_token)).await.unwrap().into_inner();
    let mut steps = Vec::new();
    for k in 0..20 {
        let acks = tokio::time::timeout(
            LIMIT,
            c.apply_strokes(authed(
                pb::ApplyStrokesRequest { session_id: id.clone(), commands: vec![press_down(&id, k, 0)] },
                &s.owner_token,
            )),
        )
        .await
        .expect("strokes are not held up by a stalled viewer")
        .unwrap();
        assert!(!acks.into_inner().acks[0].refused);
        let f = tokio::time::timeout(LIMIT, live.next())
            .await
            .expect("the live viewer keeps getting frames")
            .unwrap()
            .unwrap();
        steps.push(f.step);
    }
    assert!(steps.windows(2).all(|w| w[0] <= w[1]) && steps.last() > steps.first(), "{steps:?}");
    let info = c
        .get_session(authed(pb::GetSessionRequest { session_id: id.clone() }, &s.owner_token))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(info.viewers, 2);
    server.shutdown().await;
}

#[tokio::test]
async fn a_client_killed_mid_stream_releases_what_it_held() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 32, 2).await;
    let id = s.session_id.clone();
    {
        // A separate connection, dropped mid-stream.
        let mut doomed = server.client().await;
        let (tx, rx) = tokio::sync::mpsc::channel(4);
        let mut acks = doomed
            .stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token))
            .await
            .unwrap()
            .into_inner();
        tx.send(press_down(&id, 1, 0)).await.unwrap();
        assert!(acks.next().await.unwrap().is_ok());
        let _watch = doomed.watch(authed(watch_req(&id, 30.0), &s.viewer_token)).await.unwrap().into_inner();
        tx.send(press_down(&id, 2, 0)).await.unwrap();
        // Everything (stream, watch, connection) drops here.
    }
    // The viewer's stream task notices the closed connection and drops its
    // guard; ask until it has (bounded, no sleeping).
    let mut viewers = u32::MAX;
    for _ in 0..20_000 {
        viewers = c
            .get_session(authed(pb::GetSessionRequest { session_id: id.clone() }, &s.owner_token))
            .await
            .unwrap()
            .into_inner()
            .viewers;
        if viewers == 0 {
            break;
        }
        tokio::task::yield_now().await;
    }
    assert_eq!(viewers, 0, "the vanished viewer was released");
    let acks = c
        .apply_strokes(authed(
            pb::ApplyStrokesRequest { session_id: id.clone(), commands: vec![press_down(&id, 3, 1000)] },
            &s.owner_token,
        ))
        .await
        .unwrap();
    assert!(!acks.into_inner().acks[0].refused, "the session still works");
    server.shutdown().await;
}

#[tokio::test]
async fn concurrent_sessions_stay_independent() {
    let server = TestServer::start(ServerConfig::default()).await;
    let c = server.client().await;
    let mut tasks = Vec::new();
    for n in 0..4u32 {
        let mut c = c.clone();
        tasks.push(tokio::spawn(async move {
            let size = 24 + 8 * n;
            let s = create_press(&mut c, size, 1 + n % 2).await;
            let cmds: Vec<_> = (0..5).map(|k| press_down(&s.session_id, k, 100_000)).collect();
            let acks = c
                .apply_strokes(authed(
                    pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: cmds },
                    &s.owner_token,
                ))
                .await
                .unwrap()
                .into_inner()
                .acks;
            let state = export(&mut c, &s.session_id, &s.owner_token).await;
            let last = acks.last().unwrap();
            let scene = replay_press(size, &acks, last.step + last.settle_steps);
            assert!(same_state(&state, scene.lattice()), "session {n}");
        }));
    }
    for t in tasks {
        tokio::time::timeout(LIMIT, t).await.unwrap().unwrap();
    }
    server.shutdown().await;
}

#[tokio::test]
async fn shutdown_drains_and_ends_streams() {
    // A drain timeout far past the shutdown guard of `TestServer::shutdown`:
    // the server can only stop in time if the streams end by themselves.
    let server = TestServer::start(ServerConfig {
        transport: TransportConfig { drain_timeout: Duration::from_secs(120), ..TransportConfig::default() },
        ..ServerConfig::default()
    })
    .await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 32, 1).await;
    let mut frames = c.watch(authed(watch_req(&s.session_id, 30.0), &s.viewer_token)).await.unwrap().into_inner();
    assert!(frames.next().await.unwrap().is_ok());
    server.shutdown().await;
    // The watch stream ended with a status that says why.
    let end = tokio::time::timeout(LIMIT, async {
        loop {
            match frames.next().await {
                Some(Ok(_)) => continue,
                Some(Err(e)) => return Some(e),
                None => return None,
            }
        }
    })
    .await
    .unwrap();
    let end = end.expect("a status, not a silent end");
    assert_eq!(end.code(), tonic::Code::Unavailable, "{end:?}");
}

#[tokio::test]
async fn three_d_sessions_are_watched_by_slice_or_whole_volume() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = c
        .create_session(pb::CreateSessionRequest {
            params: crate::params(pb::Rule::Prorata, 100),
            threads: 2,
            initial: Some(pb::create_session_request::Initial::Scenario(pb::ScenarioInit {
                name: "cube-big-plate".into(),
                size: 24,
                m0: 0,
            })),
        })
        .await
        .unwrap()
        .into_inner();
    let total = s.info.as_ref().unwrap().total_mass;
    let watch = |slice: Option<pb::SliceSpec>, downsample: u32| pb::WatchRequest {
        session_id: s.session_id.clone(),
        max_fps: 30.0,
        slice,
        downsample,
    };
    let first = |mut st: tonic::Streaming<pb::Frame>| async move { st.next().await.unwrap().unwrap() };
    // Default: the plane y = ny/2, x across, z up.
    let f = first(c.watch(authed(watch(None, 0), &s.viewer_token)).await.unwrap().into_inner()).await;
    assert_eq!((f.width, f.height), (24, 24));
    // The whole volume: rows run over y, then z; it holds all the clay.
    let f = first(
        c.watch(authed(watch(Some(pb::SliceSpec { full_volume: true, axis: 0, index: None }), 0), &s.viewer_token))
            .await
            .unwrap()
            .into_inner(),
    )
    .await;
    assert_eq!((f.width, f.height), (24, 24 * 24));
    let mut grid = None;
    apply_frame(&mut grid, &f).unwrap();
    assert_eq!(grid.unwrap().mass.iter().map(|&m| m as u64).sum::<u64>(), total);
    // A plane across x, downsampled by 2.
    let f = first(
        c.watch(authed(
            watch(Some(pb::SliceSpec { full_volume: false, axis: pb::Axis::X as i32, index: Some(12) }), 2),
            &s.viewer_token,
        ))
        .await
        .unwrap()
        .into_inner(),
    )
    .await;
    assert_eq!((f.width, f.height), (12, 12));
    // Out-of-range planes are refused, naming the field.
    let e = c
        .watch(authed(
            watch(Some(pb::SliceSpec { full_volume: false, axis: pb::Axis::Z as i32, index: Some(24) }), 0),
            &s.viewer_token,
        ))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::InvalidArgument);
    assert!(e.message().contains("slice.index"), "{}", e.message());
    server.shutdown().await;
}

/// The status a stream ends with, within `LIMIT` (a silent end or none
/// fails).
async fn end_of<T>(stream: &mut tonic::Streaming<T>) -> tonic::Status {
    let ended = tokio::time::timeout(LIMIT, async {
        loop {
            match stream.next().await {
                Some(Ok(_)) => continue,
                Some(Err(e)) => return e,
                None => panic!("a silent end, not a status"),
            }
        }
    });
    ended.await.expect("the stream ended")
}

/// Deleting a session ends its open streams at once with NOT_FOUND saying
/// it was deleted: the Watch stream, and the Stroke stream though its
/// client sends nothing more.
#[tokio::test]
async fn streams_of_a_deleted_session_end_saying_so() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 32, 1).await;
    let mut frames = c.watch(authed(watch_req(&s.session_id, 30.0), &s.viewer_token)).await.unwrap().into_inner();
    assert!(frames.next().await.unwrap().is_ok());
    let (commands, rx) = tokio::sync::mpsc::channel(4);
    let stream = tokio_stream::wrappers::ReceiverStream::new(rx);
    let mut acks = c.stroke(authed(stream, &s.owner_token)).await.unwrap().into_inner();
    commands.send(press_down(&s.session_id, 0, 0)).await.unwrap();
    assert!(!acks.next().await.unwrap().unwrap().refused);
    let delete = pb::DeleteSessionRequest { session_id: s.session_id.clone() };
    c.delete_session(authed(delete, &s.owner_token)).await.unwrap();
    for (what, e) in [("watch", end_of(&mut frames).await), ("stroke", end_of(&mut acks).await)] {
        assert_eq!(e.code(), tonic::Code::NotFound, "{what}: {e:?}");
        assert!(e.message().contains("was deleted"), "{what}: {e:?}");
    }
    drop(commands);
    server.shutdown().await;
}
