#include "skidpad/study/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "skidpad/app/figure.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"
#include "skidpad/study/sweep_basin.hpp"
#include "skidpad/study/sweep_critical.hpp"
#include "skidpad/study/sweep_grid.hpp"
#include "skidpad/study/sweep_plot.hpp"
#include "skidpad/app/progress.hpp"
#include "skidpad/study/sweep_row.hpp"
#include "skidpad/study/sweep_runner.hpp"
#include "skidpad/study/sweep_store.hpp"

namespace skidpad {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

// Everything a sweep needs, checked before anything runs.
struct Plan {
  std::string name;            // the scenario's
  bool paper = false;          // the paper plant: no frictions, no mu*
  std::optional<Shard> shard;  // unset: the whole grid
  SweepGrid grid{{}, {}};
  std::vector<std::string> keys;         // the varied keys besides controller.type
  std::vector<Scenario> groups;          // one scenario a group, friction still to set
  double tol = 0.0, mu_precision = 0.0;  // [m], [-]
  unsigned jobs = 1;
  fs::path out;
  json args;  // canonical: what sweep.json holds
};

std::string key_of(const std::string& item) { return item.substr(0, item.find('=')); }

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string file_hash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << fnv1a(ss.str());
  return hex.str();
}

// "twisting, robot.m=30": a group for titles and messages.
std::string group_title(const Plan& p, std::size_t group) {
  const std::vector<std::string> v = p.grid.values(group);
  std::string t = v[0];
  for (std::size_t i = 1; i < v.size(); ++i) t += ", " + p.keys[i - 1] + "=" + v[i];
  return t;
}

