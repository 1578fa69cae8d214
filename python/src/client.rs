//! `clay.connect`: a client of `clayd`, which is `clay-client` (routing
//! among replicas, retries with back-off, `x-clay-holder` hints,
//! idempotency keys, the frame assembler, the export reader) on a tokio
//! runtime of the module's own. Every call releases the GIL while it waits
//! and checks for Ctrl-C ten times a second.

use std::future::Future;
use std::path::PathBuf;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};
use std::time::Duration;

use clay_client::command::{self as cmd, rule_pb};
use clay_client::keys::{command_key, key_prefix};
use clay_client::route::clone_request;
use clay_client::session::{Session as Handle, Watch as WatchStream};
use clay_client::{ClientError, Repeat, Replicas, Route, RoutePolicy, pb};
use clay_core::defaults;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyConnectionError, PyException, PyStopIteration, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use crate::args::{self, u32_arg, u64_arg, value_error};
use crate::lattice::Lattice;
use crate::shapes::{axis_arg, shape_arg};

pyo3::create_exception!(
    clay,
    RemoteError,
    PyException,
    "A call to clayd failed: `code` is the gRPC status code's name (\"NOT_FOUND\", \"UNAVAILABLE\", …) or None when no call failed (a session that failed, a stream cut short), `status_message` the server's words."
);

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("RemoteError", m.py().get_type::<RemoteError>())?;
    m.add_class::<Client>()?;
    m.add_class::<Session>()?;
    m.add_class::<SessionInfo>()?;
    m.add_class::<Ack>()?;
    m.add_class::<HistoryEntry>()?;
    m.add_class::<Frame>()?;
    m.add_class::<Watch>()?;
    m.add_function(wrap_pyfunction!(connect, m)?)?;
    Ok(())
}

fn runtime() -> PyResult<&'static tokio::runtime::Runtime> {
    static RUNTIME: OnceLock<tokio::runtime::Runtime> = OnceLock::new();
    if let Some(rt) = RUNTIME.get() {
        return Ok(rt);
    }
    let rt = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(2)
        .thread_name("clay-client")
        .enable_all()
        .build()
        .map_err(|e| PyConnectionError::new_err(format!("starting the client's runtime: {e}")))?;
    Ok(RUNTIME.get_or_init(|| rt))
}

/// A client error as Python sees it.
fn py_error(py: Python<'_>, e: ClientError) -> PyErr {
    let text = error_chain(&e);
    match e {
        ClientError::Address { .. } | ClientError::Token | ClientError::Points { .. } | ClientError::Core(_) => {
            PyValueError::new_err(text)
        }
        ClientError::Connect { .. } => PyConnectionError::new_err(text),
        ClientError::Call { status, .. } => {
            let err = RemoteError::new_err(text);
            let v = err.value(py);
            let _ = v.setattr("code", code_name(status.code()));
            let _ = v.setattr("status_message", status.message());
            err
        }
        other => {
            let err = RemoteError::new_err(error_chain(&other));
            let v = err.value(py);
            let _ = v.setattr("code", py.None());
            let _ = v.setattr("status_message", other.to_string());
            err
        }
    }
}

/// `e` and its sources, as the CLI prints them (`{:#}`).
fn error_chain(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let s_text = match s.downcast_ref::<tonic::Status>() {
            Some(status) => format!("{:?}: {}", status.code(), status.message()),
            None => s.to_string(),
        };
        text.push_str(": ");
        text.push_str(&s_text);
        source = s.source();
    }
    text
}

fn code_name(c: tonic::Code) -> &'static str {
    use tonic::Code::*;
    match c {
        Ok => "OK",
        Cancelled => "CANCELLED",
        Unknown => "UNKNOWN",
        InvalidArgument => "INVALID_ARGUMENT",
        DeadlineExceeded => "DEADLINE_EXCEEDED",
        NotFound => "NOT_FOUND",
        AlreadyExists => "ALREADY_EXISTS",
        PermissionDenied => "PERMISSION_DENIED",
        ResourceExhausted => "RESOURCE_EXHAUSTED",
        FailedPrecondition => "FAILED_PRECONDITION",
        Aborted => "ABORTED",
        OutOfRange => "OUT_OF_RANGE",
        Unimplemented => "UNIMPLEMENTED",
        Internal => "INTERNAL",
        Unavailable => "UNAVAILABLE",
        DataLoss => "DATA_LOSS",
        Unauthenticated => "UNAUTHENTICATED",
    }
}

