//! End-to-end tests of `clayd`: a real server on 127.0.0.1:0, a real tonic
//! client, real sockets. Every result is checked against the core run
//! directly (identical bits) or against SPEC §5's invariants.

mod api;
mod contract;
mod durable;
mod flags;
mod hostile;
mod lifecycle;
mod limits;
mod power;
mod replicas;
mod streams;
mod tls;
mod truthful;
mod undo;

use std::net::SocketAddr;
use std::time::Duration;

use clay_proto::v1 as pb;
use clay_proto::v1::clay_client::ClayClient;
use clay_server::{ServerConfig, serve};
use tokio::sync::oneshot;
use tonic::transport::Channel;

pub struct TestServer {
    pub addr: SocketAddr,
    stop: Option<oneshot::Sender<()>>,
    done: tokio::task::JoinHandle<Result<(), clay_server::ServeError>>,
}

impl TestServer {
    pub async fn start(config: ServerConfig) -> TestServer {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = listener.local_addr().unwrap();
        let (stop, stopped) = oneshot::channel::<()>();
        let done = tokio::spawn(serve(listener, config, async {
            let _ = stopped.await;
        }));
        TestServer { addr, stop: Some(stop), done }
    }

    pub async fn client(&self) -> ClayClient<Channel> {
        for _ in 0..50 {
            if let Ok(c) = ClayClient::connect(format!("http://{}", self.addr)).await {
                return c.max_decoding_message_size(64 << 20);
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        panic!("server did not come up");
    }

    pub async fn channel(&self) -> Channel {
        Channel::from_shared(format!("http://{}", self.addr)).unwrap().connect().await.unwrap()
    }

    /// Triggers the graceful shutdown and waits for the server to stop.
    pub async fn shutdown(mut self) {
        let _ = self.stop.take().unwrap().send(());
        tokio::time::timeout(Duration::from_secs(20), &mut self.done).await.expect("drained in time").unwrap().unwrap();
    }
}

/// A request carrying a bearer token.
pub fn authed<T>(msg: T, token: &str) -> tonic::Request<T> {
    clay_client::command::authed(msg, token).expect("a test token is a header value")
}

pub fn params(rule: pb::Rule, threshold: u32) -> Option<pb::Params> {
    Some(clay_client::command::params(rule, threshold))
}

pub async fn create_press(client: &mut ClayClient<Channel>, size: u32, threads: u32) -> pb::CreateSessionResponse {
    client
        .create_session(pb::CreateSessionRequest {
            params: params(pb::Rule::Bingham, 100),
            threads,
            initial: Some(pb::create_session_request::Initial::Scenario(pb::ScenarioInit {
                name: "press2d".into(),
                size,
                m0: 0,
            })),
        })
        .await
        .unwrap()
        .into_inner()
}

/// A unit move of tool 0 down along y.
pub fn press_down(session: &str, id: u64, settle: u64) -> pb::ToolCommand {
    pb::ToolCommand {
        session_id: session.into(),
        command_id: id,
        command: Some(pb::tool_command::Command::UnitMove(pb::UnitMove {
            tool: 0,
            axis: pb::Axis::Y as i32,
            positive: false,
        })),
        settle_max_steps: settle,
        ..Default::default()
    }
}

pub async fn export(client: &mut ClayClient<Channel>, session: &str, token: &str) -> clay_core::Lattice {
    use tokio_stream::StreamExt;
    let mut stream = client
        .export(authed(pb::ExportRequest { session_id: session.into(), ..Default::default() }, token))
        .await
        .unwrap()
        .into_inner();
    let mut bytes = Vec::new();
    while let Some(chunk) = stream.next().await {
        let chunk = chunk.unwrap();
        assert_eq!(chunk.offset as usize, bytes.len());
        bytes.extend_from_slice(&chunk.data);
        assert!(bytes.len() as u64 <= chunk.total);
    }
    clay_core::npz::from_bytes(&bytes).unwrap().lattice
}

/// Same masses and obstacles (a state file keeps tools as plain obstacles).
pub fn same_state(a: &clay_core::Lattice, b: &clay_core::Lattice) -> bool {
    a.dims() == b.dims() && a.mass() == b.mass() && a.obstacle_flags() == b.obstacle_flags()
}

/// The state a press2d session of `size` reaches by the history its
/// acknowledgements describe (unit moves of the plate down at each ack's
/// step), replayed on the sequential core up to step `until`.
pub fn replay_press(size: u32, acks: &[pb::Ack], until: u64) -> clay_core::Scene {
    use clay_core::history::History;
    use clay_core::scenario::{ScenarioConfig, ScenarioKind, setup};
    use clay_core::{Direction, Operation, Rule, ToolId};
    let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    cfg.size = size as usize;
    let mut history = History::new(setup(&cfg).unwrap().scene, cfg.params);
    for a in acks.iter().filter(|a| !a.refused) {
        history.record(a.step, Operation::Move { tool: ToolId(0), direction: Direction::DOWN_2D });
    }
    history.replay(until).unwrap().0
}

/// A session from any initial state.
pub async fn create(
    client: &mut ClayClient<Channel>,
    params: Option<pb::Params>,
    threads: u32,
    initial: pb::create_session_request::Initial,
) -> Result<pb::CreateSessionResponse, tonic::Status> {
    client
        .create_session(pb::CreateSessionRequest { params, threads, initial: Some(initial) })
        .await
        .map(|r| r.into_inner())
}

/// Initial states and commands, as every client builds them.
pub use clay_client::command::{command, empty, scenario};

/// A stored session's record for the store-level tests: `id`, 8×8,
/// bingham at T = 100, no tokens.
pub fn record_8x8(id: &str) -> clay_server::data::SessionRecord {
    clay_server::data::SessionRecord {
        id: id.into(),
        rule: 1,
        threshold: 100,
        alpha_q16: 1 << 15,
        seed: 0,
        threads: 1,
        sides: vec![8, 8],
        created_unix_ms: 0,
        owner_hash: String::new(),
        viewer_hash: String::new(),
        creator: String::new(),
    }
}

pub fn point(x: i64, y: i64, z: i64) -> Option<pb::Point> {
    Some(pb::Point { x, y, z })
}

pub fn box_shape(min: [i64; 3], size: [i64; 3]) -> Option<pb::Shape> {
    Some(pb::Shape {
        kind: Some(pb::shape::Kind::Box(pb::BoxShape {
            min: point(min[0], min[1], min[2]),
            size: point(size[0], size[1], size[2]),
        })),
    })
}

pub async fn apply(
    client: &mut ClayClient<Channel>,
    s: &pb::CreateSessionResponse,
    commands: Vec<pb::ToolCommand>,
) -> Vec<pb::Ack> {
    let req = pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands };
    client.apply_strokes(authed(req, &s.owner_token)).await.unwrap().into_inner().acks
}

pub async fn info(client: &mut ClayClient<Channel>, s: &pb::CreateSessionResponse) -> pb::SessionInfo {
    let req = pb::GetSessionRequest { session_id: s.session_id.clone() };
    client.get_session(authed(req, &s.viewer_token)).await.unwrap().into_inner()
}

/// The real `clayd` binary on 127.0.0.1:0, with its address read from its
/// log; killed when dropped.
pub struct Clayd {
    pub child: tokio::process::Child,
    pub addr: String,
    /// Every line it logged so far.
    pub log: std::sync::Arc<std::sync::Mutex<Vec<String>>>,
    reader: tokio::task::JoinHandle<()>,
}

impl Clayd {
    pub async fn spawn(args: &[&str]) -> Clayd {
        Self::spawn_at("127.0.0.1:0", args).await
    }

