//! SPEC §8 through the server: sessions rest at the exact step, creation at
//! rest without a step, operations land at the resting step, scenarios
//! pressed through the server reproduce `clay scenario` bit for bit, the
//! same settled commands give the same bits whatever the timing, and every
//! read after an acknowledgement includes it.

use clay_core::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario, setup};
use clay_core::step::Sequential;
use clay_proto::v1 as pb;
use clay_proto::v1::tool_command::Command as C;
use clay_server::ServerConfig;
use clay_server::frames::{Grid, apply_frame};
use tokio_stream::StreamExt;

use crate::{
    TestServer, apply, authed, box_shape, command, create, empty, export, info, params, point, same_state, scenario,
};

pub(crate) fn unit(session: &str, id: u64, tool: u8, d: clay_core::Direction, settle: u64) -> pb::ToolCommand {
    let axis = clay_server::convert::axis_to_pb(d.axis);
    command(
        session,
        id,
        C::UnitMove(pb::UnitMove { tool: tool as u32, axis: axis as i32, positive: d.positive }),
        settle,
    )
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn scenarios_pressed_through_the_server_pass_through_clay_scenarios_states() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let kinds = [
        (ScenarioKind::Press2d, 24),
        (ScenarioKind::CubeSmallPlate, 12),
        (ScenarioKind::CubeBigPlate, 12),
        (ScenarioKind::CubeTwoPlates, 12),
    ];
    let mut k = 0u32;
    for (kind, size) in kinds {
        for rule in [Rule::Arata, Rule::Bingham, Rule::Sorted, Rule::Prorata] {
            // p = 1..4 for every scenario, spread over its rules.
            let threads = 1 + k % 4;
            k += 1;
            let mut cfg = ScenarioConfig::new(kind, rule);
            cfg.size = size;
            let report = run_scenario(&cfg, &mut Sequential, |_, _| {}).unwrap();
            let moves = setup(&cfg).unwrap().moves;
            let s = create(
                &mut c,
                params(clay_server::convert::rule_to_pb(rule), 100),
                threads,
                scenario(kind.name(), size as u32),
            )
            .await
            .unwrap();
            let first = s.info.clone().unwrap();
            assert_eq!((first.step, first.state), (0, pb::SessionState::Stable as i32), "{kind:?} at rest at step 0");
            let mut step = 0;
            for (i, (tool, dir)) in moves.iter().enumerate() {
                let ack = apply(&mut c, &s, vec![unit(&s.session_id, i as u64, tool.0, *dir, cfg.max_steps)]).await;
                let ack = &ack[0];
                if i as u64 == report.unit_moves {
                    assert!(ack.refused, "{kind:?} {rule}: move {i} is where clay scenario stopped: {ack:?}");
                    break;
                }
                assert!(!ack.refused, "{kind:?} {rule} p={threads}: move {i}: {ack:?}");
                assert_eq!(ack.step, step, "{kind:?} {rule} p={threads}: move {i} lands at the resting step");
                assert_eq!(ack.settle_steps, report.steps_per_move[i], "{kind:?} {rule} p={threads}: move {i}");
                step += ack.settle_steps;
            }
            assert_eq!(step, report.total_steps);
            let got = info(&mut c, &s).await;
            assert_eq!(got.step, report.total_steps, "{kind:?} {rule}: rests exactly at the last run's end");
            let state = export(&mut c, &s.session_id, &s.viewer_token).await;
            assert!(same_state(&state, report.final_scene.lattice()), "{kind:?} {rule} p={threads}: bits differ");
            let want_tools: Vec<[i64; 3]> = report.final_scene.tools().map(|(_, t)| t.position()).collect();
            let got_tools: Vec<[i64; 3]> =
                got.tools.iter().map(|t| t.position.map(|p| [p.x, p.y, p.z]).unwrap()).collect();
            assert_eq!(got_tools, want_tools);
            assert_eq!(got.total_mass, report.final_scene.lattice().total_mass() as u64, "SPEC §5: conserved");
        }
    }
    server.shutdown().await;
}

