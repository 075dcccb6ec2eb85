"""cosim's [snapshots] against FMPy: a state cosim saved during a run (fmi2SerializeFMUstate)
is restored by FMPy into a fresh heli.fmu instance (fmi2DeSerializeFMUstate, fmi2SetFMUstate),
which then flies on with the same inputs and gives cosim's own later rows bit for bit: the
snapshot is portable between importers, and a restored state continues exactly.
"""

from __future__ import annotations

import csv
import shutil
import subprocess
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO_ROOT = Path(__file__).resolve().parents[2]
COSIM = REPO_ROOT / "target" / "release" / "cosim"
HELI_SSP = REPO_ROOT / "target" / "ssp" / "heli.ssp"
HELI = REPO_ROOT / "target" / "fmu" / "heli.fmu"

SCENARIO = """
[experiment]
stop = 2.0
step = 0.02
[parameters]
"heli.turbulence_W20" = 7.6
"heli.sensor_noise" = 0.05
[snapshots]
times = [1.0]
[record]
add = ["heli.truth.phi", "heli.truth.b1", "heli.gust.u"]
"""


def test_fmpy_continues_a_cosim_snapshot_bit_for_bit(tmp_path):
    for p in (COSIM, HELI_SSP, HELI):
        if not p.exists():
            pytest.fail(f"{p} is missing: run `cargo xtask package` and `cargo build --release -p master`", pytrace=False)
    scenario = tmp_path / "snap.toml"
    scenario.write_text(SCENARIO)
    out = tmp_path / "out"
    subprocess.run([str(COSIM), "run", str(HELI_SSP), "--scenario", str(scenario), "--out", str(out), "--quiet"],
                   check=True, capture_output=True)
    rows = list(csv.DictReader(open(out / "results.csv")))
    blob = (out / "heli@1.fmustate").read_bytes()
    md = read_model_description(str(HELI))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(HELI))
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="restored")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        state = s.deSerializeFMUstate(blob)
        s.setFMUstate(state)
        names = ["heli.truth.phi", "heli.truth.b1", "heli.p", "heli.ax", "heli.gust.u"]
        k = next(i for i, r in enumerate(rows) if abs(float(r["time"]) - 1.0) < 1e-9)
        t = 1.0
        for row in rows[k + 1:k + 26]:
            s.doStep(currentCommunicationPoint=t, communicationStepSize=0.02)
            t = float(row["time"])
            got = s.getReal([vr[n[len("heli."):]] for n in names])
            want = [float(row[n]) for n in names]
            assert got == want, (t, names, got, want)
        s.freeFMUstate(state)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
