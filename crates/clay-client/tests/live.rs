//! The client against a real `clayd` on 127.0.0.1:0 (the binary, spawned):
//! a keyed press sent twice lands once, a watch ends on a frame of the
//! session at rest that shows its state, and the export holds the mass the
//! session reports.

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use clay_client::command::{params, press, scenario};
use clay_client::keys::command_key;
use clay_client::session::Session;
use clay_client::{Repeat, Replicas, Route, RoutePolicy, pb};

/// The `clayd` binary of this target dir (built here if this run did not).
fn clayd_binary() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap().to_path_buf();
    let clayd = profile_dir.join("clayd");
    if !clayd.exists() {
        let mut build = Command::new(env!("CARGO"));
        build.args(["build", "-p", "clay-server", "--bin", "clayd"]);
        if profile_dir.file_name().is_some_and(|n| n == "release") {
            build.arg("--release");
        }
        let status = build.env("CARGO_TARGET_DIR", profile_dir.parent().unwrap()).status().unwrap();
        assert!(status.success() && clayd.exists(), "building clayd");
    }
    clayd
}

struct Clayd(Child, String);

impl Clayd {
    fn start() -> Clayd {
        let mut child = Command::new(clayd_binary())
            .args(["--addr", "127.0.0.1:0", "--ephemeral"])
            .env("CLAYD_LOG", "info")
            .env("NO_COLOR", "1")
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let addr: String = loop {
            let line = lines.next().expect("clayd logs its address").unwrap();
            if let Some(rest) = line.split("addr=").nth(1) {
                let word = rest.split_whitespace().next().unwrap();
                break word.chars().filter(|c| c.is_ascii_digit() || ".:".contains(*c)).collect();
            }
        };
        std::thread::spawn(move || lines.for_each(drop));
        Clayd(child, addr)
    }
}

impl Drop for Clayd {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_session_pressed_watched_and_exported_through_the_client() {
    let server = Clayd::start();
    // The address as the server logs it (no scheme) is enough.
    let replicas = Replicas::new([server.1.clone()]).unwrap();
    let mut route = Route::connect_first(replicas, RoutePolicy::new(Duration::from_secs(10))).await.unwrap();
    let req = pb::CreateSessionRequest {
        params: Some(params(pb::Rule::Bingham, 100)),
        threads: 2,
        initial: Some(scenario("press2d", 48)),
    };
    let created = route
        .call("create", Repeat::OnlyIfRefused, |mut c| {
            let req = req.clone();
            async move { c.create_session(req).await }
        })
        .await
        .unwrap()
        .into_inner();
    let s = Session::new(created.session_id.clone(), created.owner_token.clone());
    let keyed = |k| pb::ToolCommand { idempotency_key: command_key("live", k), ..press(&s.id, k, 1, true, 100_000) };
    let mut first = Vec::new();
    s.send_commands(&mut route, 4, 100_000, keyed, |a| first.push(a.clone())).await.unwrap();
    assert_eq!(first.iter().map(|a| a.command_id).collect::<Vec<_>>(), [0, 1, 2, 3]);
    assert!(first.iter().all(|a| !a.refused && !a.duplicate), "{first:?}");
    // The same keys again: acknowledged as duplicates at the same steps.
    let mut again = Vec::new();
    s.send_commands(&mut route, 4, 100_000, keyed, |a| again.push(a.clone())).await.unwrap();
    assert!(again.iter().all(|a| a.duplicate), "{again:?}");
    assert_eq!(again.iter().map(|a| a.step).collect::<Vec<_>>(), first.iter().map(|a| a.step).collect::<Vec<_>>());
    s.wait_for_rest(&mut route).await.unwrap();
    let info = s.info(&mut route).await.unwrap();
    assert_eq!(info.history_len, 4, "each keyed move once");

    // Watch: the first whole frame of a resting session is at rest and
    // shows its state.
    let mut watch = s.watch(50.0);
    let head = tokio::time::timeout(Duration::from_secs(30), watch.next(&mut route)).await.unwrap().unwrap().unwrap();
    assert!(head.keyframe && head.at_rest(), "{head:?}");
    assert_eq!((head.step, head.total_mass), (info.step, info.total_mass));
    let grid = watch.grid().unwrap();
    assert_eq!((grid.width, grid.height), (48, 48));
    assert_eq!(grid.total_mass(), info.total_mass);

    let bytes = s.export(&mut route, pb::ExportRequest::default()).await.unwrap();
    let state = clay_client::export::state_file(&bytes).unwrap();
    assert_eq!(u64::from(state.lattice.total_mass()), info.total_mass);
    assert_eq!(state.lattice.mass(), &grid.mass[..], "the frame and the export agree cell for cell");
}
