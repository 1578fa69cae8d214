//! Unary RPCs: lifecycle, authentication, bad input, health, reflection.

use clay_proto::v1 as pb;
use clay_server::config::TransportConfig;
use clay_server::{Limits, ServerConfig};
use tonic::Code;

use crate::{TestServer, authed, create_press, export, params, press_down, replay_press, same_state};

#[tokio::test]
async fn session_lifecycle() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let created = create_press(&mut c, 32, 2).await;
    let info = created.info.unwrap();
    assert_eq!(info.sides, vec![32, 32]);
    assert_eq!(info.total_mass, 10 * 16 * 50);
    assert_eq!(info.tools.len(), 1);
    let got = c
        .get_session(authed(pb::GetSessionRequest { session_id: created.session_id.clone() }, &created.viewer_token))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(got.session_id, created.session_id);
    assert_eq!(got.threads, 2);
    // Listing needs a credential, and shows only the sessions it opens.
    let e = c.list_sessions(pb::ListSessionsRequest::default()).await.unwrap_err();
    assert_eq!(e.code(), Code::Unauthenticated);
    let list =
        c.list_sessions(authed(pb::ListSessionsRequest::default(), &created.viewer_token)).await.unwrap().into_inner();
    assert_eq!(list.sessions.len(), 1);
    let stranger =
        c.list_sessions(authed(pb::ListSessionsRequest::default(), "not-a-token")).await.unwrap().into_inner();
    assert!(stranger.sessions.is_empty());
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: created.session_id.clone() }, &created.owner_token))
        .await
        .unwrap();
    let err = c
        .get_session(authed(pb::GetSessionRequest { session_id: created.session_id.clone() }, &created.owner_token))
        .await
        .unwrap_err();
    assert_eq!(err.code(), Code::NotFound);
    assert!(
        c.list_sessions(authed(pb::ListSessionsRequest::default(), &created.owner_token))
            .await
            .unwrap()
            .into_inner()
            .sessions
            .is_empty()
    );
    server.shutdown().await;
}

#[tokio::test]
async fn batched_strokes_replay_bit_for_bit_on_the_core() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let created = create_press(&mut c, 48, 3).await;
    let id = created.session_id.clone();
    let commands: Vec<pb::ToolCommand> =
        (0..10).map(|k| press_down(&id, k, if k % 3 == 0 { 100_000 } else { 0 })).collect();
    let acks = c
        .apply_strokes(authed(pb::ApplyStrokesRequest { session_id: id.clone(), commands }, &created.owner_token))
        .await
        .unwrap()
        .into_inner()
        .acks;
    assert_eq!(acks.len(), 10);
    assert!(acks.iter().all(|a| !a.refused && a.unit_moves == 1), "{acks:?}");
    assert!(acks.windows(2).all(|w| w[0].step <= w[1].step));
    let run = c
        .run_until_stable(authed(
            pb::RunUntilStableRequest { session_id: id.clone(), max_steps: 0 },
            &created.owner_token,
        ))
        .await
        .unwrap()
        .into_inner();
    assert!(run.stable);
    let state = export(&mut c, &id, &created.viewer_token).await;
    // The same history, run on the sequential core.
    let scene = replay_press(48, &acks, run.step);
    assert!(same_state(&state, scene.lattice()), "server state equals the core's replay of its history");
    assert_eq!(state.total_mass(), 16 * 24 * 50);
    server.shutdown().await;
}

#[tokio::test]
async fn authentication_is_enforced() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 16, 1).await;
    let get = |token: Option<&str>| {
        let msg = pb::GetSessionRequest { session_id: s.session_id.clone() };
        match token {
            Some(t) => authed(msg, t),
            None => tonic::Request::new(msg),
        }
    };
    assert_eq!(c.get_session(get(None)).await.unwrap_err().code(), Code::Unauthenticated);
    assert_eq!(c.get_session(get(Some("nonsense"))).await.unwrap_err().code(), Code::Unauthenticated);
    let other = create_press(&mut c, 16, 1).await;
    assert_eq!(
        c.get_session(get(Some(&other.owner_token))).await.unwrap_err().code(),
        Code::Unauthenticated,
        "tokens are per session"
    );
    let apply =
        pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: vec![press_down(&s.session_id, 1, 0)] };
    let err = c.apply_strokes(authed(apply.clone(), &s.viewer_token)).await.unwrap_err();
    assert_eq!(err.code(), Code::PermissionDenied);
    let err = c
        .delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.viewer_token))
        .await
        .unwrap_err();
    assert_eq!(err.code(), Code::PermissionDenied);
    assert!(c.apply_strokes(authed(apply, &s.owner_token)).await.is_ok());
    server.shutdown().await;
}