/// Runs `fut` on the client's runtime with the GIL released, checking
/// for signals (Ctrl-C raises `KeyboardInterrupt`) every 100 ms.
fn block_on<T: Send>(py: Python<'_>, fut: impl Future<Output = Result<T, ClientError>> + Send) -> PyResult<T> {
    let rt = runtime()?;
    let outcome = py.detach(|| {
        rt.block_on(async {
            tokio::pin!(fut);
            loop {
                tokio::select! {
                    r = &mut fut => return Ok(r),
                    _ = tokio::time::sleep(Duration::from_millis(100)) => {
                        Python::attach(|py| py.check_signals())?;
                    }
                }
            }
        })
    });
    match outcome {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(py_error(py, e)),
        Err(e) => Err(e),
    }
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// A route shared by the calls of one Python object: each call runs on a
/// copy and leaves its end (the replica it ended at) for the next.
struct SharedRoute(Mutex<Route>);

impl SharedRoute {
    fn get(&self) -> Route {
        lock(&self.0).clone()
    }
    fn put(&self, r: Route) {
        *lock(&self.0) = r;
    }
    /// Runs `f` on the route, with the GIL released.
    fn run<T: Send, F, Fut>(&self, py: Python<'_>, f: F) -> PyResult<T>
    where
        F: FnOnce(Route) -> Fut,
        Fut: Future<Output = (Route, Result<T, ClientError>)> + Send,
    {
        let slot = Arc::new(Mutex::new(None));
        let keep = slot.clone();
        let fut = f(self.get());
        let out = block_on(py, async move {
            let (route, out) = fut.await;
            *lock(&keep) = Some(route);
            out
        });
        // A call interrupted (Ctrl-C) leaves the route as it was.
        if let Some(route) = lock(&slot).take() {
            self.put(route);
        }
        out
    }
}

/// Connects to `clayd` at `addr` ("http://host:port" or "https://…";
/// several replicas of one store comma-separated) and returns a client.
/// `token` is presented with calls that need a credential of their own
/// (the admin token for `list()`, a create key for `create()` and
/// `fork()` on a server with `--create-tokens`). `ca_cert` (the CA that signed the server's
/// certificate; else the public web PKI) and `client_cert` / `client_key`
/// (for mTLS) are PEM file paths. Calls are sent again for `retry_for`
/// seconds after the server went away or named another replica as the
/// session's holder (reads and keyed commands; others only where the
/// answer proves they were not applied), as `clay remote --retry-for`, and
/// after a quota's refusal once the wait it asks for is over.
#[pyfunction]
#[pyo3(signature = (addr="http://127.0.0.1:50051", token=None, retry_for=30.0, ca_cert=None, client_cert=None, client_key=None))]
fn connect(
    py: Python<'_>,
    addr: &str,
    token: Option<String>,
    retry_for: f64,
    ca_cert: Option<std::path::PathBuf>,
    client_cert: Option<std::path::PathBuf>,
    client_key: Option<std::path::PathBuf>,
) -> PyResult<Client> {
    if !(retry_for.is_finite() && (0.0..=86_400.0).contains(&retry_for)) {
        return Err(PyValueError::new_err(format!(
            "invalid parameter `retry_for`: {retry_for} is not a number of seconds in 0..=86400"
        )));
    }
    let tls =
        clay_client::ClientTls::from_options(ca_cert.as_deref(), client_cert.as_deref(), client_key.as_deref(), None)
            .map_err(|e| {
            // Named as the keywords are here, not as the CLI's flags.
            let m = format!("invalid parameter: {e:#}");
            PyValueError::new_err(m.replace("--ca-cert", "ca_cert").replace("--client-", "client_"))
        })?;
    let policy = RoutePolicy::new(Duration::from_secs_f64(retry_for));
    let replicas = Replicas::parse(addr).map_err(|e| py_error(py, e))?.with_tls(tls);
    let route = block_on(py, Route::connect_first(replicas, policy))?;
    Ok(Client { route: SharedRoute(Mutex::new(route)), token, addr: addr.to_owned() })
}

/// A connection to `clayd` (`clay.connect`).
#[pyclass(module = "clay")]
pub struct Client {
    route: SharedRoute,
    token: Option<String>,
    addr: String,
}

fn new_session(
    route: &Route,
    (id, token): (String, String),
    owner: Option<String>,
    viewer: Option<String>,
    create_key: Option<String>,
) -> Session {
    Session {
        handle: Handle::new(id, token),
        route: SharedRoute(Mutex::new(route.clone())),
        owner_token: owner,
        viewer_token: viewer,
        create_key,
    }
}

#[pymethods]
impl Client {
    /// Creates a session from a scenario (`scenario="press2d"`, `size`), a
    /// state (`lattice=`, a `clay.Lattice`, or `npz=`, a path or bytes), or
    /// an empty lattice (`empty=(nx, ny[, nz])`), with the CLI's defaults
    /// (`clay remote create`): bingham, T = 100, one thread.
    #[pyo3(signature = (scenario=None, size=None, rule=None, threshold=None, alpha=None, seed=None, threads=None, lattice=None, npz=None, empty=None), text_signature = "($self, scenario=None, size=0, rule='bingham', threshold=100, alpha=None, seed=0, threads=1, lattice=None, npz=None, empty=None)")]
    #[allow(clippy::too_many_arguments)]
    fn create(
        &self,
        py: Python<'_>,
        scenario: Option<String>,
        size: Option<&Bound<'_, PyAny>>,
        rule: Option<&Bound<'_, PyAny>>,
        threshold: Option<&Bound<'_, PyAny>>,
        alpha: Option<f64>,
        seed: Option<&Bound<'_, PyAny>>,
        threads: Option<&Bound<'_, PyAny>>,
        lattice: Option<PyRef<'_, Lattice>>,
        npz: Option<&Bound<'_, PyAny>>,
        empty: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Session> {
        use pb::create_session_request::Initial;
        let size = args::opt(size, 0, |v| u32_arg("size", v))?;
        let threads = args::opt(threads, 1, |v| u32_arg("threads", v))?;
        let empty =
            empty.map(|e| e.try_iter()?.map(|v| u32_arg("empty", &v?)).collect::<PyResult<Vec<u32>>>()).transpose()?;
        let given = [scenario.is_some(), lattice.is_some(), npz.is_some(), empty.is_some()];
        let initial = match (scenario, lattice, npz, empty) {
            _ if given.iter().filter(|g| **g).count() != 1 => {
                return Err(PyValueError::new_err("give one of scenario=, lattice=, npz= or empty="));
            }
            (Some(name), ..) => cmd::scenario(&name, size),
            (_, Some(l), ..) => Initial::Npz(clay_core::npz::scene_to_bytes(&l.scene).map_err(value_error)?),
            (_, _, Some(n), _) => Initial::Npz(match n.extract::<Vec<u8>>() {
                Ok(bytes) if n.is_instance_of::<PyBytes>() => bytes,
                _ => {
                    let path: PathBuf = n.extract()?;
                    std::fs::read(&path)
                        .map_err(|e| pyo3::exceptions::PyOSError::new_err(format!("reading {}: {e}", path.display())))?
                }
            }),
            (.., Some(sides)) => cmd::empty(&sides),
            _ => unreachable!("one of the four is given"),
        };
        let rule = match rule {
            Some(r) if !r.is_none() => rule_pb(args::rule(r)?.name()).map_err(|e| py_error(py, e))?,
            _ => pb::Rule::Bingham as i32,
        };
        let threshold = args::opt(threshold, defaults::THRESHOLD, |v| u32_arg("threshold", v))?;
        if let Some(a) = alpha {
            clay_core::AlphaQ16::from_real(a).map_err(value_error)?;
        }
        let seed = args::opt(seed, defaults::SEED, |v| u64_arg("seed", v))?;
        let params = Some(pb::Params { rule, threshold, alpha: alpha.unwrap_or(0.0), seed });
        let req = pb::CreateSessionRequest { params, threads, initial: Some(initial) };
        let token = self.token.clone();
        let s = self.route.run(py, move |mut r| async move {
            let out = r
                .call("create", Repeat::OnlyIfRefused, |mut c| {
                    let mut req = tonic::Request::new(req.clone());
                    if let Some(t) = &token
                        && let Ok(v) = format!("Bearer {t}").parse()
                    {
                        req.metadata_mut().insert("authorization", v);
                    }
                    async move { c.create_session(req).await }
                })
                .await;
            (r, out.map(|r| r.into_inner()))
        })?;
        let route = self.route.get();
        let key = self.token.clone();
        Ok(new_session(&route, (s.session_id, s.owner_token.clone()), Some(s.owner_token), Some(s.viewer_token), key))
    }

    /// A session already there, by id and token (owner or viewer).
    fn session(&self, id: String, token: String) -> Session {
        new_session(&self.route.get(), (id, token), None, None, self.token.clone())
    }

    /// The state of session `id`, read with `token` (owner or viewer).
    fn get(&self, py: Python<'_>, id: String, token: String) -> PyResult<SessionInfo> {
        self.session(id, token).info(py)
    }

    /// The sessions the credentials open: the client's token (the admin
    /// token lists all), or the session tokens given.
    #[pyo3(signature = (tokens=None))]
    fn list(&self, py: Python<'_>, tokens: Option<Vec<String>>) -> PyResult<Vec<SessionInfo>> {
        let tokens: Vec<String> = tokens.unwrap_or_default().into_iter().chain(self.token.clone()).collect();
        let out = self.route.run(py, move |mut r| async move {
            // Every page, in id order.
            let mut sessions = Vec::new();
            let mut page_token = String::new();
            loop {
                let page = r
                    .call("list", Repeat::Safe, |mut c| {
                        let mut req = tonic::Request::new(pb::ListSessionsRequest {
                            page_size: 0,
                            page_token: page_token.clone(),
                        });
                        for t in &tokens {
                            if let Ok(v) = format!("Bearer {t}").parse() {
                                req.metadata_mut().append("authorization", v);
                            }
                        }
                        async move { c.list_sessions(req).await }
                    })
                    .await;
                match page {
                    Ok(p) => {
                        let p = p.into_inner();
                        sessions.extend(p.sessions);
                        if p.next_page_token.is_empty() {
                            return (r, Ok(sessions));
                        }
                        page_token = p.next_page_token;
                    }
                    Err(e) => return (r, Err(e)),
                }
            }
        })?;
        Ok(out.into_iter().map(SessionInfo::from).collect())
    }

    fn __repr__(&self) -> String {
        format!("clay.Client({:?} at {})", self.addr, self.route.get().current())
    }
}

/// One session of `clayd`: its id and the token its calls present
/// (`owner_token` and `viewer_token` are known when this client made it).
#[pyclass(module = "clay")]
pub struct Session {
    handle: Handle,
    route: SharedRoute,
    #[pyo3(get)]
    owner_token: Option<String>,
    #[pyo3(get)]
    viewer_token: Option<String>,
    /// The client's token, sent beside the session's with `fork()` (a
    /// create key, on a clayd with `--create-tokens`).
    create_key: Option<String>,
}

impl Session {
    /// Sends commands `0..count` (`make(k)`, keyed `PREFIX-k`) on a stroke
    /// stream that goes on after a cut: their acks.
    fn send(
        &self,
        py: Python<'_>,
        count: u64,
        settle: u64,
        key: Option<String>,
        make: impl Fn(&str, u64) -> pb::ToolCommand + Send + Sync,
    ) -> PyResult<Vec<Ack>> {
        let handle = self.handle.clone();
        let prefix = key_prefix(key.as_deref());
        let acks = self.route.run(py, move |mut r| async move {
            let mut acks = Vec::new();
            let keyed = |k| pb::ToolCommand { idempotency_key: command_key(&prefix, k), ..make(&handle.id, k) };
            let out = handle.send_commands(&mut r, count, settle, keyed, |a| acks.push(Ack::from(a))).await;
            (r, out.map(|()| acks))
        })?;
        Ok(acks)
    }

    fn one(&self, py: Python<'_>, settle: u64, key: Option<String>, c: pb::tool_command::Command) -> PyResult<Ack> {
        let acks = self.send(py, 1, settle, key, move |id, k| cmd::command(id, k, c.clone(), settle))?;
        acks.into_iter().next().ok_or_else(|| RemoteError::new_err("the server acknowledged nothing"))
    }

    fn info_now(&self, py: Python<'_>) -> PyResult<pb::SessionInfo> {
        let handle = self.handle.clone();
        self.route.run(py, move |mut r| async move {
            let out = handle.info(&mut r).await;
            (r, out)
        })
    }
}

fn point(p: [i64; 3]) -> pb::Point {
    pb::Point { x: p[0], y: p[1], z: p[2] }
}

fn shape_pb(s: &clay_core::Shape) -> pb::Shape {
    use pb::shape::Kind;
    let kind = match *s {
        clay_core::Shape::Box { min, size } => {
            Kind::Box(pb::BoxShape { min: Some(point(min)), size: Some(point(size.map(|v| v as i64))) })
        }
        clay_core::Shape::Sphere { center, radius } => {
            Kind::Sphere(pb::SphereShape { center: Some(point(center)), radius })
        }
        clay_core::Shape::Cylinder { axis, center, radius, length } => {
            Kind::Cylinder(pb::CylinderShape { axis: axis.index() as i32, center: Some(point(center)), radius, length })
        }
    };
    pb::Shape { kind: Some(kind) }
}

fn settle_arg(v: Option<&Bound<'_, PyAny>>) -> PyResult<u64> {
    args::opt(v, defaults::MAX_STEPS, |v| u64_arg("settle", v))
}

#[pymethods]
impl Session {
    #[getter]
    fn id(&self) -> String {
        self.handle.id.clone()
    }
    /// The token this object's calls present.
    #[getter]
    fn token(&self) -> String {
        self.handle.token.clone()
    }

    /// The session's state.
    fn info(&self, py: Python<'_>) -> PyResult<SessionInfo> {
        Ok(SessionInfo::from(self.info_now(py)?))
    }

    /// Waits until the session rests (stable, or stopped by the server's
    /// step cap).
    fn wait_for_rest(&self, py: Python<'_>) -> PyResult<()> {
        let handle = self.handle.clone();
        self.route.run(py, move |mut r| async move {
            let out = handle.wait_for_rest(&mut r).await;
            (r, out)
        })
    }

    /// Presses tool 0 down along the vertical axis, `moves` unit moves,
    /// each run to stability (`settle` steps at most; 0 lets the session
    /// run on) before the next lands, as `clay remote press`. Move k has
    /// the idempotency key `KEY-k` (`key` given, or unique to this call), so
    /// a press sent again after a failure applies nothing twice. The acks,
    /// in order.
    #[pyo3(signature = (moves=None, settle=None, key=None), text_signature = "($self, moves=8, settle=100000, key=None)")]
    fn press(
        &self,
        py: Python<'_>,
        moves: Option<&Bound<'_, PyAny>>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Vec<Ack>> {
        let (moves, settle) = (args::opt(moves, 8, |v| u64_arg("moves", v))?, settle_arg(settle)?);
        let vertical = self.info_now(py)?.sides.len().saturating_sub(1);
        self.send(py, moves, settle, key, move |id, k| cmd::press(id, k, vertical, true, settle))
    }

    /// Moves tool `tool` along `path` (points of 2 or 3 integers), as
    /// `clay remote stroke`, keyed: its ack.
    #[pyo3(signature = (path, tool=None, settle=None, key=None), text_signature = "($self, path, tool=0, settle=100000, key=None)")]
    fn stroke(
        &self,
        py: Python<'_>,
        path: &Bound<'_, PyAny>,
        tool: Option<&Bound<'_, PyAny>>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, tool) = (settle_arg(settle)?, args::opt(tool, 0, |v| u32_arg("tool", v))?);
        let points: Vec<pb::Point> =
            path.try_iter()?.map(|p| args::point("path", &p?).map(point)).collect::<PyResult<_>>()?;
        self.one(py, settle, key, pb::tool_command::Command::Move(pb::MoveTool { tool, path: points }))
    }

    /// One unit move of tool `tool` along `axis` (0–2 or "x"/"y"/"z").
    #[pyo3(signature = (tool, axis, positive=true, settle=None, key=None), text_signature = "($self, tool, axis, positive=True, settle=100000, key=None)")]
    fn unit_move(
        &self,
        py: Python<'_>,
        tool: &Bound<'_, PyAny>,
        axis: &Bound<'_, PyAny>,
        positive: bool,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, tool) = (settle_arg(settle)?, u32_arg("tool", tool)?);
        let axis = axis_arg(axis)?.index() as i32;
        self.one(py, settle, key, pb::tool_command::Command::UnitMove(pb::UnitMove { tool, axis, positive }))
    }

    /// Places tool `tool` of `shape` (`clay.Box`, `clay.Sphere`, `clay.Cylinder`).
    #[pyo3(signature = (tool, shape, settle=None, key=None), text_signature = "($self, tool, shape, settle=100000, key=None)")]
    fn place(
        &self,
        py: Python<'_>,
        tool: &Bound<'_, PyAny>,
        shape: &Bound<'_, PyAny>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, shape) = (settle_arg(settle)?, shape_pb(&shape_arg(shape)?));
        let tool = u32_arg("tool", tool)?;
        self.one(py, settle, key, pb::tool_command::Command::Place(pb::PlaceTool { tool, shape: Some(shape) }))
    }

    /// Removes tool `tool`.
    #[pyo3(signature = (tool, settle=None, key=None), text_signature = "($self, tool, settle=100000, key=None)")]
    fn remove(
        &self,
        py: Python<'_>,
        tool: &Bound<'_, PyAny>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, tool) = (settle_arg(settle)?, u32_arg("tool", tool)?);
        self.one(py, settle, key, pb::tool_command::Command::Remove(pb::RemoveTool { tool }))
    }

    /// Adds `amount` to every free cell of `shape`.
    #[pyo3(signature = (shape, amount, settle=None, key=None), text_signature = "($self, shape, amount, settle=100000, key=None)")]
    fn deposit(
        &self,
        py: Python<'_>,
        shape: &Bound<'_, PyAny>,
        amount: &Bound<'_, PyAny>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, shape, amount) = (settle_arg(settle)?, shape_pb(&shape_arg(shape)?), u32_arg("amount", amount)?);
        self.one(py, settle, key, pb::tool_command::Command::Deposit(pb::Deposit { shape: Some(shape), amount }))
    }

    /// Empties the free cells of `shape`.
    #[pyo3(signature = (shape, settle=None, key=None), text_signature = "($self, shape, settle=100000, key=None)")]
    fn carve(
        &self,
        py: Python<'_>,
        shape: &Bound<'_, PyAny>,
        settle: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Ack> {
        let (settle, shape) = (settle_arg(settle)?, shape_pb(&shape_arg(shape)?));
        self.one(py, settle, key, pb::tool_command::Command::Carve(pb::Carve { shape: Some(shape) }))
    }

    /// Takes back the last `count` operations (owner token): the session's
    /// state after.
    #[pyo3(signature = (count=None), text_signature = "($self, count=1)")]
    fn undo(&self, py: Python<'_>, count: Option<&Bound<'_, PyAny>>) -> PyResult<SessionInfo> {
        let count = args::opt(count, 1, |v| u64_arg("count", v))?;
        let handle = self.handle.clone();
        let info = self.route.run(py, move |mut r| async move {
            let out = handle.undo(&mut r, count).await;
            (r, out)
        })?;
        Ok(SessionInfo::from(info))
    }

    /// Applies again the first `count` undone operations (owner token).
    #[pyo3(signature = (count=None), text_signature = "($self, count=1)")]
    fn redo(&self, py: Python<'_>, count: Option<&Bound<'_, PyAny>>) -> PyResult<SessionInfo> {
        let count = args::opt(count, 1, |v| u64_arg("count", v))?;
        let handle = self.handle.clone();
        let info = self.route.run(py, move |mut r| async move {
            let out = handle.redo(&mut r, count).await;
            (r, out)
        })?;
        Ok(SessionInfo::from(info))
    }

    /// The operations applied to the session, oldest first, from seq
    /// `start` (1: the first), at most `limit` of them; with `key`, only
    /// the one sent with that idempotency key (how a client without a
    /// clear answer learns whether its command landed).
    #[pyo3(signature = (start=None, limit=None, key=None), text_signature = "($self, start=1, limit=1000, key=None)")]
    fn history(
        &self,
        py: Python<'_>,
        start: Option<&Bound<'_, PyAny>>,
        limit: Option<&Bound<'_, PyAny>>,
        key: Option<String>,
    ) -> PyResult<Vec<HistoryEntry>> {
        let start = args::opt(start, 1, |v| u64_arg("start", v))?;
        let limit = args::opt(limit, 1000, |v| u64_arg("limit", v))?;
        let handle = self.handle.clone();
        let entries = self.route.run(py, move |mut r| async move {
            let out = handle.history(&mut r, start, limit, key.as_deref()).await;
            (r, out)
        })?;
        entries.into_iter().map(|e| HistoryEntry::new(py, e)).collect()
    }

    /// A new session from this one's state just before operation `before`
    /// (0: its current state), on `threads` threads (0: this one's).
    #[pyo3(signature = (before=None, threads=None), text_signature = "($self, before=0, threads=0)")]
    fn fork(
        &self,
        py: Python<'_>,
        before: Option<&Bound<'_, PyAny>>,
        threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Session> {
        let before = args::opt(before, 0, |v| u64_arg("before", v))?;
        let threads = args::opt(threads, 0, |v| u32_arg("threads", v))?;
        let mut req = self
            .handle
            .request(pb::ForkSessionRequest { session_id: self.handle.id.clone(), before_seq: before, threads })
            .map_err(|e| py_error(py, e))?;
        if let Some(key) = &self.create_key {
            clay_client::command::add_bearer(&mut req, key).map_err(|e| py_error(py, e))?;
        }
        let f = self.route.run(py, move |mut r| async move {
            let out = r
                .call("fork", Repeat::OnlyIfRefused, |mut c| {
                    let req = clone_request(&req);
                    async move { c.fork_session(req).await }
                })
                .await;
            (r, out.map(|r| r.into_inner()))
        })?;
        let route = self.route.get();
        let key = self.create_key.clone();
        Ok(new_session(&route, (f.session_id, f.owner_token.clone()), Some(f.owner_token), Some(f.viewer_token), key))
    }

    /// Deletes the session (owner token).
    fn delete(&self, py: Python<'_>) -> PyResult<()> {
        let req = self
            .handle
            .request(pb::DeleteSessionRequest { session_id: self.handle.id.clone() })
            .map_err(|e| py_error(py, e))?;
        self.route.run(py, move |mut r| async move {
            let out = r
                .call("delete", Repeat::OnlyIfRefused, |mut c| {
                    let req = clone_request(&req);
                    async move { c.delete_session(req).await }
                })
                .await;
            (r, out.map(|_| ()))
        })
    }

    /// The session's current state (every acknowledged operation in it).
    /// `format="npz"` without `path`: a `clay.Lattice`; with `path`: the
    /// file is written and its path returned; other formats ("png", "vti",
    /// "stl", "obj", "ply", with `level` for meshes) without `path`: bytes.
    #[pyo3(signature = (path=None, format="npz", level=None), text_signature = "($self, path=None, format='npz', level=0)")]
    fn export<'py>(
        &self,
        py: Python<'py>,
        path: Option<PathBuf>,
        format: &str,
        level: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let level = args::opt(level, 0, |v| u32_arg("level", v))?;
        let fmt = match format.to_ascii_lowercase().as_str() {
            "npz" => pb::ExportFormat::Npz,
            "png" => pb::ExportFormat::Png,
            "vti" => pb::ExportFormat::Vti,
            "stl" => pb::ExportFormat::Stl,
            "obj" => pb::ExportFormat::Obj,
            "ply" => pb::ExportFormat::Ply,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "invalid parameter `format`: unknown format `{format}` (known: npz, png, vti, stl, obj, ply)"
                )));
            }
        };
        let handle = self.handle.clone();
        let req = pb::ExportRequest { session_id: String::new(), format: fmt as i32, level };
        let bytes = self.route.run(py, move |mut r| async move {
            let out = handle.export(&mut r, req).await;
            (r, out)
        })?;
        match (path, fmt) {
            (Some(p), _) => {
                std::fs::write(&p, &bytes)
                    .map_err(|e| pyo3::exceptions::PyOSError::new_err(format!("writing {}: {e}", p.display())))?;
                Ok(p.into_pyobject(py)?.into_any())
            }
            (None, pb::ExportFormat::Npz) => {
                Ok(Bound::new(py, Lattice::from_npz_bytes(&bytes, usize::MAX)?)?.into_any())
            }
            (None, _) => Ok(PyBytes::new(py, &bytes).into_any()),
        }
    }

    /// The session's frames as they are published, at most `fps` a second:
    /// an iterator of `clay.Frame`, for `frames` frames (None: until the
    /// stream ends), or until the session rests with `until_rest`. A 3D
    /// session sends one plane (normal `axis`, at `index`; default y =
    /// ny / 2), or its whole volume with `full_volume`.
    #[pyo3(signature = (frames=None, fps=10.0, until_rest=false, axis=None, index=None, full_volume=false, downsample=None), text_signature = "($self, frames=None, fps=10.0, until_rest=False, axis=None, index=None, full_volume=False, downsample=0)")]
    #[allow(clippy::too_many_arguments)]
    fn watch(
        &self,
        frames: Option<&Bound<'_, PyAny>>,
        fps: f64,
        until_rest: bool,
        axis: Option<&Bound<'_, PyAny>>,
        index: Option<&Bound<'_, PyAny>>,
        full_volume: bool,
        downsample: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Watch> {
        let frames = frames.filter(|f| !f.is_none()).map(|f| u64_arg("frames", f)).transpose()?;
        let index = index.filter(|i| !i.is_none()).map(|i| u32_arg("index", i)).transpose()?;
        let downsample = args::opt(downsample, 0, |v| u32_arg("downsample", v))?;
        if !(fps.is_finite() && fps >= 0.0) {
            return Err(PyValueError::new_err(format!("invalid parameter `fps`: {fps} is not a frame rate")));
        }
        let slice = match (axis, index, full_volume) {
            (None, None, false) => None,
            (axis, index, full_volume) => Some(pb::SliceSpec {
                full_volume,
                axis: axis.map(axis_arg).transpose()?.map_or(pb::Axis::Y as i32, |a| a.index() as i32),
                index,
            }),
        };
        let stream = self.handle.watch(fps).with_view(slice, downsample);
        Ok(Watch { state: Mutex::new(Some((self.route.get(), stream))), left: frames, until_rest, done: false })
    }

    fn __repr__(&self) -> String {
        format!("clay.Session(id={:?})", self.handle.id)
    }
}

