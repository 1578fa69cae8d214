//! `clay demo`: the whole loop on loopback. It starts `clayd` in process
//! (`clay_server::serve`, the one use of the server crate by the CLI),
//! creates a press2d session, presses the plate through a `Stroke` stream
//! paced like a hand, writes every frame a viewer receives as a PNG, and
//! exports the final state.

use std::path::PathBuf;
use std::time::Duration;

use anyhow::{Context, Result};
use clap::Args;
use clay_client::command::{authed, params, press, scenario};
use clay_client::frames::Assembler;
use clay_client::{ClientTls, connect_with, pb};
use indicatif::{ProgressBar, ProgressStyle};
use tokio_stream::StreamExt;

use crate::args::runtime;
use crate::picture::write_grid;

#[derive(Args)]
pub(crate) struct DemoArgs {
    /// Folder for the frames (PNG) and the final state.
    #[arg(long, default_value = "out/demo")]
    out: PathBuf,
    #[arg(long, default_value_t = 128)]
    size: u32,
    /// Unit moves of the plate.
    #[arg(long, default_value_t = 24)]
    moves: u64,
    #[arg(long, default_value_t = 2)]
    threads: u32,
    /// Serve the demo's clayd over TLS with this certificate (PEM; its
    /// names must include 127.0.0.1) and `--tls-key`, and call it with
    /// `https://`, trusting `--ca-cert`.
    #[arg(long, requires_all = ["tls_key", "ca_cert"])]
    tls_cert: Option<PathBuf>,
    #[arg(long, requires = "tls_cert")]
    tls_key: Option<PathBuf>,
    #[arg(long, requires = "tls_cert")]
    ca_cert: Option<PathBuf>,
}

pub(crate) fn run(a: DemoArgs) -> Result<()> {
    runtime()?.block_on(demo(a))
}

async fn demo(a: DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
    let addr = listener.local_addr()?;
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let mut config = clay_server::ServerConfig::default();
    config.security.tls = a.tls_cert.clone().zip(a.tls_key.clone()).map(|(cert, key)| clay_server::config::TlsFiles {
        cert,
        key,
        client_ca: None,
    });
    let tls = a.ca_cert.as_deref().map(|ca| ClientTls::from_files(Some(ca), None, None)).transpose()?;
    let server = tokio::spawn(clay_server::serve(listener, config, async {
        let _ = stopped.await;
    }));
    let url = format!("{}://{addr}", if tls.is_some() { "https" } else { "http" });
    println!("clayd on {url}");
    let mut c = connect_with(&url, tls.as_ref()).await?;
    let s = c
        .create_session(pb::CreateSessionRequest {
            params: Some(params(pb::Rule::Bingham, 100)),
            threads: a.threads,
            initial: Some(scenario("press2d", a.size)),
        })
        .await?
        .into_inner();
    println!("session {} ({}² press2d, bingham, {} threads)", s.session_id, a.size, a.threads);
    let mut viewer = c.clone();
    let (sid, vtok, out) = (s.session_id.clone(), s.viewer_token.clone(), a.out.clone());
    let watcher = tokio::spawn(async move {
        let req = pb::WatchRequest { session_id: sid, max_fps: 20.0, slice: None, downsample: 0 };
        let mut frames = viewer.watch(authed(req, &vtok)?).await?.into_inner();
        let mut frame_grid = Assembler::new();
        let (mut n, mut bytes, mut key_bytes) = (0u64, 0usize, 0usize);
        while let Some(frame) = frames.next().await {
            let Ok(frame) = frame else { break };
            let Some(head) = frame_grid.push(&frame)? else { continue };
            if head.keyframe {
                key_bytes = head.bytes;
            } else {
                bytes += head.bytes;
            }
            let g = frame_grid.grid().expect("a whole frame has a grid");
            write_grid(g, 100, &format!("press2d, step {}", head.step), &out.join(format!("frame-{n:04}.png")))?;
            n += 1;
        }
        anyhow::Ok((n, bytes, key_bytes))
    });
    let bar = ProgressBar::new(a.moves).with_style(
        ProgressStyle::with_template("pressing [{bar:30}] {pos}/{len} moves").expect("static").progress_chars("=> "),
    );
    // Paced like a hand on a plate, so that the viewer sees every move.
    let (tx, rx) = tokio::sync::mpsc::channel(4);
    let (sid, moves) = (s.session_id.clone(), a.moves);
    tokio::spawn(async move {
        for k in 0..moves {
            if tx.send(press(&sid, k, 1, true, clay_core::defaults::MAX_STEPS)).await.is_err() {
                return;
            }
            tokio::time::sleep(Duration::from_millis(60)).await;
        }
    });
    let mut acks =
        c.stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token)?).await?.into_inner();
    let (mut done, mut steps) = (0, 0);
    while let Some(ack) = acks.next().await {
        let ack = ack?;
        if ack.refused {
            bar.println(format!("move {} refused: {}", ack.command_id, ack.reason));
            break;
        }
        done += 1;
        steps += ack.settle_steps;
        bar.inc(1);
    }
    bar.finish_and_clear();
    // Let the viewer catch the final state, then end the session.
    tokio::time::sleep(Duration::from_millis(300)).await;
    let export = pb::ExportRequest { session_id: s.session_id.clone(), ..Default::default() };
    let stream = c.export(authed(export, &s.owner_token)?).await?.into_inner();
    let bytes = clay_client::export::read_chunks(stream).await?;
    std::fs::write(a.out.join("final.npz"), &bytes)?;
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.owner_token)?).await?;
    let (frames, delta_bytes, key_bytes) = watcher.await??;
    let _ = stop.send(());
    server.await??;
    println!("pressed {done} unit moves ({steps} steps to stability in all) through gRPC");
    println!(
        "received {frames} frames; keyframe {key_bytes} B, deltas {:.0} B on average ({:.1}% of a keyframe)",
        delta_bytes as f64 / (frames.saturating_sub(1)).max(1) as f64,
        100.0 * delta_bytes as f64 / (frames.saturating_sub(1)).max(1) as f64 / key_bytes.max(1) as f64
    );
    println!("wrote {} frame PNGs and final.npz to {}", frames, a.out.display());
    Ok(())
}
