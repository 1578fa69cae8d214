//! Durable sessions, on the real `clayd` binary and real files: a restart
//! (even SIGKILL) brings every session back bit for bit with every
//! acknowledged operation; tokens keep working; a store that cannot be used
//! is refused with a message naming the file.

use clay_core::step;
use clay_core::{Operation, Params, Rule, Scene};
use clay_proto::v1 as pb;
use clay_proto::v1::tool_command::Command as C;
use tokio_stream::StreamExt;

use crate::{Clayd, apply, authed, box_shape, command, create, empty, export, info, params, press_down, scenario};

type Client = clay_proto::v1::clay_client::ClayClient<tonic::transport::Channel>;

fn kill9(clayd: &mut Clayd) {
    let pid = clayd.child.id().unwrap().to_string();
    assert!(std::process::Command::new("kill").args(["-KILL", &pid]).status().unwrap().success());
}

pub(crate) async fn rest(c: &mut Client, id: &str, token: &str) -> pb::RunUntilStableResponse {
    let req = pb::RunUntilStableRequest { session_id: id.into(), max_steps: 0 };
    c.run_until_stable(authed(req, token)).await.unwrap().into_inner()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn sessions_survive_a_restart_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let mut clayd = Clayd::spawn(&["--data-dir", data, "--snapshot-every", "7"]).await;
    let mut c = clayd.client().await;
    let s = create(&mut c, params(pb::Rule::Prorata, 100), 2, scenario("press2d", 48)).await.unwrap();
    let id = s.session_id.clone();
    let mut cmds: Vec<pb::ToolCommand> = (0..10).map(|k| press_down(&id, k, 100_000)).collect();
    cmds.push(command(
        &id,
        10,
        C::Deposit(pb::Deposit { shape: box_shape([2, 2, 0], [5, 5, 1]), amount: 120 }),
        100_000,
    ));
    cmds.extend((11..15).map(|k| press_down(&id, k, 0)));
    let acks = apply(&mut c, &s, cmds).await;
    assert!(acks.iter().all(|a| !a.refused), "{acks:?}");
    let before_rest = rest(&mut c, &id, &s.owner_token).await;
    let before = export(&mut c, &id, &s.viewer_token).await;
    let before_info = info(&mut c, &s).await;
    kill9(&mut clayd);
    let _ = clayd.child.wait().await;

    let clayd = Clayd::spawn(&["--data-dir", data, "--snapshot-every", "7"]).await;
    let mut c = clayd.client().await;
    // The old tokens work; the session rests where it rested.
    let after_rest = rest(&mut c, &id, &s.owner_token).await;
    assert_eq!(after_rest.step, before_rest.step, "the same resting step");
    let after = export(&mut c, &id, &s.viewer_token).await;
    assert_eq!(after.mass(), before.mass(), "bit for bit");
    assert_eq!(after.obstacle_flags(), before.obstacle_flags());
    let after_info = info(&mut c, &s).await;
    assert_eq!(after_info.tools, before_info.tools);
    assert_eq!(after_info.total_mass, before_info.total_mass);
    let e = c.get_session(authed(pb::GetSessionRequest { session_id: id.clone() }, "wrong")).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::Unauthenticated);
    // It goes on, and a delete removes it from disk.
    let more = apply(&mut c, &s, vec![press_down(&id, 99, 100_000)]).await;
    assert!(!more[0].refused);
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: id.clone() }, &s.owner_token)).await.unwrap();
    clayd.kill().await;
    let snapshots: Vec<_> = std::fs::read_dir(dir.path().join("snapshots")).unwrap().collect();
    assert!(snapshots.is_empty(), "{snapshots:?}");
    let clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let e = c.get_session(authed(pb::GetSessionRequest { session_id: id.clone() }, &s.owner_token)).await.unwrap_err();
    assert_eq!(e.code(), tonic::Code::NotFound);
}

