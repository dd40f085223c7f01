"""The hand-accuracy map (plugins/walking/tools/hand_accuracy.py, docs/balance.md "Hand accuracy"): the
tool's numbers are those of the runs' own logs, and the cause found for the shipped hierarchy's errors holds —
with the posture regularisation at weight 0.01 instead of 0.1, two targets the shipped hierarchy holds 4.5 cm
off while stepping in place end within 1 cm on both engines."""
import csv

import numpy as np
import pytest

import stride.log
from conftest import load_tool

TARGETS = [(0.9, -0.8, 0.9), (0.3, -0.8, 1.1)]


@pytest.fixture(scope="module")
def tool():
    return load_tool("plugins/walking/tools/hand_accuracy.py")


@pytest.fixture(scope="module")
def study(tool, tmp_path_factory):
    out = tmp_path_factory.mktemp("hand_accuracy")
    rows = []
    for x, y, z in TARGETS:  # one target per call: the grid is the product of --x, --y and --z
        assert tool.main(["--engines", "ideal,ode", "--x", str(x), "--y", str(y), "--z", str(z),
                          "--set", "posture.weight=0.01", "--out", str(out / f"{x}_{y}_{z}")]) == 0
        with open(out / f"{x}_{y}_{z}" / "results.csv") as f:
            rows += [(out / f"{x}_{y}_{z}", r) for r in csv.DictReader(f)]
    return rows


def test_without_the_posture_s_pull_the_targets_end_within_a_centimetre_on_both_engines(study):
    assert sorted((r["engine"], float(r["x"])) for _, r in study) == [("ideal", 0.3), ("ideal", 0.9),
                                                                     ("ode", 0.3), ("ode", 0.9)]
    for _, r in study:
        assert r["fell"] == "False", r
        assert float(r["window_max_m"]) < 0.01, r


def test_the_errors_are_those_of_the_runs_logs(study):
    for out, r in study:
        run = out / "runs" / f"{r['engine']}_{float(r['x']):+.2f}_{float(r['y']):+.2f}_{float(r['z']):.2f}"
        log = stride.log.load(run / "log.stlog", columns=["hand_error"])
        t, e = log["time"].to_numpy(), log["hand_error"].to_numpy()
        assert t[-1] == pytest.approx(10.0, abs=0.006)
        assert float(r["window_max_m"]) == pytest.approx(np.max(e[t > t[-1] - 2.0 - 1e-9]), rel=1e-12)
        assert float(r["final_m"]) == pytest.approx(e[-1], rel=1e-12)
    assert (out / "hand_accuracy.png").stat().st_size > 10_000


def test_bad_options_are_refused(tool, capsys):
    with pytest.raises(SystemExit) as e:
        tool.main(["--engines", "mujoco"])
    assert e.value.code == 2
    assert "--engines: expected ode and/or ideal, got 'mujoco'" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        tool.main(["--set", "posture_weight"])
    assert e.value.code == 2
    assert "--set 'posture_weight': expected OBJECT.PARAMETER=VALUE" in capsys.readouterr().err
