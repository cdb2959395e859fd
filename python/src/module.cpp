// skidpad._skidpad: the C++ side of the Python package (python/skidpad/__init__.py wraps it).
// Runs release the GIL; a controller written in Python takes it back for each step only.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <streambuf>

#include "scenario_values.hpp"
#include "skidpad/app/metrics.hpp"
#include "skidpad/app/output_dir.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/run_output.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/app/version.hpp"
#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/frame_writer.hpp"
#include "skidpad/render/run_recorder.hpp"
#include "skidpad/study/compare.hpp"
#include "skidpad/study/sweep.hpp"
#include "skidpad/study/sweep_store.hpp"

namespace py = pybind11;

namespace skidpad::python {
namespace {

// A loaded scenario and where it came from (to load it again with more overrides).
struct LoadedScenario {
  Scenario scenario;
  std::filesystem::path file;  // absolute
  std::vector<std::string> sets;
};

// A file not found from the working directory may be one of skidpad's (data_dirs()).
LoadedScenario load(const std::filesystem::path& given, const std::vector<std::string>& sets) {
  const std::filesystem::path file = given.empty() ? given : resolve_data_path(given);
  return {load_scenario(file, sets), std::filesystem::absolute(file), sets};
}

// What a controller written in Python returns from step(): the command, and what the log
// records beside it (zeros when the law has no w~ or sliding variables).
struct PyCommand {
  CommandLevel level = CommandLevel::jerk;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  Eigen::Vector2d w_tilde = Eigen::Vector2d::Zero();  // [m/s^3]
  Eigen::Vector2d s = Eigen::Vector2d::Zero();        // [m/s]
  Eigen::Vector2d ds = Eigen::Vector2d::Zero();       // [m/s^2]
};

// skidpad.Controller: Python subclasses define step(t, body, ref) -> Command and may set
// the class attributes `level` ("jerk" or "velocity") and `name`.
class PyController : public Controller {
 public:
  // Reads name and level, under the GIL, before a run.
  void prepare() {
    const py::object self = py::cast(this, py::return_value_policy::reference);
    name_ = py::str(py::getattr(self, "name", py::type::of(self).attr("__name__")));
    const std::string level = py::str(py::getattr(self, "level", py::str("jerk")));
    if (level != "jerk" && level != "velocity")
      throw py::value_error("Controller.level: expected \"jerk\" or \"velocity\", got \"" + level + "\"");
    level_ = level == "jerk" ? CommandLevel::jerk : CommandLevel::velocity;
    step_ = py::get_override(static_cast<const PyController*>(this), "step");
    if (!step_) throw py::type_error("a skidpad.Controller subclass defines step(t, body, ref)");
  }
  std::string name() const override { return name_; }
  CommandLevel command_level() const override { return level_; }

 private:
  ControllerOutput do_step(const ControllerInput& in) override {
    py::gil_scoped_acquire gil;
    const py::object r = step_(in.t, in.body, in.ref);
    if (!py::isinstance<PyCommand>(r))
      throw py::type_error(name_ + ".step must return a skidpad.Command, not " +
                           std::string(py::str(py::type::of(r).attr("__name__"))));
    const auto& c = r.cast<const PyCommand&>();
    if (c.level != level_)
      throw py::value_error(name_ + ".step returned a command of the other level than "
                                    "Controller.level");
    ControllerOutput out;
    out.command = {c.level, c.u};
    out.w_tilde = c.w_tilde;
    out.sliding = {c.s, c.ds};
    return out;
  }

  std::string name_;
  CommandLevel level_ = CommandLevel::jerk;
  py::function step_;
};

// The cheapest C++ law, zero jerk: the baseline for the cost of a Python step
// (bench/python_bench.py).
class ZeroController final : public Controller {
 public:
  std::string name() const override { return "zero"; }