/// The operations of the crash trials: a tool pushed around an empty
/// lattice, deposits; every one settles, so each lands at the resting step
/// of the one before and a sequential replay knows every step.
fn trial_ops(id: &str, n: u64, seed: u64) -> Vec<pb::ToolCommand> {
    let mut z = seed;
    (0..n)
        .map(|k| {
            z = clay_core::rule::splitmix64(z);
            let cmd = if k == 0 {
                C::Place(pb::PlaceTool { tool: 0, shape: box_shape([20, 20, 0], [3, 3, 1]) })
            } else if z.is_multiple_of(3) {
                let (x, y) = ((z >> 8) % 40, (z >> 16) % 40);
                C::Deposit(pb::Deposit {
                    shape: box_shape([x as i64, y as i64, 0], [3, 2, 1]),
                    amount: 90 + (z >> 24) as u32 % 60,
                })
            } else {
                C::UnitMove(pb::UnitMove { tool: 0, axis: ((z >> 4) % 2) as i32, positive: (z >> 5).is_multiple_of(2) })
            };
            command(id, k, cmd, 100_000)
        })
        .collect()
}

/// The state a session reaches by the trial operations up to the `h`-th
/// applied one (refused ones leave no record), each applied at rest and
/// followed by its run to rest, on the sequential core.
fn replay_trial(cmds: &[pb::ToolCommand], h: u64) -> (Scene, u64) {
    let p = Params::new(Rule::Bingham, 100);
    let mut scene = Scene::new(clay_core::Lattice::new(clay_core::Dims::new2(48, 48).unwrap()));
    let (mut s, mut applied) = (0u64, 0u64);
    for c in cmds {
        if applied == h {
            break;
        }
        let op: Operation = clay_server::convert::operation(c, 4096).unwrap();
        if scene.apply(&op).is_ok() {
            applied += 1;
            s += step::stabilize(scene.lattice_mut(), &p, s, 100_000).steps;
        }
    }
    assert_eq!(applied, h, "the server recorded more operations than were sent");
    (scene, s)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_crash_loses_no_acknowledged_operation() {
    let trials: u64 = std::env::var("CLAY_CRASH_TRIALS").ok().and_then(|v| v.parse().ok()).unwrap_or(3);
    for trial in 0..trials {
        let dir = tempfile::tempdir().unwrap();
        let data = dir.path().to_str().unwrap();
        let mut clayd = Clayd::spawn(&["--data-dir", data, "--snapshot-every", "5"]).await;
        let mut c = clayd.client().await;
        let s = create(&mut c, params(pb::Rule::Bingham, 100), 1 + (trial % 3) as u32, empty(&[48, 48])).await.unwrap();
        let cmds = trial_ops(&s.session_id, 2000, trial);
        let kill_after = 3 + clay_core::rule::splitmix64(trial ^ 0xC1A7) % 400;
        let mut acks = c.stroke(authed(tokio_stream::iter(cmds.clone()), &s.owner_token)).await.unwrap().into_inner();
        let (mut acked, mut acked_applied) = (0u64, 0u64);
        while let Some(Ok(a)) = acks.next().await {
            assert_eq!(a.command_id, acked);
            acked += 1;
            acked_applied += (!a.refused) as u64;
            if acked == kill_after {
                kill9(&mut clayd);
                break;
            }
        }
        let _ = clayd.child.wait().await;
        let clayd = Clayd::spawn(&["--data-dir", data, "--snapshot-every", "5"]).await;
        let mut c = clayd.client().await;
        let r = rest(&mut c, &s.session_id, &s.owner_token).await;
        let h = info(&mut c, &s).await.history_len;
        assert!(h >= acked_applied, "trial {trial}: {acked_applied} acknowledged operations, {h} recovered");
        // The recovered history is the first h applied operations sent.
        let (want, want_step) = replay_trial(&cmds, h);
        let state = export(&mut c, &s.session_id, &s.viewer_token).await;
        assert_eq!(
            state.mass(),
            want.lattice().mass(),
            "trial {trial}: the recovered state is the replay of its history"
        );
        assert_eq!(r.step, want_step, "trial {trial}: the same resting step");
        eprintln!("crash trial {trial}: killed after {acked} acks, {h} operations recovered, step {want_step}");
    }
}

#[tokio::test]
async fn a_store_that_cannot_be_used_is_refused_naming_the_file() {
    use std::process::Stdio;
    let run = |dir: String| async move {
        let out = tokio::process::Command::new(env!("CARGO_BIN_EXE_clayd"))
            .args(["--addr", "127.0.0.1:0", "--data-dir", &dir])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .output()
            .await
            .unwrap();
        assert!(!out.status.success());
        String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&out.stdout)
    };
    // Corrupt.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("clayd.redb"), vec![0x5Au8; 8192]).unwrap();
    let text = run(dir.path().to_str().unwrap().to_string()).await;
    assert!(text.contains("clayd.redb"), "{text}");
    // Newer format.
    let dir = tempfile::tempdir().unwrap();
    drop(clay_server::store::redb::RedbStore::open(dir.path()).unwrap());
    {
        let db = redb::Database::open(dir.path().join("clayd.redb")).unwrap();
        let tx = db.begin_write().unwrap();
        tx.open_table(redb::TableDefinition::<&str, u64>::new("meta")).unwrap().insert("format", 99).unwrap();
        tx.commit().unwrap();
    }
    let text = run(dir.path().to_str().unwrap().to_string()).await;
    assert!(text.contains("clayd.redb") && text.contains("newer"), "{text}");
    // Not a directory one can write.
    let text = run("/dev/null/clayd-data".into()).await;
    assert!(text.contains("/dev/null/clayd-data"), "{text}");
}

