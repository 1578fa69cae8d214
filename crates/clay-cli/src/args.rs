//! Command-line pieces more than one subcommand takes: the automaton's
//! parameters, a state file in and out, the size limit on state files
//! read, the engine's worker pool, and the runtime of the gRPC commands.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use clay_core::{AlphaQ16, Params, Rule, npz};
use clay_engine::{Pool, PoolConfig};

/// The automaton's parameters as typed on the command line.
#[derive(Args, Clone)]
pub(crate) struct RuleArgs {
    /// Redistribution rule: arata, bingham, sorted or prorata (or 0..3).
    #[arg(long)]
    rule: String,
    /// Threshold T: cells above it are donors.
    #[arg(long)]
    threshold: u32,
    /// Alpha of Arata's rule, a real number mapped to Q16.
    #[arg(long, default_value_t = clay_core::defaults::ALPHA)]
    alpha: f64,
    /// Seed of the remainder placement.
    #[arg(long, default_value_t = clay_core::defaults::SEED)]
    seed: u64,
}

impl RuleArgs {
    pub(crate) fn params(&self) -> Result<Params> {
        Ok(Params::new(self.rule.parse()?, self.threshold)
            .with_alpha(AlphaQ16::from_real(self.alpha)?)
            .with_seed(self.seed))
    }
}

/// A state file in, a state file out, from step J on P threads.
#[derive(Args)]
pub(crate) struct IoArgs {
    /// Input state (.npz with `mass` and optional `obstacle`).
    #[arg(long = "in")]
    pub(crate) input: PathBuf,
    /// Output state.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// First step index J (its parity picks the block offset).
    #[arg(long, default_value_t = 0)]
    pub(crate) start_step: u64,
    /// Worker threads P.
    #[arg(long, default_value_t = 1)]
    pub(crate) threads: usize,
    #[command(flatten)]
    pub(crate) limit: LimitArgs,
}

/// The most cells a state file may declare unless `--max-cells` says otherwise.
const DEFAULT_MAX_CELLS: usize = 1 << 28;

/// How large a state file the command will read.
#[derive(Args, Clone, Copy)]
pub(crate) struct LimitArgs {
    /// Refuse state files whose arrays hold more than this many cells, before
    /// reading their data (a file's header cannot make `clay` allocate more).
    #[arg(long, env = "CLAY_MAX_CELLS", default_value_t = DEFAULT_MAX_CELLS)]
    pub(crate) max_cells: usize,
}

impl LimitArgs {
    /// Reads a state file, refusing one larger than the limit.
    pub(crate) fn load(self, path: &std::path::Path) -> Result<npz::StateFile> {
        Ok(npz::load_limited(path, self.max_cells)?)
    }
}

/// The pipelined engine's worker pool for `--threads P`.
pub(crate) fn pool(p: usize) -> Result<Pool> {
    Ok(Pool::new(PoolConfig::new(p))?)
}

/// Rules named on the command line: one, or `all`.
pub(crate) fn parse_rules(s: &str) -> Result<Vec<Rule>> {
    if s.eq_ignore_ascii_case("all") { Ok(Rule::ALL.to_vec()) } else { Ok(vec![s.parse()?]) }
}

/// The runtime the gRPC commands (`remote`, `load`, `demo`) run on.
pub(crate) fn runtime() -> Result<tokio::runtime::Runtime> {
    Ok(tokio::runtime::Builder::new_multi_thread().enable_all().build()?)
}

/// How `clay` reaches a server over TLS (`https://` addresses), and the
/// create key a server with `--create-tokens` asks of CreateSession and
/// ForkSession.
#[derive(clap::Args, Clone, Debug, Default)]
pub(crate) struct ConnectArgs {
    /// The CA that signed the server's certificate (PEM); without it,
    /// `https://` trusts the public web PKI.
    #[arg(long, env = "CLAY_CA_CERT")]
    pub ca_cert: Option<std::path::PathBuf>,
    /// A client certificate (PEM), for a server that requires one (mTLS).
    #[arg(long, env = "CLAY_CLIENT_CERT", requires = "client_key")]
    pub client_cert: Option<std::path::PathBuf>,
    #[arg(long, env = "CLAY_CLIENT_KEY", requires = "client_cert")]
    pub client_key: Option<std::path::PathBuf>,
    /// The name to check servers' certificates against instead of each
    /// address's host: replicas found by `x-clay-holder` are named by IP,
    /// which their certificates rarely list.
    #[arg(long, env = "CLAY_TLS_SERVER_NAME")]
    pub tls_server_name: Option<String>,
    /// The create key (clayd --create-tokens) sent with create and fork.
    #[arg(long, env = "CLAY_CREATE_KEY", hide_env_values = true)]
    pub create_key: Option<String>,
}

impl ConnectArgs {
    /// The TLS options, if any is given (then addresses without a scheme
    /// are `https://`); `https://` alone needs none.
    pub fn tls(&self) -> anyhow::Result<Option<clay_client::ClientTls>> {
        Ok(clay_client::ClientTls::from_options(
            self.ca_cert.as_deref(),
            self.client_cert.as_deref(),
            self.client_key.as_deref(),
            self.tls_server_name.clone(),
        )?)
    }
}
