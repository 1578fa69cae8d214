//! SPEC §8 undo and redo through the server: undoing the last k operations
//! returns exactly to the state just before the earliest of them landed, at
//! its step, in the run it found; redoing gives the bits of never undoing; a
//! new operation discards the redo branch; all of it survives a restart.

use clay_core::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, setup};
use clay_proto::v1 as pb;
use clay_proto::v1::clay_client::ClayClient;
use clay_server::ServerConfig;
use tonic::transport::Channel;

use crate::contract::unit;
use crate::{Clayd, TestServer, apply, authed, create, export, info, params, same_state, scenario};

/// What a session looked like at rest: its step, lattice and tools.
struct Rest {
    step: u64,
    lattice: clay_core::Lattice,
    tools: Vec<pb::ToolState>,
    total_mass: u64,
}

async fn at_rest(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse) -> Rest {
    let req = pb::RunUntilStableRequest { session_id: s.session_id.clone(), max_steps: 0 };
    let r = c.run_until_stable(authed(req, &s.owner_token)).await.unwrap().into_inner();
    let i = info(c, s).await;
    assert_eq!(r.step, i.step);
    Rest {
        step: i.step,
        lattice: export(c, &s.session_id, &s.viewer_token).await,
        tools: i.tools,
        total_mass: i.total_mass,
    }
}

/// The session is exactly `want`, now, without running to rest first.
async fn check_is(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse, want: &Rest, what: &str) {
    let i = info(c, s).await;
    assert_eq!(i.step, want.step, "{what}: step");
    assert_eq!(i.tools, want.tools, "{what}: tools");
    assert_eq!(i.total_mass, want.total_mass, "{what}: SPEC §5 mass");
    let lattice = export(c, &s.session_id, &s.viewer_token).await;
    assert!(same_state(&lattice, &want.lattice), "{what}: bits differ");
}

async fn undo(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse, count: u64) -> pb::SessionInfo {
    let req = pb::UndoRequest { session_id: s.session_id.clone(), count };
    c.undo(authed(req, &s.owner_token)).await.unwrap().into_inner()
}

async fn redo(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse, count: u64) -> pb::SessionInfo {
    let req = pb::RedoRequest { session_id: s.session_id.clone(), count };
    c.redo(authed(req, &s.owner_token)).await.unwrap().into_inner()
}

async fn history(c: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse) -> Vec<pb::HistoryEntry> {
    let req =
        pb::ListHistoryRequest { session_id: s.session_id.clone(), start_seq: 1, limit: 1000, ..Default::default() };
    c.list_history(authed(req, &s.viewer_token)).await.unwrap().into_inner().entries
}

/// Presses a scenario's unit moves one at a time, each run to rest;
/// returns the rest before the first move and after each.
async fn press(
    c: &mut ClayClient<Channel>,
    s: &pb::CreateSessionResponse,
    cfg: &ScenarioConfig,
    moves: usize,
) -> Vec<Rest> {
    let plan = setup(cfg).unwrap().moves;
    let mut rests = vec![at_rest(c, s).await];
    for (i, (tool, dir)) in plan.iter().take(moves).enumerate() {
        let ack = apply(c, s, vec![unit(&s.session_id, i as u64, tool.0, *dir, cfg.max_steps)]).await;
        assert!(!ack[0].refused, "move {i}: {:?}", ack[0]);
        assert_eq!(ack[0].step, rests[i].step, "move {i} lands at the resting step");
        rests.push(at_rest(c, s).await);
    }
    rests
}