#[tokio::test]
async fn bad_input_gets_the_right_status_and_changes_nothing() {
    let limits =
        Limits { max_sessions: 3, max_cells_per_session: 100 * 100, max_threads_per_session: 4, ..Limits::default() };
    let server = TestServer::start(ServerConfig { limits, ..ServerConfig::default() }).await;
    let mut c = server.client().await;
    let create = |p: Option<pb::Params>, threads: u32, initial: pb::create_session_request::Initial| {
        pb::CreateSessionRequest { params: p, threads, initial: Some(initial) }
    };
    let scen = |name: &str, size: u32| {
        pb::create_session_request::Initial::Scenario(pb::ScenarioInit { name: name.into(), size, m0: 0 })
    };
    let expect = |r: Result<tonic::Response<pb::CreateSessionResponse>, tonic::Status>, code: Code, needle: &str| {
        let e = r.unwrap_err();
        assert_eq!(e.code(), code, "{}", e.message());
        assert!(e.message().contains(needle), "{needle:?} not in {:?}", e.message());
    };
    expect(
        c.create_session(create(params(pb::Rule::Unspecified, 100), 1, scen("press2d", 32))).await,
        Code::InvalidArgument,
        "params.rule",
    );
    expect(c.create_session(create(None, 1, scen("press2d", 32))).await, Code::InvalidArgument, "params");
    let mut bad_alpha = params(pb::Rule::Arata, 100);
    bad_alpha.as_mut().unwrap().alpha = 1.5;
    expect(c.create_session(create(bad_alpha, 1, scen("press2d", 32))).await, Code::InvalidArgument, "params.alpha");
    expect(
        c.create_session(create(params(pb::Rule::Bingham, 100), 1, scen("press9d", 32))).await,
        Code::InvalidArgument,
        "scenario.name",
    );
    expect(
        c.create_session(create(params(pb::Rule::Bingham, 100), 1, scen("press2d", 4))).await,
        Code::InvalidArgument,
        "size",
    );
    expect(
        c.create_session(create(params(pb::Rule::Bingham, 100), 1, scen("press2d", 512))).await,
        Code::ResourceExhausted,
        "limit",
    );
    expect(
        c.create_session(create(params(pb::Rule::Bingham, 100), 9, scen("press2d", 32))).await,
        Code::ResourceExhausted,
        "threads",
    );
    let empty = |sides: Vec<u32>| pb::create_session_request::Initial::Empty(pb::EmptyInit { sides });
    expect(
        c.create_session(create(params(pb::Rule::Bingham, 100), 1, empty(vec![0, 5]))).await,
        Code::InvalidArgument,
        "empty.sides",
    );
    let npz = pb::create_session_request::Initial::Npz(b"not an npz".to_vec());
    expect(c.create_session(create(params(pb::Rule::Bingham, 100), 1, npz)).await, Code::InvalidArgument, "npz");
    let err = c.get_session(authed(pb::GetSessionRequest { session_id: "nope".into() }, "x")).await.unwrap_err();
    assert_eq!(err.code(), Code::NotFound);
    // Refused operations: acknowledged as refused, state untouched.
    let s = create_press(&mut c, 32, 2).await;
    let before = c
        .get_session(authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.owner_token))
        .await
        .unwrap()
        .into_inner();
    let state_before = export(&mut c, &s.session_id, &s.owner_token).await;
    use pb::tool_command::Command as C;
    let cmd = |command: C| pb::ToolCommand {
        session_id: s.session_id.clone(),
        command_id: 7,
        command: Some(command),
        settle_max_steps: 0,
        ..Default::default()
    };
    let on_clay = C::Place(pb::PlaceTool {
        tool: 1,
        shape: Some(pb::Shape {
            kind: Some(pb::shape::Kind::Sphere(pb::SphereShape {
                center: Some(pb::Point { x: 16, y: 2, z: 0 }),
                radius: 1,
            })),
        }),
    });
    let commands = vec![
        cmd(on_clay),
        cmd(C::Place(pb::PlaceTool { tool: 2, shape: None })),
        cmd(C::UnitMove(pb::UnitMove { tool: 5, axis: 0, positive: true })),
        cmd(C::Move(pb::MoveTool { tool: 0, path: vec![pb::Point { x: 1 << 40, y: 0, z: 0 }] })),
        cmd(C::Deposit(pb::Deposit {
            shape: Some(pb::Shape {
                kind: Some(pb::shape::Kind::Box(pb::BoxShape {
                    min: Some(pb::Point::default()),
                    size: Some(pb::Point { x: 32, y: 32, z: 1 }),
                })),
            }),
            amount: u32::MAX,
        })),
        pb::ToolCommand {
            session_id: s.session_id.clone(),
            command_id: 8,
            command: None,
            settle_max_steps: 0,
            ..Default::default()
        },
    ];
    let acks = c
        .apply_strokes(authed(pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands }, &s.owner_token))
        .await
        .unwrap()
        .into_inner()
        .acks;
    let reasons: Vec<&str> = acks.iter().map(|a| a.reason.as_str()).collect();
    assert!(acks.iter().all(|a| a.refused), "{reasons:?}");
    for (ack, needle) in acks.iter().zip(["holds clay", "place.shape", "no tool 5", "path", "exceeds", "command"]) {
        assert!(ack.reason.contains(needle), "{needle:?} not in {:?}", ack.reason);
    }
    let after = c
        .get_session(authed(pb::GetSessionRequest { session_id: s.session_id.clone() }, &s.owner_token))
        .await
        .unwrap()
        .into_inner();
    assert_eq!(after.history_len, before.history_len, "refused operations are not recorded");
    assert_eq!(after.total_mass, before.total_mass);
    assert!(
        same_state(&export(&mut c, &s.session_id, &s.owner_token).await, &state_before),
        "refused operations change nothing"
    );
    // Too many sessions.
    create_press(&mut c, 16, 1).await;
    create_press(&mut c, 16, 1).await;
    let r = c.create_session(create(params(pb::Rule::Bingham, 100), 1, scen("press2d", 16))).await;
    expect(r, Code::ResourceExhausted, "sessions");
    server.shutdown().await;
}

