"""stride.Controller: loading errors as Python exceptions, inspection of levels, terms and parameters, live
parameters, the command of a cycle as NumPy views, the problem of the cycle."""
import os
import subprocess
import threading

import numpy as np
import pytest

import stride
from conftest import CONFIGS

STAND = str(CONFIGS / "hrp2_stand.xml")


@pytest.fixture(scope="module")
def controller():
    return stride.Controller(STAND)


def broken_copy(tmp_path, old, new):
    text = (CONFIGS / "hrp2_stand.xml").read_text().replace(old, new, 1)
    path = tmp_path / "hrp2_stand.xml"
    path.write_text(text.replace('description="../robots/', f'description="{CONFIGS.parent}/robots/'))
    return path


def test_config_error_carries_the_file_line_message(tmp_path):
    path = broken_copy(tmp_path, 'kp="10" kd="6.3246"', 'kq="10" kd="6.3246"')
    with pytest.raises(stride.ConfigError) as info:
        stride.Controller(str(path))
    e = info.value
    assert isinstance(e, stride.Error) and e.kind == "unknown parameter"
    assert e.file == str(path) and e.line > 0
    assert str(e).startswith(f"{path}:{e.line}:") and "kq" in str(e)
    checker = os.environ.get("STRIDE_CHECK")
    if checker:  # the same message as the C++ tool prints
        out = subprocess.run([checker, str(path)], capture_output=True, text=True)
        assert out.returncode != 0 and str(e) in out.stdout + out.stderr


def test_unknown_type_is_a_plugin_error(tmp_path):
    path = broken_copy(tmp_path, 'type="joint_pd"', 'type="joint_pdd"')
    with pytest.raises(stride.UnknownTypeError, match="joint_pdd") as info:
        stride.Controller(str(path))
    assert isinstance(info.value, stride.PluginError)


def test_levels_terms_and_parameter_schema(controller):
    levels = controller.levels()
    assert [l.name for l in levels] == ["bounds", "whole_body", "objectives"]
    assert [t.name for t in levels[2].terms] == ["torso", "posture", "wrenches"]
    assert controller.type_of("posture") == "joint_pd"
    specs = {s.name: s for s in controller.parameters("posture")}
    kp = specs["kp"]
    assert kp.type == "real" and kp.live and kp.unit == "1/s^2" and kp.min == 0 and kp.default == 10.0
    assert "'kp'" in kp.describe() and "live" in kp.describe()
    frame = {s.name: s for s in controller.parameters("torso")}["frame"]
    assert frame.type == "frame" and not frame.live and frame.required
    assert controller.parameter("posture", "kp") == 10.0
    assert "contacts" in controller.components() and "robot" in controller.components()
    assert "posture.residual" in controller.signals() and "contacts.tau" in controller.outputs()


def test_set_live_parameters_and_refusals():
    c = stride.Controller(STAND)
    c.set_parameter("posture", "kp", 20)
    assert c.parameter("posture", "kp") == 20.0
    c.set_parameter("torso", "kp", "30")  # the XML text form
    assert c.parameter("torso", "kp") == 30.0
    c.set_parameter("posture", "kd", np.int64(7))  # NumPy scalars too
    assert c.parameter("posture", "kd") == 7.0
    c.set_parameter("posture", "reference", np.zeros(c.nv - 6))
    np.testing.assert_array_equal(c.parameter("posture", "reference"), np.zeros(c.nv - 6))
    with pytest.raises(stride.ConfigError, match="live"):
        c.set_parameter("torso", "frame", "chest")
    with pytest.raises(stride.ConfigError):
        c.set_parameter("posture", "kp", -1.0)
    with pytest.raises(stride.ConfigError, match="expected one of"):
        c.set_parameter("posture", "kq", 1.0)
    with pytest.raises(stride.ConfigError, match="posturee"):
        c.parameter("posturee", "kp")


def test_step_gives_the_command_as_views(controller):
    q, v = controller.initial_state()
    assert q.shape == (controller.nq,) and v.shape == (controller.nv,)
    cycle = controller.step(q, v, 0.0)
    assert cycle.status == "Solved" and cycle.iterations >= 0 and cycle.message == ""
    assert cycle.qdd.shape == (controller.nv,) and cycle.tau.shape == (controller.nv - 6,)
    assert cycle.wrench is not None and set(cycle.blocks) == {v.name for v in controller.variables()}
    assert not cycle.qdd.flags.writeable and not cycle.qdd.flags.owndata  # a view, not a copy
    np.testing.assert_array_equal(cycle.qdd, controller.value("qdd"))
    np.testing.assert_array_equal(cycle.tau, controller.output("contacts.tau"))
    assert set(cycle.timing) == {"model", "assembly", "solve", "post", "total"} and cycle.timing["total"] > 0
    assert [l["name"] for l in cycle.levels] == ["bounds", "whole_body", "objectives"]
    assert cycle.levels[0]["violation"] == pytest.approx(0, abs=1e-9)
    kept = cycle.copy()
    assert kept.qdd.flags.owndata
    # at rest in half-sitting the dynamics holds: H qdd + h = S^T tau + J^T f, checked through the model
    model = stride.Model(str(CONFIGS.parent / "robots" / "hrp2" / "hrp2.robot.xml"))
    residual = controller.signal("dynamics.residual")
    assert np.abs(residual).max() < 1e-6
    assert np.isfinite(model.inverse_dynamics(q, v, cycle.qdd)).all()
    next_cycle = controller.step(q, v, 0.005)
    assert next_cycle.index == cycle.index + 1


def test_wrong_sizes_are_value_errors(controller):
    with pytest.raises(ValueError, match="q has 2 elements; expected nq"):
        controller.step(np.zeros(2), np.zeros(controller.nv), 0.0)


def test_problem_as_matrices(controller):
    q, v = controller.initial_state()
    controller.step(q, v, 0.0)
    p = controller.problem()
    n, x = p["n"], p["x"]
    assert x.shape == (n,)
    b = p["bounds"]
    assert b is not None and len(b["index"]) == len(b["lb"]) == len(b["status"])
    assert np.all(x[b["index"]] >= b["lb"] - 1e-6) and np.all(x[b["index"]] <= b["ub"] + 1e-6)
    names = [level["name"] for level in p["levels"]]
    assert names == ["whole_body", "objectives"]
    whole_body = p["levels"][0]
    assert whole_body["A"].shape == (len(whole_body["lb"]), n)
    Ax = whole_body["A"] @ x
    violation = Ax - np.clip(Ax, whole_body["lb"], whole_body["ub"])
    assert np.abs(violation).max() < 1e-6  # the strict level is met


def test_threads_step_controllers_in_parallel():
    controllers = [stride.Controller(STAND) for _ in range(2)]
    results = [None, None]

    def work(i):
        c = controllers[i]
        q, v = c.initial_state()
        for k in range(20):
            cycle = c.step(q, v, 0.005 * k)
        results[i] = cycle.copy().qdd

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    np.testing.assert_allclose(results[0], results[1], atol=1e-12)
