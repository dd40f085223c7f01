"""stride.sim: whole runs (summary and log), the stepped Sim on both engines, pushes, errors, and two
simulations in parallel threads (the GIL is released while they run)."""
import threading

import numpy as np
import pytest

import stride
import stride.sim
from conftest import CONFIGS

STAND = str(CONFIGS / "scenarios" / "stand.xml")


def test_run_returns_the_summary_and_the_log(tmp_path):
    run = stride.sim.run(STAND, engine="ideal", overrides={"duration": 0.2, "posture.kp": np.int64(12)}, out_dir=tmp_path)
    assert run.summary["fell"] is False and run.summary["cycles"] == 40
    log = run.log
    assert len(log) == 40 and "time" in log.columns
    np.testing.assert_allclose(log["time"].to_numpy(), 0.005 * np.arange(40), atol=1e-9)
    assert set(run.columns.columns) >= {"column", "unit"}


def test_run_errors(tmp_path):
    # a change at t = 0 that the hierarchy refuses: located like stride-sim --set
    with pytest.raises(stride.sim.ScenarioError, match="posture.kq=1: unknown parameter"):
        stride.sim.run(STAND, engine="ideal", overrides={"duration": 0.01, "posture.kq": 1}, out_dir=tmp_path)
    with pytest.raises(ValueError, match="object.parameter"):
        stride.sim.run(STAND, overrides={"length": 1})
    broken = tmp_path / "broken.xml"
    broken.write_text((CONFIGS / "scenarios" / "stand.xml").read_text().replace('duration="3"', 'duration="soon"')
                      .replace('hierarchy="../', f'hierarchy="{CONFIGS}/'))
    with pytest.raises(stride.sim.ScenarioError, match=f"{broken}:[0-9]+:") as info:
        stride.sim.run(broken, out_dir=tmp_path)
    assert isinstance(info.value, stride.Error)


@pytest.mark.parametrize("engine", ["ideal", "ode"])
def test_stepping_stands_and_a_push_moves_the_robot(engine):
    sim = stride.sim.Sim(STAND, engine=engine)
    assert sim.engine == engine and sim.time == 0 and sim.cycles == 0
    q0 = sim.q.copy()
    for _ in range(20):
        result = sim.step()
    assert result["status"] == "Solved" and sim.cycles == 20
    assert sim.time == pytest.approx(20 * sim.control_period)
    assert np.abs(sim.q[:3] - q0[:3]).max() < 1e-3  # standing still
    assert all(sim.feet_in_contact) or engine == "ideal"
    assert sim.tau.shape == (len(q0) - 7,)
    pushed_at = sim.time
    sim.apply_push("torso", [10.0, 0.0, 0.0], duration=0.05)
    model = stride.Model(str(CONFIGS.parent / "robots" / "hrp2" / "hrp2.robot.xml"))
    forward = 0.0
    for _ in range(20):
        sim.step()
        forward = max(forward, (model.com_jacobian(sim.q) @ sim.v)[0])
    assert forward > 0.05  # the push moved the centre of mass forward (10 N s on 58 kg: up to 0.17 m/s)
    (report,) = [r for r in sim.push_reports if r["push"].time == pytest.approx(pushed_at)]
    assert report["done"] and report["delivered"][0] == pytest.approx(10.0, rel=0.05)
    sim.reset()
    assert sim.time == 0 and np.allclose(sim.q, q0)


def test_stepping_errors():
    sim = stride.sim.Sim(STAND, engine="ideal")
    with pytest.raises(ValueError, match="not a frame"):
        sim.apply_push("tosro", [1, 0, 0])
    sim.step(2)
    with pytest.raises(ValueError, match="in the past"):
        sim.apply_push("torso", [1, 0, 0], at=0.0)
    with pytest.raises(ValueError, match="duration"):
        stride.sim.Sim(STAND, overrides={"duration": 1})
    with pytest.raises(stride.ConfigError):
        sim.set_parameter("posture.kp", -3)


def test_two_simulations_in_threads(tmp_path):
    outputs = {}

    def work(name):
        outputs[name] = stride.sim.run(STAND, engine="ode", overrides={"duration": 0.3}, out_dir=tmp_path / name)

    threads = [threading.Thread(target=work, args=(n,)) for n in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    a, b = outputs["a"].log, outputs["b"].log
    assert len(a) == len(b) == 60
    np.testing.assert_allclose(a["com_x"], b["com_x"], atol=1e-12)  # the same deterministic run


def test_two_stepped_simulations_in_threads_match_one_alone():
    alone = stride.sim.Sim(STAND, engine="ode")
    alone.step(40)
    sims = [stride.sim.Sim(STAND, engine="ode") for _ in range(2)]
    threads = [threading.Thread(target=s.step, args=(40,)) for s in sims]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in sims:
        assert s.cycles == 40
        np.testing.assert_array_equal(s.q, alone.q)


def test_stepping_a_saved_session(tmp_path):
    """A saved live session's scenario: its controller a copy read as the file it stands for (<controller as>,
    here a copy whose relative robot path only resolves from the config folder); a <reload> is refused."""
    copy = tmp_path / "hierarchy_0.xml"
    copy.write_text((CONFIGS / "hrp2_stand.xml").read_text())
    text = (CONFIGS / "scenarios" / "stand.xml").read_text().replace(
        'hierarchy="../hrp2_stand.xml"', f'hierarchy="{copy}" as="{CONFIGS / "hrp2_stand.xml"}"')
    saved = tmp_path / "saved.xml"
    saved.write_text(text)
    sim = stride.sim.Sim(saved, engine="ideal")
    assert sim.step()["status"] == "Solved"
    without_as = tmp_path / "without_as.xml"
    without_as.write_text(text.replace(f' as="{CONFIGS / "hrp2_stand.xml"}"', ""))
    with pytest.raises(stride.ConfigError, match="hrp2.robot.xml"):
        stride.sim.Sim(without_as, engine="ideal")
    reloading = tmp_path / "reloading.xml"
    reloading.write_text(text.replace("<pushes>", f'<timeline><reload time="1" hierarchy="{copy}"/></timeline>\n  <pushes>'))
    with pytest.raises(stride.sim.ScenarioError, match=r"reloading.xml:\d+: <reload>: a stepped session does not switch"):
        stride.sim.Sim(reloading, engine="ideal")