/// Undo k then redo k is never undoing; undo k is the state just before
/// operation n − k + 1 landed (the rest after operation n − k), at its
/// step; a partial redo is the undo of the rest; a new operation after an
/// undo discards the redo branch and goes on as the original did. Two
/// scenarios × the four rules, p = 1..4.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn undo_and_redo_follow_the_replay_on_the_scenarios() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let mut k = 0u32;
    // A cube scenario presses N/8 units: 32³ gives 4.
    for (kind, size) in [(ScenarioKind::Press2d, 24), (ScenarioKind::CubeBigPlate, 32)] {
        for rule in [Rule::Arata, Rule::Bingham, Rule::Sorted, Rule::Prorata] {
            let threads = 1 + k % 4;
            k += 1;
            let what = format!("{kind:?} {rule} p={threads}");
            let mut cfg = ScenarioConfig::new(kind, rule);
            cfg.size = size;
            let n = setup(&cfg).unwrap().moves.len().min(6);
            assert!(n >= 4, "{what}: {n} moves");
            let p = params(clay_server::convert::rule_to_pb(rule), 100);
            let s = create(&mut c, p, threads, scenario(kind.name(), size as u32)).await.unwrap();
            let e = c
                .undo(authed(pb::UndoRequest { session_id: s.session_id.clone(), count: 1 }, &s.owner_token))
                .await
                .unwrap_err();
            assert_eq!(e.code(), tonic::Code::FailedPrecondition, "{what}: nothing to undo yet");
            let rests = press(&mut c, &s, &cfg, n).await;

            // Undo 3: just before move n − 2 landed, at rest as it was.
            let i = undo(&mut c, &s, 3).await;
            assert_eq!((i.history_len, i.redo_len, i.undo_len), (n as u64 - 3, 3, n as u64 - 3), "{what}");
            assert_eq!(i.state, pb::SessionState::Stable as i32, "{what}: at rest, as it was then");
            check_is(&mut c, &s, &rests[n - 3], &format!("{what}: undo 3")).await;
            let h = history(&mut c, &s).await;
            assert_eq!(h.len(), n, "{what}: undone operations stay listed");
            assert_eq!(h.iter().map(|e| e.undone).filter(|&u| u).count(), 3);
            assert!(h[n - 3..].iter().all(|e| e.undone) && h[..n - 3].iter().all(|e| !e.undone));
            // Redo 1 is undo 2; redo 2 more is never having undone.
            redo(&mut c, &s, 1).await;
            check_is(&mut c, &s, &rests[n - 2], &format!("{what}: undo 3, redo 1")).await;
            let i = redo(&mut c, &s, 2).await;
            assert_eq!((i.redo_len, i.history_len), (0, n as u64));
            let again = at_rest(&mut c, &s).await;
            assert_eq!(again.step, rests[n].step, "{what}: redo rests where the original rested");
            assert!(same_state(&again.lattice, &rests[n].lattice), "{what}: redo bits");
            assert_eq!(again.tools, rests[n].tools);
            // Undo 2, then the same move as the original n − 1th: the
            // branch is gone and the session goes on as before.
            undo(&mut c, &s, 2).await;
            let plan = setup(&cfg).unwrap().moves;
            let (tool, dir) = plan[n - 2];
            let ack = apply(&mut c, &s, vec![unit(&s.session_id, 99, tool.0, dir, cfg.max_steps)]).await;
            assert!(!ack[0].refused);
            assert_eq!(ack[0].step, rests[n - 2].step, "{what}: lands where the undo left the session");
            check_is(&mut c, &s, &rests[n - 1], &format!("{what}: the same move after undo")).await;
            let i = info(&mut c, &s).await;
            assert_eq!((i.redo_len, i.history_len), (0, n as u64 - 1), "{what}: the redo branch is discarded");
            let e = c
                .redo(authed(pb::RedoRequest { session_id: s.session_id.clone(), count: 1 }, &s.owner_token))
                .await
                .unwrap_err();
            assert_eq!(e.code(), tonic::Code::FailedPrecondition, "{what}: nothing to redo");
            assert_eq!(history(&mut c, &s).await.len(), n - 1);
            // Undo everything: the creation state at step 0.
            undo(&mut c, &s, n as u64 - 1).await;
            check_is(&mut c, &s, &rests[0], &format!("{what}: undo all")).await;
            c.delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.owner_token))
                .await
                .unwrap();
        }
    }
    server.shutdown().await;
}