/// The recovered history, in full, and a sequential replay of it run to
/// rest: the state and resting step a restarted session must show.
async fn replay_history(
    c: &mut Client,
    s: &pb::CreateSessionResponse,
    initial: Scene,
    p: &Params,
) -> (Scene, u64, u64) {
    let (mut scene, mut step, mut next, mut n) = (initial, 0u64, 1u64, 0u64);
    while next != 0 {
        let req = pb::ListHistoryRequest {
            session_id: s.session_id.clone(),
            start_seq: next,
            limit: 1000,
            ..Default::default()
        };
        let page = c.list_history(authed(req, &s.viewer_token)).await.unwrap().into_inner();
        for e in &page.entries {
            assert_eq!(e.seq, n + 1, "the history has no hole");
            n += 1;
            step::run(scene.lattice_mut(), p, step, e.step - step);
            step = e.step;
            let op = clay_server::convert::operation(e.command.as_ref().unwrap(), 4096).unwrap();
            scene.apply(&op).unwrap();
        }
        next = page.next_seq;
    }
    step += step::stabilize(scene.lattice_mut(), p, step, 1 << 20).steps;
    (scene, step, n)
}

/// A full disk (every file capped by RLIMIT_FSIZE): commands are refused
/// with RESOURCE_EXHAUSTED or UNAVAILABLE, reads go on, and after a
/// restart with room every acknowledged operation is there, the state the
/// sequential replay of the recovered history.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_full_disk_refuses_commands_and_loses_nothing_acknowledged() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let clayd = Clayd::spawn_with_file_limit(768, &["--data-dir", data, "--snapshot-every", "1000000"]).await;
    let mut c = clayd.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, empty(&[48, 48])).await.unwrap();
    // Small deposits that do not wait: cheap to apply, each a log entry.
    let cmds: Vec<pb::ToolCommand> = (0..400_000u64)
        .map(|k| {
            let z = clay_core::rule::splitmix64(k);
            let shape = box_shape([(z % 46) as i64, ((z >> 8) % 46) as i64, 0], [2, 2, 1]);
            command(&s.session_id, k, C::Deposit(pb::Deposit { shape, amount: 1 + (z >> 16) as u32 % 7 }), 0)
        })
        .collect();
    let (mut acked, mut refusal) = (0u64, None);
    for chunk in cmds.chunks(256) {
        let req = pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: chunk.to_vec() };
        match c.apply_strokes(authed(req, &s.owner_token)).await {
            Ok(r) => acked += r.into_inner().acks.iter().filter(|a| !a.refused).count() as u64,
            Err(e) => {
                refusal = Some(e);
                break;
            }
        }
    }
    let e = refusal.expect("the store filled up");
    assert!(
        matches!(e.code(), tonic::Code::ResourceExhausted | tonic::Code::Unavailable),
        "{:?}: {}",
        e.code(),
        e.message()
    );
    eprintln!("full disk after {acked} acknowledged operations: {:?} {}", e.code(), e.message());
    // Reads go on, and show only what was acknowledged.
    let i = info(&mut c, &s).await;
    assert_eq!(i.history_len, acked, "a refused batch is taken back");
    let state = export(&mut c, &s.session_id, &s.viewer_token).await;
    assert_eq!(state.total_mass() as u64, i.total_mass);
    let mut refused =
        c.stroke(authed(tokio_stream::iter(cmds[..1].to_vec()), &s.owner_token)).await.unwrap().into_inner();
    let first = refused.next().await.unwrap();
    assert!(first.is_err(), "still full: {first:?}");
    drop(c);
    clayd.kill().await;

    let clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let r = rest(&mut c, &s.session_id, &s.owner_token).await;
    let p = Params::new(Rule::Bingham, 100);
    let initial = Scene::new(clay_core::Lattice::new(clay_core::Dims::new2(48, 48).unwrap()));
    let (want, want_step, h) = replay_history(&mut c, &s, initial, &p).await;
    assert!(h >= acked, "{acked} acknowledged, {h} recovered");
    let state = export(&mut c, &s.session_id, &s.viewer_token).await;
    assert_eq!(state.mass(), want.lattice().mass(), "the recovered state is the replay of its history");
    assert_eq!(r.step, want_step, "the same resting step");
    // With room again, it takes commands.
    let more = apply(&mut c, &s, vec![cmds[0].clone()]).await;
    assert!(!more[0].refused, "{:?}", more[0]);
}