 private:
  ControllerOutput do_step(const ControllerInput&) override { return {}; }
};

// A finished run, kept whole so that the log's columns can be numpy views into it.
struct RunOutput {
  RunResult run;
  std::string metrics_json;
  std::string status;
  std::size_t frames = 0;
};

std::shared_ptr<RunOutput> run(const LoadedScenario& sc, Controller* controller, bool render,
                               const std::optional<std::filesystem::path>& out) {
  const Scenario& s = sc.scenario;
  std::optional<RunRecorder> recorder;
  if (render) {
    RenderConfig config = s.render;
    if (config.dir == RenderConfig{}.dir) config.dir = "renders/" + s.name;  // as the CLI
    config.progress = false;
    try {
      recorder.emplace(s, config);
    } catch (const std::invalid_argument& e) {
      throw InputError(sc.file.string() + ": " + e.what());
    }
  }
  if (auto* p = dynamic_cast<PyController*>(controller)) p->prepare();
  auto result = std::make_shared<RunOutput>();
  {
    py::gil_scoped_release release;
    // As the CLI's run: with out=, the files stream into a temporary directory renamed into
    // place once all is written; the log is kept in memory either way.
    std::optional<OutputDir> dir;
    std::optional<RunWriter> writer;
    if (out) dir.emplace(*out), writer.emplace(dir->path(), s);
    LogTee sinks{&result->run.log, writer ? &*writer : nullptr, recorder ? &*recorder : nullptr};
    const RunHooks hooks = recorder ? recorder->hooks() : RunHooks{};
    static_cast<RunOutcome&>(result->run) =
        controller ? simulate(s, *controller, sinks, hooks) : simulate(s, sinks, hooks);
    if (recorder) recorder->finish(), result->frames = recorder->frames();
    Metrics m;
    if (writer) {
      write_source(dir->path(), {sc.file, sc.sets});
      m = writer->finish(result->run);
      dir->commit();
    } else {
      m = compute_metrics(result->run, s.metrics, s.controller.te);
    }
    result->metrics_json = metrics_json(m, result->run, s);
    result->status = status_name(m.verdict.status);
  }
  return result;
}

// Column `name` of the log as a float64 array viewing the log (no copy), kept alive by it.
py::array column(const std::shared_ptr<RunOutput>& r, const std::string& name) {
  const RunLog& log = r->run.log;
  const int c = log.index(name);
  if (c < 0) throw py::key_error(name);
  const auto stride = static_cast<py::ssize_t>(sizeof(double) * log.columns().size());
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(log.rows())}, {stride},
              log.values().data() + c, py::cast(r));
  a.attr("flags").attr("writeable") = false;  // the log is the run's record
  return a;
}

// A stream that drops what it is given (a sweep's progress when not wanted).
struct NullBuffer : std::streambuf {
  int overflow(int c) override { return c; }
};

py::dict report_dict(const SweepReport& r) {
  py::dict d;
  d["dir"] = r.dir, d["rows"] = r.rows, d["ran"] = r.ran, d["failed"] = r.failed;
  d["files"] = r.files, d["summary"] = r.summary;
  return d;
}

py::dict sweep(const SweepOptions& o, bool progress) {
  SweepReport r;
  {
    py::gil_scoped_release release;
    NullBuffer null;
    std::ostream quiet(&null);
    r = run_sweep(o, progress ? std::cerr : quiet, false);
  }
  return report_dict(r);
}

py::dict merge(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out,
               unsigned jobs, bool force) {
  SweepReport r;
  {
    py::gil_scoped_release release;
    NullBuffer null;
    std::ostream quiet(&null);
    r = merge_sweeps(dirs, out, jobs, force, quiet, false);
  }
  return report_dict(r);
}

py::dict compare(const CompareOptions& o) {
  CompareReport r;
  {
    py::gil_scoped_release release;
    r = run_compare(o);
  }
  py::dict d;
  d["dir"] = r.dir, d["table"] = r.table;
  return d;
}