    /// `clayd` listening on `addr` (a restart on the address another had).
    pub async fn spawn_at(addr: &str, args: &[&str]) -> Clayd {
        Self::spawn_in(tokio::process::Command::new(env!("CARGO_BIN_EXE_clayd")), addr, args).await
    }

    /// `clayd` unable to grow any file past `kib` KiB (RLIMIT_FSIZE, with
    /// SIGXFSZ ignored, so a write past it fails with EFBIG): a full disk.
    pub async fn spawn_with_file_limit(kib: u64, args: &[&str]) -> Clayd {
        let mut cmd = tokio::process::Command::new("bash");
        cmd.args(["-c", &format!("trap '' XFSZ; ulimit -f {kib}; exec \"$0\" \"$@\""), env!("CARGO_BIN_EXE_clayd")]);
        Self::spawn_in(cmd, "127.0.0.1:0", args).await
    }

    async fn spawn_in(mut cmd: tokio::process::Command, addr: &str, args: &[&str]) -> Clayd {
        use std::process::Stdio;
        use tokio::io::{AsyncBufReadExt, BufReader};
        let mut child = cmd
            .args(["--addr", addr])
            .args(if args.contains(&"--data-dir") || args.contains(&"--store") {
                &[][..]
            } else {
                &["--ephemeral"][..]
            })
            .args(args)
            .env("CLAYD_LOG", std::env::var("CLAY_TEST_CLAYD_LOG").unwrap_or_else(|_| "info".into()))
            .env("NO_COLOR", "1")
            .stdout(Stdio::piped())
            .kill_on_drop(true)
            .spawn()
            .unwrap();
        let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
        let mut early = Vec::new();
        let addr = loop {
            let line = tokio::time::timeout(Duration::from_secs(20), lines.next_line())
                .await
                .unwrap()
                .unwrap()
                .expect("clayd logs its address");
            early.push(line.clone());
            if let Some(rest) = line.split("addr=").nth(1) {
                break rest.split_whitespace().next().unwrap().to_string();
            }
        };
        let addr: String = addr.chars().filter(|c| c.is_ascii_digit() || *c == '.' || *c == ':').collect();
        // Keep reading its log so that it never blocks on a full pipe.
        let log = std::sync::Arc::new(std::sync::Mutex::new(early));
        let kept = log.clone();
        let reader = tokio::spawn(async move {
            while let Ok(Some(line)) = lines.next_line().await {
                kept.lock().unwrap().push(line);
            }
        });
        Clayd { child, addr, log, reader }
    }

