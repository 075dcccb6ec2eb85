"""Run a cosim campaign on a Dask distributed cluster.

The campaign is expanded by `cosim campaign expand` (the same runs, ids and seeds as a local
`cosim campaign run`); the runs the output folder's journal has not finished are sent as
batches to the workers, each batch a task that calls `cosim campaign batch` as a subprocess
(a crashing FMU takes down one run's process, never the worker); rows are appended to
DIR/runs.jsonl as tasks finish, and DIR/runs.parquet is written by `cosim campaign table`,
so the table is the one the local pool writes. Rerunning resumes in the same way.

The system archive (.ssp) and the cosim executable are shipped to every worker with
`Client.upload_file`; an .ssd system, --fmus folders and scenario table files must be on a
filesystem the workers share, at the same paths.

    python master/dask/cosim_dask.py campaigns/smoke.toml --out out/campaigns/smoke \
        --scheduler tcp://head-node:8786
"""

from __future__ import annotations

import argparse
import json
import os
import stat
import subprocess
import sys
import time
from pathlib import Path

from dask.distributed import Client, as_completed, get_worker

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_COSIM = REPO_ROOT / "target" / "release" / "cosim"
JOURNAL = "runs.jsonl"


def run_batch(runs: list[dict], cosim_name: str, shipped: dict[str, str], jobs: int) -> list[dict]:
    """On a worker: make `runs` with the shipped cosim; returns their rows (failed runs too)."""
    worker = get_worker()
    local = Path(worker.local_directory)
    cosim = local / cosim_name
    mode = cosim.stat().st_mode
    if not mode & stat.S_IXUSR:
        cosim.chmod(mode | stat.S_IXUSR | stat.S_IXGRP)
    for run in runs:
        if run["system"] in shipped:
            run["system"] = str(local / shipped[run["system"]])
    proc = subprocess.run(
        [str(cosim), "campaign", "batch", "--jobs", str(jobs), "--name", worker.address],
        input=json.dumps(runs),
        capture_output=True,
        text=True,
        check=False,
    )
    rows = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    if proc.returncode != 0 and not rows:
        raise RuntimeError(f"cosim campaign batch exited {proc.returncode}: {proc.stderr.strip()}")
    return rows


PLACE = ("id", "index", "scenario", "point", "sample", "replicate", "seed", "axes", "parameters")


def failed_rows(batch: list[dict], why: str) -> list[dict]:
    """Rows for a batch whose task itself failed (its worker died, cosim would not start)."""
    return [
        {
            **{k: run[k] for k in PLACE},
            "status": "failed",
            "error": f"the Dask task failed: {why}",
            "metrics": {},
            "wall_time_s": 0.0,
            "worker": "dask",
        }
        for run in batch
    ]


def expand(cosim: Path, campaign: Path, out: Path, retry_failed: bool) -> list[dict]:
    """The runs still to make (cosim writes out/campaign.json on the way)."""
    cmd = [str(cosim), "campaign", "expand", str(campaign), "--pending", str(out)]
    if retry_failed:
        cmd.append("--retry-failed")
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        sys.exit(f"cosim_dask: {proc.stderr.strip()}")
    return json.loads(proc.stdout)


def batches(runs: list[dict], workers: int, size: int | None) -> list[list[dict]]:
    """Runs cut into batches: about four per worker, at most 16 runs, as the local pool does."""
    if size is None:
        size = max(1, min(16, -(-len(runs) // (4 * max(1, workers)))))
    return [runs[i : i + size] for i in range(0, len(runs), size)]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("campaign", type=Path, help="the campaign file (TOML)")
    parser.add_argument("--out", type=Path, required=True, help="output folder")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="scheduler address, e.g. tcp://127.0.0.1:8786")
    where.add_argument("--scheduler-file", type=Path, help="a Dask scheduler file")
    parser.add_argument("--cosim", type=Path, default=DEFAULT_COSIM, help="the cosim executable")
    parser.add_argument("--batch", type=int, help="runs per task (default: as the local pool)")
    parser.add_argument("--in-flight", type=int, help="tasks at once (default: 2 per worker)")
    parser.add_argument("--jobs-per-task", type=int, default=1, help="cosim workers per task")
    parser.add_argument("--retry-failed", action="store_true", help="make failed runs again")
    args = parser.parse_args()

    cosim = args.cosim.resolve()
    if not cosim.is_file():
        sys.exit(f"cosim_dask: {cosim} not found: build it with `cargo build --release -p master`")
    args.out.mkdir(parents=True, exist_ok=True)
    runs = expand(cosim, args.campaign, args.out, args.retry_failed)
    client = (
        Client(args.scheduler)
        if args.scheduler
        else Client(scheduler_file=str(args.scheduler_file))
    )
    workers = len(client.scheduler_info(n_workers=-1)["workers"])
    if workers == 0:
        sys.exit("cosim_dask: the cluster has no workers")
    print(f"{args.campaign}: {len(runs)} runs to make on {workers} Dask workers", flush=True)

    # Ship the cosim executable and every .ssp archive once to each worker.
    shipped: dict[str, str] = {}
    client.upload_file(str(cosim), load=False)
    for system in sorted({r["system"] for r in runs}):
        path = Path(system)
        if path.suffix.lower() == ".ssp" and path.is_file():
            client.upload_file(str(path), load=False)
            shipped[system] = path.name

    started = time.monotonic()
    made = failed = 0
    todo = batches(runs, workers, args.batch)
    in_flight = args.in_flight or 2 * workers
    journal = (args.out / JOURNAL).open("a", encoding="utf-8")

    batch_of = {}

    def submit(batch: list[dict]):
        future = client.submit(
            run_batch, batch, cosim.name, shipped, args.jobs_per_task, pure=False, retries=0
        )
        batch_of[future.key] = batch
        return future

    pending = as_completed([submit(b) for b in todo[:in_flight]])
    next_batch = in_flight
    try:
        for future in pending:
            try:
                rows = future.result()
            except Exception as error:  # a task that failed is its runs' failure, not ours
                rows = failed_rows(batch_of[future.key], f"{type(error).__name__}: {error}")
            del batch_of[future.key]
            for row in rows:
                journal.write(json.dumps(row) + "\n")
                made += 1
                failed += row["status"] == "failed"
            journal.flush()
            if next_batch < len(todo):
                pending.add(submit(todo[next_batch]))
                next_batch += 1
            rate = made / max(time.monotonic() - started, 1e-9)
            print(f"  {made}/{len(runs)} runs, {failed} failed, {rate:.2f} runs/s", flush=True)
    except KeyboardInterrupt:
        print("cosim_dask: interrupted; run the same command again to make the rest")
        return 130
    finally:
        journal.close()
        client.close()
    table = subprocess.run([str(cosim), "campaign", "table", str(args.out)], check=False)
    wall = time.monotonic() - started
    print(f"made {made} runs in {wall:.1f} s ({made / max(wall, 1e-9):.2f} runs/s), {failed} failed")
    if table.returncode != 0:
        return table.returncode
    return 4 if failed else 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONUNBUFFERED", "1")
    sys.exit(main())