/// Bad undo and redo requests are refused with the right code and change
/// nothing.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_undo_and_redo_are_refused_and_change_nothing() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    cfg.size = 16;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, scenario("press2d", 16)).await.unwrap();
    let rests = press(&mut c, &s, &cfg, 3).await;
    let id = s.session_id.clone();
    let cases: Vec<(tonic::Request<pb::UndoRequest>, tonic::Code)> = vec![
        (authed(pb::UndoRequest { session_id: id.clone(), count: 4 }, &s.owner_token), tonic::Code::FailedPrecondition),
        (
            authed(pb::UndoRequest { session_id: id.clone(), count: u64::MAX }, &s.owner_token),
            tonic::Code::FailedPrecondition,
        ),
        (authed(pb::UndoRequest { session_id: id.clone(), count: 1 }, &s.viewer_token), tonic::Code::PermissionDenied),
        (authed(pb::UndoRequest { session_id: id.clone(), count: 1 }, "nope"), tonic::Code::Unauthenticated),
        (authed(pb::UndoRequest { session_id: "none".into(), count: 1 }, &s.owner_token), tonic::Code::NotFound),
    ];
    for (req, code) in cases {
        assert_eq!(c.undo(req).await.unwrap_err().code(), code);
    }
    let e = c.redo(authed(pb::RedoRequest { session_id: id.clone(), count: 1 }, &s.viewer_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::PermissionDenied);
    check_is(&mut c, &s, &rests[3], "after refused undos").await;
    undo(&mut c, &s, 1).await;
    let e = c.redo(authed(pb::RedoRequest { session_id: id.clone(), count: 2 }, &s.owner_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::FailedPrecondition);
    let e = c
        .fork_session(authed(
            pb::ForkSessionRequest { session_id: id.clone(), before_seq: 3, threads: 0 },
            &s.owner_token,
        ))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::FailedPrecondition, "an undone operation cannot be forked before");
    check_is(&mut c, &s, &rests[2], "after refused redos").await;
    // The caller's role is reported.
    for (token, role) in [(&s.owner_token, pb::Role::Owner), (&s.viewer_token, pb::Role::Viewer)] {
        let i = c.get_session(authed(pb::GetSessionRequest { session_id: id.clone() }, token)).await.unwrap();
        assert_eq!(i.into_inner().caller_role, role as i32);
    }
    server.shutdown().await;
}

/// An operation that landed while the session was running: undoing it
/// leaves the session running on from where it landed, so it rests with
/// the bits of a fork taken before it; redo rests with the bits of never
/// undoing.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn undoing_an_operation_that_landed_mid_run_runs_on_as_then() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create(&mut c, params(pb::Rule::Prorata, 100), 3, scenario("press2d", 48)).await.unwrap();
    let cfg = {
        let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Prorata);
        cfg.size = 48;
        cfg
    };
    let plan = setup(&cfg).unwrap().moves;
    // Unsettled: each lands wherever the run is.
    let cmds = plan.iter().take(6).enumerate().map(|(i, (t, d))| unit(&s.session_id, i as u64, t.0, *d, 0)).collect();
    let acks = apply(&mut c, &s, cmds).await;
    assert!(acks.iter().all(|a| !a.refused));
    let original = at_rest(&mut c, &s).await;
    let req = pb::ForkSessionRequest { session_id: s.session_id.clone(), before_seq: 6, threads: 1 };
    let fork = c.fork_session(authed(req, &s.owner_token)).await.unwrap().into_inner();
    let forked = at_rest(&mut c, &fork).await;
    let i = undo(&mut c, &s, 1).await;
    assert_eq!(i.step, acks[5].step, "back at the step the operation landed at");
    let undone = at_rest(&mut c, &s).await;
    assert!(same_state(&undone.lattice, &forked.lattice), "undo runs on like the state before the operation");
    assert_eq!(undone.total_mass, forked.total_mass);
    redo(&mut c, &s, 1).await;
    let redone = at_rest(&mut c, &s).await;
    assert_eq!(redone.step, original.step, "redo rests where the original rested");
    assert!(same_state(&redone.lattice, &original.lattice), "redo bits");
    server.shutdown().await;
}