Plan make_plan(const SweepOptions& o) {
  Plan p;
  p.paper = o.plant == PlantKind::paper;
  std::vector<double> mu;
  if (p.paper && !o.mu.empty())
    throw InputError("--mu: the paper plant has no friction; leave --mu out");
  if (!p.paper && o.mu.empty())
    throw InputError("--mu is required on the MuJoCo plant (start:stop:count or a,b,c)");
  if (!p.paper) mu = parse_friction_list(o.mu);
  try {
    if (o.tol) require_positive("--tol", *o.tol);
    require_positive("--mu-precision", o.mu_precision);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  p.mu_precision = o.mu_precision;
  std::set<std::string> set_keys;
  for (const std::string& s : o.sets) {
    const std::string key = key_of(s);
    if (key == "mujoco.mu") throw InputError("--set mujoco.mu: give the frictions with --mu");
    if (key == "controller.type")
      throw InputError("--set controller.type: give the controllers with --controller");
    if (key == "simulation.plant")
      throw InputError("--set simulation.plant: give the plant with --plant");
    if (key == "metrics.tol_lost" && o.tol)
      throw InputError("--set metrics.tol_lost: also given as --tol (its shorthand); give one");
    set_keys.insert(key);
  }
  std::vector<SweepAxis> axes(1);
  for (const std::string& v : o.vary) {
    SweepAxis a = parse_vary(v);
    if (set_keys.count(a.key)) throw InputError("--vary " + a.key + ": also given with --set");
    for (const SweepAxis& b : axes)
      if (b.key == a.key) throw InputError("--vary " + a.key + ": given twice");
    p.keys.push_back(a.key);
    axes.push_back(std::move(a));
  }
  const Scenario base = load_scenario(o.scenario, o.sets);
  p.name = base.name;
  p.tol = o.tol.value_or(base.metrics.tol_lost);
  axes[0] = {"controller.type",
             o.controllers.empty() ? std::vector{base.controller.type} : o.controllers};
  for (std::size_t i = 0; i < axes[0].values.size(); ++i) {
    const std::string& c = axes[0].values[i];
    if (c.empty()) throw InputError("--controller: empty controller name");
    if (std::count(axes[0].values.begin(), axes[0].values.end(), c) > 1)
      throw InputError("--controller: '" + c + "' is listed twice");
  }
  p.grid = SweepGrid(mu, axes);

  const Shard shard = o.shard ? parse_shard(*o.shard)
                              : shard_from_slurm(std::getenv("SLURM_ARRAY_TASK_ID"),
                                                 std::getenv("SLURM_ARRAY_TASK_MIN"),
                                                 std::getenv("SLURM_ARRAY_TASK_COUNT"))
                                    .value_or(Shard{});
  if (shard.n > 1) p.shard = shard;

  for (std::size_t g = 0; g < p.grid.groups(); ++g) {
    const std::vector<std::string> v = p.grid.values(g);
    std::vector<std::string> overrides = o.sets;
    for (std::size_t i = 1; i < v.size(); ++i) overrides.push_back(p.keys[i - 1] + "=" + v[i]);
    overrides.push_back("controller.type=\"" + v[0] + "\"");
    overrides.push_back(std::string("simulation.plant=\"") + (p.paper ? "paper" : "mujoco") +
                        "\"");
    Scenario s = load_scenario(o.scenario, overrides);
    s.metrics.tol_lost = p.tol;
    const std::string where = o.scenario.string() + ": " + group_title(p, g) + ": ";
    if (!(s.metrics.settle_time < s.simulation.duration))
      throw InputError(where + "metrics.settle_time (" + number_text(s.metrics.settle_time) +
                       " s) must be below simulation.duration (" +
                       number_text(s.simulation.duration) + " s), or nothing is measured");
    try {  // what only building them checks (the controller's type, the model's geometry)
      make_controller(s.controller, s.robot);
      make_plant(s);
    } catch (const std::exception& e) {
      throw InputError(where + e.what());
    }
    p.groups.push_back(std::move(s));
  }

  p.jobs = o.jobs ? o.jobs : available_cores();
  p.out = o.out.empty() ? fs::path("sweeps") / p.name : o.out;
  json vary = json::array();
  for (std::size_t i = 1; i < axes.size(); ++i)
    vary.push_back({{"key", axes[i].key}, {"values", axes[i].values}});
  p.args = {{"scenario", fs::absolute(o.scenario).lexically_normal().string()},
            {"scenario_fnv1a", file_hash(o.scenario)},
            {"mu", mu},
            {"controller", axes[0].values},
            {"vary", vary},
            {"set", o.sets},
            {"tol_m", p.tol},
            {"mu_precision", p.mu_precision},
            {"shard", p.shard ? json(p.shard->text()) : json(nullptr)}};
  if (p.paper) p.args["plant"] = "paper";  // MuJoCo, the default, is left out as before
  return p;
}

// The options that make the plan stored in `args` (read from `where`), with the shard dropped.
SweepOptions options_from_args(const json& args, const fs::path& where) {
  SweepOptions o;
  try {
    o.scenario = args.at("scenario").get<std::string>();
    if (args.value("plant", "mujoco") == "paper") o.plant = PlantKind::paper;
    std::string mu;
    for (const json& m : args.at("mu")) {
      if (!mu.empty()) mu += ',';
      mu += number_text(m.get<double>());
    }
    o.mu = mu;
    o.controllers = args.at("controller").get<std::vector<std::string>>();
    for (const json& a : args.at("vary")) {
      std::string item = a.at("key").get<std::string>() + "=";
      for (const json& v : a.at("values")) {
        if (item.back() != '=') item += ',';
        item += v.get<std::string>();
      }
      o.vary.push_back(item);
    }
    o.sets = args.at("set").get<std::vector<std::string>>();
    o.tol = args.at("tol_m").get<double>();
    o.mu_precision = args.at("mu_precision").get<double>();
  } catch (const json::exception& e) {
    throw InputError((where / "sweep.json").string() + ": not a sweep's arguments (" + e.what() +
                     ")");
  }
  o.shard = "1/1";
  return o;
}

SweepRow planned_row(const Plan& p, bool refine, std::size_t group, std::size_t point,
                     std::optional<double> mu) {
  SweepRow row;
  row.refine = refine;
  row.group = group;
  row.point = point;
  row.mu = mu;
  std::vector<std::string> v = p.grid.values(group);
  row.controller = v[0];
  row.values.assign(v.begin() + 1, v.end());
  return row;
}

// Runs the rows in worker processes and appends each to the store as it ends. A worker
// (one a job slot) runs row after row and sends back each row's JSON (one line); the model
// is compiled once, in this process, and each worker copies it, then keeps its allocations
// and its rest cache from row to row (rows of one model and pose, e.g. other controllers at
// the same friction, skip the rest). Rests are not sent back to this process: at about
// 250 KB each the transfer, and every later worker's copy, cost more than the 0.5 s of
// physics a hit saves.
void run_rows(const Plan& p, SweepStore& store, const std::vector<SweepRow>& rows,
              ProgressBar& bar) {
  run_jobs(
      rows.size(), p.jobs,
      [&](std::size_t i) {
        SweepRow row = rows[i];
        Scenario s = p.groups[row.group];
        if (row.mu) s.mujoco.mu = *row.mu;
        run_row(row, s);
        return row_json(row, p.keys).dump();
      },
      [&](const JobOutcome& o) {
        SweepRow row = rows[o.job];
        try {
          if (!o.ok) throw std::runtime_error(o.text);
          row = row_from_json(json::parse(o.text), p.keys);
        } catch (const std::exception& e) {
          row.status = Status::error;
          row.failure = e.what();
        }
        store.append(row);
        bar.add(!row.passes());
      });
}

struct Critical {
  GridCritical grid;
  std::optional<Bisection> bisection;
  std::optional<double> mu_req;   // [-]
  std::optional<double> mu_phys;  // [-]
  std::optional<double> mu_star() const {
    if (bisection) return bisection->hi();
    return grid.hi;
  }
};

// rows: sorted, so that mu_req comes from each group's first grid point.
std::vector<Critical> grid_criticals(const Plan& p, const std::vector<SweepRow>& rows) {
  std::vector<Critical> c(p.grid.groups());
  std::vector<std::vector<std::pair<double, bool>>> mu_pass(p.grid.groups());
  for (const SweepRow& r : rows) {
    if (r.refine) continue;
    mu_pass[r.group].push_back({*r.mu, r.passes()});
    if (!c[r.group].mu_req) c[r.group].mu_req = r.mu_req;
    if (!c[r.group].mu_phys) c[r.group].mu_phys = r.mu_phys;
  }
  for (std::size_t g = 0; g < c.size(); ++g) {
    c[g].grid = grid_critical(mu_pass[g]);
    if (c[g].grid.kind == CriticalKind::bracketed)
      c[g].bisection.emplace(*c[g].grid.lo, *c[g].grid.hi, p.mu_precision);
  }
  return c;
}

// Bisects every bracketed group at once, one run a group a round; rows already in the
// store (a resumed sweep) are replayed instead of run. Returns the runs carried out.
std::size_t refine(const Plan& p, SweepStore& store, std::vector<Critical>& criticals,
                   std::ostream& progress, bool tty) {
  std::size_t total = 0;
  for (const Critical& c : criticals)
    if (c.bisection) total += static_cast<std::size_t>(c.bisection->runs());
  const auto done = static_cast<std::size_t>(std::count_if(
      store.rows().begin(), store.rows().end(), [](const SweepRow& r) { return r.refine; }));
  total = total > done ? total - done : 0;
  std::optional<ProgressBar> bar;
  if (total) bar.emplace(ProgressStyle::runs("refine"), total, progress, tty);
  std::size_t ran = 0;
  for (;;) {
    std::vector<SweepRow> round;
    for (std::size_t g = 0; g < criticals.size(); ++g) {
      std::optional<Bisection>& b = criticals[g].bisection;
      while (b && b->next()) {
        const std::size_t step = static_cast<std::size_t>(b->steps()) + 1;
        const SweepRow* r = store.find(true, g, step);
        if (!r) {
          round.push_back(planned_row(p, true, g, step, *b->next()));
          break;
        }
        b->record(r->passes());
      }
    }
    if (round.empty()) break;
    run_rows(p, store, round, *bar);
    ran += round.size();
  }
  if (bar) bar->finish();
  return ran;
}

const char* kind_name(CriticalKind k) {
  switch (k) {
    case CriticalKind::bracketed:
      return "bracketed";
    case CriticalKind::at_or_below_grid:
      return "at_or_below_grid";
    case CriticalKind::not_reached:
      return "not_reached";
  }
  return "";
}

ordered_json optional_json(const std::optional<double>& x) {
  return x ? ordered_json(*x) : ordered_json(nullptr);
}

// mu* over a limit (mu_req, mu_phys), when both exist.
std::optional<double> ratio(const Critical& c, const std::optional<double>& limit) {
  if (!c.mu_star() || !limit || !(*limit > 0.0)) return std::nullopt;
  return *c.mu_star() / *limit;
}

ordered_json critical_json(const Plan& p, const std::vector<Critical>& criticals) {
  ordered_json list = ordered_json::array();
  for (std::size_t g = 0; g < criticals.size(); ++g) {
    const Critical& c = criticals[g];
    const std::vector<std::string> v = p.grid.values(g);
    ordered_json j;
    j["group"] = g;
    j["controller"] = v[0];
    for (std::size_t i = 1; i < v.size(); ++i) j[p.keys[i - 1]] = v[i];
    j["kind"] = kind_name(c.grid.kind);
    j["mu_star"] = optional_json(c.mu_star());
    j["mu_req"] = optional_json(c.mu_req);
    j["mu_star_over_mu_req"] = optional_json(ratio(c, c.mu_req));
    j["mu_phys"] = optional_json(c.mu_phys);
    j["mu_star_over_mu_phys"] = optional_json(ratio(c, c.mu_phys));
    // The bracket mu* lies in: (lo fails, hi passes].
    j["lo"] = optional_json(c.bisection ? std::optional(c.bisection->lo()) : c.grid.lo);
    j["hi"] = optional_json(c.mu_star());
    j["grid_mu_star"] = optional_json(c.grid.hi);
    j["refine_runs"] = c.bisection ? c.bisection->steps() : 0;
    j["non_monotonic"] = c.grid.non_monotonic;
    list.push_back(j);
  }
  return list;
}

std::string summary_table(const Plan& p, const std::vector<Critical>& criticals) {
  std::ostringstream t;
  t << "critical friction mu* (ok and RMS position error after settling < " << number_text(p.tol)
    << " m; bisection to " << number_text(p.mu_precision) << "):\n";
  std::size_t width = 5;
  for (std::size_t g = 0; g < criticals.size(); ++g)
    width = std::max(width, group_title(p, g).size());
  char line[256];
  std::snprintf(line, sizeof line, "  %-*s  %10s  %10s  %12s  %10s  %11s\n",
                static_cast<int>(width), "group", "mu_req", "mu_phys", "mu*", "mu*/mu_req",
                "mu*/mu_phys");
  t << line;
  const double mu_max = *std::max_element(p.grid.mu().begin(), p.grid.mu().end());
  auto text = [](const std::optional<double>& x) {
    char b[32];
    if (!x) return std::string("-");
    std::snprintf(b, sizeof b, "%.4g", *x);
    return std::string(b);
  };
  for (std::size_t g = 0; g < criticals.size(); ++g) {
    const Critical& c = criticals[g];
    std::string star = text(c.mu_star()), r = text(ratio(c, c.mu_req)),
                rp = text(ratio(c, c.mu_phys));
    if (c.grid.kind == CriticalKind::at_or_below_grid)
      star = "<= " + star, r = "<= " + r, rp = "<= " + rp;
    if (c.grid.kind == CriticalKind::not_reached) star = "> " + text(mu_max);
    std::snprintf(line, sizeof line, "  %-*s  %10s  %10s  %12s  %10s  %11s%s\n",
                  static_cast<int>(width), group_title(p, g).c_str(), text(c.mu_req).c_str(),
                  text(c.mu_phys).c_str(), star.c_str(), r.c_str(), rp.c_str(),
                  c.grid.non_monotonic ? "  (passes below mu* too)" : "");
    t << line;
  }
  return t.str();
}

std::vector<SweepSeries> series(const Plan& p, const std::vector<SweepRow>& rows,
                                const std::vector<Critical>& criticals) {
  std::vector<std::vector<const SweepRow*>> by_group(p.grid.groups());
  for (const SweepRow& r : rows) by_group[r.group].push_back(&r);
  std::vector<SweepSeries> out;
  for (std::size_t g = 0; g < by_group.size(); ++g) {
    std::vector<const SweepRow*>& rs = by_group[g];
    std::sort(rs.begin(), rs.end(),
              [](const SweepRow* a, const SweepRow* b) { return a->mu < b->mu; });
    SweepSeries s;
    s.title = group_title(p, g);
    for (const SweepRow* r : rs) {
      s.mu.push_back(*r->mu);
      s.passes.push_back(r->passes());
      s.rms_pos.push_back(r->rms_pos);
      s.peak_slip_lat.push_back(r->peak_slip_lat);
      s.peak_slip_ratio.push_back(r->peak_slip_ratio);
    }
    s.mu_star = criticals[g].mu_star();
    s.mu_req = criticals[g].mu_req;
    out.push_back(std::move(s));
  }
  return out;
}

SweepReport execute(const Plan& p, SweepStore& store, std::ostream& progress, bool tty) {
  SweepReport report;
  report.dir = p.out;
  std::vector<SweepRow> todo;
  for (std::size_t point : p.grid.points(p.shard.value_or(Shard{})))
    if (!store.find(false, p.grid.group_of(point), point))
      todo.push_back(planned_row(p, false, p.grid.group_of(point), point, p.grid.mu_of(point)));
  progress << "skidpad sweep: " << p.out.string() << ": "
           << (p.shard ? "shard " + p.shard->text() + ", " : std::string()) << todo.size()
           << " grid runs to do, " << store.rows().size() << " rows done before, " << p.jobs
           << " workers\n";
  if (!todo.empty()) {
    ProgressBar grid_bar(ProgressStyle::runs("grid"), todo.size(), progress, tty);
    run_rows(p, store, todo, grid_bar);
    grid_bar.finish();
  }
  report.ran = todo.size();

  const auto sorted_rows = [&store] {
    std::vector<SweepRow> rows = store.rows();
    std::sort(rows.begin(), rows.end());
    return rows;
  };
  std::vector<Critical> criticals;
  if (!p.shard && !p.paper) {
    criticals = grid_criticals(p, sorted_rows());
    report.ran += refine(p, store, criticals, progress, tty);
  }
  const std::vector<SweepRow> rows = sorted_rows();
  report.rows = rows.size();
  for (const SweepRow& r : rows) report.failed += r.passes() ? 0 : 1;

  ordered_json results;
  results["scenario"] = p.name;
  results["arguments"] = p.args;
  std::optional<Basin> basin;
  if (!p.shard && has_basin(p.grid)) basin = make_basin(p.grid, rows);
  if (p.shard)
    results["shard"] = p.shard->text();
  else if (!p.paper)
    results["critical"] = critical_json(p, criticals);
  if (basin) results["basin"] = basin_json(*basin);
  results["rows"] = ordered_json::array();
  for (const SweepRow& r : rows) results["rows"].push_back(row_json(r, p.keys));
  store.write_file("results.csv", rows_csv(rows, p.keys));
  store.write_file("results.json", results.dump(2) + "\n");
  report.files = {"results.csv", "results.json"};
  if (p.shard) {
    report.summary = "shard " + p.shard->text() + ": " + std::to_string(rows.size()) +
                     " rows; mu* comes from `skidpad merge` over every shard's directory\n";
    return report;
  }
  std::vector<std::pair<std::string, Chart>> figures;  // each also as a gnuplot script
  if (!p.paper) {  // against friction
    const std::vector<SweepSeries> s = series(p, rows, criticals);
    store.write_file("sweep.gp", sweep_figure_script(s, p.tol, "sweep.png"));
    store.write_file("slip.gp", slip_figure_script(s, "slip.png"));
    figures.emplace_back("sweep", sweep_figure_chart(s, p.tol));
    figures.emplace_back("slip", slip_figure_chart(s));
    if (!basin) report.summary = summary_table(p, criticals);  // a basin has one group a start
  }
  if (basin) {
    store.write_file("basin.gp", basin_figure_script(*basin, "basin.png"));
    figures.emplace_back("basin", basin_figure_chart(*basin));
    report.summary += basin_summary(*basin);
  }
  for (const auto& f : figures) report.files.push_back(f.first + ".gp");
  for (const auto& [name, chart] : figures)
    if (write_chart_png(p.out / (name + ".png"), chart)) report.files.push_back(name + ".png");
  return report;
}

}  // namespace

