// `skidpad compare`, the real binary: one row a controller in compare.md and compare.csv, the
// same numbers in both and in each run's metrics.json, a figure, and bad input refused with
// one line before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace skidpad {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> all_controllers = {
    "twisting", "twisting-implicit", "qc3", "super-twisting", "smc1", "kanayama", "cascade"};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, sep);) fields.push_back(f);
  if (!line.empty() && line.back() == sep) fields.emplace_back();
  return fields;
}

// compare.csv as header name -> value, one map a controller (in file order).
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::stringstream in(test::slurp(file));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, ',');
    EXPECT_EQ(f.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < f.size() && i < header.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

// The markdown table's body rows, as cells.
std::vector<std::vector<std::string>> read_table(const fs::path& file) {
  std::stringstream in(test::slurp(file));
  std::vector<std::vector<std::string>> rows;
  bool past_rule = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("|---", 0) == 0) {
      past_rule = true;
    } else if (past_rule && line.rfind("| ", 0) == 0) {
      std::vector<std::string> cells;
      for (const std::string& c : split(line.substr(2), '|')) {
        const auto first = c.find_first_not_of(' ');
        if (first != std::string::npos)
          cells.push_back(c.substr(first, c.find_last_not_of(' ') - first + 1));
      }
      rows.push_back(cells);
    }
  }
  return rows;
}

bool is_png(const fs::path& file) { return test::slurp(file).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

class Compare : public test::CliTest {};

TEST_F(Compare, PaperPlantWritesOneRowAControllerAndTheRunsFiles) {
  const test::Outcome o = run("compare " + test::scenario_path("paper-circle") +
                              " --set simulation.duration=20" +
                              " --out result");
  ASSERT_EQ(o.status, 0) << o.err;
  const fs::path out = dir_ / "result";
  const auto table = read_table(out / "compare.md");
  const auto csv = read_csv(out / "compare.csv");
  ASSERT_EQ(table.size(), all_controllers.size());
  ASSERT_EQ(csv.size(), all_controllers.size());
  for (std::size_t i = 0; i < all_controllers.size(); ++i) {
    const std::string& c = all_controllers[i];
    EXPECT_EQ(table[i][0], c);
    EXPECT_EQ(table[i][1], "ok");
    EXPECT_EQ(csv[i].at("controller"), c);
    // The table's RMS error [mm] is the CSV's [m] to three digits, and the run's metrics.json.
    const double rms = std::stod(csv[i].at("rms_pos_settled_m"));
    EXPECT_NEAR(std::stod(table[i][2]), 1e3 * rms, 5e-3 * 1e3 * rms + 1e-12) << c;
    const auto metrics = nlohmann::json::parse(test::slurp(out / c / "metrics.json"));
    EXPECT_EQ(metrics["position_error_m"]["rms_settled"].get<double>(), rms) << c;
    EXPECT_TRUE(fs::exists(out / c / "log.csv")) << c;
    // No torques on the paper plant; kanayama has no w~.
    EXPECT_EQ(csv[i].at("torque_tv_rate_Nmps"), "") << c;
    EXPECT_EQ(csv[i].at("w_tilde_tv_rate_mps4").empty(), c == "kanayama") << c;
  }
  EXPECT_EQ(test::slurp(out / "compare.md").find("torque"), std::string::npos);
  EXPECT_NE(o.out.find("| qc3 | ok |"), std::string::npos) << o.out;  // the table, printed
  EXPECT_TRUE(fs::exists(out / "compare.gp"));
  EXPECT_TRUE(is_png(out / "compare.png"));  // drawn by skidpad
}

TEST_F(Compare, MujocoPlantAddsTheTorqueFigures) {
  const test::Outcome o = run("compare " + test::scenario_path("paper-circle") +
                              " --plant mujoco --controllers kanayama,twisting"
                              " --set simulation.duration=2 --set metrics.settle_time=1"
                              " --out result");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto csv = read_csv(dir_ / "result" / "compare.csv");
  ASSERT_EQ(csv.size(), 2u);
  EXPECT_EQ(csv[0].at("controller"), "kanayama");  // in the order given
  EXPECT_EQ(csv[1].at("controller"), "twisting");
  for (const auto& row : csv)
    for (const char* c : {"torque_tv_rate_Nmps", "torque_tv_rate_settled_Nmps",
                          "torque_hf_power_N2m2", "torque_hf_power_settled_N2m2", "energy_J"})
      EXPECT_GT(std::stod(row.at(c)), 0.0) << row.at("controller") << " " << c;
  // Explicit twisting chatters: its torque has more power above the cut-off than kanayama's.
  EXPECT_GT(std::stod(csv[1].at("torque_hf_power_settled_N2m2")),
            10.0 * std::stod(csv[0].at("torque_hf_power_settled_N2m2")));
  const std::string gp = test::slurp(dir_ / "result" / "compare.gp");
  EXPECT_NE(gp.find("tau_left_Nm"), std::string::npos);
  EXPECT_NE(gp.find("'kanayama/log.csv'"), std::string::npos);
}

TEST_F(Compare, BadInputIsOneLineAndWritesNothing) {
  const std::string s = test::scenario_path("paper-circle");
  expect_bad_input("compare " + s + " --controllers qc3,pid",
                   {"--controllers: unknown controller 'pid' (known: twisting, "});
  expect_bad_input("compare " + s + " --controllers qc3,qc3", {"--controllers: 'qc3' given twice"});
  expect_bad_input("compare " + s + " --set controller.qc3.L=5",
                   {"--set: controller.qc3.L: L >= alpha + C violated"});
  expect_bad_input("compare " + s + " --set simulation.duration=10",
                   {"metrics.settle_time: must be below simulation.duration"});
  expect_bad_input("compare " + s + " --plant gazebo", {"simulation.plant: expected"});
  expect_bad_input("compare missing.toml", {"missing.toml: cannot open the scenario file"});
}

}  // namespace
}  // namespace skidpad