/// Undo and redo are durable: after SIGKILL and a restart the session is
/// where the undo left it, the undone operations are listed and can be
/// redone, and undo still reaches back past the newest snapshot.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn undo_and_redo_survive_a_restart() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let args = ["--data-dir", data, "--snapshot-every", "3"];
    let mut clayd = Clayd::spawn(&args).await;
    let mut c = clayd.client().await;
    let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    cfg.size = 32;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, scenario("press2d", 32)).await.unwrap();
    let n = 8;
    let rests = press(&mut c, &s, &cfg, n).await;
    undo(&mut c, &s, 2).await;
    check_is(&mut c, &s, &rests[n - 2], "undo 2").await;
    let pid = clayd.child.id().unwrap().to_string();
    assert!(std::process::Command::new("kill").args(["-KILL", &pid]).status().unwrap().success());
    let _ = clayd.child.wait().await;

    let clayd = Clayd::spawn(&args).await;
    let mut c = clayd.client().await;
    check_is(&mut c, &s, &rests[n - 2], "undo 2 after a restart").await;
    let i = info(&mut c, &s).await;
    assert_eq!((i.history_len, i.redo_len), (n as u64 - 2, 2));
    let h = history(&mut c, &s).await;
    assert_eq!(h.iter().filter(|e| e.undone).map(|e| e.seq).collect::<Vec<_>>(), vec![n as u64 - 1, n as u64]);
    // Each names the command it came from (move i was sent as command i),
    // undone ones too, as the log kept them.
    assert_eq!(h.iter().map(|e| e.command_id).collect::<Vec<_>>(), (0..n as u64).collect::<Vec<_>>());
    // Back past the newest snapshot (after operation 6), then forward.
    undo(&mut c, &s, 4).await;
    check_is(&mut c, &s, &rests[n - 6], "undo 6 in all, across a restart").await;
    redo(&mut c, &s, 6).await;
    let again = at_rest(&mut c, &s).await;
    assert_eq!(again.step, rests[n].step);
    assert!(same_state(&again.lattice, &rests[n].lattice), "redo after a restart: never undone");
    // A new operation after an undo discards the stored branch too.
    undo(&mut c, &s, 3).await;
    let plan = setup(&cfg).unwrap().moves;
    let (tool, dir) = plan[n - 3];
    let keyed =
        pb::ToolCommand { idempotency_key: "again".into(), ..unit(&s.session_id, 77, tool.0, dir, cfg.max_steps) };
    apply(&mut c, &s, vec![keyed]).await;
    drop(c);
    clayd.kill().await;
    let clayd = Clayd::spawn(&args).await;
    let mut c = clayd.client().await;
    let i = info(&mut c, &s).await;
    assert_eq!((i.history_len, i.redo_len), (n as u64 - 2, 0));
    let h = history(&mut c, &s).await;
    let ids: Vec<(u64, &str)> = h.iter().map(|e| (e.command_id, e.idempotency_key.as_str())).collect();
    let mut want: Vec<(u64, &str)> = (0..n as u64 - 3).map(|k| (k, "")).collect();
    want.push((77, "again"));
    assert_eq!(ids, want, "redone ones and the new one, named as sent, after a restart");
    let req = pb::ListHistoryRequest {
        session_id: s.session_id.clone(),
        idempotency_key: "again".into(),
        ..Default::default()
    };
    let by_key = c.list_history(authed(req, &s.viewer_token)).await.unwrap().into_inner().entries;
    assert_eq!(by_key.iter().map(|e| (e.seq, e.command_id)).collect::<Vec<_>>(), vec![(n as u64 - 2, 77)]);
    let again = at_rest(&mut c, &s).await;
    assert!(same_state(&again.lattice, &rests[n - 2].lattice), "the same move again, after a restart");
}
