// skidpad: the command line. Parses, builds a scenario, calls the library, and turns the
// outcome into one line and an exit status:
//   0 done, 1 internal error, 2 bad input, 3 the run diverged (non-finite state),
//   4 an output could not be written.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <unistd.h>

#include "skidpad/study/compare.hpp"
#include "skidpad/app/output_dir.hpp"
#include "skidpad/app/run_output.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/app/version.hpp"
#include "skidpad/study/sweep.hpp"
#include "skidpad/study/sweep_store.hpp"
#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/frame_writer.hpp"
#include "skidpad/render/run_recorder.hpp"

namespace {

using namespace skidpad;

enum Exit { ok = 0, internal = 1, bad_input = 2, diverged = 3, write_failed = 4 };

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The render flags of run and render-frames: shorthands for --set render.<key>=...
struct RenderFlags {
  bool render = false;
  std::string fps, width, height, camera, quality, dir;

  void add_to(CLI::App* cmd, bool with_switch) {
    if (with_switch)
      cmd->add_flag("--render", render, "Render frames (PNG) and a video (ffmpeg) of a MuJoCo run");
    cmd->add_option("--fps", fps, "Frames per second of simulated time (render.fps, default 30)");
    cmd->add_option("--width", width, "Image width in px (render.width, default 1280)");
    cmd->add_option("--height", height, "Image height in px (render.height, default 720)");
    cmd->add_option("--camera", camera, "follow, top or fixed (render.camera; fixed uses "
                                        "render.fixed_pos and render.fixed_lookat)");
    cmd->add_option("--quality", quality, "fast (no shadows or multisampling) or pretty");
    cmd->add_option("--render-dir", dir, "Frames and video go here (default renders/<scenario name>)");
  }
  void append(std::vector<std::string>& sets) const {
    for (const auto& [key, value] : {std::pair{"fps", fps}, std::pair{"width", width},
                                     std::pair{"height", height}})
      if (!value.empty()) sets.push_back("render." + std::string(key) + "=" + value);
    for (const auto& [key, value] : {std::pair{"camera", camera}, std::pair{"quality", quality},
                                     std::pair{"dir", dir}})
      if (!value.empty()) sets.push_back("render." + std::string(key) + "=\"" + value + "\"");
  }
};

struct RunOptions {
  std::string scenario;
  std::vector<std::string> sets;
  std::string out;
  std::string plant;
  std::string controller;
  RenderFlags render;
};

// --plant and --controller are shorthands for --set simulation.plant=... / controller.type=...
std::vector<std::string> overrides(const RunOptions& o) {
  std::vector<std::string> sets = o.sets;
  if (!o.plant.empty()) sets.push_back("simulation.plant=\"" + o.plant + "\"");
  if (!o.controller.empty()) sets.push_back("controller.type=\"" + o.controller + "\"");
  o.render.append(sets);
  return sets;
}

// The scenario's render settings, the directory defaulting to renders/<scenario name>.
RenderConfig render_config(const Scenario& scenario, const RenderFlags& flags) {
  RenderConfig c = scenario.render;
  if (flags.dir.empty() && c.dir == RenderConfig{}.dir) c.dir = "renders/" + scenario.name;
  return c;
}

int run_command(const RunOptions& o) {
  const std::vector<std::string> sets = overrides(o);
  const Scenario scenario = load_scenario(o.scenario, sets);
  const std::filesystem::path out = o.out.empty() ? "runs/" + scenario.name : o.out;
  std::optional<RunRecorder> recorder;
  if (o.render.render) {
    try {
      recorder.emplace(scenario, render_config(scenario, o.render));
    } catch (const std::invalid_argument& e) {
      throw InputError(o.scenario + ": " + e.what());
    }
  }
  // The log streams into a temporary directory renamed into place once all is written.
  std::optional<OutputDir> dir;
  std::optional<RunWriter> writer;
  try {
    dir.emplace(out);
    writer.emplace(dir->path(), scenario);
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
  RunOutcome run;
  try {
    LogThread log(*writer);  // the log, metrics and figure data on another core
    LogTee sinks{&log, recorder ? &*recorder : nullptr};
    run = simulate(scenario, sinks, recorder ? recorder->hooks() : RunHooks{});
    log.finish();
    if (recorder) recorder->finish();
  } catch (const RenderWriteError& e) {
    throw OutputError(e.what());
  } catch (const LogWriteError& e) {
    throw OutputError(e.what());
  }
  Metrics m;
  try {
    write_source(dir->path(), {std::filesystem::absolute(o.scenario), sets});
    m = writer->finish(run);
    dir->commit();
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
  std::cout << "skidpad: " << scenario.name << " (" << run.controller
            << "): " << status_name(m.verdict.status) << "; ";
  if (m.duration >= scenario.metrics.settle_time)
    std::cout << "RMS position error " << m.position.rms_settled << " m and max |theta~| "
              << m.errors.at("theta_err_rad").max_settled << " rad after "
              << scenario.metrics.settle_time << " s";
  else
    std::cout << "the run ends before metrics.settle_time = " << scenario.metrics.settle_time
              << " s; RMS position error " << m.position.rms << " m over the whole run";
  std::cout << "; mu_req = " << m.mu_req;
  if (m.mu_phys) std::cout << ", mu_phys = " << *m.mu_phys;
  std::cout << "\n"
            << "skidpad: wrote " << out.string() << "/{log.csv,metrics.json,figure.png,figure.gp,figure.dat}\n";
  if (recorder)
    std::cout << "skidpad: rendered " << recorder->frames() << " frames into "
              << render_config(scenario, o.render).dir << "\n";
  if (m.verdict.status == Status::diverged) {
    std::cerr << "skidpad: " << o.scenario << ": " << m.verdict.reason << "\n";
    return diverged;
  }
  if (m.verdict.status != Status::ok)  // the run is done: exit 0, and say so
    std::cerr << "skidpad: " << o.scenario << ": " << status_name(m.verdict.status) << ": "
              << m.verdict.reason << "\n";
  return ok;
}

struct RenderFramesOptions {
  std::string run_dir;
  RenderFlags render;
};

// Re-renders a finished MuJoCo run from its log.csv and run.json, without simulating.
int render_frames_command(const RenderFramesOptions& o) {
  RunSource source;
  try {
    source = read_source(o.run_dir);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  std::vector<std::string> sets = source.overrides;
  o.render.append(sets);
  const Scenario scenario = load_scenario(source.scenario, sets);
  const RenderConfig config = render_config(scenario, o.render);
  std::size_t frames = 0;
  try {
    frames = render_run_log(scenario, std::filesystem::path(o.run_dir) / "log.csv", config);
  } catch (const RenderWriteError& e) {
    throw OutputError(e.what());
  } catch (const std::exception& e) {
    throw InputError(o.run_dir + ": " + e.what());
  }
  std::cout << "skidpad: rendered " << frames << " frames into " << config.dir << "\n";
  return ok;
}

// ---- sweep and merge (issue 5): parsing here, the work in study/sweep.hpp ----------------

struct SweepCommands {
  CLI::App* sweep = nullptr;
  CLI::App* merge = nullptr;
  SweepOptions options;
  std::string shard;                    // --shard K/N; empty: from Slurm's variables
  std::string plant;                    // --plant
  std::vector<std::string> merge_dirs;  // merge's shard directories
};

// A study's subcommand with the scenario argument and the --set that every run takes.
template <class Path>  // std::string or std::filesystem::path
CLI::App* add_study_command(CLI::App& app, const char* name, const char* about, Path& scenario,
                            std::vector<std::string>& sets) {
  CLI::App* cmd = app.add_subcommand(name, about);
  cmd->add_option("scenario", scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--set", sets, "Override a scenario key in every run: section.key=value")
      ->allow_extra_args(false);
  return cmd;
}

void add_sweep_commands(CLI::App& app, SweepCommands& c) {
  SweepOptions& o = c.options;
  c.sweep = add_study_command(
      app, "sweep",
      "Run a scenario over frictions, controllers and other keys; find the critical friction "
      "mu* per controller (MuJoCo) and draw basin maps (two varied keys)",
      o.scenario, o.sets);
  c.sweep->add_option("--plant", c.plant, "mujoco (default) or paper (no frictions, no --mu)");
  c.sweep->add_option("--mu", o.mu,
                      "Frictions: start:stop:count (both ends included) or a,b,c; required on "
                      "MuJoCo");
  // One value an occurrence, so that a list option does not swallow the scenario after it.
  c.sweep->add_option("--controller", o.controllers, "Controller types (default: the scenario's)")
      ->delimiter(',')
      ->allow_extra_args(false);
  c.sweep
      ->add_option("--vary", o.vary,
                   "Sweep another key too: section.key=start:stop:count or =a,b,c; repeatable")
      ->allow_extra_args(false);
  c.sweep->add_option("--jobs", o.jobs, "Worker processes at once (default: every core)")
      ->check(CLI::Range(1u, 4096u));
  c.sweep->add_option("--out", o.out, "Sweep directory (default sweeps/<scenario name>)");
  c.sweep->add_option("--shard", c.shard,
                      "Run only slice K of N, K from 1 (default: SLURM_ARRAY_TASK_ID - "
                      "SLURM_ARRAY_TASK_MIN + 1 of SLURM_ARRAY_TASK_COUNT when set)");
  c.sweep->add_option("--tol", o.tol,
                      "Shorthand for --set metrics.tol_lost: tracking is lost when the position "
                      "error never stays within it or its RMS after settling reaches it [m] "
                      "(default: the scenario's, 0.05)");
  c.sweep->add_option("--mu-precision", o.mu_precision, "Bisection precision of mu* [-]")
      ->capture_default_str();
  c.sweep->add_flag("--force", o.force, "Replace a sweep with other arguments in --out");
  c.sweep->add_flag("--dry-run", o.dry_run,
                    "Check every argument and each run's scenario; run and write nothing");

  c.merge = app.add_subcommand("merge", "Join the shard directories of one sweep and find mu*");
  c.merge->add_option("dirs", c.merge_dirs, "Every shard's directory")->required();
  c.merge->add_option("--out", o.out, "Merged sweep directory")->required();
  c.merge->add_option("--jobs", o.jobs, "Worker processes at once for the bisection runs")
      ->check(CLI::Range(1u, 4096u));
  c.merge->add_flag("--force", o.force, "Replace a sweep with other arguments in --out");
}

int sweep_command(const SweepCommands& c) {
  SweepOptions o = c.options;
  if (!c.shard.empty()) o.shard = c.shard;
  if (c.plant == "paper")
    o.plant = PlantKind::paper;
  else if (!c.plant.empty() && c.plant != "mujoco")
    throw InputError("--plant " + c.plant + ": expected paper or mujoco");
  const bool tty = ::isatty(STDERR_FILENO);
  try {
    const SweepReport r =
        *c.sweep ? run_sweep(o, std::cerr, tty)
                 : merge_sweeps({c.merge_dirs.begin(), c.merge_dirs.end()}, o.out, o.jobs,
                                o.force, std::cerr, tty);
    if (o.dry_run) {
      std::cout << r.summary;
      return ok;
    }
    std::string files;
    for (const std::string& f : r.files) files += (files.empty() ? "" : ",") + f;
    std::cout << r.summary << "skidpad: " << r.rows << " rows (" << r.ran << " run now, "
              << r.failed << " not ok); wrote " << r.dir.string() << "/{" << files << "}\n";
  } catch (const SweepWriteError& e) {
    throw OutputError(e.what());
  }
  return ok;
}

// ---- end of sweep and merge ----------------------------------------------------------------

// ---- compare (issue 6): parsing here, the work in study/compare.hpp ------------------------

struct CompareCommand {
  CLI::App* cmd = nullptr;
  CompareOptions options;
  std::string plant;  // --plant: a shorthand for --set simulation.plant=...
};

void add_compare_command(CLI::App& app, CompareCommand& c) {
  CompareOptions& o = c.options;
  c.cmd = add_study_command(app, "compare",
                            "Run a scenario with each controller: a table, an overlaid figure "
                            "and every run's files (exit 0 also when a run diverges: its row "
                            "says so)",
                            o.scenario, o.sets);
  c.cmd->add_option("--controllers", o.controllers,
                    "Controller types, comma-separated (default: all six)")
      ->delimiter(',');
  c.cmd->add_option("--plant", c.plant, "paper (the paper's model) or mujoco (contact physics)");
  c.cmd->add_option("--out", o.out, "Output directory (default compare/<scenario name>)");
}

int compare_command(const CompareCommand& c) {
  CompareOptions o = c.options;
  if (!c.plant.empty()) o.sets.push_back("simulation.plant=\"" + c.plant + "\"");
  try {
    const CompareReport r = run_compare(o);
    std::string files = "compare.md,compare.csv,compare.gp,compare.png";
    for (const CompareRow& row : r.rows) files += "," + row.controller + "/";
    std::cout << r.table << "skidpad: wrote " << r.dir.string() << "/{" << files << "}\n";
  } catch (const CompareWriteError& e) {
    throw OutputError(e.what());
  }
  return ok;
}

// ---- end of compare ------------------------------------------------------------------------

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"skidpad: trajectory-tracking controllers for wheeled robots on slippery ground.\n"
               "Exit status: 0 done, 1 internal error, 2 bad input, 3 run diverged, "
               "4 output not written."};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_line(), "Print skidpad's and MuJoCo's versions");
  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one scenario and write its log, metrics and figure");
  run_cmd->add_option("scenario", run.scenario, "Scenario file (TOML)")->required();
  run_cmd->add_option("--set", run.sets,
                      "Override a scenario key: section.key=value (TOML value), repeatable")
      ->allow_extra_args(false);
  run_cmd->add_option("--out", run.out, "Output directory (default runs/<scenario name>)");
  run_cmd->add_option("--plant", run.plant, "paper (the paper's model) or mujoco (contact physics)");
  run_cmd->add_option("--controller", run.controller, "Controller type (overrides controller.type)");
  run.render.add_to(run_cmd, true);
  RenderFramesOptions frames;
  CLI::App* frames_cmd = app.add_subcommand(
      "render-frames", "Re-render a finished MuJoCo run from its log.csv, without simulating");
  frames_cmd->add_option("run_dir", frames.run_dir, "The run's directory (holding log.csv, run.json)")
      ->required();
  frames.render.add_to(frames_cmd, false);
  SweepCommands sweep;
  add_sweep_commands(app, sweep);
  CompareCommand compare;
  add_compare_command(app, compare);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "skidpad: " << e.what() << " (see skidpad --help)\n";
    return bad_input;
  }
  // A scenario not found from the working directory may be one of the installed ones.
  auto find = [](const std::filesystem::path& f) { return f.empty() ? f : resolve_data_path(f); };
  run.scenario = find(run.scenario).string();
  compare.options.scenario = find(compare.options.scenario);
  sweep.options.scenario = find(sweep.options.scenario);
  try {
    if (*run_cmd) return run_command(run);
    if (*frames_cmd) return render_frames_command(frames);
    if (*sweep.sweep || *sweep.merge) return sweep_command(sweep);
    if (*compare.cmd) return compare_command(compare);
  } catch (const InputError& e) {
    std::cerr << "skidpad: " << e.what() << "\n";
    return bad_input;
  } catch (const OutputError& e) {
    std::cerr << "skidpad: " << e.what() << "\n";
    return write_failed;
  } catch (const std::exception& e) {
    std::cerr << "skidpad: internal error: " << e.what() << "\n";
    return internal;
  }
  return ok;
}