/// One stored session whose snapshot file is damaged comes back FAILED
/// (its owner sees why and can delete it); the others come back alive.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_unreadable_session_is_marked_failed_and_the_others_recover() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let good = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 24)).await.unwrap();
    let bad = create(&mut c, params(pb::Rule::Bingham, 100), 1, scenario("press2d", 24)).await.unwrap();
    apply(&mut c, &good, vec![press_down(&good.session_id, 0, 100_000)]).await;
    let before = export(&mut c, &good.session_id, &good.viewer_token).await;
    drop(c);
    clayd.kill().await;
    let snap = dir.path().join("snapshots").join(format!("{}-0.npz", bad.session_id));
    std::fs::write(&snap, b"not an npz").unwrap();

    let clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let after = export(&mut c, &good.session_id, &good.viewer_token).await;
    assert_eq!(after.mass(), before.mass());
    let e = c
        .get_session(authed(pb::GetSessionRequest { session_id: bad.session_id.clone() }, &bad.owner_token))
        .await
        .unwrap_err();
    assert_eq!(e.code(), tonic::Code::Internal, "{e:?}");
    assert!(e.message().contains(&format!("{}-0.npz", bad.session_id)), "names the file: {}", e.message());
    let listed =
        c.list_sessions(authed(pb::ListSessionsRequest::default(), &bad.owner_token)).await.unwrap().into_inner();
    assert_eq!(listed.sessions.len(), 1);
    assert_eq!(listed.sessions[0].state, pb::SessionState::Failed as i32);
    let e = c.stroke(authed(tokio_stream::iter(vec![press_down(&bad.session_id, 0, 0)]), &bad.owner_token)).await;
    let refused = match e {
        Err(e) => e.code(),
        Ok(r) => r.into_inner().next().await.unwrap().unwrap_err().code(),
    };
    assert_eq!(refused, tonic::Code::Internal);
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: bad.session_id.clone() }, &bad.owner_token))
        .await
        .unwrap();
    assert!(!snap.exists(), "delete removes its files");
}

