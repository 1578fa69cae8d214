//! Power loss: the embedded store, its database and its write-ahead log
//! each on a storage backend that loses every write not yet synced when
//! the power goes (and, harsher, keeps a random part of them, as a disk
//! that flushed some dirty pages would). Whatever
//! the moment, every operation whose append returned (whose ack would have
//! left) is there after the restart, the log has no hole, and the snapshot
//! references name files that exist.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use clay_core::{Dims, Lattice, Operation, Scene, Shape};
use clay_server::data::{Cut, Landed, LogEntry, RunState, SessionRecord};
use clay_server::store::Store;
use clay_server::store::redb::{Checkpoints, FORMAT, FORMAT_CLOSED, RedbStore};
use parking_lot::Mutex;
use rand::{RngExt, SeedableRng};
use redb::{BackendError, ReadableTable, StorageBackend};

/// The storage as the disk holds it (`durable`) and as the OS shows it
/// (`current`, with the writes since the last sync, by offset).
#[derive(Debug, Default)]
struct Disk {
    durable: Vec<u8>,
    current: Vec<u8>,
    unsynced: BTreeMap<u64, Vec<u8>>,
}

#[derive(Debug, Clone, Default)]
struct LossyBackend {
    disk: Arc<Mutex<Disk>>,
    dead: Arc<AtomicBool>,
}

fn gone() -> BackendError {
    BackendError::Io(std::io::Error::other("the power is off"))
}

impl LossyBackend {
    fn from_image(image: Vec<u8>) -> LossyBackend {
        let disk = Disk { durable: image.clone(), current: image, unsynced: BTreeMap::new() };
        LossyBackend { disk: Arc::new(Mutex::new(disk)), dead: Arc::default() }
    }

    /// Cuts the power: from now on every call fails; returns what the disk
    /// holds: the synced image, plus (when `keep_some`) a random part of
    /// the writes not synced.
    fn cut(&self, keep_some: Option<&mut rand::rngs::StdRng>) -> Vec<u8> {
        self.dead.store(true, Ordering::SeqCst);
        let disk = self.disk.lock();
        let mut image = disk.durable.clone();
        if let Some(rng) = keep_some {
            for (&offset, data) in &disk.unsynced {
                if rng.random_bool(0.5) {
                    let end = offset as usize + data.len();
                    if image.len() < end {
                        image.resize(end, 0);
                    }
                    image[offset as usize..end].copy_from_slice(data);
                }
            }
        }
        image
    }
}

impl StorageBackend for LossyBackend {
    fn len(&self) -> Result<u64, BackendError> {
        if self.dead.load(Ordering::SeqCst) {
            return Err(gone());
        }
        Ok(self.disk.lock().current.len() as u64)
    }

    fn read(&self, offset: u64, out: &mut [u8]) -> Result<(), BackendError> {
        if self.dead.load(Ordering::SeqCst) {
            return Err(gone());
        }
        let disk = self.disk.lock();
        let end = offset as usize + out.len();
        if end > disk.current.len() {
            return Err(BackendError::Io(std::io::Error::from(std::io::ErrorKind::UnexpectedEof)));
        }
        out.copy_from_slice(&disk.current[offset as usize..end]);
        Ok(())
    }

    fn set_len(&self, len: u64) -> Result<(), BackendError> {
        if self.dead.load(Ordering::SeqCst) {
            return Err(gone());
        }
        // A length change counts as synced metadata: the model loses data
        // writes, which is what a commit protocol has to survive.
        let mut disk = self.disk.lock();
        disk.current.resize(len as usize, 0);
        disk.durable.resize(len as usize, 0);
        disk.unsynced.retain(|&o, _| o < len);
        Ok(())
    }

    fn sync_data(&self) -> Result<(), BackendError> {
        if self.dead.load(Ordering::SeqCst) {
            return Err(gone());
        }
        let mut disk = self.disk.lock();
        disk.durable = disk.current.clone();
        disk.unsynced.clear();
        Ok(())
    }

    fn write(&self, offset: u64, data: &[u8]) -> Result<(), BackendError> {
        if self.dead.load(Ordering::SeqCst) {
            return Err(gone());
        }
        let mut disk = self.disk.lock();
        let end = offset as usize + data.len();
        if disk.current.len() < end {
            disk.current.resize(end, 0);
        }
        disk.current[offset as usize..end].copy_from_slice(data);
        disk.unsynced.insert(offset, data.to_vec());
        Ok(())
    }
}

/// The store on `disk`: its database and its write-ahead log, each on a
/// lossy backend of its own; checkpoints every few milliseconds.
fn open(dir: &std::path::Path, disk: &Disks) -> RedbStore {
    let db = disk.db.clone();
    let often = Checkpoints { idle: Duration::from_millis(2), every: Duration::from_millis(10), bytes: 4096 };
    RedbStore::open_with_log(
        dir,
        move |_| redb::Database::builder().create_with_backend(db),
        Box::new(disk.wal.clone()),
        often,
    )
    .unwrap()
}

/// The two files the power cut hits at once.
#[derive(Default)]
struct Disks {
    db: LossyBackend,
    wal: LossyBackend,
}

