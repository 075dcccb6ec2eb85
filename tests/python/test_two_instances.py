"""Two instances of the FMU in one process stay independent.

Both instances come from the same unzipped FMU, so they share one loaded heli.so: any
global state in the library (RNG, trim cache, a "current instance" pointer, buffers)
would couple them. Instance A hovers (trim_speed 0) and flies a 3211 on delta_lon;
instance B trims at 20 m/s and flies a 3211 on delta_lat; both with turbulence and
sensor noise but different seeds. They are instantiated, initialized and stepped
interleaved (A, B, A, B, ...) with fmpy.fmi2.FMU2Slave, and each must equal, bit for
bit, the same call sequence run solo in a fresh instance.
"""

import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

from heli_inputs import Multistep3211, held_value

DT = 0.02
STEPS = 1000  # 20 s
SETUPS = {
    "A": dict(params={"trim_speed": 0.0, "turbulence_W20": 7.6, "sensor_noise": 0.05}, seed=3,
              maneuver=Multistep3211("delta_lon", 0.01, 0.5, 1.0)),
    "B": dict(params={"trim_speed": 20.0, "turbulence_W20": 7.6, "sensor_noise": 0.05}, seed=4,
              maneuver=Multistep3211("delta_lat", 0.01, 0.5, 2.0)),
}


class Runner:
    """One FMU2Slave driven step by step, recording all outputs after each step."""

    def __init__(self, name, unzipdir, model_description, vr, output_names):
        self.setup = SETUPS[name]
        self.vr = vr
        self.out_vrs = [vr[n] for n in output_names]
        self.fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                             modelIdentifier=model_description.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        times = np.arange(STEPS) * DT
        self.input_vr = vr[self.setup["maneuver"].channel]
        self.inputs = held_value(self.setup["maneuver"], times)
        self.rows = []

    def enter_init(self):
        p = self.setup["params"]
        self.fmu.setReal([self.vr[k] for k in p], list(p.values()))
        self.fmu.setInteger([self.vr["seed"]], [self.setup["seed"]])
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def exit_init(self):
        self.fmu.exitInitializationMode()
        self.rows.append(self.fmu.getReal(self.out_vrs))

    def step(self, k):
        self.fmu.setReal([self.input_vr], [float(self.inputs[k])])
        self.fmu.doStep(currentCommunicationPoint=k * DT, communicationStepSize=DT)
        self.rows.append(self.fmu.getReal(self.out_vrs))

    def finish(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        return np.array(self.rows)


@pytest.fixture(scope="module")
def make(unzipdir, model_description, value_references, output_names):
    return lambda name: Runner(name, unzipdir, model_description, value_references, output_names)


@pytest.fixture(scope="module")
def solo(make):
    results = {}
    for name in SETUPS:
        r = make(name)
        r.enter_init()
        r.exit_init()
        for k in range(STEPS):
            r.step(k)
        results[name] = r.finish()
    return results


@pytest.fixture(scope="module")
def interleaved(make):
    a, b = make("A"), make("B")
    a.enter_init()
    b.enter_init()
    a.exit_init()
    b.exit_init()
    for k in range(STEPS):
        a.step(k)
        b.step(k)
    return {"A": a.finish(), "B": b.finish()}


def test_instances_really_differ(solo):
    # otherwise the independence test below would prove nothing
    assert not np.array_equal(solo["A"], solo["B"])


@pytest.mark.parametrize("name", list(SETUPS))
def test_interleaved_equals_solo(solo, interleaved, name, output_names):
    a, b = solo[name], interleaved[name]
    assert a.shape == b.shape == (STEPS + 1, len(output_names))
    differing = [output_names[j] for j in range(a.shape[1]) if not np.array_equal(a[:, j], b[:, j])]
    assert differing == [], f"instance {name} interleaved differs from solo in {differing}"
