"""nnrfc.fmu through FMPy: validation, its directional derivatives against FMPy-side finite
differences, and the specifications of thesis 5.3 at 0, 10 and 20 m/s with the a priori
derivatives (heli.fmu linearized through Model Exchange, nnrfc.fmu through
fmi2GetDirectionalDerivative, margins by python-control; evaluation/python/loop_specs.py). The same
check with estimated derivatives runs in tests/tests/nnrfc_closed_loop.rs, which first flies
the closed loop through cosim to get them.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

REPO_ROOT = Path(__file__).resolve().parents[2]
NNRFC = REPO_ROOT / "target" / "fmu" / "nnrfc.fmu"
HELI = REPO_ROOT / "target" / "fmu" / "heli.fmu"
sys.path.insert(0, str(REPO_ROOT / "evaluation" / "python"))

import adaptive_margin  # noqa: E402
import loop_specs  # noqa: E402


@pytest.fixture(scope="module")
def nnrfc_fmu() -> Path:
    if not NNRFC.is_file():
        pytest.fail(f"{NNRFC} is missing: run `cargo xtask package`", pytrace=False)
    return NNRFC


def test_validate_fmu_reports_no_problem(nnrfc_fmu):
    problems = validate_fmu(str(nnrfc_fmu))
    assert problems == [], "\n".join(map(str, problems))
    md = read_model_description(str(nnrfc_fmu))
    assert md.coSimulation.providesDirectionalDerivative
    assert md.modelExchange is None


def test_directional_derivatives_match_fmpy_finite_differences(nnrfc_fmu):
    md = read_model_description(str(nnrfc_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(nnrfc_fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="nnrfc", instanceName="dd")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    knowns = ["phi", "theta", "p", "q", "a1", "b1", "p_dot", "q_dot", "phi_ref", "theta_ref"]
    x = np.array([0.1, -0.01, 0.05, -0.02, 0.001, 0.009, 0.3, -0.1, 0.02, -0.03])
    s.setReal([vr[k] for k in knowns], list(x))
    for k in range(50):  # weights away from zero
        s.doStep(currentCommunicationPoint=k * 0.02, communicationStepSize=0.02)
    for out in ["delta_lon", "delta_lat"]:
        for j, name in enumerate(knowns):
            dd = s.getDirectionalDerivative([vr[out]], [vr[name]], [1.0])[0]
            h = 1e-6
            xp = x.copy(); xp[j] += h
            s.setReal([vr[k] for k in knowns], list(xp))
            up = s.getReal([vr[out]])[0]
            xm = x.copy(); xm[j] -= h
            s.setReal([vr[k] for k in knowns], list(xm))
            down = s.getReal([vr[out]])[0]
            s.setReal([vr[k] for k in knowns], list(x))
            fd = (up - down) / (2 * h)
            assert abs(dd - fd) <= 1e-6 * max(abs(fd), 1e-3), f"d{out}/d{name}: {dd} vs {fd}"
    s.terminate()
    s.freeInstance()


def test_specifications_with_a_priori_derivatives(nnrfc_fmu):
    results = loop_specs.check(str(HELI), str(nnrfc_fmu), [0.0, 10.0, 20.0])
    print("\n" + loop_specs.table(results))
    for r in results:
        assert loop_specs.meets(r), r


def test_the_learning_rate_keeps_a_margin_against_the_adaptive_loop_instability(nnrfc_fmu):
    # evaluation/python/adaptive_margin.py: the weight update closed in the sampled-data loop.
    # Flown after the hub fault at hover, the prediction holds to about 10%: roll cycles from
    # Gamma = 7-8 (predicted 7.4 with the 35 rad/s low-pass then), pitch from 8.5 (predicted
    # 8.7). Margins now 1.90-3.10 (the 30 rad/s low-pass); 1.5 leaves room for a learning
    # rate raised by half before the loop oscillates.
    results = adaptive_margin.margins(str(HELI), str(nnrfc_fmu), [0.0, 10.0, 20.0])
    for r in results:
        assert r["learning_rate_margin"] >= 1.5, r
        # The update integrates the errors with the sign that reduces them.
        assert all(g < 0 for g in r["update_gains"]), r
