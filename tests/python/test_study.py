"""skidpad.sweep, merge and compare: the CLI's studies from Python, results as rows."""

import pytest

import skidpad
from conftest import cli, scenario

SWEEP = dict(mu="0.1,0.5", controller=["twisting", "kanayama"], mu_precision=0.1,
             set={"simulation.duration": 9})


def test_sweep_matches_the_cli(workdir):
    path = scenario("tight-circle")
    status, out, err = cli("sweep", path, "--mu", "0.1,0.5", "--controller", "twisting,kanayama",
                           "--mu-precision", "0.1", "--set", "simulation.duration=9",
                           "--out", "cli", cwd=workdir)
    assert status == 0, err
    r = skidpad.sweep(path, out="py", jobs=2, **SWEEP)
    for name in ("results.csv", "results.json"):
        assert (workdir / "py" / name).read_bytes() == (workdir / "cli" / name).read_bytes(), name
    assert r.summary in out
    assert r.ran == len(r.rows) == 8                  # 4 grid runs, 2 bisection runs a group
    grid = {(row["controller"], row["mu"]): row for row in r.rows if row["kind"] == "grid"}
    for law in ("twisting", "kanayama"):             # mu_req = 0.205: 0.1 fails, 0.5 holds
        assert grid[(law, 0.1)]["status"] != "ok" and grid[(law, 0.5)]["status"] == "ok"
        assert grid[(law, 0.5)]["mu_req"] == pytest.approx(0.205, abs=1e-3)
    assert [c["controller"] for c in r.critical] == ["twisting", "kanayama"]
    assert all(c["mu_req"] < c["mu_star"] <= 0.5 for c in r.critical)


def test_shards_and_merge(workdir):
    path = scenario("tight-circle")
    whole = skidpad.sweep(path, out="whole", **SWEEP)
    for k in (1, 2):
        shard = skidpad.sweep(path, out=f"shard-{k}", shard=f"{k}/2", **SWEEP)
        assert shard.critical is None
    merged = skidpad.merge(["shard-1", "shard-2"], out="merged")
    assert merged.rows == whole.rows and merged.critical == whole.critical


def test_sweep_bad_arguments_are_value_errors(workdir):
    with pytest.raises(ValueError, match="--mu"):
        skidpad.sweep(scenario("tight-circle"), mu="0.5:0.1:3")
    with pytest.raises(ValueError, match="did you mean"):
        skidpad.sweep(scenario("tight-circle"), mu="0.5", vary={"robot.mm": "20,30"})
    assert list(workdir.iterdir()) == []


def test_compare_rows(workdir):
    pandas = pytest.importorskip("pandas")
    r = skidpad.compare(scenario("paper-circle"), controllers=["twisting", "qc3"],
                        plant="mujoco", set={"simulation.duration": 16}, out="cmp")
    assert [row["controller"] for row in r.rows] == ["twisting", "qc3"]
    assert all(row["status"] == "ok" for row in r.rows)
    assert (workdir / "cmp" / "compare.md").read_text() == r.table
    assert list(r.to_pandas()["controller"]) == ["twisting", "qc3"]
