//! The Dask driver (`master/dask/cosim_dask.py`) on a cluster made on the loopback
//! interface: a `dask scheduler` on 127.0.0.1 and two `dask worker` processes, each in a
//! folder of its own, so the system archive and cosim really have to be shipped to them. A
//! dozen runs of the crashing-sensor system: every row is there, both workers ran, the
//! crashes are failed rows, a rerun makes nothing, and every run measures what the local
//! pool measures for the same run.
//!
//! This proves the protocol, the file shipping and resuming, not network performance.

mod support;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

use support::{cosim, crash_campaign, crashing_sensor_ssp, p, workspace_root};

/// Processes killed when the test ends, however it ends.
struct Cluster(Vec<Child>);

impl Drop for Cluster {
    fn drop(&mut self) {
        for c in &mut self.0 {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

fn venv(tool: &str) -> PathBuf {
    let path = workspace_root().join(".venv/bin").join(tool);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask setup`",
        path.display()
    );
    path
}

/// A scheduler and two workers on 127.0.0.1; returns them and the scheduler's address.
fn cluster(dir: &Path) -> (Cluster, String) {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port();
    let address = format!("tcp://127.0.0.1:{port}");
    let spawn = |args: &[&str], folder: &Path| {
        std::fs::create_dir_all(folder).expect("folder");
        Command::new(venv("dask"))
            .args(args)
            .current_dir(folder)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start dask")
    };
    let mut procs = vec![spawn(
        &[
            "scheduler",
            "--host",
            "127.0.0.1",
            "--port",
            &port.to_string(),
            "--no-dashboard",
        ],
        &dir.join("scheduler"),
    )];
    for w in ["w1", "w2"] {
        let folder = dir.join(w);
        procs.push(spawn(
            &[
                "worker",
                &address,
                "--nworkers",
                "1",
                "--nthreads",
                "1",
                "--name",
                w,
                "--local-directory",
                p(&folder),
                "--no-dashboard",
            ],
            &folder,
        ));
    }
    let cluster = Cluster(procs);
    let ready = Command::new(venv("python"))
        .args([
            "-c",
            "import sys\nfrom dask.distributed import Client\nc = Client(sys.argv[1], timeout=90)\nc.wait_for_workers(2, timeout=90)\nc.close()",
            &address,
        ])
        .status()
        .expect("python");
    assert!(ready.success(), "the loopback cluster did not come up");
    (cluster, address)
}

fn driver(file: &Path, out: &Path, address: &str) -> std::process::Output {
    Command::new(venv("python"))
        .arg(workspace_root().join("master/dask/cosim_dask.py"))
        .args([p(file), "--out", p(out), "--scheduler", address])
        .args(["--cosim", env!("CARGO_BIN_EXE_cosim")])
        .output()
        .expect("run the driver")
}

/// Metrics of each run, by id.
fn metrics(rows: &[serde_json::Map<String, serde_json::Value>]) -> BTreeMap<String, (String, f64)> {
    rows.iter()
        .map(|r| {
            let id = r["id"].as_str().expect("id").to_owned();
            let status = r["status"].as_str().expect("status").to_owned();
            (id, (status, r["roll_rms_rad"].as_f64().unwrap_or(f64::NAN)))
        })
        .collect()
}

#[test]
fn a_campaign_on_a_loopback_dask_cluster_is_the_campaign_run_locally() {
    let tmp = tempfile::tempdir().expect("tmp");
    let ssp = crashing_sensor_ssp(tmp.path());
    let file = crash_campaign(tmp.path(), &ssp, "[0.5, 100.0]", 6);
    let (_cluster, address) = cluster(&tmp.path().join("cluster"));
    let out = tmp.path().join("dask");
    let run = driver(&file, &out, &address);
    let said = format!(
        "{}{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    assert_eq!(
        run.status.code(),
        Some(4),
        "failed runs make exit code 4: {said}"
    );
    let rows = support::parquet_rows(&out.join("runs.parquet"));
    assert_eq!(rows.len(), 12, "{said}");
    let workers: std::collections::BTreeSet<&str> = rows
        .iter()
        .map(|r| r["worker"].as_str().expect("worker"))
        .collect();
    assert!(workers.len() > 1, "both Dask workers ran: {workers:?}");
    for r in &rows {
        let crashed = r["sensor.t_fail"].as_f64() == Some(0.5);
        assert_eq!(r["status"], if crashed { "failed" } else { "ok" }, "{r:?}");
        if crashed {
            let why = r["error"].as_str().expect("error");
            assert!(why.contains("worker process died"), "{why}");
        }
    }
    for w in ["w1", "w2"] {
        let shipped = walk(&tmp.path().join("cluster").join(w))
            .into_iter()
            .any(|f| f.file_name().is_some_and(|n| n == "crashing_sensor.ssp"));
        assert!(shipped, "the archive was shipped to {w}");
    }

    // pyarrow (pinned for users) reads the same table, and the metadata says which columns
    // are axes, parameters and metrics.
    let read = Command::new(venv("python"))
        .args([
            "-c",
            "import json, sys\nimport pyarrow.parquet as pq\nt = pq.read_table(sys.argv[1])\nm = t.schema.metadata\nprint(json.dumps({'rows': t.num_rows, 'metrics': json.loads(m[b'cosim.metrics']), 'parameters': json.loads(m[b'cosim.parameters']), 'ids': t.column('id').to_pylist()}))",
            p(&out.join("runs.parquet")),
        ])
        .output()
        .expect("python");
    assert!(
        read.status.success(),
        "{}",
        String::from_utf8_lossy(&read.stderr)
    );
    let seen: serde_json::Value = serde_json::from_slice(&read.stdout).expect("JSON");
    assert_eq!(seen["rows"], 12);
    assert!(
        seen["metrics"]
            .as_array()
            .is_some_and(|m| m.iter().any(|x| x == "roll_rms_rad")),
        "{seen}"
    );
    assert!(
        seen["parameters"]
            .as_array()
            .is_some_and(|m| m.iter().any(|x| x == "sensor.t_fail")),
        "{seen}"
    );
    let ids: Vec<&serde_json::Value> = rows.iter().map(|r| &r["id"]).collect();
    assert_eq!(
        seen["ids"].as_array().map(|a| a.iter().collect::<Vec<_>>()),
        Some(ids)
    );

    let journal = std::fs::read_to_string(out.join("runs.jsonl")).expect("journal");
    let again = driver(&file, &out, &address);
    assert!(String::from_utf8_lossy(&again.stdout).contains("0 runs to make"));
    assert_eq!(
        std::fs::read_to_string(out.join("runs.jsonl")).expect("journal"),
        journal
    );

    let local = tmp.path().join("local");
    let here = cosim(&[
        "campaign",
        "run",
        p(&file),
        "--out",
        p(&local),
        "--jobs",
        "2",
    ]);
    assert_eq!(here.status.code(), Some(4));
    let local_rows = support::parquet_rows(&local.join("runs.parquet"));
    let (dask, local) = (metrics(&rows), metrics(&local_rows));
    assert_eq!(
        dask.keys().collect::<Vec<_>>(),
        local.keys().collect::<Vec<_>>()
    );
    for (id, (status, rms)) in &dask {
        assert_eq!(status, &local[id].0, "{id}");
        assert!(
            rms.to_bits() == local[id].1.to_bits(),
            "{id}: {rms} vs {}",
            local[id].1
        );
    }
}

/// Every file below `dir`.
fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let path = entry.path();
        if path.is_dir() {
            files.extend(walk(&path));
        } else {
            files.push(path);
        }
    }
    files
}
