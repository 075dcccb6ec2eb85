"""estimator.fmu through FMPy: validation, and an identification flight flown by FMPy twice,
first heli.fmu alone (3211 on the lateral cyclic at hover, ideal case), then estimator.fmu fed
with heli's recorded outputs and the same input table: the lateral flapping derivatives it
estimates must match heli's own reference derivatives.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

REPO_ROOT = Path(__file__).resolve().parents[2]
ESTIMATOR = REPO_ROOT / "target" / "fmu" / "estimator.fmu"
HELI = REPO_ROOT / "target" / "fmu" / "heli.fmu"

STEP = 0.02
STOP = 10.0
STATES = ["u", "v", "w", "p", "q", "r", "phi", "theta", "a1", "b1"]
CONTROLS = ["delta_lon", "delta_lat", "delta_col", "delta_ped", "delta_thr"]
CHANNELS = ["ax", "ay", "az", "p_dot", "q_dot", "r_dot", "a1_dot", "b1_dot"]


@pytest.fixture(scope="module")
def estimator_fmu() -> Path:
    if not ESTIMATOR.is_file():
        pytest.fail(f"{ESTIMATOR} is missing: run `cargo xtask package`", pytrace=False)
    return ESTIMATOR


def test_validate_fmu_reports_no_problem(estimator_fmu):
    assert validate_fmu(str(estimator_fmu)) == []


def test_co_simulation_only_with_its_parameters(estimator_fmu):
    md = read_model_description(str(estimator_fmu))
    assert md.coSimulation is not None and md.modelExchange is None
    names = {v.name: v for v in md.modelVariables}
    assert names["mode"].start == "4" and names["window"].start == "100"
    assert all(names[c].causality == "input" for c in STATES + CONTROLS + CHANNELS)
    assert names["B_lat.ok"].type == "Boolean"


def lateral_3211(t: np.ndarray, start=0.5, unit=0.5, amplitude=0.004) -> np.ndarray:
    x = (t - start) / unit
    return np.select(
        [(x >= 0) & (x < 3), (x >= 3) & (x < 5), (x >= 5) & (x < 6), (x >= 6) & (x < 7)],
        [amplitude, -amplitude, amplitude, -amplitude],
        0.0,
    )


def test_fmpy_flies_heli_then_the_estimator_finds_its_lateral_flapping_derivatives(estimator_fmu):
    t = np.arange(0.0, STOP + STEP / 2, STEP)
    table = np.zeros(len(t), dtype=[("time", np.float64), ("delta_lat", np.float64)])
    table["time"] = t
    table["delta_lat"] = lateral_3211(t)
    plant = simulate_fmu(
        str(HELI),
        stop_time=STOP,
        output_interval=STEP,
        step_size=STEP,
        input=table,
        output=STATES + CHANNELS + ["ref.B_lat", "ref.B_b1", "ref.L_b1"],
    )
    assert len(plant) == len(t)
    # The estimator's sample at t_k is heli's outputs at t_k with the input applied from t_k.
    names = STATES + CONTROLS + CHANNELS
    feed = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    feed["time"] = t
    for n in STATES + CHANNELS:
        feed[n] = plant[n]
    feed["delta_lat"] = table["delta_lat"]
    estimates = simulate_fmu(
        str(estimator_fmu),
        stop_time=STOP,
        output_interval=STEP,
        step_size=STEP,
        input=feed,
        output=[
            "B_lat", "B_b1", "L_b1", "B_lat.ok", "B_lat.ci95", "B_lat.ci95_fit", "samples",
            "retrains",
        ],
    )
    last = estimates[-1]
    assert last["samples"] == 100 and last["retrains"] > 0
    # `.ok` while the window (2 s) holds the manoeuvre, which ends at 4 s; once the cyclic
    # has rested for a whole window the estimate is held and no longer `.ok`.
    during = estimates[np.searchsorted(estimates["time"], 5.0 - 1e-9)]
    assert during["B_lat.ok"] and not last["B_lat.ok"]
    assert last["B_lat"] == during["B_lat"]
    for name in ["B_lat", "B_b1", "L_b1"]:
        reference = plant[f"ref.{name}"][0]
        assert abs(last[name] - reference) < 0.05 * abs(reference), (name, last[name], reference)
    # The fit's interval is finite and within a quarter of the value wherever the estimate
    # is `.ok` (what `.ok` is judged on); the published interval holds it and the
    # errors-in-variables allowance besides; both are infinite (as their descriptions say)
    # once the window cannot identify it.
    ok = estimates["B_lat.ok"]
    assert np.all(estimates["B_lat.ci95_fit"][ok] <= 0.25 * np.abs(estimates["B_lat"][ok]))
    assert np.all(estimates["B_lat.ci95"][ok] >= estimates["B_lat.ci95_fit"][ok])
    assert np.isinf(last["B_lat.ci95"]) and np.isinf(last["B_lat.ci95_fit"])


def test_settings_out_of_range_fail_before_the_run(estimator_fmu):
    with pytest.raises(Exception, match="fmi2SetInteger|above max"):
        simulate_fmu(str(estimator_fmu), stop_time=0.1, step_size=STEP, start_values={"window": 5000})
    with pytest.raises(Exception):
        simulate_fmu(
            str(estimator_fmu),
            stop_time=0.1,
            step_size=STEP,
            start_values={"mode": 0, "gyro_model": True},
        )