#[tokio::test]
async fn health_and_reflection_answer() {
    use tokio_stream::StreamExt;
    use tonic_health::pb::health_client::HealthClient;
    use tonic_health::pb::{HealthCheckRequest, health_check_response::ServingStatus};
    use tonic_reflection::pb::v1::server_reflection_client::ServerReflectionClient;
    use tonic_reflection::pb::v1::{
        ServerReflectionRequest, server_reflection_request::MessageRequest, server_reflection_response::MessageResponse,
    };
    let server = TestServer::start(ServerConfig::default()).await;
    let _ = server.client().await;
    let mut health = HealthClient::new(server.channel().await);
    let status = health.check(HealthCheckRequest { service: "clay.v1.Clay".into() }).await.unwrap().into_inner().status;
    assert_eq!(status, ServingStatus::Serving as i32);
    let mut reflection = ServerReflectionClient::new(server.channel().await);
    let req = ServerReflectionRequest {
        host: String::new(),
        message_request: Some(MessageRequest::ListServices(String::new())),
    };
    let mut replies = reflection.server_reflection_info(tokio_stream::iter(vec![req])).await.unwrap().into_inner();
    let reply = replies.next().await.unwrap().unwrap();
    let Some(MessageResponse::ListServicesResponse(list)) = reply.message_response else { panic!("{reply:?}") };
    let names: Vec<String> = list.service.into_iter().map(|s| s.name).collect();
    assert!(
        names.contains(&"clay.v1.Clay".to_string()) && names.contains(&"grpc.health.v1.Health".to_string()),
        "{names:?}"
    );
    // The older v1alpha protocol (grpcio-reflection, Postman, Evans) too.
    {
        use tonic_reflection::pb::v1alpha::server_reflection_client::ServerReflectionClient;
        use tonic_reflection::pb::v1alpha::{
            ServerReflectionRequest, server_reflection_request::MessageRequest,
            server_reflection_response::MessageResponse,
        };
        let mut reflection = ServerReflectionClient::new(server.channel().await);
        let req = ServerReflectionRequest {
            host: String::new(),
            message_request: Some(MessageRequest::ListServices(String::new())),
        };
        let mut replies = reflection.server_reflection_info(tokio_stream::iter(vec![req])).await.unwrap().into_inner();
        let reply = replies.next().await.unwrap().unwrap();
        let Some(MessageResponse::ListServicesResponse(list)) = reply.message_response else { panic!("{reply:?}") };
        assert!(list.service.iter().any(|s| s.name == "clay.v1.Clay"), "{list:?}");
    }
    server.shutdown().await;
}