SweepReport run_sweep(const SweepOptions& options, std::ostream& progress, bool tty) {
  const Plan p = make_plan(options);
  if (options.dry_run) {
    SweepReport r;
    r.dir = p.out;
    r.rows = p.shard ? p.grid.points(*p.shard).size() : p.grid.size();
    r.summary = "dry run: " + std::to_string(r.rows) + " grid runs (" +
                std::to_string(p.grid.groups()) + " groups" +
                (p.paper ? std::string(" on the paper plant")
                         : " x " + std::to_string(p.grid.mu().size()) + " frictions") +
                (p.shard ? ", shard " + p.shard->text() : std::string()) +
                "), arguments valid; nothing run or written\n";
    return r;
  }
  SweepStore store(p.out, p.args, p.keys, options.force);
  return execute(p, store, progress, tty);
}

SweepReport merge_sweeps(const std::vector<fs::path>& dirs, const fs::path& out, unsigned jobs,
                         bool force, std::ostream& progress, bool tty) {
  if (dirs.empty()) throw InputError("merge: no shard directories given");
  json first;
  std::map<int, fs::path> shards;
  int n = 0;
  for (const fs::path& d : dirs) {
    std::error_code ec;
    if (fs::weakly_canonical(d, ec) == fs::weakly_canonical(out, ec))
      throw InputError("merge: --out " + out.string() + " is one of the shard directories");
    json args = read_sweep_args(d);
    if (args.is_null()) throw InputError(d.string() + ": not a sweep directory (no sweep.json)");
    if (!args.contains("shard") || !args["shard"].is_string())
      throw InputError(d.string() + ": a whole sweep, not a shard");
    const Shard s = parse_shard(args["shard"].get<std::string>());
    args["shard"] = nullptr;
    if (first.is_null()) {
      first = args;
      n = s.n;
    } else if (args != first) {
      throw InputError(d.string() + ": another sweep than " + dirs[0].string() + " (" +
                       args_difference(args, first) + ")");
    }
    if (s.n != n)
      throw InputError(d.string() + ": shard " + s.text() + " of a sweep cut in " +
                       std::to_string(n));
    if (!shards.emplace(s.k, d).second)
      throw InputError(d.string() + ": shard " + s.text() + " given twice (also " +
                       shards[s.k].string() + ")");
  }
  for (int k = 1; k <= n; ++k)
    if (!shards.count(k)) throw InputError("merge: shard " + Shard{k, n}.text() + " is missing");

  SweepOptions o = options_from_args(first, dirs[0]);
  o.jobs = jobs;
  o.out = out;
  o.force = force;
  const Plan p = make_plan(o);
  if (p.args != first)
    throw InputError("merge: the sweep no longer matches its shards (" +
                     args_difference(first, p.args) + "); was the scenario file changed?");
  SweepStore store(p.out, p.args, p.keys, force);
  for (const auto& [k, d] : shards)
    for (const SweepRow& r : read_rows(d, p.keys))
      if (!r.refine && !store.find(false, r.group, r.point)) store.append(r);
  return execute(p, store, progress, tty);
}

}  // namespace skidpad
