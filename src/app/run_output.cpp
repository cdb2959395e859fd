#include "skidpad/app/run_output.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "skidpad/app/figure.hpp"

namespace skidpad {

void write_source(const std::filesystem::path& dir, const RunSource& source) {
  const nlohmann::ordered_json j{{"scenario", source.scenario.string()},
                                 {"overrides", source.overrides}};
  std::ofstream out(dir / "run.json");
  out << j.dump(2) << "\n";
  if (!out.flush()) throw std::runtime_error((dir / "run.json").string() + ": write failed");
}

RunSource read_source(const std::filesystem::path& dir) {
  const auto file = dir / "run.json";
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open (is this a run directory?)");
  try {
    const auto j = nlohmann::json::parse(in);
    return {j.at("scenario").get<std::string>(), j.at("overrides").get<std::vector<std::string>>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

RunWriter::RunWriter(const std::filesystem::path& dir, const Scenario& scenario, bool figure)
    : dir_(dir),
      scenario_(scenario),
      csv_(dir / "log.csv"),
      metrics_(scenario.metrics, scenario.controller.te) {
  if (figure) figure_.emplace(dir / "figure.dat", scenario.simulation.duration);
}

void RunWriter::begin(const std::vector<std::string>& columns, std::size_t max_rows) {
  csv_.begin(columns, max_rows);
  metrics_.begin(columns, max_rows);
  if (figure_) figure_->begin(columns, max_rows);
}

void RunWriter::append(std::span<const double> row) {
  csv_.append(row);
  metrics_.append(row);
  if (figure_) figure_->append(row);
}

Metrics RunWriter::finish(const RunOutcome& run) {
  csv_.close();
  const Metrics m = metrics_.finish(run);
  std::ofstream json(dir_ / "metrics.json");
  json << metrics_json(m, run, scenario_);
  if (!json.flush()) throw std::runtime_error((dir_ / "metrics.json").string() + ": write failed");
  if (figure_) {
    figure_->close();
    const std::string title = scenario_.name + " - " + run.controller + " on the " +
                              (scenario_.simulation.plant == PlantKind::paper ? "paper" : "MuJoCo") +
                              " plant";
    std::ofstream gp(dir_ / "figure.gp");
    gp << figure_->script(title, "figure.dat", "figure.png");
    if (!gp.flush()) throw std::runtime_error((dir_ / "figure.gp").string() + ": write failed");
    gp.close();
    write_chart_png(dir_ / "figure.png", figure_->chart(title));
  }
  return m;
}

Metrics write_run(const std::filesystem::path& dir, const RunResult& run, const Scenario& scenario,
                  bool figure) {
  RunWriter writer(dir, scenario, figure);
  run.log.replay(writer);
  return writer.finish(run);
}

}  // namespace skidpad