/// A browser's gRPC-web call: HTTP/1.1, `application/grpc-web+proto`, the
/// status in a trailer frame inside the body.
#[tokio::test]
async fn grpc_web_is_accepted() {
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 16, 1).await;
    let text = grpc_web_list(server.addr, &s.viewer_token, None).await;
    assert!(text.starts_with("http/1.1 200"), "{text}");
    assert!(text.contains("application/grpc-web"), "{text}");
    assert!(text.contains("grpc-status:0") || text.contains("grpc-status: 0"), "{text}");
    server.shutdown().await;
}

/// A gRPC-web ListSessions over raw HTTP/1.1, as a browser sends it.
async fn grpc_web_list(addr: std::net::SocketAddr, token: &str, origin: Option<&str>) -> String {
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let mut sock = tokio::net::TcpStream::connect(addr).await.unwrap();
    // ListSessionsRequest is empty: a 5-byte frame header with length 0.
    let body = [0u8, 0, 0, 0, 0];
    let origin = origin.map(|o| format!("origin: {o}\r\n")).unwrap_or_default();
    let head = format!(
        "POST /clay.v1.Clay/ListSessions HTTP/1.1\r\nhost: {addr}\r\n{origin}authorization: Bearer {token}\r\ncontent-type: application/grpc-web+proto\r\nx-grpc-web: 1\r\ncontent-length: {}\r\nconnection: close\r\n\r\n",
        body.len()
    );
    sock.write_all(head.as_bytes()).await.unwrap();
    sock.write_all(&body).await.unwrap();
    let mut reply = Vec::new();
    tokio::time::timeout(std::time::Duration::from_secs(10), sock.read_to_end(&mut reply)).await.unwrap().unwrap();
    String::from_utf8_lossy(&reply).to_lowercase()
}

/// CORS: same-origin only by default; an allowed origin gets its grant.
#[tokio::test]
async fn grpc_web_from_another_origin_needs_an_allowed_origin() {
    let allowed = "http://viewer.example";
    let transport = TransportConfig { cors_origins: vec![allowed.into()], ..TransportConfig::default() };
    let config = ServerConfig { transport, ..ServerConfig::default() };
    let server = TestServer::start(config).await;
    let mut c = server.client().await;
    let s = create_press(&mut c, 16, 1).await;
    let granted = grpc_web_list(server.addr, &s.viewer_token, Some(allowed)).await;
    assert!(granted.contains(&format!("access-control-allow-origin: {allowed}")), "{granted}");
    let other = grpc_web_list(server.addr, &s.viewer_token, Some("http://evil.example")).await;
    assert!(!other.contains("access-control-allow-origin"), "{other}");
    server.shutdown().await;
    let default = TestServer::start(ServerConfig::default()).await;
    let mut c = default.client().await;
    let s = create_press(&mut c, 16, 1).await;
    let none = grpc_web_list(default.addr, &s.viewer_token, Some(allowed)).await;
    assert!(!none.contains("access-control-allow-origin"), "{none}");
    default.shutdown().await;
}

