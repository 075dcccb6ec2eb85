"""The FMU refuses bad values instead of flying them, and says why when it cannot trim."""

import math

import pytest
from fmpy.fmi1 import FMICallException  # FMPy raises this class for FMI 2.0 calls too
from fmpy.fmi2 import FMU2Slave, fmi2Error


@pytest.fixture()
def slave(unzipdir, model_description):
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier="heli", instanceName="bad_input")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    yield fmu
    fmu.freeInstance()


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf, 0.5], ids=["nan", "inf", "-inf", "above_max"])
def test_bad_delta_lat_is_refused_and_nothing_is_set(slave, value_references, bad):
    vr = value_references["delta_lat"]
    slave.setReal([vr], [0.01])
    with pytest.raises(FMICallException) as info:
        slave.setReal([vr], [bad])  # 0.5 is above the declared max 0.3 rad
    assert info.value.status == fmi2Error
    assert slave.getReal([vr]) == [0.01]


def test_refused_value_does_not_reach_the_dynamics(slave, unzipdir, model_description, value_references):
    """After a refused NaN, a step flies the previous value: same state as a clean instance."""
    vr_in, vr_p = value_references["delta_lat"], value_references["truth.p"]
    slave.setReal([vr_in], [0.01])
    with pytest.raises(FMICallException):
        slave.setReal([vr_in], [math.nan])
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    p_after = slave.getReal([vr_p])[0]

    clean = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                      modelIdentifier="heli", instanceName="clean")
    clean.instantiate()
    clean.setupExperiment(startTime=0.0)
    clean.enterInitializationMode()
    clean.exitInitializationMode()
    clean.setReal([vr_in], [0.01])
    clean.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    p_clean = clean.getReal([vr_p])[0]
    clean.terminate()
    clean.freeInstance()

    assert math.isfinite(p_after) and p_after > 0.0  # measured 3.5e-4 rad/s: rolling right
    assert p_after == p_clean


def test_infeasible_trim_fails_initialization_with_a_message(simulate):
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    with pytest.raises(FMICallException) as info:
        simulate(stop_time=1.0, start_values={"trim_speed": 25.0, "P_eng_max": 1500.0}, logger=logger)
    assert info.value.function == "fmi2ExitInitializationMode"
    assert info.value.status == fmi2Error
    errors = [m for status, _, m in messages if status == fmi2Error]
    assert any("trim" in m.lower() for m in errors), f"no error message mentioning trim in {messages}"
