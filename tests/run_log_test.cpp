// The log sinks: the CSV streamed while a run goes is byte for byte the in-memory log's CSV,
// and the in-memory log reads back what was written.
#include "skidpad/app/run_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "render_support.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvLog, StreamedFileEqualsTheMemoryLogsCsvAndReadsBack) {
  const test::ScratchDir dir;
  // 20,000 rows of awkward numbers: well past the 64 KiB write block.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  RunLog memory({"t_s", "a_m", "b_rad"});
  CsvLog stream(dir.path() / "stream.csv");
  LogTee both{&memory, &stream};
  both.begin(memory.columns(), 20000);
  for (int k = 0; k < 20000; ++k) {
    const std::vector<double> row{k * 0.01, u(rng), u(rng) * 1e-9};
    both.append(row);
  }
  stream.close();
  memory.write_csv(dir.path() / "memory.csv");
  const std::string streamed = slurp(dir.path() / "stream.csv");
  EXPECT_GT(streamed.size(), 200000u);
  EXPECT_EQ(streamed, slurp(dir.path() / "memory.csv"));
  const RunLog back = RunLog::read_csv(dir.path() / "stream.csv");
  ASSERT_EQ(back.rows(), memory.rows());
  for (std::size_t r = 0; r < back.rows(); r += 997)
    for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(back.at(r, c), memory.at(r, c));
}

TEST(CsvLog, AFileThatCannotBeMadeIsNamed) {
  try {
    CsvLog log("/nonexistent-dir/log.csv");
    FAIL() << "no error";
  } catch (const LogWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/log.csv"), std::string::npos);
  }
}

TEST(CsvLog, ARunStreamedToDiskEqualsTheRunKeptInMemory) {
  const test::ScratchDir dir;
  const Scenario s = load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/paper-circle.toml",
                                   {"simulation.plant=\"mujoco\"", "simulation.duration=3"});
  CsvLog csv(dir.path() / "streamed.csv");
  const RunOutcome streamed = simulate(s, csv);
  csv.close();
  const RunResult kept = simulate(s);
  kept.log.write_csv(dir.path() / "kept.csv");
  EXPECT_EQ(streamed.status, kept.status);
  EXPECT_EQ(kept.log.rows(), 301u);
  EXPECT_EQ(slurp(dir.path() / "streamed.csv"), slurp(dir.path() / "kept.csv"));
}

}  // namespace
}  // namespace skidpad