/// The real binary: serves, answers health, drains and exits 0 on SIGTERM.
#[tokio::test]
async fn clayd_drains_and_exits_on_sigterm() {
    use tonic_health::pb::HealthCheckRequest;
    use tonic_health::pb::health_client::HealthClient;
    let crate::Clayd { mut child, addr, .. } = crate::Clayd::spawn(&["--drain-seconds", "5"]).await;
    let channel = tonic::transport::Channel::from_shared(format!("http://{addr}")).unwrap().connect().await.unwrap();
    let status = HealthClient::new(channel)
        .check(HealthCheckRequest { service: String::new() })
        .await
        .unwrap()
        .into_inner()
        .status;
    assert_eq!(status, 1, "SERVING");
    let pid = child.id().unwrap().to_string();
    assert!(std::process::Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
    let exit = tokio::time::timeout(std::time::Duration::from_secs(15), child.wait())
        .await
        .expect("exits after draining")
        .unwrap();
    assert!(exit.success(), "{exit:?}");
}

#[tokio::test]
async fn uploads_are_checked_against_the_cell_limit_before_decoding() {
    let limits = Limits { max_cells_per_session: 64 * 64, ..Limits::default() };
    let server = TestServer::start(ServerConfig { limits, ..ServerConfig::default() }).await;
    let mut c = server.client().await;
    let big = clay_core::npz::to_bytes(&clay_core::Lattice::new(clay_core::Dims::new2(512, 512).unwrap())).unwrap();
    let req = |npz: Vec<u8>| pb::CreateSessionRequest {
        // T above every mass: the uploaded state is already stable.
        params: params(pb::Rule::Prorata, 100),
        threads: 1,
        initial: Some(pb::create_session_request::Initial::Npz(npz)),
    };
    let e = c.create_session(req(big)).await.unwrap_err();
    assert_eq!(e.code(), Code::ResourceExhausted);
    assert!(e.message().contains("npz") && e.message().contains("cells"), "{}", e.message());
    let mut small = clay_core::Lattice::new(clay_core::Dims::new2(32, 16).unwrap());
    small.set_mass([3, 4, 0], 77).unwrap();
    let ok = c.create_session(req(clay_core::npz::to_bytes(&small).unwrap())).await.unwrap().into_inner();
    assert_eq!(ok.info.unwrap().total_mass, 77);
    let back = export(&mut c, &ok.session_id, &ok.viewer_token).await;
    assert!(same_state(&back, &small));
    server.shutdown().await;
}

/// Export formats over gRPC: the same bytes as `clay_export` gives for the
/// exported state; meshes need 3D; re-uploading an npz export restores its
/// tools as tools.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn exports_come_in_every_format_and_keep_tools() {
    use tokio_stream::StreamExt;
    let server = TestServer::start(ServerConfig::default()).await;
    let mut c = server.client().await;
    let cube =
        crate::create(&mut c, params(pb::Rule::Bingham, 100), 2, crate::scenario("cube-big-plate", 12)).await.unwrap();
    let client = c.clone();
    let fetch = |format: pb::ExportFormat, id: String, token: String| {
        let mut c = client.clone();
        async move {
            let req = pb::ExportRequest { session_id: id, format: format as i32, level: 0 };
            let mut stream = c.export(authed(req, &token)).await?.into_inner();
            let mut bytes = Vec::new();
            while let Some(chunk) = stream.next().await {
                bytes.extend_from_slice(&chunk?.data);
            }
            Ok::<_, tonic::Status>(bytes)
        }
    };
    let npz = fetch(pb::ExportFormat::Npz, cube.session_id.clone(), cube.viewer_token.clone()).await.unwrap();
    let scene = clay_core::npz::from_bytes(&npz).unwrap().into_scene().unwrap();
    assert_eq!(scene.tools().count(), 1, "the plate is a tool, not a wall");
    for (format, name) in [
        (pb::ExportFormat::Png, clay_export::Format::Png),
        (pb::ExportFormat::Vti, clay_export::Format::Vti),
        (pb::ExportFormat::Stl, clay_export::Format::Stl),
        (pb::ExportFormat::Obj, clay_export::Format::Obj),
        (pb::ExportFormat::Ply, clay_export::Format::Ply),
    ] {
        let got = fetch(format, cube.session_id.clone(), cube.viewer_token.clone()).await.unwrap();
        let want = clay_export::export(&scene, name, &clay_export::ExportOptions::new(100)).unwrap();
        assert_eq!(got, want, "{name}");
    }
    // A re-upload of the export continues with the plate as a tool.
    let again = crate::create(&mut c, params(pb::Rule::Bingham, 100), 1, pb::create_session_request::Initial::Npz(npz))
        .await
        .unwrap();
    assert_eq!(again.info.unwrap().tools.len(), 1);
    let flat = create_press(&mut c, 16, 1).await;
    let e = fetch(pb::ExportFormat::Stl, flat.session_id.clone(), flat.viewer_token.clone()).await.unwrap_err();
    assert_eq!(e.code(), Code::InvalidArgument, "{e:?}");
    server.shutdown().await;
}
