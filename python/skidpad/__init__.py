"""skidpad from Python: scenarios, runs, sweeps, comparisons and controllers of your own.

    import skidpad
    s = skidpad.Scenario.load("scenarios/paper-circle.toml", set={"mujoco.mu": 0.4})
    r = skidpad.run(s, plant="mujoco")
    r.status, r.metrics["position_error_m"], r.log["x_err_m"]

The work is done by skidpad's C++ library (the same code as the `skidpad` command line),
with the GIL released; bad input raises ValueError with the command line's one line.
docs/python.md has a worked study.
"""

import csv as _csv
import json as _json
import os as _os

from . import _skidpad
from ._skidpad import BodyState, Command, Controller, ReferenceSample

__version__ = _skidpad.__version__
mujoco_version = _skidpad.mujoco_version

__all__ = ["Scenario", "run", "Result", "sweep", "merge", "SweepResult", "compare",
           "CompareResult", "Controller", "Command", "BodyState", "ReferenceSample",
           "scenario_keys"]


def scenario_keys():
    """Every key a scenario accepts ("controller.te", ...), sorted."""
    return list(_skidpad.scenario_keys())


def _toml(value):
    """A Python value as the TOML literal `--set` takes."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return _json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"cannot write {type(value).__name__} as a scenario value")


def _sets(set):
    """`set=` as "section.key=value" items: a dict of Python values, or such strings."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_toml(v)}" for k, v in set.items()]
    return [str(item) for item in set]


class _Section:
    """scenario.controller, scenario.controller.qc3: attribute access down to a key."""

    def __init__(self, scenario, prefix):
        self._scenario, self._prefix = scenario, prefix

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return self._scenario._lookup(self._prefix + name)

    def __dir__(self):
        return sorted({k[len(self._prefix):].split(".")[0]
                       for k in self._scenario._keys if k.startswith(self._prefix)})

    def __repr__(self):
        return f"<scenario section {self._prefix[:-1]}>"


class Scenario:
    """A scenario file loaded and validated as `skidpad run` does. Every key reads as an
    attribute: scenario.controller.te, scenario.mujoco.mu, scenario.controller.qc3.alpha."""

    _keys = frozenset(_skidpad.scenario_keys())

    def __init__(self, loaded):
        self._loaded = loaded

    @classmethod
    def load(cls, path, set=None):
        """Loads `path` (TOML) with overrides `set`: a dict {"mujoco.mu": 0.4} of Python
        values or a list of "section.key=value" strings. Raises ValueError with the CLI's
        one line ("<file>: <key>: <problem>") for bad input."""
        return cls(_skidpad.load_scenario(_os.fspath(path), _sets(set)))

    def with_set(self, set):
        """The same file with more overrides (later ones win), validated again."""
        return Scenario(_skidpad.load_scenario(self.file, self.sets + _sets(set)))

    @property
    def file(self):
        """The scenario file, absolute."""
        return str(self._loaded.file)

    @property
    def sets(self):
        """The overrides, as "section.key=value" strings in order."""
        return list(self._loaded.sets)

    def get(self, key):
        """The value of one key by its full name ("controller.te")."""
        if key not in self._keys:
            raise KeyError(key)
        return self._loaded.value(key)

    def to_dict(self):
        """{key: value} for every key."""
        return {k: self._loaded.value(k) for k in sorted(self._keys)}

    def _lookup(self, key):
        if key in self._keys:
            return self._loaded.value(key)
        if any(k.startswith(key + ".") for k in self._keys):
            return _Section(self, key + ".")
        raise AttributeError(f"scenario has no key or section '{key}'")

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return self._lookup(name)

    def __dir__(self):
        return sorted(set(super().__dir__()) | {k.split(".")[0] for k in self._keys})

    def __repr__(self):
        return f"<skidpad.Scenario {self.name!r} from {self.file}>"


def _as_scenario(scenario, extra):
    if isinstance(scenario, Scenario):
        return scenario.with_set(extra) if extra else scenario
    return Scenario.load(scenario, set=extra)


class Result:
    """A finished run. status ("ok", "diverged", ...), metrics (metrics.json's content as a
    dict), log (numpy arrays by column name, viewing the run's log without copies),
    controller, failure, files (the run's directory when out= was given, else None)."""

    def __init__(self, output, out):
        self._output = output
        self.status = output.status
        self.failure = output.failure
        self.controller = output.controller
        self.metrics = _json.loads(output.metrics_json)
        self.columns = list(output.columns)
        self.log = {c: output.column(c) for c in self.columns}
        self.frames = output.frames
        self.files = _os.fspath(out) if out is not None else None

    def to_pandas(self):
        """The log as a pandas DataFrame (pandas must be importable)."""
        import pandas
        return pandas.DataFrame(self.log, columns=self.columns)

    def __repr__(self):
        return f"<skidpad.Result {self.controller} {self.status}, {len(self.log['t_s'])} samples>"


