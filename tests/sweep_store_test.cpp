// The sweep directory: resumes the same sweep, refuses another (unless forced, and then
// touches only its own files), drops a line cut short by a kill, and locks out a second sweep.
#include "skidpad/study/sweep_store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "skidpad/app/scenario_io.hpp"

namespace {

using namespace skidpad;
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SweepRow row(std::size_t point, double mu) {
  SweepRow r;
  r.point = point;
  r.mu = mu;
  r.controller = "twisting";
  r.values = {"30"};
  r.status = Status::ok;
  r.rms_pos = 0.01 * mu;
  return r;
}

class SweepStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skidpad_store_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string message(const nlohmann::json& args, bool force) { return message(dir_, args, force); }
  std::string message(const fs::path& dir, const nlohmann::json& args, bool force) {
    try {
      SweepStore s(dir, args, keys_, force);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(opened)";
  }

  fs::path dir_;
  const std::vector<std::string> keys_ = {"robot.m"};
  const nlohmann::json args_ = {{"mu", {0.1, 0.2}}, {"tol_m", 0.05}};
  const nlohmann::json other_ = {{"mu", {0.1, 0.3}}, {"tol_m", 0.05}};
};

TEST_F(SweepStoreTest, ResumesTheSameSweepWithItsRows) {
  {
    SweepStore s(dir_, args_, keys_, false);
    EXPECT_TRUE(s.rows().empty());
    s.append(row(0, 0.1));
    s.append(row(1, 0.2));
    EXPECT_EQ(slurp(dir_ / "rows.jsonl").size(), slurp(dir_ / "rows.jsonl").rfind('\n') + 1);
  }
  EXPECT_EQ(read_sweep_args(dir_), args_);
  SweepStore s(dir_, args_, keys_, false);
  ASSERT_EQ(s.rows().size(), 2u);
  ASSERT_TRUE(s.find(false, 0, 1));
  EXPECT_EQ(s.find(false, 0, 1)->mu, 0.2);
  EXPECT_FALSE(s.find(true, 0, 1));
}

TEST_F(SweepStoreTest, ALineCutShortIsDroppedAndOverwritten) {
  {
    SweepStore s(dir_, args_, keys_, false);
    s.append(row(0, 0.1));
  }
  std::ofstream(dir_ / "rows.jsonl", std::ios::app) << R"({"kind":"grid","gro)";
  {
    SweepStore s(dir_, args_, keys_, false);
    EXPECT_EQ(s.rows().size(), 1u);
    s.append(row(1, 0.2));
  }
  SweepStore s(dir_, args_, keys_, false);
  EXPECT_EQ(s.rows().size(), 2u);
}

TEST_F(SweepStoreTest, AnotherSweepIsRefusedUntouchedUnlessForced) {
  {
    SweepStore s(dir_, args_, keys_, false);
    s.append(row(0, 0.1));
    s.write_file("results.csv", "old\n");
  }
  std::ofstream(dir_ / "notes.txt") << "mine\n";
  const std::string rows = slurp(dir_ / "rows.jsonl"), args = slurp(dir_ / "sweep.json");
  const std::string m = message(other_, false);
  EXPECT_NE(m.find("holds a sweep with other arguments"), std::string::npos) << m;
  EXPECT_NE(m.find("mu: [0.1,0.2] vs [0.1,0.3]"), std::string::npos) << m;
  EXPECT_NE(m.find("--force"), std::string::npos) << m;
  EXPECT_EQ(slurp(dir_ / "rows.jsonl"), rows);
  EXPECT_EQ(slurp(dir_ / "sweep.json"), args);
  EXPECT_TRUE(fs::exists(dir_ / "results.csv"));

  SweepStore s(dir_, other_, keys_, true);
  EXPECT_TRUE(s.rows().empty());
  EXPECT_EQ(read_sweep_args(dir_), other_);
  EXPECT_FALSE(fs::exists(dir_ / "results.csv"));
  EXPECT_EQ(slurp(dir_ / "notes.txt"), "mine\n");  // not the sweep's: kept
}

TEST_F(SweepStoreTest, ADirectoryOfOtherFilesIsRefused) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "thesis.tex") << "\\documentclass{article}\n";
  EXPECT_NE(message(args_, false).find("holds files but no sweep"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "rows.jsonl"));
  std::ofstream(dir_ / "plain") << "x";
  EXPECT_NE(message(dir_ / "plain", args_, true).find("exists and is not a directory"),
            std::string::npos);
  EXPECT_EQ(slurp(dir_ / "plain"), "x");
}

TEST_F(SweepStoreTest, ASecondSweepInTheSameDirectoryIsLockedOut) {
  SweepStore first(dir_, args_, keys_, false);
  EXPECT_NE(message(args_, false).find("another sweep is running"), std::string::npos);
  EXPECT_NE(message(other_, true).find("another sweep is running"), std::string::npos);
  EXPECT_EQ(read_sweep_args(dir_), args_);
}

TEST(SweepArgs, DifferenceNamesTheFirstDifferingField) {
  EXPECT_EQ(args_difference({{"a", 1}, {"b", 2}}, {{"a", 1}, {"b", 3}}), "b: 2 vs 3");
  EXPECT_EQ(args_difference({{"a", 1}}, {{"a", 1}, {"c", true}}), "c: null vs true");
  EXPECT_EQ(args_difference({{"a", 1}}, {{"a", 1}}), "");
  const std::string long_diff =
      args_difference({{"mu", std::vector<double>(100, 0.125)}}, {{"mu", {0.5}}});
  EXPECT_LT(long_diff.size(), 90u);
}

}  // namespace