/// A session's frames, whole (`Session.watch`).
#[pyclass(module = "clay")]
pub struct Watch {
    state: Mutex<Option<(Route, WatchStream)>>,
    left: Option<u64>,
    until_rest: bool,
    done: bool,
}

#[pymethods]
impl Watch {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__(&mut self, py: Python<'_>) -> PyResult<Frame> {
        if self.done || self.left == Some(0) {
            return Err(PyStopIteration::new_err(()));
        }
        let Some((route, stream)) = lock(&self.state).take() else {
            return Err(PyStopIteration::new_err(()));
        };
        let cell = std::sync::Arc::new(Mutex::new(None));
        let keep = cell.clone();
        let next = block_on(py, async move {
            let (mut route, mut stream) = (route, stream);
            let out = stream.next(&mut route).await;
            let frame = match &out {
                Ok(Some(_)) => stream.grid().cloned(),
                _ => None,
            };
            *lock(&keep) = Some((route, stream));
            out.map(|head| head.map(|h| (h, frame)))
        });
        *lock(&self.state) = lock(&cell).take();
        let Some((head, grid)) = next? else {
            self.done = true;
            return Err(PyStopIteration::new_err(()));
        };
        let grid = grid.ok_or_else(|| RemoteError::new_err("a whole frame without a grid"))?;
        self.left = self.left.map(|n| n - 1);
        if self.until_rest && head.at_rest() {
            self.done = true;
        }
        Frame::new(py, head, grid)
    }
}

