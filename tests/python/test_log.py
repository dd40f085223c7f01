"""stride.log: a run's log.stlog as a DataFrame, checked against the CSV the same run writes from the same
samples (--log-csv); column and time selection; a run killed with SIGKILL reads up to its last chunk and
its summary says it was interrupted; SIGINT stops a run cleanly (exit 130) with everything logged."""
import json
import os
import signal
import subprocess
import time

import numpy as np
import pandas
import pytest

import stride.log
from conftest import CONFIGS

WALK = str(CONFIGS / "scenarios" / "walk_in_place.xml")
PERIOD = 0.005
CHUNK = 100  # rows per chunk: half a second of 5 ms cycles (sim/host/src/run_log.hpp)


def stride_sim():
    program = os.environ.get("STRIDE_SIM")
    if not program:
        pytest.skip("STRIDE_SIM is not set (ctest sets it)")
    return program


@pytest.fixture(scope="module")
def walk(tmp_path_factory):
    out = tmp_path_factory.mktemp("walk")
    subprocess.run([stride_sim(), WALK, "--engine", "ideal", "--duration", "1.2", "--no-plots", "--log-csv",
                    "--out", str(out)], check=True, capture_output=True)
    return out


def test_the_log_holds_what_the_csv_holds(walk):
    log = stride.log.load(walk / "log.stlog")
    csv = pandas.read_csv(walk / "log.csv", keep_default_na=False, na_values=["nan"])
    assert list(log.columns) == list(csv.columns) and len(log) == len(csv) == 240
    formats = dict(zip(stride.log.columns(walk / "log.stlog")["column"], stride.log.columns(walk / "log.stlog")["format"]))
    for name in csv.columns:
        a, b, form = log[name], csv[name], formats[name]
        if form == "text":
            assert list(a.astype(str)) == list(b.astype(str)), name
        elif form == "integer":
            assert a.dtype == np.int64 and (a.to_numpy() == b.to_numpy()).all(), name
        elif form == "exact":  # %.17g round-trips a double
            np.testing.assert_array_equal(a.to_numpy(), b.to_numpy(), err_msg=name)
        elif form == "fixed":  # %.6f: the CSV cell is the value rounded to 1e-6
            np.testing.assert_allclose(a.to_numpy(), b.to_numpy(), rtol=0, atol=5.000001e-7, err_msg=name)
        else:  # %.9g: nine significant digits
            np.testing.assert_allclose(a.to_numpy(), b.to_numpy(), rtol=5.000001e-9, atol=0, err_msg=name)
    assert log["status"].dtype.name == "category"
    assert log.attrs["units"]["com_x"] == "m" and log.attrs["quantities"]["q_RLEG_JOINT3"] == "q"
    assert "ms_solve" in log.attrs["wall_clock"] and "com_x" not in log.attrs["wall_clock"]
    assert log.attrs["metadata"]["scenario"] == "walk_in_place" and log.attrs["metadata"]["engine"] == "ideal"


def test_columns_and_rows_are_selected_as_stride_log_does(walk):
    part = stride.log.load(walk / "log.stlog", columns=["com_*", "status"], start=0.5, stop=0.6)
    assert list(part.columns) == ["time", "com_x", "com_y", "com_z", "status"]
    np.testing.assert_allclose(part["time"].to_numpy(), 0.5 + PERIOD * np.arange(21), atol=1e-9)
    whole = stride.log.load(walk / "log.stlog")
    np.testing.assert_array_equal(part["com_x"].to_numpy(), whole["com_x"].to_numpy()[100:121])
    with pytest.raises(KeyError, match="'nope_\\*' matches no column"):
        stride.log.load(walk / "log.stlog", columns="nope_*")
    info = stride.log.info(walk / "log.stlog")
    assert info["rows"] == 240 and info["chunks"] == 3 and not info["cut"]


def test_a_file_that_is_not_a_log_is_a_log_error(walk):
    with pytest.raises(stride.log.LogError, match="log.csv: byte 0: not a Stride log"):
        stride.log.load(walk / "log.csv")


def start_long_run(out):
    """A walk of a minute on the ideal engine, started as its own process; returns once its log holds at
    least three chunks."""
    proc = subprocess.Popen([stride_sim(), WALK, "--engine", "ideal", "--duration", "60", "--no-plots",
                             "--out", str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if (out / "log.stlog").exists():
            try:
                if stride.log.info(out / "log.stlog")["chunks"] >= 3:
                    return proc
            except stride.log.LogError:
                pass  # the header is not written yet
        time.sleep(0.05)
    proc.kill()
    pytest.fail(f"stride-sim did not log three chunks in time: {proc.stderr.read().decode()[-2000:]}")


def test_a_killed_run_reads_up_to_its_last_chunk(tmp_path):
    proc = start_long_run(tmp_path)
    proc.send_signal(signal.SIGKILL)
    assert proc.wait() == -signal.SIGKILL
    info = stride.log.info(tmp_path / "log.stlog")
    log = stride.log.load(tmp_path / "log.stlog")
    assert info["rows"] >= 3 * CHUNK and info["rows"] % CHUNK == 0 and len(log) == info["rows"]
    np.testing.assert_allclose(log["time"].to_numpy(), PERIOD * np.arange(len(log)), atol=1e-9)
    assert np.isfinite(log["com_z"]).all()
    with open(tmp_path / "summary.json") as f:
        assert json.load(f)["stop_reason"] == "interrupted"


def test_sigint_stops_a_run_cleanly_with_every_cycle_logged(tmp_path):
    proc = start_long_run(tmp_path)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) == 130
    with open(tmp_path / "summary.json") as f:
        summary = json.load(f)
    assert summary["stop_reason"] == "interrupted" and "cycle_ms" in summary  # the full summary
    info = stride.log.info(tmp_path / "log.stlog")
    assert not info["cut"] and info["rows"] == summary["cycles"] and summary["cycles"] < 12000