/// Runs session `s` (on `c`) and its twin `t` (on `tc`) until stable: they
/// rest at the same step in the same state, bit for bit.
pub(crate) async fn rest_like_twin(
    (c, s): (&mut Client, &pb::CreateSessionResponse),
    (tc, t): (&mut Client, &pb::CreateSessionResponse),
    what: &str,
) {
    let rest_at = until_stable(c, &s.session_id, &s.owner_token).await;
    assert_eq!(rest_at, until_stable(tc, &t.session_id, &t.owner_token).await, "the same resting step: {what}");
    let (a, b) = (export(c, &s.session_id, &s.viewer_token).await, export(tc, &t.session_id, &t.viewer_token).await);
    assert!(crate::same_state(&a, &b), "bit for bit: {what}");
    assert_eq!(a.total_mass(), b.total_mass());
}

/// `clayd` recovered one session, from a drain's snapshot, replaying nothing.
pub(crate) async fn went_on_from_a_drain(clayd: &Clayd) {
    // Its log is read as it comes: the line may follow the reply.
    let mut restored = clayd.logged("session restored");
    for _ in 0..500 {
        if !restored.is_empty() {
            break;
        }
        tokio::time::sleep(std::time::Duration::from_millis(10)).await;
        restored = clayd.logged("session restored");
    }
    assert_eq!(restored.len(), 1, "{restored:?}");
    let fields = ["cut_in_run=true", "replayed_ops=0", "replayed_steps=0"];
    assert!(fields.iter().all(|f| restored[0].contains(f)), "it went on from the drain's snapshot: {restored:?}");
}