/// One whole frame of a watch: its grid as NumPy arrays (`mass` `uint32`
/// and `obstacle` `uint8`: 0 free, 1 wall, 2 tool) of shape `(height,
/// width)` (a full volume: rows over y then z), and what the server said
/// of it.
#[pyclass(module = "clay", frozen, get_all)]
pub struct Frame {
    pub step: u64,
    pub total_mass: u64,
    pub stable: bool,
    /// "running", "stable", "capped" or "failed".
    pub state: String,
    pub at_rest: bool,
    pub keyframe: bool,
    /// Frames published since the one before that this viewer skipped.
    pub skipped: u64,
    /// `[(tool, (x, y, z))]`.
    pub tools: Vec<(u32, (i64, i64, i64))>,
    pub mass: Py<PyAny>,
    pub obstacle: Py<PyAny>,
}

impl Frame {
    fn new(py: Python<'_>, head: clay_client::frames::FrameHead, grid: clay_client::frames::Grid) -> PyResult<Frame> {
        let shape = [grid.height, grid.width];
        let mass = PyArray1::from_vec(py, grid.mass).reshape(shape)?.into_any().unbind();
        let obstacle = PyArray1::from_vec(py, grid.obstacle).reshape(shape)?.into_any().unbind();
        Ok(Frame {
            step: head.step,
            total_mass: head.total_mass,
            stable: head.stable,
            state: state_name(head.state).to_owned(),
            at_rest: head.at_rest(),
            keyframe: head.keyframe,
            skipped: head.skipped,
            tools: head.tools.iter().map(tool_state).collect(),
            mass,
            obstacle,
        })
    }
}

