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

fn kill9(clayd: &mut Clayd) {
    let pid = clayd.child.id().unwrap().to_string();
    assert!(std::process::Command::new("kill").args(["-KILL", &pid]).status().unwrap().success());
}

async fn rest(
    c: &mut clay_proto::v1::clay_client::ClayClient<tonic::transport::Channel>,
    id: &str,
    token: &str,
) -> pb::RunUntilStableResponse {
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
    drop(clayd);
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
    drop(clay_server::store::RedbStore::open(dir.path()).unwrap());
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