pub(crate) fn sigterm(clayd: &Clayd) {
    let pid = clayd.child.id().unwrap().to_string();
    assert!(std::process::Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
}

/// Runs `id` until it is stable, however often the server's run cap stops it.
pub(crate) async fn until_stable(c: &mut Client, id: &str, token: &str) -> u64 {
    for _ in 0..100_000 {
        let r = rest(c, id, token).await;
        if r.stable {
            return r.step;
        }
    }
    panic!("`{id}` never became stable");
}

/// One session driven the same way on a server that stops (SIGTERM) and on
/// one that does not: presses, each waited for, then `last`, which the
/// server runs after acknowledging it. Returns the session on `drained`.
pub(crate) async fn drive_twins(
    drained: &Clayd,
    twin: &Clayd,
    size: u32,
    last: impl Fn(&str) -> pb::ToolCommand,
) -> (pb::CreateSessionResponse, pb::CreateSessionResponse) {
    let mut out = Vec::new();
    for clayd in [drained, twin] {
        let mut c = clayd.client().await;
        let s = create(&mut c, params(pb::Rule::Prorata, 100), 2, scenario("press2d", size)).await.unwrap();
        let mut cmds: Vec<pb::ToolCommand> = (0..4).map(|k| press_down(&s.session_id, k, 100_000)).collect();
        cmds.push(last(&s.session_id));
        let acks = apply(&mut c, &s, cmds).await;
        assert!(acks.iter().all(|a| !a.refused), "{acks:?}");
        out.push(s);
    }
    let twin_session = out.pop().unwrap();
    (out.pop().unwrap(), twin_session)
}

/// SPEC §8 across a drain: SIGTERM stores each session as it stands (the
/// step, and the run it is in: running, or capped), so that the restarted
/// server replays nothing and the session goes on bit for bit as its twin
/// on a server that never stopped — the same resting step, the same state.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_drained_session_goes_on_where_it_stood() {
    for cap in ["100000", "7"] {
        let dir = tempfile::tempdir().unwrap();
        let data = dir.path().to_str().unwrap();
        let args = ["--data-dir", data, "--snapshot-every", "1000", "--max-run-steps", cap];
        let mut clayd = Clayd::spawn(&args).await;
        let twin = Clayd::spawn(&["--max-run-steps", cap]).await;
        let (s, t) = if cap == "7" {
            // A heap poured on: its run takes far more than 7 steps.
            let heap = |id: &str| {
                let pour = pb::Deposit { shape: box_shape([30, 30, 0], [4, 4, 1]), amount: 4000 };
                command(id, 4, C::Deposit(pour), 0)
            };
            drive_twins(&clayd, &twin, 64, heap).await
        } else {
            drive_twins(&clayd, &twin, 256, |id| press_down(id, 4, 0)).await
        };
        let mut before = info(&mut clayd.client().await, &s).await;
        if cap == "7" {
            // Its last run is over within 7 steps: drained at rest, capped.
            while before.state == pb::SessionState::Running as i32 {
                before = info(&mut clayd.client().await, &s).await;
            }
            assert_eq!(before.state, pb::SessionState::Capped as i32, "{before:?}");
        }
        sigterm(&clayd);
        assert!(clayd.exited().await.success(), "a drain exits 0");
        let stored = clayd.logged("stored as it stands");
        assert_eq!(stored.len(), 1, "one session stored as it stood: {stored:?}");
        let stood_at: u64 =
            stored[0].split("step=").nth(1).unwrap().split_whitespace().next().unwrap().parse().unwrap();
        assert!(stood_at >= before.step, "{stored:?} vs {before:?}");

        let restarted = Clayd::spawn(&args).await;
        let mut c = restarted.client().await;
        // Stored sessions come back when first called.
        let back = info(&mut c, &s).await;
        went_on_from_a_drain(&restarted).await;
        assert!(back.step >= stood_at, "{back:?} stood at {stood_at}");
        if cap == "7" {
            // Capped runs: exactly where it stood, capped, with its run's steps.
            assert_eq!((back.step, back.state, back.run_steps), (before.step, before.state, before.run_steps));
            assert_eq!(stood_at, before.step);
        }
        assert_eq!(back.history_len, 5);
        let mut tc = twin.client().await;
        rest_like_twin((&mut c, &s), (&mut tc, &t), &format!("as a session that never stopped (cap {cap})")).await;
        // Undo reaches as far back as before the drain, to the same states.
        assert_eq!(info(&mut c, &s).await.undo_len, before.undo_len);
        for (client, session) in [(&mut c, &s), (&mut tc, &t)] {
            let undo = pb::UndoRequest { session_id: session.session_id.clone(), count: 3 };
            client.undo(authed(undo, &session.owner_token)).await.unwrap();
        }
        rest_like_twin((&mut c, &s), (&mut tc, &t), &format!("undone (cap {cap})")).await;
        restarted.kill().await;
        twin.kill().await;
    }
}