#[pymethods]
impl Frame {
    fn __repr__(&self) -> String {
        format!(
            "clay.Frame(step={}, state={:?}, total_mass={}, keyframe={})",
            self.step, self.state, self.total_mass, self.keyframe
        )
    }
}

fn tool_state(t: &pb::ToolState) -> (u32, (i64, i64, i64)) {
    let p = t.position.unwrap_or_default();
    (t.id, (p.x, p.y, p.z))
}

fn state_name(s: i32) -> &'static str {
    match pb::SessionState::try_from(s).unwrap_or_default() {
        pb::SessionState::Running => "running",
        pb::SessionState::Stable => "stable",
        pb::SessionState::Capped => "capped",
        pb::SessionState::Failed => "failed",
        _ => "unspecified",
    }
}

/// A session's state (`Session.info`, `undo`, `redo`, `Client.list`).
#[pyclass(module = "clay", frozen, get_all)]
pub struct SessionInfo {
    pub session_id: String,
    /// x, y[, z].
    pub sides: Vec<u32>,
    pub rule: String,
    pub threshold: u32,
    pub threads: u32,
    /// Steps 0 .. step have run.
    pub step: u64,
    pub stable: bool,
    /// "running", "stable", "capped" or "failed".
    pub state: String,
    pub total_mass: u64,
    pub tools: Vec<(u32, (i64, i64, i64))>,
    pub viewers: u32,
    pub history_len: u64,
    pub undo_len: u64,
    pub redo_len: u64,
    pub run_steps: u64,
    pub run_cap: u64,
    pub failure: String,
    /// What the caller's credential allows: "viewer", "owner" or "admin".
    pub role: String,
    /// On a replica, for a session another replica steps: that one.
    pub holder: String,
    /// Who created it (`key:NAME`, `cert:SUBJECT`, `addr:IP`); shown to
    /// the admin only, empty otherwise.
    pub creator: String,
    /// In memory now (false: hibernated; the next call brings it back).
    pub resident: bool,
    /// When a call last named it (Unix milliseconds).
    pub last_used_unix_ms: u64,
}