/// A fixed script of settled commands: a tool, strokes, deposits, carves.
fn script(id: &str) -> Vec<pb::ToolCommand> {
    let pt = |x, y| pb::Point { x, y, z: 0 };
    let sphere = |x, y, r| {
        Some(pb::Shape { kind: Some(pb::shape::Kind::Sphere(pb::SphereShape { center: point(x, y, 0), radius: r })) })
    };
    vec![
        command(id, 1, C::Deposit(pb::Deposit { shape: box_shape([4, 0, 0], [20, 10, 1]), amount: 260 }), 100_000),
        command(id, 2, C::Place(pb::PlaceTool { tool: 0, shape: sphere(14, 30, 3) }), 100_000),
        command(id, 3, C::Move(pb::MoveTool { tool: 0, path: vec![pt(14, 16), pt(9, 12)] }), 100_000),
        command(id, 4, C::Carve(pb::Carve { shape: box_shape([0, 0, 0], [3, 3, 1]) }), 100_000),
        command(id, 5, C::Deposit(pb::Deposit { shape: sphere(20, 20, 4), amount: 90 }), 100_000),
        command(id, 6, C::Move(pb::MoveTool { tool: 0, path: vec![pt(20, 8)] }), 100_000),
    ]
    .into_iter()
    .map(|mut c| {
        c.session_id = id.into();
        c
    })
    .collect()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_same_settled_commands_give_the_same_bits_whatever_the_timing() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let p = params(pb::Rule::Prorata, 100);
    let quiet = create(&mut c, p, 1, empty(&[32, 40])).await.unwrap();
    let busy = create(&mut c, p, 3, empty(&[32, 40])).await.unwrap();
    // The busy one has viewers and a neighbour that runs a long run.
    let mut viewers = Vec::new();
    for _ in 0..2 {
        let req = pb::WatchRequest { session_id: busy.session_id.clone(), max_fps: 500.0, ..Default::default() };
        let mut frames = c.watch(authed(req, &busy.viewer_token)).await.unwrap().into_inner();
        viewers.push(tokio::spawn(async move { while let Some(Ok(_)) = frames.next().await {} }));
    }
    let neighbour = create(&mut c, params(pb::Rule::Sorted, 1), 2, empty(&[256, 256])).await.unwrap();
    apply(
        &mut c,
        &neighbour,
        vec![command(
            &neighbour.session_id,
            0,
            C::Deposit(pb::Deposit { shape: box_shape([0, 0, 0], [256, 8, 1]), amount: 1000 }),
            0,
        )],
    )
    .await;
    let a = apply(&mut c, &quiet, script(&quiet.session_id)).await;
    let b = apply(&mut c, &busy, script(&busy.session_id)).await;
    let strip = |acks: Vec<pb::Ack>| {
        acks.into_iter().map(|a| (a.step, a.settle_steps, a.refused, a.unit_moves, a.mass_delta)).collect::<Vec<_>>()
    };
    let (a, b) = (strip(a), strip(b));
    assert!(a.iter().all(|x| !x.2), "{a:?}");
    assert_eq!(a, b, "same landing steps and settle runs");
    let sa = export(&mut c, &quiet.session_id, &quiet.owner_token).await;
    let sb = export(&mut c, &busy.session_id, &busy.owner_token).await;
    assert!(same_state(&sa, &sb));
    assert_eq!(info(&mut c, &quiet).await.step, info(&mut c, &busy).await.step);
    for v in viewers {
        v.abort();
    }
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_read_after_an_ack_includes_it() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, empty(&[64, 64])).await.unwrap();
    let req = pb::WatchRequest { session_id: s.session_id.clone(), max_fps: 1000.0, ..Default::default() };
    let mut frames = c.watch(authed(req, &s.viewer_token)).await.unwrap().into_inner();
    let key = frames.next().await.unwrap().unwrap();
    assert!(key.keyframe);
    assert_eq!(key.total_mass, 0);
    for k in 1..=20u64 {
        let deposit = C::Deposit(pb::Deposit { shape: box_shape([k as i64, 3, 0], [2, 2, 1]), amount: 150 });
        let ack = apply(&mut c, &s, vec![command(&s.session_id, k, deposit, 0)]).await;
        assert_eq!(ack[0].mass_delta, 600);
        let want = 600 * k;
        // Export and info, right after the ack.
        let state = export(&mut c, &s.session_id, &s.viewer_token).await;
        assert_eq!(state.total_mass() as u64, want, "export after ack {k}");
        assert_eq!(info(&mut c, &s).await.total_mass, want, "info after ack {k}");
    }
    // The frames that follow the acks show them.
    let mut grid: Option<Grid> = None;
    apply_frame(&mut grid, &key).unwrap();
    loop {
        let f = frames.next().await.unwrap().unwrap();
        apply_frame(&mut grid, &f).unwrap();
        assert!(f.total_mass > 0, "the first frame after the first ack includes it");
        if f.total_mass == 12_000 && !f.partial {
            assert_eq!(grid.as_ref().unwrap().total_mass(), 12_000);
            break;
        }
    }
    server.shutdown().await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_quiet_large_session_is_at_rest_at_step_zero() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create(&mut c, params(pb::Rule::Bingham, 100), 2, empty(&[4096, 4096])).await.unwrap();
    let i = s.info.clone().unwrap();
    assert_eq!((i.step, i.state, i.run_steps), (0, pb::SessionState::Stable as i32, 0));
    // One deposit below T: two quiet steps, then at rest — however sliced.
    let deposit = C::Deposit(pb::Deposit { shape: box_shape([100, 100, 0], [4, 4, 1]), amount: 40 });
    let ack = apply(&mut c, &s, vec![command(&s.session_id, 1, deposit, 1000)]).await;
    assert_eq!((ack[0].step, ack[0].settle_steps, ack[0].stable), (0, 2, true), "{:?}", ack[0]);
    let req = pb::RunUntilStableRequest { session_id: s.session_id.clone(), max_steps: 0 };
    let r = c.run_until_stable(authed(req, &s.owner_token)).await.unwrap().into_inner();
    assert_eq!((r.steps, r.stable, r.step), (0, true, 2));
    server.shutdown().await;
}

