#pragma once
// Friction-sensitivity sweeps and basin-of-attraction maps. Every combination of the
// frictions (--mu; none on the paper plant), the controllers and the other varied keys runs
// on the MuJoCo (or the paper) plant in its own worker process; each
// finished run is one row (study/sweep_row.hpp). A sweep directory resumes where it stopped
// (study/sweep_store.hpp); a sharded sweep runs one deterministic slice of the grid and
// `merge_sweeps` joins the slices. Per group (a controller and the other varied values) the
// critical friction mu* is found on the grid and refined by bisection
// (study/sweep_critical.hpp); shards skip that step and the merge performs it.
//
// Files in the directory: sweep.json, rows.jsonl, results.csv, results.json, and for a
// whole sweep on MuJoCo sweep.gp/sweep.png and slip.gp/slip.png; a whole sweep varying two
// keys or more also draws the basin map basin.gp/basin.png (study/sweep_plot.hpp) and gives
// each controller's share of converging starts in results.json. results.* depend only on the
// arguments: equal whatever --jobs is, and whether or not the sweep was interrupted.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "skidpad/app/scenario.hpp"

namespace skidpad {

// The sweep's arguments, as the command line gives them.
struct SweepOptions {
  std::filesystem::path scenario;        // scenario file (TOML)
  PlantKind plant = PlantKind::mujoco;   // the paper plant takes no frictions
  std::string mu;                        // frictions: start:stop:count or a comma list [-];
                                         // required on MuJoCo, refused on the paper plant
  std::vector<std::string> controllers;  // controller types; empty: the scenario's
  std::vector<std::string> vary;         // "section.key=LIST", one axis each
  std::vector<std::string> sets;         // "section.key=value", applied to every run
  std::optional<std::string> shard;      // "K/N"; unset: from Slurm's array variables, if any
  std::optional<double> tol;             // metrics.tol_lost of every run (the tolerance of
                                         // app/run_status.hpp); unset: the scenario's [m]
  double mu_precision = 0.005;           // bisection stops when mu* is known this closely [-]
  unsigned jobs = 0;                     // worker processes at once; 0: every available core
  std::filesystem::path out;             // empty: sweeps/<scenario name>
  bool force = false;                    // replace a directory holding another sweep
  bool dry_run = false;                  // check everything and describe the plan; run nothing,
                                         // write nothing (scripts/slurm-sweep.sh before sbatch)
};

struct SweepReport {
  std::filesystem::path dir;
  std::size_t rows = 0;            // rows in results.csv
  std::size_t ran = 0;             // runs carried out by this call (the others were there before)
  std::size_t failed = 0;          // rows whose status is not ok
  std::vector<std::string> files;  // the final files written into dir
  std::string summary;             // the mu* table, or for a shard how to finish it
};

// Runs or resumes the sweep (with dry_run: only plans it, summary saying what it would run).
// Progress goes to `progress`, redrawn in place when `tty`.
// Throws InputError (bad arguments, a refused directory) and SweepWriteError.
SweepReport run_sweep(const SweepOptions& options, std::ostream& progress, bool tty);

// Joins the directories of every shard of one sweep into `out`, runs what the shards left
// undone and the bisection for mu*, and writes the final files: `out` then holds what the
// unsharded sweep would (and resumes as it). Throws InputError when the directories are not
// all the shards of one sweep, or the scenario file changed since they ran.
SweepReport merge_sweeps(const std::vector<std::filesystem::path>& dirs,
                         const std::filesystem::path& out, unsigned jobs, bool force,
                         std::ostream& progress, bool tty);

}  // namespace skidpad
