//! `clay remote` against a real server that goes away mid-press and comes
//! back on the same address with the same store: the press goes on where
//! it was cut and every move lands exactly once (SPEC §5: the same bits as
//! a press that nothing interrupted).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn clay(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_clay")).args(args).output().expect("run clay")
}

fn ok_stdout(o: std::process::Output) -> String {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The `clayd` binary beside `clay` (built here if this run did not).
fn clayd_binary() -> PathBuf {
    let clay = Path::new(env!("CARGO_BIN_EXE_clay"));
    let clayd = clay.with_file_name("clayd");
    if !clayd.exists() {
        let profile_dir = clay.parent().unwrap();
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

/// A real `clayd` with its store in `data`; SIGKILLed by `crash` (nothing
/// drains, nothing is flushed but what it already made durable).
struct Server {
    child: Child,
    addr: String,
}

impl Server {
    fn start(bind: &str, data: &Path) -> Server {
        let mut child = Command::new(clayd_binary())
            .args(["--addr", bind, "--data-dir", data.to_str().unwrap()])
            .env("CLAYD_LOG", "info")
            .env("NO_COLOR", "1")
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let addr = loop {
            let line = lines.next().expect("clayd logs its address").unwrap();
            if let Some(rest) = line.split("addr=").nth(1) {
                break rest
                    .split_whitespace()
                    .next()
                    .unwrap()
                    .chars()
                    .filter(|c| c.is_ascii_digit() || ".:".contains(*c))
                    .collect();
            }
        };
        // Keep reading its log so that it never blocks on a full pipe.
        std::thread::spawn(move || lines.for_each(drop));
        Server { child, addr }
    }

    fn url(&self) -> String {
        format!("http://{}", self.addr)
    }

    fn crash(self) {}
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// (session, owner token) of a new press2d session of side `size`.
fn create(url: &str, size: &str) -> (String, String) {
    let out = ok_stdout(clay(&["remote", "--addr", url, "create", "--scenario", "press2d", "--size", size]));
    let field =
        |name: &str| out.split_whitespace().find_map(|w| w.strip_prefix(&format!("{name}="))).unwrap().to_string();
    (field("session"), field("owner"))
}

fn remote(url: &str, session: &str, token: &str, rest: &[&str]) -> std::process::Output {
    let mut args = vec!["remote", "--addr", url, "--session", session, "--token", token];
    args.extend_from_slice(rest);
    clay(&args)
}

/// Exports sessions `a` and `b` (id, token) through `clay remote export`
/// into `dir` and checks that they hold the same bits (SPEC §5).
fn assert_same_state(url: &str, dir: &Path, a: (&str, &str), b: (&str, &str)) {
    let (fa, fb) = (dir.join(format!("{}.npz", a.0)), dir.join(format!("{}.npz", b.0)));
    ok_stdout(remote(url, a.0, a.1, &["export", "--out", fa.to_str().unwrap()]));
    ok_stdout(remote(url, b.0, b.1, &["export", "--out", fb.to_str().unwrap()]));
    let (sa, sb) = (clay_core::npz::load(&fa).unwrap(), clay_core::npz::load(&fb).unwrap());
    assert_eq!(sa.lattice.total_mass(), sb.lattice.total_mass(), "mass conserved");
    assert!(sa.lattice.mass() == sb.lattice.mass(), "the same bits");
    assert_eq!(sa.lattice.obstacle_flags(), sb.lattice.obstacle_flags());
}

#[test]
fn a_press_cut_by_a_crash_goes_on_after_the_restart_and_lands_each_move_once() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    let server = Server::start("127.0.0.1:0", &data);
    let url = server.url();
    let (session, token) = create(&url, "1024");
    let moves = 60;
    let mut press = Command::new(env!("CARGO_BIN_EXE_clay"))
        .args(["remote", "--addr", &url, "--session", &session, "--token", &token, "--retry-for", "60"])
        .args(["press", "--moves", &moves.to_string()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Acks come once the moves are durable, which the store batches: the
    // crash is timed by the history, not by them. Each move of a 1024²
    // press settles for milliseconds to tens of them, more as the plate goes
    // down: after three, most of the press is still to come.
    let t0 = Instant::now();
    let landed = loop {
        let info = ok_stdout(remote(&url, &session, &token, &["info"]));
        let h: u64 = info.split_whitespace().find_map(|w| w.strip_prefix("history=")).unwrap().parse().unwrap();
        if h >= 3 {
            break h;
        }
        assert!(t0.elapsed() < Duration::from_secs(60), "the press never started: {info}");
        std::thread::sleep(Duration::from_millis(5));
    };
    assert!(landed < moves, "the press ended before the crash ({landed} moves landed)");
    let bind = server.addr.clone();
    server.crash();
    std::thread::sleep(Duration::from_millis(300));
    let server = Server::start(&bind, &data);
    let acked: Vec<String> = BufReader::new(press.stdout.take().unwrap()).lines().map(|l| l.unwrap()).collect();
    let status = press.wait().unwrap();
    let mut err = String::new();
    std::io::Read::read_to_string(&mut press.stderr.take().unwrap(), &mut err).unwrap();
    eprintln!("the press's stderr:\n{err}");
    assert!(status.success(), "press failed: {err}\n{acked:?}");
    assert!(err.contains("trying"), "the press was cut and sent again: {err}\n{acked:?}");

    // Every move acknowledged once, in order, none refused (after the cut,
    // the moves that had landed unacknowledged come back as duplicates).
    let ids: Vec<u64> = acked
        .iter()
        .map(|l| l.split_whitespace().next().unwrap().strip_prefix("command=").unwrap().parse().unwrap())
        .collect();
    assert_eq!(ids, (0..moves).collect::<Vec<u64>>(), "{acked:?}");
    assert!(acked.iter().all(|l| l.contains("refused=false")), "{acked:?}");
    let info = ok_stdout(remote(&url, &session, &token, &["info"]));
    assert!(info.contains(&format!("history={moves}")), "{moves} moves, each once: {info}");

    // The same bits as a press that nothing cut.
    let (clean, clean_token) = create(&url, "1024");
    ok_stdout(remote(&url, &clean, &clean_token, &["press", "--moves", &moves.to_string()]));
    assert_same_state(&url, dir.path(), (&session, &token), (&clean, &clean_token));
    server.crash();
}

#[test]
fn a_keyed_press_run_again_after_a_restart_lands_only_what_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    let server = Server::start("127.0.0.1:0", &data);
    let url = server.url();
    let (session, token) = create(&url, "1024");
    ok_stdout(remote(&url, &session, &token, &["press", "--moves", "5", "--key", "job"]));
    let bind = server.addr.clone();
    server.crash();
    let server = Server::start(&bind, &data);
    // The same job again: the five stored moves are acknowledged as
    // duplicates, the fifteen others land, each at its resting step.
    let again = ok_stdout(remote(&url, &session, &token, &["press", "--moves", "20", "--key", "job"]));
    assert_eq!(again.matches("duplicate=true").count(), 5, "{again}");
    let (clean, clean_token) = create(&url, "1024");
    ok_stdout(remote(&url, &clean, &clean_token, &["press", "--moves", "20"]));
    assert_same_state(&url, dir.path(), (&session, &token), (&clean, &clean_token));
    drop(server);
}

#[test]
fn the_same_key_twice_applies_the_press_once() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start("127.0.0.1:0", &dir.path().join("data"));
    let url = server.url();
    let (session, token) = create(&url, "64");
    let first = ok_stdout(remote(&url, &session, &token, &["press", "--moves", "3", "--key", "job-1"]));
    assert!(!first.contains("duplicate"), "{first}");
    let again = ok_stdout(remote(&url, &session, &token, &["press", "--moves", "3", "--key", "job-1"]));
    assert_eq!(again.matches("duplicate=true").count(), 3, "{again}");
    // Steps as first acknowledged.
    let steps =
        |out: &str| -> Vec<String> { out.lines().map(|l| l.split_whitespace().nth(1).unwrap().to_string()).collect() };
    assert_eq!(steps(&first), steps(&again));
    let info = ok_stdout(remote(&url, &session, &token, &["info"]));
    assert!(info.contains("history=3"), "{info}");
    // A server that never answered is an error at once, not retried.
    let o = clay(&["remote", "--addr", "http://127.0.0.1:1", "--session", "x", "--token", "y", "info"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("connecting to"));
    server.crash();
}

#[test]
fn a_watch_cut_by_a_crash_subscribes_again_after_the_restart() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("data");
    let server = Server::start("127.0.0.1:0", &data);
    let url = server.url();
    let (session, token) = create(&url, "64");
    let frames = dir.path().join("frames");
    let watch = Command::new(env!("CARGO_BIN_EXE_clay"))
        .args(["remote", "--addr", &url, "--session", &session, "--token", &token, "--retry-for", "60"])
        .args(["watch", "--out", frames.to_str().unwrap(), "--frames", "2", "--fps", "50"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A session at rest sends its keyframe, then nothing until it changes.
    let t0 = Instant::now();
    while !frames.join("frame-0000.png").exists() {
        assert!(t0.elapsed() < Duration::from_secs(60), "no first frame");
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(!frames.join("frame-0001.png").exists());
    let bind = server.addr.clone();
    server.crash();
    std::thread::sleep(Duration::from_millis(300));
    let _server = Server::start(&bind, &data);
    // The new stream's keyframe is the second frame.
    let out = watch.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("watch: ") && err.contains("trying"), "{err}");
    assert!(String::from_utf8_lossy(&out.stdout).contains("wrote 2 frames"));
    assert!(frames.join("frame-0001.png").exists());
}
