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

/// Runs `clay` to its end, for at most `limit`: its output, or a failure
/// (the process killed) if it ran longer.
fn clay_within(args: &[&str], limit: Duration) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_clay"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run clay");
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > limit {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!("clay {args:?} still running after {limit:?}: {}", String::from_utf8_lossy(&out.stderr));
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

/// A watch of a session at rest gets one frame and then nothing (no
/// change, no frame): it says so on stderr and waits for the next change;
/// `--until-rest` ends it at the resting frame instead, also after the
/// session ran on (a press that does not settle).
#[test]
fn a_watch_at_rest_says_it_waits_and_until_rest_ends_it() {
    let dir = tempfile::tempdir().unwrap();
    let server = Server::start("127.0.0.1:0", &dir.path().join("data"));
    let url = server.url();
    let (session, token) = create(&url, "64");
    let rests = |what: &str| {
        let t0 = Instant::now();
        loop {
            let info = ok_stdout(remote(&url, &session, &token, &["info"]));
            if info.contains("stable=true") {
                break;
            }
            assert!(t0.elapsed() < Duration::from_secs(60), "{what}: never at rest: {info}");
            std::thread::sleep(Duration::from_millis(10));
        }
    };
    rests("created");

    // Without --until-rest: the first frame, the message, and a wait.
    let waiting = dir.path().join("waiting");
    let mut watch = Command::new(env!("CARGO_BIN_EXE_clay"))
        .args(["remote", "--addr", &url, "--session", &session, "--token", &token])
        .args(["watch", "--out", waiting.to_str().unwrap(), "--frames", "3", "--fps", "50"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    let stderr = watch.stderr.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines() {
            let _ = tx.send(line.unwrap());
        }
    });
    let t0 = Instant::now();
    let said = loop {
        let left = Duration::from_secs(60).saturating_sub(t0.elapsed());
        let line = rx.recv_timeout(left).expect("the watch says that the session rests");
        if line.contains("resting") {
            break line;
        }
    };
    assert!(said.contains("no new frame until something changes") && said.contains("--until-rest"), "{said}");
    std::thread::sleep(Duration::from_millis(500));
    assert!(watch.try_wait().unwrap().is_none(), "it waits for a change");
    assert!(waiting.join("frame-0000.png").exists() && !waiting.join("frame-0001.png").exists());
    let _ = watch.kill();
    let _ = watch.wait();

    // With --until-rest: the resting frame ends it.
    let at_rest = dir.path().join("at-rest");
    let args = ["remote", "--addr", &url, "--session", &session, "--token", &token, "watch"];
    let out = clay_within(
        &[&args[..], &["--out", at_rest.to_str().unwrap(), "--frames", "30", "--until-rest"]].concat(),
        Duration::from_secs(60),
    );
    let stdout = ok_stdout(out);
    assert!(stdout.contains("wrote 1 frames"), "{stdout}");
    assert!(at_rest.join("frame-0000.png").exists() && !at_rest.join("frame-0001.png").exists());

    // A session that runs on (moves that do not wait to settle): the watch
    // ends once it rests, with the frames it saw on the way.
    let (big, big_token) = create(&url, "512");
    ok_stdout(remote(&url, &big, &big_token, &["press", "--moves", "12", "--settle", "0"]));
    let running = dir.path().join("running");
    let out = clay_within(
        &[
            "remote",
            "--addr",
            &url,
            "--session",
            &big,
            "--token",
            &big_token,
            "watch",
            "--out",
            running.to_str().unwrap(),
            "--frames",
            "100000",
            "--fps",
            "50",
            "--until-rest",
        ],
        Duration::from_secs(120),
    );
    let stdout = ok_stdout(out);
    let written: u64 = stdout.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!(written >= 1 && running.join(format!("frame-{:04}.png", written - 1)).exists(), "{stdout}");
    let info = ok_stdout(remote(&url, &big, &big_token, &["info"]));
    assert!(info.contains("stable=true"), "ended at rest: {info}");
    drop(server);
}