impl From<pb::SessionInfo> for SessionInfo {
    fn from(i: pb::SessionInfo) -> SessionInfo {
        let params = i.params.unwrap_or_default();
        let rule = pb::Rule::try_from(params.rule).unwrap_or_default();
        SessionInfo {
            session_id: i.session_id,
            sides: i.sides,
            rule: rule.as_str_name().trim_start_matches("RULE_").to_ascii_lowercase(),
            threshold: params.threshold,
            threads: i.threads,
            step: i.step,
            stable: i.stable,
            state: state_name(i.state).to_owned(),
            total_mass: i.total_mass,
            tools: i.tools.iter().map(tool_state).collect(),
            viewers: i.viewers,
            history_len: i.history_len,
            undo_len: i.undo_len,
            redo_len: i.redo_len,
            run_steps: i.run_steps,
            run_cap: i.run_cap,
            failure: i.failure,
            role: match pb::Role::try_from(i.caller_role).unwrap_or_default() {
                pb::Role::Viewer => "viewer",
                pb::Role::Owner => "owner",
                pb::Role::Admin => "admin",
                _ => "none",
            }
            .to_owned(),
            holder: i.holder,
            creator: i.creator,
            resident: i.resident,
            last_used_unix_ms: i.last_used_unix_ms,
        }
    }
}

