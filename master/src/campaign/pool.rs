//! The local process pool: `jobs` worker slots, each running batches of runs in a child
//! `cosim campaign worker` process, so that an FMU that crashes its process takes down the
//! run it was in and nothing else: that run becomes a failed row, and the rest of its batch
//! goes back into the queue for a fresh process.
//!
//! Each worker process gets a temporary folder of its own (`TMPDIR`), removed when it ends,
//! so that what a crashed worker unpacked does not stay behind.
//!
//! The protocol with a worker: the batch as a JSON array of [`RunSpec`] on its stdin; on
//! its stdout one [`WorkerLine`] per line, `start` before each run and `row` after it.

use std::collections::{BTreeSet, VecDeque};
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, mpsc};
use std::time::Duration;

use serde::{Deserialize, Serialize};

use super::CampaignError;
use super::expand::RunSpec;
use super::journal::{Row, Status};

/// One line of a worker's stdout.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WorkerLine {
    /// The worker starts the run with this id.
    Start(String),
    /// The worker finished a run.
    Row(Box<Row>),
}

/// How the pool runs.
#[derive(Debug, Clone)]
pub struct PoolOptions {
    /// Worker processes at once.
    pub jobs: usize,
    /// Runs per worker process (at most).
    pub batch: usize,
    /// The `cosim` executable the workers run.
    pub executable: PathBuf,
    /// Worker names are `{name}-{slot}` (`local-1`, ...).
    pub name: String,
}

impl PoolOptions {
    /// A batch size for `pending` runs: about four batches per slot (so slots finish close
    /// together), at most 16 runs (so a crash requeues little).
    pub fn batch_for(pending: usize, jobs: usize) -> usize {
        pending.div_ceil(4 * jobs.max(1)).clamp(1, 16)
    }
}