std::string level_name(CommandLevel l) { return l == CommandLevel::jerk ? "jerk" : "velocity"; }
CommandLevel level_of(const std::string& l) {
  if (l == "jerk") return CommandLevel::jerk;
  if (l == "velocity") return CommandLevel::velocity;
  throw py::value_error("Command.level: expected \"jerk\" or \"velocity\", got \"" + l + "\"");
}

}  // namespace
}  // namespace skidpad::python

PYBIND11_MODULE(_skidpad, m) {
  using namespace skidpad;
  using namespace skidpad::python;
  m.doc() = "skidpad's C++ library; use the skidpad package, which wraps it";
  m.attr("__version__") = version();
  m.attr("mujoco_version") = mujoco_version();

  // Bad input is a ValueError carrying the CLI's one line; an unwritable output an OSError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const SweepWriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const CompareWriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const RenderWriteError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<LoadedScenario>(m, "_Scenario")
      .def_property_readonly("file", [](const LoadedScenario& s) { return s.file; })
      .def_property_readonly("sets", [](const LoadedScenario& s) { return s.sets; })
      .def("value", [](const LoadedScenario& s, const std::string& key) {
        return scenario_value(s.scenario, key);
      });
  m.def("load_scenario", &load, py::arg("file"), py::arg("sets"));
  m.def("scenario_keys", &scenario_keys);
  m.def("data_dirs", &data_dirs);
  m.def("resolve_data_path", &resolve_data_path);

  py::class_<BodyState>(m, "BodyState", "What a controller knows of the robot at a sample")
      .def_property_readonly("p_WM", [](const BodyState& b) { return py::make_tuple(b.p_WM.x(), b.p_WM.y()); },
                             "position of M, world frame [m]")
      .def_readonly("theta", &BodyState::theta, "heading [rad]")
      .def_readonly("v_x", &BodyState::v_x, "lateral (skid) velocity of N, body frame [m/s]")
      .def_readonly("v_y", &BodyState::v_y, "longitudinal velocity of N, body frame [m/s]")
      .def_readonly("v_theta", &BodyState::v_theta, "l * yaw rate [m/s]")
      .def_readonly("a_y", &BodyState::a_y, "dv_y/dt [m/s^2]")
      .def_readonly("a_theta", &BodyState::a_theta, "dv_theta/dt [m/s^2]");
  py::class_<ReferenceSample>(m, "ReferenceSample", "The reference at a sample")
      .def_readonly("t", &ReferenceSample::t, "[s]")
      .def_property_readonly("p_WMr", [](const ReferenceSample& r) { return py::make_tuple(r.p_WMr.x(), r.p_WMr.y()); },
                             "reference point M_r, world [m]")
      .def_readonly("theta_r", &ReferenceSample::theta_r, "[rad]")
      .def_readonly("v_xr", &ReferenceSample::v_xr, "[m/s]")
      .def_readonly("v_yr", &ReferenceSample::v_yr, "[m/s]")
      .def_readonly("v_thetar", &ReferenceSample::v_thetar, "[m/s]")
      .def_readonly("dv_xr", &ReferenceSample::dv_xr, "[m/s^2]")
      .def_readonly("dv_yr", &ReferenceSample::dv_yr, "[m/s^2]")
      .def_readonly("dv_thetar", &ReferenceSample::dv_thetar, "[m/s^2]")
      .def_readonly("ddv_yr", &ReferenceSample::ddv_yr, "[m/s^3]")
      .def_readonly("ddv_thetar", &ReferenceSample::ddv_thetar, "[m/s^3]");

  py::class_<PyCommand>(m, "Command",
                        "A controller's command, held until the next sample: u = (longitudinal, "
                        "angular), jerk [m/s^3] or velocity [m/s] level; w_tilde, s, ds only "
                        "fill the log's columns")
      .def(py::init([](const Eigen::Vector2d& u, const std::string& level,
                       const Eigen::Vector2d& w_tilde, const Eigen::Vector2d& s,
                       const Eigen::Vector2d& ds) {
             return PyCommand{level_of(level), u, w_tilde, s, ds};
           }),
           py::arg("u"), py::arg("level") = "jerk", py::arg("w_tilde") = Eigen::Vector2d::Zero(),
           py::arg("s") = Eigen::Vector2d::Zero(), py::arg("ds") = Eigen::Vector2d::Zero())
      .def_property_readonly("level", [](const PyCommand& c) { return level_name(c.level); })
      .def_readonly("u", &PyCommand::u)
      .def_readonly("w_tilde", &PyCommand::w_tilde)
      .def_readonly("s", &PyCommand::s)
      .def_readonly("ds", &PyCommand::ds);

  py::class_<Controller>(m, "_ControllerBase");
  py::class_<PyController, Controller>(m, "Controller",
                                       "Subclass with step(self, t, body, ref) -> Command; class "
                                       "attributes level (\"jerk\" or \"velocity\") and name")
      .def(py::init<>());
  py::class_<ZeroController, Controller>(m, "_ZeroController").def(py::init<>());

  py::class_<RunOutput, std::shared_ptr<RunOutput>>(m, "_RunOutput")
      .def_property_readonly("status", [](const RunOutput& r) { return r.status; })
      .def_property_readonly("failure", [](const RunOutput& r) { return r.run.failure; })
      .def_property_readonly("controller", [](const RunOutput& r) { return r.run.controller; })
      .def_property_readonly("metrics_json", [](const RunOutput& r) { return r.metrics_json; })
      .def_property_readonly("columns", [](const RunOutput& r) { return r.run.log.columns(); })
      .def_property_readonly("rows", [](const RunOutput& r) { return r.run.log.rows(); })
      .def_property_readonly("frames", [](const RunOutput& r) { return r.frames; })
      .def("column", &column);
  m.def("run", &run, py::arg("scenario"), py::arg("controller"), py::arg("render"), py::arg("out"));

  py::class_<SweepOptions>(m, "_SweepOptions")
      .def(py::init<>())
      .def_readwrite("scenario", &SweepOptions::scenario)
      .def_readwrite("mu", &SweepOptions::mu)
      .def_readwrite("controllers", &SweepOptions::controllers)
      .def_readwrite("vary", &SweepOptions::vary)
      .def_readwrite("sets", &SweepOptions::sets)
      .def_readwrite("shard", &SweepOptions::shard)
      .def_readwrite("tol", &SweepOptions::tol)
      .def_property(
          "plant",
          [](const SweepOptions& o) { return o.plant == PlantKind::paper ? "paper" : "mujoco"; },
          [](SweepOptions& o, const std::string& p) {
            if (p != "paper" && p != "mujoco")
              throw InputError("plant '" + p + "': expected \"paper\" or \"mujoco\"");
            o.plant = p == "paper" ? PlantKind::paper : PlantKind::mujoco;
          })
      .def_readwrite("mu_precision", &SweepOptions::mu_precision)
      .def_readwrite("jobs", &SweepOptions::jobs)
      .def_readwrite("out", &SweepOptions::out)
      .def_readwrite("force", &SweepOptions::force);
  m.def("sweep", &sweep, py::arg("options"), py::arg("progress"));
  m.def("merge", &merge, py::arg("dirs"), py::arg("out"), py::arg("jobs"), py::arg("force"));

  py::class_<CompareOptions>(m, "_CompareOptions")
      .def(py::init<>())
      .def_readwrite("scenario", &CompareOptions::scenario)
      .def_readwrite("controllers", &CompareOptions::controllers)
      .def_readwrite("sets", &CompareOptions::sets)
      .def_readwrite("out", &CompareOptions::out);
  m.def("compare", &compare, py::arg("options"));
}