def run(scenario, plant=None, controller=None, render=None, out=None, set=None):
    """Runs a scenario (a Scenario or a path) as `skidpad run` does.

    plant: "paper" or "mujoco" (simulation.plant); controller: a controller type
    ("twisting", "qc3", ...) or an instance of a skidpad.Controller subclass; render: None,
    True, or a dict of [render] keys ({"fps": 10, "dir": "renders/x"}) to render frames and
    a video of a MuJoCo run; out: a directory for the run's files (log.csv, metrics.json,
    figure.png, run.json), none are written without it; set: more overrides."""
    extra = _sets(set)
    if plant is not None:
        extra.append(f"simulation.plant={_toml(plant)}")
    law = None
    if isinstance(controller, _skidpad._ControllerBase):
        law = controller
    elif controller is not None:
        extra.append(f"controller.type={_toml(controller)}")
    if isinstance(render, dict):
        extra += [f"render.{k}={_toml(v)}" for k, v in render.items()]
    s = _as_scenario(scenario, extra)
    output = _skidpad.run(s._loaded, law, render is not None and render is not False,
                          None if out is None else _os.fspath(out))
    return Result(output, out)


def _number(text):
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


class SweepResult:
    """A finished sweep: rows (results.json's rows, one dict a run), critical (mu* per
    group; None for a shard), dir, summary (the CLI's table), ran, failed."""

    def __init__(self, report):
        self.dir = str(report["dir"])
        self.summary = report["summary"]
        self.ran, self.failed = report["ran"], report["failed"]
        with open(_os.path.join(self.dir, "results.json")) as f:
            results = _json.load(f)
        self.rows = results["rows"]
        self.critical = results.get("critical")

    def to_pandas(self):
        """The rows as a pandas DataFrame."""
        import pandas
        return pandas.DataFrame(self.rows)

    def __repr__(self):
        return f"<skidpad.SweepResult {len(self.rows)} rows in {self.dir}>"


def _scenario_file(scenario):
    """A Scenario's file, or a path as the CLI finds it (also among the installed scenarios)."""
    if isinstance(scenario, Scenario):
        return scenario.file
    return str(_skidpad.resolve_data_path(_os.fspath(scenario)))


def _list(value):
    if value is None:
        return []
    return [value] if isinstance(value, str) else list(value)


def sweep(scenario, mu=None, controller=None, vary=None, set=None, jobs=None, out=None,
          shard=None, tol=None, mu_precision=0.005, force=False, progress=False, plant="mujoco"):
    """`skidpad sweep`: scenario a path; mu "start:stop:count" or "a,b,c" (or a list of
    numbers; required on plant "mujoco", none on "paper"); controller a type or a list; vary
    {"robot.m": "20:40:3"} or ["robot.m=20:40:3"] (two keys draw a basin map); set as for
    Scenario.load; tol metrics.tol_lost (default the scenario's); jobs (default every core);
    out (default sweeps/<scenario name>); shard "K/N". Returns a SweepResult."""
    o = _skidpad._SweepOptions()
    o.scenario = _scenario_file(scenario)
    o.plant = plant
    if mu is not None:
        o.mu = mu if isinstance(mu, str) else ",".join(repr(float(m)) for m in mu)
    o.controllers = _list(controller)
    if isinstance(vary, dict):
        vary = [f"{k}={v if isinstance(v, str) else ','.join(_toml(x) for x in v)}"
                for k, v in vary.items()]
    o.vary = _list(vary)
    o.sets = (scenario.sets if isinstance(scenario, Scenario) else []) + _sets(set)
    o.shard = shard
    o.tol = None if tol is None else float(tol)
    o.mu_precision = float(mu_precision)
    o.jobs = int(jobs or 0)
    o.out = _os.fspath(out) if out is not None else ""
    o.force = bool(force)
    return SweepResult(_skidpad.sweep(o, bool(progress)))


def merge(dirs, out, jobs=None, force=False):
    """`skidpad merge`: joins every shard's directory of one sweep into `out`."""
    return SweepResult(_skidpad.merge([_os.fspath(d) for d in dirs], _os.fspath(out),
                                      int(jobs or 0), bool(force)))


class CompareResult:
    """A finished comparison: rows (compare.csv, one dict a controller), table (compare.md's
    text), dir."""

    def __init__(self, report):
        self.dir = str(report["dir"])
        self.table = report["table"]
        with open(_os.path.join(self.dir, "compare.csv"), newline="") as f:
            self.rows = [{k: _number(v) for k, v in row.items()} for row in _csv.DictReader(f)]

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(self.rows)

    def __repr__(self):
        return f"<skidpad.CompareResult {len(self.rows)} controllers in {self.dir}>"


def compare(scenario, controllers=None, plant=None, set=None, out=None):
    """`skidpad compare`: the scenario run with each controller (default all); writes
    compare.md, compare.csv, compare.png and each run into out (default
    compare/<scenario name>). Returns a CompareResult."""
    o = _skidpad._CompareOptions()
    o.scenario = _scenario_file(scenario)
    o.controllers = _list(controllers)
    sets = (scenario.sets if isinstance(scenario, Scenario) else []) + _sets(set)
    if plant is not None:
        sets.append(f"simulation.plant={_toml(plant)}")
    o.sets = sets
    o.out = _os.fspath(out) if out is not None else ""
    return CompareResult(_skidpad.compare(o))
