"""skidpad.run: the CLI's run, its metrics and log, from Python."""

import json
import os

import numpy as np
import pytest

import skidpad
from conftest import cli, scenario


def test_run_matches_the_cli_byte_for_byte(workdir):
    path = scenario("paper-circle")
    status, out, err = cli("run", path, "--plant", "mujoco", "--set", "simulation.duration=16",
                           "--out", "cli", cwd=workdir)
    assert status == 0, err
    r = skidpad.run(path, plant="mujoco", set={"simulation.duration": 16}, out="py")
    assert r.status == "ok" and r.controller == "twisting"
    assert r.files == "py"
    for name in ("log.csv", "metrics.json"):
        assert (workdir / "py" / name).read_bytes() == (workdir / "cli" / name).read_bytes(), name
    assert r.metrics == json.loads((workdir / "cli" / "metrics.json").read_text())
    run_json = json.loads((workdir / "py" / "run.json").read_text())
    assert run_json["scenario"] == path


def test_no_files_without_out(workdir):
    r = skidpad.run(scenario("paper-circle"), set={"simulation.duration": 2,
                                                   "metrics.settle_time": 1})
    assert r.files is None
    assert list(workdir.iterdir()) == []


def test_log_columns_are_views_of_the_run(workdir):
    r = skidpad.run(skidpad.Scenario.load(scenario("paper-straight")), controller="qc3")
    assert r.controller == "qc3"
    t, x = r.log["t_s"], r.log["x_err_m"]
    assert t.dtype == np.float64 and len(t) == 3001 and t[-1] == 30.0
    assert not t.flags.owndata and not t.flags.writeable     # no copy, read-only
    assert t.base is x.base                                   # one buffer, the run's log
    with pytest.raises(ValueError):
        t[0] = 1.0
    del r                                                     # the views keep the log alive
    assert t[-1] == 30.0 and np.isfinite(x).all()
    assert set(skidpad.run(scenario("paper-straight")).log) >= {"s1_mps", "w1_mps3"}


def test_metrics_and_pandas(workdir):
    pandas = pytest.importorskip("pandas")
    r = skidpad.run(scenario("paper-circle"))
    assert r.metrics["status"] == "ok"
    assert r.metrics["position_error_m"]["max_settled"] < 0.01
    df = r.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == r.columns
    assert df["x_err_m"].to_numpy().tobytes() == r.log["x_err_m"].tobytes()


def test_a_diverged_run_is_a_status_not_an_exception(workdir):
    r = skidpad.run(scenario("paper-straight"),
                    set={"controller.lambda_m1": 1e300, "controller.lambda_M1": 1e307})
    assert r.status == "diverged" and "non-finite" in r.failure


def test_render_writes_frames(workdir):
    r = skidpad.run(scenario("paper-circle"), plant="mujoco",
                    render={"fps": 5, "width": 64, "height": 48, "dir": "frames", "video": False},
                    set={"simulation.duration": 1, "metrics.settle_time": 0.5})
    assert r.frames == 6
    assert sorted(os.listdir("frames"))[:1] == ["frame_00000.png"]
    with pytest.raises(ValueError, match="mujoco"):
        skidpad.run(scenario("paper-circle"), render=True)
