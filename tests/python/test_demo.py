"""The demo (demo_hover_3211.py) runs from the command line and writes sane files."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from heli_inputs import Multistep3211, input_table

HERE = Path(__file__).resolve().parent
DEMO = HERE / "demo_hover_3211.py"
REPO_ROOT = HERE.parents[1]
SENSED = "u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot".split()
CONTROLS = ["delta_lon", "delta_lat", "delta_col", "delta_ped", "delta_thr"]


def run_demo(fmu_path, out, *extra):
    return subprocess.run(
        [sys.executable, str(DEMO), "--fmu", str(fmu_path), "--out", str(out), *extra],
        cwd=REPO_ROOT, capture_output=True, text=True, timeout=120,
    )


def load(out):
    csv = out / "hover_3211.csv"
    header = csv.read_text().split("\n", 1)[0].split(",")
    data = np.loadtxt(csv, delimiter=",", skiprows=1)
    return header, data, json.loads((out / "summary.json").read_text())


@pytest.fixture(scope="module")
def clean(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("demo_clean")
    proc = run_demo(fmu_path, out)
    assert proc.returncode == 0, proc.stderr
    return out, proc


@pytest.fixture(scope="module")
def noisy(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("demo_noisy")
    proc = run_demo(fmu_path, out, "--noisy")
    assert proc.returncode == 0, proc.stderr
    return out, proc


def test_writes_the_three_files_and_says_where(clean):
    out, proc = clean
    for name in ("hover_3211.csv", "hover_3211.png", "summary.json"):
        path = out / name
        assert path.is_file() and path.stat().st_size > 0, name
        assert str(path) in proc.stdout, f"{name} location not printed"


def test_csv_has_header_time_grid_inputs_and_all_outputs(clean, model_description):
    out, _ = clean
    header, data, summary = load(out)
    outputs = [v.name for v in model_description.modelVariables if v.causality == "output"]
    assert header[0] == "time"
    assert header[1:6] == CONTROLS
    assert set(outputs) <= set(header), set(outputs) - set(header)
    assert len(header) == len(set(header)) == data.shape[1]
    assert data.shape[0] == 2001  # 40 s at 50 Hz
    t = data[:, 0]
    assert t[0] == 0.0 and t[-1] == pytest.approx(40.0)
    assert np.allclose(np.diff(t), 0.02)
    assert np.all(np.isfinite(data))
    col = {n: data[:, i] for i, n in enumerate(header)}
    # each control moves only inside its own 3211, with its amplitude; throttle untouched
    for m in summary["maneuvers"]:
        x = col[m["channel"]]
        inside = (t >= m["start_s"] - 1e-9) & (t < m["end_s"] - 1e-9)
        assert np.all(x[~inside] == 0.0), m["channel"]
        assert set(np.abs(x[inside])) == {m["amplitude_rad"]}, m["channel"]
    assert np.all(col["delta_thr"] == 0.0)
    # calm and noise-free: sensed = truth
    for n in SENSED:
        assert np.array_equal(col[n], col[f"truth.{n}"]), n


def test_csv_is_the_simulation(clean, simulate, model_description):
    """The CSV holds the FMU's numbers: rerun the same flight and compare bit for bit."""
    out, _ = clean
    header, data, summary = load(out)
    maneuvers = [Multistep3211(m["channel"], m["amplitude_rad"], m["unit_time_s"], m["start_s"])
                 for m in summary["maneuvers"]]
    names = ["truth.q", "truth.p", "truth.w", "truth.r", "Omega", "az"]
    r = simulate(stop_time=40.0, input=input_table(model_description, maneuvers, 40.0), output=names)
    for n in names:
        assert np.array_equal(data[:, header.index(n)], r[n]), n  # %.17g round-trips float64


def test_png_is_a_real_plot(clean):
    out, _ = clean
    png = out / "hover_3211.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image

    image = matplotlib.image.imread(png)
    assert image.shape[0] >= 800 and image.shape[1] >= 800
    assert image[..., :3].std() > 0.05  # not blank


def test_summary_reports_run_trim_and_physical_peaks(clean, simulate):
    out, _ = clean
    _, _, s = load(out)
    assert [m["channel"] for m in s["maneuvers"]] == ["delta_lon", "delta_lat", "delta_col", "delta_ped"]
    assert all(m["type"] == "3211" and m["unit_time_s"] == 0.5 for m in s["maneuvers"])
    assert s["condition"]["trim_speed"] == 0.0 and s["condition"]["noisy"] is False
    assert s["seed"] is None
    assert s["simulation"]["output_interval"] == 0.02 and s["simulation"]["samples"] == 2001
    # trim values are the FMU's calculated parameters
    names = ["trim.phi", "trim.theta", "trim.delta_col", "trim.delta_thr", "trim.u"]
    r = simulate(stop_time=0.02, output=names)
    for n in names:
        assert s["trim"][n[5:]] == r[n][0], n
    assert "L_b1" in s["reference_derivatives"]
    # first-pulse responses with the conventions' signs (perturbations, truth)
    first = {ch: {n: e["first_pulse_mean_truth"] for n, e in p["responses"].items()} for ch, p in s["peaks"].items()}
    assert first["delta_lon"]["q"] > 0 and first["delta_lon"]["theta"] > 0
    assert first["delta_lat"]["p"] > 0 and first["delta_lat"]["phi"] > 0
    assert first["delta_col"]["w"] < 0 and first["delta_col"]["az"] < 0
    assert first["delta_ped"]["r"] > 0
    for channel, p in s["peaks"].items():
        for name, e in p["responses"].items():
            assert e["truth"]["max"] >= 0 >= e["truth"]["min"], (channel, name)
            assert e["truth"]["max"] - e["truth"]["min"] > 0, (channel, name)


def test_noisy_run_prints_and_records_the_seed(noisy, clean):
    out, proc = noisy
    header, data, s = load(out)
    seed = s["seed"]
    assert isinstance(seed, int)
    assert f"seed = {seed}" in proc.stdout
    assert s["condition"] == {"trim_speed": 0.0, "noisy": True, "turbulence_W20": 7.6,
                              "sensor_noise": 0.05, "seed": seed}
    col = {n: data[:, i] for i, n in enumerate(header)}
    for n in ("u", "q", "az"):
        assert not np.array_equal(col[n], col[f"truth.{n}"]), f"{n}: no sensor noise"
    _, clean_data, _ = load(clean[0])
    assert not np.array_equal(col["truth.u"], clean_data[:, header.index("truth.u")]), "no turbulence"


def test_missing_fmu_is_a_clear_error(tmp_path):
    proc = run_demo(tmp_path / "nope.fmu", tmp_path / "out")
    assert proc.returncode == 2
    assert "cargo xtask package" in proc.stderr