/// Idempotency keys: a command sent again with the key of an applied
/// operation is acknowledged as a duplicate (its step, nothing applied), in
/// the same batch, in a later call, and after SIGKILL and a restart (the
/// keys are logged); once that operation is undone, its key counts again.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_command_sent_again_with_its_key_is_applied_once() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().to_str().unwrap();
    let mut clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, empty(&[48, 48])).await.unwrap();
    let keyed = |id: u64, key: &str, at: i64| {
        let pour = pb::Deposit { shape: box_shape([at, at, 0], [3, 3, 1]), amount: 400 };
        pb::ToolCommand { idempotency_key: key.into(), ..command(&s.session_id, id, C::Deposit(pour), 100_000) }
    };
    let first = apply(&mut c, &s, vec![keyed(1, "pour-a", 10)]).await;
    assert!(!first[0].refused && !first[0].duplicate, "{first:?}");
    let mass = info(&mut c, &s).await.total_mass;
    let again = apply(&mut c, &s, vec![keyed(2, "pour-a", 10)]).await;
    assert!(again[0].duplicate && !again[0].refused, "{again:?}");
    assert_eq!(again[0].step, first[0].step, "the original's step");
    let both = apply(&mut c, &s, vec![keyed(3, "pour-b", 20), keyed(4, "pour-b", 20)]).await;
    assert!(!both[0].duplicate && both[1].duplicate && both[1].step == both[0].step, "{both:?}");
    let i = info(&mut c, &s).await;
    assert_eq!((i.history_len, i.total_mass), (2, mass + 9 * 400), "each applied once");
    let long = apply(&mut c, &s, vec![keyed(5, &"k".repeat(129), 30)]).await;
    assert!(long[0].refused && long[0].reason.contains("idempotency_key"), "{long:?}");

    kill9(&mut clayd);
    let _ = clayd.child.wait().await;
    let clayd = Clayd::spawn(&["--data-dir", data]).await;
    let mut c = clayd.client().await;
    let after = apply(&mut c, &s, vec![keyed(6, "pour-a", 10), keyed(7, "pour-b", 20)]).await;
    assert!(after.iter().all(|a| a.duplicate), "the keys were logged: {after:?}");
    assert_eq!((after[0].step, after[1].step), (first[0].step, both[0].step));
    assert_eq!(info(&mut c, &s).await.history_len, 2);
    // Undone, a key counts again.
    let undo = pb::UndoRequest { session_id: s.session_id.clone(), count: 1 };
    c.undo(authed(undo, &s.owner_token)).await.unwrap();
    let redone = apply(&mut c, &s, vec![keyed(8, "pour-b", 20)]).await;
    assert!(!redone[0].duplicate && !redone[0].refused, "{redone:?}");
    let i = info(&mut c, &s).await;
    assert_eq!((i.history_len, i.total_mass), (2, mass + 9 * 400));
}

/// A duplicate sent with a settle is acknowledged once the session rests,
/// as its first acknowledgement was: a client that resends after a lost
/// ack and goes on must send its next command to a resting session, where
/// it would have landed (SPEC §8), not into the run in progress.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_duplicate_with_a_settle_is_acknowledged_at_rest() {
    let clayd = Clayd::spawn(&[]).await;
    let mut c = clayd.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 1, empty(&[48, 48])).await.unwrap();
    let pour = |id: u64, key: &str, at: i64, settle: u64| {
        let pour = pb::Deposit { shape: box_shape([at, at, 0], [3, 3, 1]), amount: 400 };
        pb::ToolCommand { idempotency_key: key.into(), ..command(&s.session_id, id, C::Deposit(pour), settle) }
    };
    let first = apply(&mut c, &s, vec![pour(1, "a", 10, 100_000)]).await;
    assert!(first[0].stable && !first[0].duplicate, "{first:?}");
    // In one batch: a pour that starts a run and is acknowledged at once,
    // the first pour again, and a new one.
    let acks = apply(&mut c, &s, vec![pour(2, "", 30, 0), pour(3, "a", 10, 100_000), pour(4, "c", 20, 100_000)]).await;
    assert!(acks.iter().all(|a| !a.refused), "{acks:?}");
    assert!(acks[1].duplicate && acks[1].step == first[0].step, "{acks:?}");
    assert!(acks[1].stable, "the duplicate's ack waited for the run after the pour at 30: {acks:?}");
    assert!(acks[2].step > acks[0].step, "the new pour landed at the resting step, not mid-run: {acks:?}");
    // That step is where the pour at 30 came to rest.
    let t = create(&mut c, params(pb::Rule::Bingham, 100), 1, empty(&[48, 48])).await.unwrap();
    let again = |id: u64, at: i64, settle: u64| {
        let pour = pb::Deposit { shape: box_shape([at, at, 0], [3, 3, 1]), amount: 400 };
        command(&t.session_id, id, C::Deposit(pour), settle)
    };
    let clean = apply(&mut c, &t, vec![again(1, 10, 100_000), again(2, 30, 100_000), again(3, 20, 100_000)]).await;
    assert_eq!(acks[2].step, clean[2].step, "{acks:?} against {clean:?}");
}
