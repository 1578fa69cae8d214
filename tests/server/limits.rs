//! Messages cut by their encoded size (issue 20, item 5): a full-volume
//! watch of a 256³ session (84 MB of cells a frame) goes out under the
//! default 64 MiB message limit, as two messages each within it, and
//! assembles into the session's state.

use clay_client::frames::Assembler;
use clay_proto::v1 as pb;
use clay_server::ServerConfig;
use tokio_stream::StreamExt;

use crate::{TestServer, authed, params};

#[tokio::test]
async fn a_full_volume_watch_of_256_cubed_fits_the_default_message_limit() {
    let config = ServerConfig::default();
    let limit = config.transport.max_message_bytes;
    let server = TestServer::start(config).await;
    // The client's own decoding limit is the server's: a message over it
    // would fail here as it did in the field.
    let mut c = server.client().await.max_decoding_message_size(limit);
    let s = c
        .create_session(pb::CreateSessionRequest {
            params: params(pb::Rule::Sorted, 100),
            threads: 2,
            initial: Some(pb::create_session_request::Initial::Empty(pb::EmptyInit { sides: vec![256, 256, 256] })),
        })
        .await
        .unwrap()
        .into_inner();
    // Some clay, so that the frame has something to say.
    let deposit = pb::ToolCommand {
        session_id: s.session_id.clone(),
        command: Some(pb::tool_command::Command::Deposit(pb::Deposit {
            shape: Some(clay_client::command::box_shape([100, 100, 0], [56, 56, 40])),
            amount: 60,
        })),
        settle_max_steps: 100_000,
        ..Default::default()
    };
    let acks = c
        .apply_strokes(authed(
            pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: vec![deposit] },
            &s.owner_token,
        ))
        .await
        .unwrap()
        .into_inner();
    assert!(acks.acks[0].stable && !acks.acks[0].refused, "{:?}", acks.acks[0]);
    let watch = pb::WatchRequest {
        session_id: s.session_id.clone(),
        max_fps: 30.0,
        slice: Some(pb::SliceSpec { full_volume: true, axis: 0, index: None }),
        downsample: 0,
    };
    let mut frames = c.watch(authed(watch, &s.viewer_token)).await.unwrap().into_inner();
    let mut assembler = Assembler::new();
    let mut messages = 0;
    let head = loop {
        let msg = frames.next().await.expect("a whole keyframe").expect("every message within the limit");
        assert!(clay_proto::size::encoded_len(&msg) <= limit);
        messages += 1;
        if let Some(head) = assembler.push(&msg).unwrap() {
            break head;
        }
    };
    assert!(head.keyframe && messages >= 2, "{messages} messages");
    let grid = assembler.grid().unwrap();
    assert_eq!((grid.width, grid.height), (256, 256 * 256));
    assert_eq!(grid.total_mass(), 56 * 56 * 40 * 60);
    assert_eq!(head.total_mass, 56 * 56 * 40 * 60);
    server.shutdown().await;
}