    /// SIGKILL, and wait until the process is gone (and its store's lock).
    pub async fn kill(mut self) {
        let _ = self.child.kill().await;
    }

    pub async fn client(&self) -> ClayClient<Channel> {
        ClayClient::connect(format!("http://{}", self.addr)).await.unwrap().max_decoding_message_size(64 << 20)
    }

    /// Waits for it to exit and for the last of its log to be read.
    pub async fn exited(&mut self) -> std::process::ExitStatus {
        let status = self.child.wait().await.unwrap();
        let _ = tokio::time::timeout(Duration::from_secs(10), &mut self.reader).await;
        status
    }

    /// The lines it logged so far that contain `needle`.
    pub fn logged(&self, needle: &str) -> Vec<String> {
        self.log.lock().unwrap().iter().filter(|l| l.contains(needle)).cloned().collect()
    }

    /// The process's peak resident memory, in KiB.
    pub fn peak_rss_kib(&self) -> u64 {
        self.proc_status("VmHWM:")
    }

    /// Its CPU time so far, user and system, in clock ticks (`/proc/PID/stat`).
    pub fn cpu_ticks(&self) -> u64 {
        let stat = std::fs::read_to_string(format!("/proc/{}/stat", self.child.id().unwrap())).unwrap();
        // Fields after the command's closing parenthesis: utime is the 12th, stime the 13th.
        let rest = &stat[stat.rfind(')').unwrap() + 2..];
        let f: Vec<&str> = rest.split_whitespace().collect();
        f[11].parse::<u64>().unwrap() + f[12].parse::<u64>().unwrap()
    }

    /// Its threads whose name starts with `prefix` (`/proc/PID/task/*/comm`).
    pub fn threads_named(&self, prefix: &str) -> usize {
        let Ok(tasks) = std::fs::read_dir(format!("/proc/{}/task", self.child.id().unwrap())) else { return 0 };
        tasks
            .filter_map(|t| std::fs::read_to_string(t.ok()?.path().join("comm")).ok())
            .filter(|name| name.starts_with(prefix))
            .count()
    }

    /// A number of its `/proc/PID/status` (`Threads:`, `VmRSS:` in KiB…).
    pub fn proc_status(&self, field: &str) -> u64 {
        let status = std::fs::read_to_string(format!("/proc/{}/status", self.child.id().unwrap())).unwrap();
        let line = status.lines().find(|l| l.starts_with(field)).unwrap();
        line.split_whitespace().nth(1).unwrap().parse().unwrap()
    }
}