impl Disks {
    /// Cuts the power of both (`LossyBackend::cut`); returns the disks as
    /// they come back.
    fn cut(&self, mut keep_some: Option<&mut rand::rngs::StdRng>) -> Disks {
        let db = self.db.cut(keep_some.as_deref_mut());
        let wal = self.wal.cut(keep_some);
        Disks { db: LossyBackend::from_image(db), wal: LossyBackend::from_image(wal) }
    }
}

fn record(id: &str) -> SessionRecord {
    SessionRecord {
        id: id.into(),
        rule: 1,
        threshold: 100,
        alpha_q16: 32768,
        seed: 0,
        threads: 1,
        sides: vec![16, 16],
        created_unix_ms: 0,
        owner_hash: "00".repeat(32),
        viewer_hash: "11".repeat(32),
        creator: String::new(),
    }
}

fn deposit(k: u64) -> Operation {
    let x = (k % 14) as i64;
    Operation::Deposit { shape: Shape::Box { min: [x, x, 0], size: [2, 2, 1] }, amount: 1 + (k % 50) as u32 }
}

fn entry(seq: u64) -> LogEntry {
    LogEntry {
        seq,
        step: seq * 3,
        op: deposit(seq),
        landed: Landed { state: RunState::Stable, run_steps: 2, quiet: true },
        key: None,
        command_id: seq,
    }
}

/// The store's `meta["format"]` on `disk`, read with redb alone.
fn format_on(disk: &LossyBackend) -> u64 {
    let db = redb::Database::builder().create_with_backend(disk.clone()).unwrap();
    let tx = redb::ReadableDatabase::begin_read(&db).unwrap();
    let meta = tx.open_table(redb::TableDefinition::<&str, u64>::new("meta")).unwrap();
    meta.get("format").unwrap().unwrap().value()
}

/// Appends from `from` on (a snapshot every ten) until a write fails;
/// `acked` is the last that returned.
fn write_until_it_fails(store: Arc<RedbStore>, scene: Scene, from: u64, acked: Arc<Mutex<u64>>) {
    for seq in from.. {
        if store.append("s", vec![entry(seq)]).is_err() {
            return;
        }
        *acked.lock() = seq;
        if seq % 10 == 0 && store.snapshot("s", Cut::after(seq, seq * 3), &scene, seq.saturating_sub(15)).is_err() {
            return;
        }
    }
}

/// Every trial cuts the power twice: once while writing into a fresh
/// store, then again while writing into the store recovered from the first
/// cut (a replay that must itself survive a cut). Checkpoints come every
/// few milliseconds, so cuts fall after checkpoints and on reused logs too.
#[test]
fn a_power_cut_loses_only_unacknowledged_operations() {
    let trials: u64 = std::env::var("CLAY_POWER_TRIALS").ok().and_then(|v| v.parse().ok()).unwrap_or(12);
    let seed: u64 = std::env::var("CLAY_POWER_SEED").ok().and_then(|v| v.parse().ok()).unwrap_or(7);
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let scene = Scene::new(Lattice::new(Dims::new2(16, 16).unwrap()));
    for trial in 0..trials {
        let dir = tempfile::tempdir().unwrap();
        let mut disks = Disks::default();
        let mut store = Arc::new(open(dir.path(), &disks));
        store.create(&record("s"), &scene, 0).unwrap();
        let mut from = 1;
        for cut in 0..2 {
            let acked = Arc::new(Mutex::new(0u64));
            let writer = {
                let (store, acked, scene) = (store.clone(), acked.clone(), scene.clone());
                std::thread::spawn(move || write_until_it_fails(store, scene, from, acked))
            };
            // The cut comes at a random moment after the first append
            // returned (a busy host can take longer than the random delay
            // to get there).
            let started = std::time::Instant::now();
            while *acked.lock() == 0 && started.elapsed() < std::time::Duration::from_secs(30) {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            std::thread::sleep(std::time::Duration::from_millis(rng.random_range(0..60)));
            let harsh = (trial + cut) % 2 == 1;
            let after = disks.cut(harsh.then_some(&mut rng));
            writer.join().unwrap();
            // The writer stopped at its first failure: every append that
            // returned before it had synced, so before the cut.
            let acked_before_cut = *acked.lock();
            drop(store);
            let why = format!("trial {trial}, cut {cut} (harsh: {harsh})");
            assert!(acked_before_cut > 0, "{why}: the cut came before anything was written; lengthen it");
            // Cut while open: at the format an older clayd refuses.
            assert_eq!(format_on(&after.db), FORMAT, "{why}");

            store = Arc::new(open(dir.path(), &after));
            let loaded = store.load().unwrap();
            assert_eq!(loaded.len(), 1, "{why}");
            let s = loaded.into_iter().next().unwrap().unwrap_or_else(|e| panic!("{why}: {e:?}"));
            let last = s.log.last().map_or(s.base.cut.seq, |e| e.seq);
            assert!(last >= acked_before_cut, "{why}: acknowledged {acked_before_cut}, recovered up to {last}");
            for (e, seq) in s.log.iter().zip(s.base.cut.seq + 1..) {
                assert_eq!(e.seq, seq, "{why}: a hole in the log");
                assert_eq!((e.step, &e.op), (seq * 3, &deposit(seq)), "{why}: entry {seq}");
            }
            from = last + 1;
            disks = after;
        }
        // Closed cleanly: at the format an older clayd reads.
        drop(store);
        assert_eq!(format_on(&disks.db), FORMAT_CLOSED, "trial {trial}");
    }
}