/// SPEC §8 replay through the history: a fork before operation i is a
/// fresh session given the first i − 1 operations (p = 1..4), and the
/// history lists what was applied, in pages.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn forks_and_histories_follow_the_replay() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let p = params(pb::Rule::Bingham, 100);
    let src = create(&mut c, p, 2, empty(&[32, 40])).await.unwrap();
    let cmds = script(&src.session_id);
    let acks = apply(&mut c, &src, cmds.clone()).await;
    assert!(acks.iter().all(|a| !a.refused));
    // The history, two entries a page.
    let mut seen = Vec::new();
    let mut next = 1;
    while next != 0 {
        let req = pb::ListHistoryRequest {
            session_id: src.session_id.clone(),
            start_seq: next,
            limit: 2,
            ..Default::default()
        };
        let page = c.list_history(authed(req, &src.viewer_token)).await.unwrap().into_inner();
        assert!(page.entries.len() <= 2);
        seen.extend(page.entries);
        next = page.next_seq;
    }
    assert_eq!(seen.iter().map(|e| e.seq).collect::<Vec<_>>(), (1..=cmds.len() as u64).collect::<Vec<_>>());
    assert_eq!(seen.iter().map(|e| e.step).collect::<Vec<_>>(), acks.iter().map(|a| a.step).collect::<Vec<_>>());
    for (i, threads) in (1..=cmds.len()).zip([1u32, 2, 3, 4].into_iter().cycle()) {
        let req = pb::ForkSessionRequest { session_id: src.session_id.clone(), before_seq: i as u64, threads };
        let fork = c.fork_session(authed(req, &src.viewer_token)).await.unwrap().into_inner();
        let fresh = create(&mut c, p, threads, empty(&[32, 40])).await.unwrap();
        let mut head = script(&fresh.session_id);
        head.truncate(i - 1);
        if !head.is_empty() {
            apply(&mut c, &fresh, head).await;
        }
        let (a, b) = (info(&mut c, &fork).await, info(&mut c, &fresh).await);
        assert_eq!((a.step, a.state), (b.step, b.state), "fork before {i}");
        assert_eq!(a.step, acks[i - 1].step, "the fork is at the step operation {i} landed at");
        let (sa, sb) = (
            export(&mut c, &fork.session_id, &fork.viewer_token).await,
            export(&mut c, &fresh.session_id, &fresh.viewer_token).await,
        );
        assert!(same_state(&sa, &sb), "fork before {i}: bits differ");
        // Both go on alike.
        let tail = script(&fork.session_id)[i - 1..].to_vec();
        let mut tail_b = script(&fresh.session_id)[i - 1..].to_vec();
        let ra = apply(&mut c, &fork, tail).await;
        tail_b.iter_mut().for_each(|c| c.session_id = fresh.session_id.clone());
        let rb = apply(&mut c, &fresh, tail_b).await;
        assert_eq!(
            ra.iter().map(|a| (a.step, a.settle_steps)).collect::<Vec<_>>(),
            rb.iter().map(|a| (a.step, a.settle_steps)).collect::<Vec<_>>()
        );
        for s in [&fork, &fresh] {
            c.delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.owner_token))
                .await
                .unwrap();
        }
    }
    server.shutdown().await;
}