/// The queue shared by the slots, and the pids of the live workers (to pass on a signal).
struct Shared {
    queue: Mutex<VecDeque<Vec<RunSpec>>>,
    pids: Mutex<BTreeSet<u32>>,
    stopping: AtomicBool,
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Runs `specs` on the pool; `on_row` gets each finished run's row in the order they
/// finish. `interrupt` is polled: once it names a signal the workers are sent SIGTERM (each
/// stops after its step in progress), no new batch starts, and the runs not finished are
/// left out (a resumed campaign makes them). Returns whether it was interrupted.
pub fn run(
    specs: Vec<RunSpec>,
    options: &PoolOptions,
    on_row: &mut dyn FnMut(Row) -> Result<(), CampaignError>,
    interrupt: &dyn Fn() -> bool,
) -> Result<bool, CampaignError> {
    let queue: VecDeque<Vec<RunSpec>> = specs
        .chunks(options.batch.max(1))
        .map(<[RunSpec]>::to_vec)
        .collect();
    let shared = Arc::new(Shared {
        queue: Mutex::new(queue),
        pids: Mutex::new(BTreeSet::new()),
        stopping: AtomicBool::new(false),
    });
    let (tx, rx) = mpsc::channel::<Result<Row, CampaignError>>();
    let mut handles = Vec::new();
    for slot in 1..=options.jobs.max(1) {
        let shared = Arc::clone(&shared);
        let tx = tx.clone();
        let exe = options.executable.clone();
        let name = format!("{}-{slot}", options.name);
        handles.push(std::thread::spawn(move || {
            slot_loop(&shared, &exe, &name, &tx)
        }));
    }
    drop(tx);
    let mut interrupted = false;
    let mut first_error = None;
    loop {
        match rx.recv_timeout(Duration::from_millis(100)) {
            Ok(Ok(row)) => {
                if let Err(e) = on_row(row) {
                    first_error.get_or_insert(e);
                    stop(&shared);
                }
            }
            Ok(Err(e)) => {
                first_error.get_or_insert(e);
                stop(&shared);
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
        if !interrupted && interrupt() {
            interrupted = true;
            stop(&shared);
        }
    }
    for h in handles {
        let _ = h.join();
    }
    match first_error {
        Some(e) => Err(e),
        None => Ok(interrupted),
    }
}

/// No new batch, and SIGTERM to every live worker (through `kill`, which needs no unsafe).
fn stop(shared: &Shared) {
    shared.stopping.store(true, Ordering::SeqCst);
    for pid in lock(&shared.pids).iter() {
        let _ = Command::new("kill")
            .args(["-TERM", &pid.to_string()])
            .stderr(Stdio::null())
            .status();
    }
}

/// One slot: batches off the queue until it is empty or the pool stops.
fn slot_loop(
    shared: &Shared,
    exe: &std::path::Path,
    name: &str,
    tx: &mpsc::Sender<Result<Row, CampaignError>>,
) {
    loop {
        if shared.stopping.load(Ordering::SeqCst) {
            return;
        }
        let Some(batch) = lock(&shared.queue).pop_front() else {
            return;
        };
        match run_batch(shared, exe, name, &batch, tx) {
            Ok(left) if !left.is_empty() && !shared.stopping.load(Ordering::SeqCst) => {
                lock(&shared.queue).push_front(left);
            }
            Ok(_) => {}
            Err(e) => {
                let _ = tx.send(Err(e));
                return;
            }
        }
    }
}

/// Runs `batch` in one worker process; returns the runs it never started (after a crash,
/// to be run by a fresh process). The run a dead worker was making gets a failed row.
fn run_batch(
    shared: &Shared,
    exe: &std::path::Path,
    name: &str,
    batch: &[RunSpec],
    tx: &mpsc::Sender<Result<Row, CampaignError>>,
) -> Result<Vec<RunSpec>, CampaignError> {
    let worker_error = |m: String| CampaignError::Worker(format!("{}: {m}", exe.display()));
    let input = serde_json::to_vec(batch).map_err(|e| worker_error(e.to_string()))?;
    // The worker's temporary folders (its unpacked SSP and FMUs) go into one of the pool's,
    // removed when the worker has ended: a worker killed by its FMU cannot clean up itself.
    let scratch = tempfile::Builder::new()
        .prefix("cosim-worker-")
        .tempdir()
        .map_err(|e| worker_error(format!("cannot make a temporary folder: {e}")))?;
    let mut child = Command::new(exe)
        .args(["campaign", "worker", "--name", name])
        .env("TMPDIR", scratch.path())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| worker_error(format!("cannot start a worker: {e}")))?;
    let pid = child.id();
    lock(&shared.pids).insert(pid);
    // The batch is written from a thread of its own: a worker that dies early must not
    // leave this one blocked on a full pipe.
    let mut stdin = child.stdin.take();
    let writer = std::thread::spawn(move || {
        if let Some(s) = stdin.as_mut() {
            let _ = s.write_all(&input);
        }
    });
    let stderr = child.stderr.take();
    let errors = std::thread::spawn(move || {
        let mut tail: VecDeque<String> = VecDeque::new();
        if let Some(s) = stderr {
            for line in BufReader::new(s).lines().map_while(Result::ok) {
                if tail.len() == 8 {
                    tail.pop_front();
                }
                tail.push_back(line);
            }
        }
        tail.into_iter().collect::<Vec<_>>().join(" | ")
    });
    let mut finished: BTreeSet<String> = BTreeSet::new();
    let mut current: Option<String> = None;
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            match serde_json::from_str::<WorkerLine>(&line) {
                Ok(WorkerLine::Start(id)) => current = Some(id),
                Ok(WorkerLine::Row(row)) => {
                    current = None;
                    finished.insert(row.place.id.clone());
                    let _ = tx.send(Ok(*row));
                }
                Err(_) => {} // not a protocol line: a message an FMU printed on stdout
            }
        }
    }
    let _ = writer.join();
    let status = child
        .wait()
        .map_err(|e| worker_error(format!("waiting for worker {pid}: {e}")))?;
    lock(&shared.pids).remove(&pid);
    drop(scratch);
    let stderr_tail = errors.join().unwrap_or_default();
    let unfinished: Vec<&RunSpec> = batch
        .iter()
        .filter(|s| !finished.contains(&s.place.id))
        .collect();
    if status.success() || unfinished.is_empty() || shared.stopping.load(Ordering::SeqCst) {
        return Ok(Vec::new());
    }
    let death = format!(
        "the worker process died while making this run ({status}){}",
        if stderr_tail.is_empty() {
            String::new()
        } else {
            format!(": {stderr_tail}")
        }
    );
    // The run in progress failed. A worker that died between runs leaves its rest to a
    // fresh process; one that died before finishing anything without starting a run (it
    // could not read its batch) fails the whole batch rather than looping on it.
    let culprits: Vec<&RunSpec> = match &current {
        Some(id) => unfinished
            .iter()
            .copied()
            .filter(|s| &s.place.id == id)
            .collect(),
        None if finished.is_empty() => unfinished.clone(),
        None => Vec::new(),
    };
    for spec in &culprits {
        let _ = tx.send(Ok(Row::new(
            spec,
            Status::Failed,
            Some(death.clone()),
            name,
        )));
    }
    Ok(unfinished
        .into_iter()
        .filter(|s| !culprits.iter().any(|c| c.place.id == s.place.id))
        .cloned()
        .collect())
}