#[pymethods]
impl SessionInfo {
    fn __repr__(&self) -> String {
        format!(
            "clay.SessionInfo(session_id={:?}, sides={:?}, rule={:?}, step={}, state={:?}, total_mass={}, history_len={})",
            self.session_id, self.sides, self.rule, self.step, self.state, self.total_mass, self.history_len
        )
    }
}

/// A command's acknowledgement.
#[pyclass(module = "clay", frozen, get_all)]
pub struct Ack {
    pub command_id: u64,
    /// The step the command landed at.
    pub step: u64,
    pub refused: bool,
    pub reason: String,
    pub unit_moves: u64,
    pub mass_delta: i64,
    pub settle_steps: u64,
    pub stable: bool,
    /// The key was applied before: this is that application's ack.
    pub duplicate: bool,
}

impl From<&pb::Ack> for Ack {
    fn from(a: &pb::Ack) -> Ack {
        Ack {
            command_id: a.command_id,
            step: a.step,
            refused: a.refused,
            reason: a.reason.clone(),
            unit_moves: a.unit_moves,
            mass_delta: a.mass_delta,
            settle_steps: a.settle_steps,
            stable: a.stable,
            duplicate: a.duplicate,
        }
    }
}

#[pymethods]
impl Ack {
    fn __repr__(&self) -> String {
        format!(
            "clay.Ack(command_id={}, step={}, refused={}, unit_moves={}, settle_steps={}, stable={}, duplicate={})",
            self.command_id, self.step, self.refused, self.unit_moves, self.settle_steps, self.stable, self.duplicate
        )
    }
}

/// One operation of a session's history: its seq, the step before which
/// it landed, whether it is undone, the `command_id` and
/// `idempotency_key` it was sent with (the key "" when it had none), and
/// the command (`kind`: "unit_move", "move", "place", "remove", "deposit",
/// "carve"; `command`: its fields).
#[pyclass(module = "clay", frozen, get_all)]
pub struct HistoryEntry {
    pub seq: u64,
    pub step: u64,
    pub undone: bool,
    pub command_id: u64,
    pub idempotency_key: String,
    pub kind: String,
    pub command: Py<PyDict>,
}

impl HistoryEntry {
    fn new(py: Python<'_>, e: pb::HistoryEntry) -> PyResult<HistoryEntry> {
        use pb::tool_command::Command;
        let d = PyDict::new(py);
        let shape_py = |s: &Option<pb::Shape>| -> PyResult<Py<PyAny>> {
            Ok(match s.as_ref().and_then(|s| s.kind.as_ref()) {
                Some(pb::shape::Kind::Box(b)) => {
                    let (m, z) = (b.min.unwrap_or_default(), b.size.unwrap_or_default());
                    ("box", (m.x, m.y, m.z), (z.x, z.y, z.z)).into_pyobject(py)?.into_any().unbind()
                }
                Some(pb::shape::Kind::Sphere(s)) => {
                    let c = s.center.unwrap_or_default();
                    ("sphere", (c.x, c.y, c.z), s.radius).into_pyobject(py)?.into_any().unbind()
                }
                Some(pb::shape::Kind::Cylinder(c)) => {
                    let p = c.center.unwrap_or_default();
                    ("cylinder", c.axis, (p.x, p.y, p.z), c.radius, c.length).into_pyobject(py)?.into_any().unbind()
                }
                None => py.None(),
            })
        };
        let kind = match e.command.as_ref().and_then(|c| c.command.as_ref()) {
            Some(Command::UnitMove(m)) => {
                d.set_item("tool", m.tool)?;
                d.set_item("axis", m.axis)?;
                d.set_item("positive", m.positive)?;
                "unit_move"
            }
            Some(Command::Move(m)) => {
                d.set_item("tool", m.tool)?;
                d.set_item("path", m.path.iter().map(|p| (p.x, p.y, p.z)).collect::<Vec<_>>())?;
                "move"
            }
            Some(Command::Place(p)) => {
                d.set_item("tool", p.tool)?;
                d.set_item("shape", shape_py(&p.shape)?)?;
                "place"
            }
            Some(Command::Remove(r)) => {
                d.set_item("tool", r.tool)?;
                "remove"
            }
            Some(Command::Deposit(dep)) => {
                d.set_item("shape", shape_py(&dep.shape)?)?;
                d.set_item("amount", dep.amount)?;
                "deposit"
            }
            Some(Command::Carve(c)) => {
                d.set_item("shape", shape_py(&c.shape)?)?;
                "carve"
            }
            None => "none",
        };
        Ok(HistoryEntry {
            seq: e.seq,
            step: e.step,
            undone: e.undone,
            command_id: e.command_id,
            idempotency_key: e.idempotency_key,
            kind: kind.to_owned(),
            command: d.unbind(),
        })
    }
}

#[pymethods]
impl HistoryEntry {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "clay.HistoryEntry(seq={}, step={}, undone={}, kind={:?}, command={})",
            self.seq,
            self.step,
            self.undone,
            self.kind,
            self.command.bind(py).repr().map(|r| r.to_string()).unwrap_or_default()
        )
    }
}
