// `skidpad sweep` and `skidpad merge`, the real binary on the MuJoCo plant: results do not
// depend on --jobs, on being killed and resumed, or on sharding; mu* of the twisting
// controller respects physics; bad input gets one line, exit 2, and nothing is overwritten.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace {

namespace fs = std::filesystem;

// A circle of 1 m radius at 1 m/s (|a_ref| about 1 m/s^2, mu_req about 0.1), started on
// the path; 4 s simulated, errors measured from 2 s.
const char* const tight_circle = R"(
[robot]
l = 1.0
d = 0.2
r = 0.35
track = 1.0
eps = 1e-4
m = 30.0
Gx = 0.15

[reference]
v_yr = 1.0
v_thetar = 1.0

[initial]
v_y = 1.0
v_theta = 1.0

[controller]
type = "twisting"
te = 0.01

[simulation]
duration = 4.0

[metrics]
settle_time = 2.0
)";

// 5 grid points, a bisection of 3 runs (0.24 wide to 0.03 <= 0.04).
const std::string grid = " --mu 0.02:0.98:5 --mu-precision 0.04";

struct Outcome {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t lines(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skidpad_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "circle.toml") << tight_circle;
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome run(const std::string& args, const std::string& env = "") {
    const std::string cmd = "cd '" + dir_.string() + "' && " + env + " '" + SKIDPAD_BINARY + "' " +
                            args + " >out.txt 2>err.txt";
    const int raw = std::system(cmd.c_str());
    return {WEXITSTATUS(raw), slurp(dir_ / "out.txt"), slurp(dir_ / "err.txt")};
  }
  // The final files of a sweep directory, which must match byte for byte.
  void expect_same_results(const std::string& a, const std::string& b) {
    for (const char* f : {"results.csv", "results.json"}) {
      const std::string x = slurp(dir_ / a / f), y = slurp(dir_ / b / f);
      EXPECT_FALSE(x.empty()) << a << "/" << f;
      EXPECT_EQ(x, y) << a << "/" << f << " vs " << b << "/" << f;
    }
  }
  // Exit 2, exactly one line on stderr holding `what`.
  void expect_bad_input(const std::string& args, const std::string& what) {
    const Outcome o = run(args);
    EXPECT_EQ(o.status, 2) << args << "\n" << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << args << "\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  fs::path dir_;
};

TEST_F(SweepCli, JobsOneAndJobsTwoGiveIdenticalResults) {
  const Outcome one = run("sweep circle.toml" + grid + " --jobs 1 --out one");
  ASSERT_EQ(one.status, 0) << one.err;
  const Outcome two = run("sweep circle.toml" + grid + " --jobs 2 --out two");
  ASSERT_EQ(two.status, 0) << two.err;
  expect_same_results("one", "two");
  EXPECT_EQ(lines(dir_ / "one" / "results.csv"), 1u + 5u + 3u);
  for (const char* f : {"sweep.json", "rows.jsonl", "sweep.gp", "sweep.png", "slip.gp", "slip.png"})
    EXPECT_TRUE(fs::exists(dir_ / "two" / f)) << f;
  EXPECT_NE(one.out.find("critical friction mu*"), std::string::npos) << one.out;
  EXPECT_NE(one.err.find("grid 100%  5/5 runs"), std::string::npos) << one.err;  // not a tty
  // Started again with the same arguments, nothing runs and nothing changes.
  const std::string before = slurp(dir_ / "one" / "results.json");
  const Outcome again = run("sweep circle.toml" + grid + " --jobs 2 --out one");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_NE(again.out.find("(0 run now"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir_ / "one" / "results.json"), before);
}

// Killed in the grid phase (after 3 rows) and in the bisection (after 6 of 5 + 3).
TEST_F(SweepCli, AKilledSweepResumesToTheFilesOfAnUninterruptedOne) {
  ASSERT_EQ(run("sweep circle.toml" + grid + " --out whole").status, 0);
  for (const std::size_t rows_before_kill : {3u, 6u}) {
    const std::string out = "cut" + std::to_string(rows_before_kill);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::chdir(dir_.c_str()) != 0) ::_exit(127);
      std::freopen("/dev/null", "w", stderr);
      std::freopen("/dev/null", "w", stdout);
      ::execl(SKIDPAD_BINARY, SKIDPAD_BINARY, "sweep", "circle.toml", "--mu", "0.02:0.98:5",
              "--mu-precision", "0.04", "--jobs", "1", "--out", out.c_str(), nullptr);
      ::_exit(127);
    }
    while (lines(dir_ / out / "rows.jsonl") < rows_before_kill)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
    const std::size_t kept = lines(dir_ / out / "rows.jsonl");
    ASSERT_LT(kept, 8u);
    EXPECT_FALSE(fs::exists(dir_ / out / "results.csv"));

    const Outcome resumed = run("sweep circle.toml" + grid + " --jobs 2 --out " + out);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_NE(resumed.err.find(std::to_string(kept) + " rows done before"), std::string::npos)
        << resumed.err;
    EXPECT_NE(resumed.out.find("(" + std::to_string(8 - kept) + " run now"), std::string::npos)
        << resumed.out;
    expect_same_results("whole", out);
  }
}

TEST_F(SweepCli, ShardsMergedEqualTheUnshardedSweep) {
  ASSERT_EQ(run("sweep circle.toml" + grid + " --out whole").status, 0);
  for (int k = 1; k <= 2; ++k) {
    const Outcome o = run("sweep circle.toml" + grid + " --shard " + std::to_string(k) +
                          "/3 --out s" + std::to_string(k));
    ASSERT_EQ(o.status, 0) << o.err;
  }
  // The third from Slurm's array variables, as a job array with --array=0-2 sets them.
  const Outcome slurm =
      run("sweep circle.toml" + grid + " --out s3",
          "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=3");
  ASSERT_EQ(slurm.status, 0) << slurm.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "s3" / "sweep.json"))["shard"], "3/3");
  EXPECT_EQ(lines(dir_ / "s1" / "results.csv") + lines(dir_ / "s2" / "results.csv") +
                lines(dir_ / "s3" / "results.csv"),
            3u + 5u);  // headers and the grid; no bisection in shards
  EXPECT_FALSE(fs::exists(dir_ / "s1" / "sweep.png"));

  expect_bad_input("merge s1 s3 --out merged", "shard 2/3 is missing");
  expect_bad_input("merge s1 s2 s2 s3 --out merged", "given twice");
  expect_bad_input("merge s1 s2 s3 whole --out merged", "whole: a whole sweep, not a shard");
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
  const Outcome merged = run("merge s1 s2 s3 --out merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_NE(merged.out.find("(3 run now"), std::string::npos) << merged.out;  // the bisection
  expect_same_results("whole", "merged");
  EXPECT_EQ(slurp(dir_ / "whole" / "sweep.json"), slurp(dir_ / "merged" / "sweep.json"));
}

// No controller beats physics: below mu_req no path-following is possible, so mu* >= mu_req.
TEST_F(SweepCli, CriticalFrictionOfTwistingIsAtLeastMuReqAndBelowOne) {
  const Outcome o = run("sweep circle.toml --mu 0.02:0.98:5 --controller twisting --out mu");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json r = nlohmann::json::parse(slurp(dir_ / "mu" / "results.json"));
  ASSERT_EQ(r["critical"].size(), 1u);
  const nlohmann::json& c = r["critical"][0];
  EXPECT_EQ(c["kind"], "bracketed") << c.dump();
  const double mu_star = c["mu_star"], mu_req = c["mu_req"];
  EXPECT_NEAR(mu_req, 1.0 / 9.81, 0.01);
  EXPECT_GE(mu_star, mu_req) << c.dump();
  EXPECT_LT(mu_star, 1.0) << c.dump();
  EXPECT_LE(c["hi"].get<double>() - c["lo"].get<double>(), 0.005);
  EXPECT_DOUBLE_EQ(c["mu_star_over_mu_req"].get<double>(), mu_star / mu_req);
  std::cout << "[          ] twisting on a 1 m circle at 1 m/s: mu* = " << mu_star
            << ", mu_req = " << mu_req << ", ratio " << mu_star / mu_req << "\n";
}

TEST_F(SweepCli, ListOptionsBeforeTheScenarioDoNotSwallowIt) {
  const Outcome o =
      run("sweep --controller twisting --controller twisting-implicit --vary robot.m=20,30 "
          "--set mujoco.timestep=0.002 circle.toml --mu 0.5 --out lists");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json args = nlohmann::json::parse(slurp(dir_ / "lists" / "sweep.json"));
  EXPECT_EQ(args["controller"], nlohmann::json({"twisting", "twisting-implicit"}));
  EXPECT_EQ(args["set"], nlohmann::json({"mujoco.timestep=0.002"}));
  EXPECT_EQ(lines(dir_ / "lists" / "results.csv"), 1u + 4u);
}

// A basin map on the paper plant: two varied keys of [initial], no frictions; the grid
// prints as written; each controller's share of converging starts is its ok rows.
TEST_F(SweepCli, PaperPlantBasinMapOverTwoInitialKeys) {
  const Outcome o = run(
      "sweep circle.toml --plant paper --controller twisting,kanayama"
      " --vary initial.theta=0:0.6:3 --vary initial.x=-0.2,0.2 --out basin");
  ASSERT_EQ(o.status, 0) << o.err;
  const fs::path d = dir_ / "basin";
  const std::string csv = slurp(d / "results.csv");
  EXPECT_EQ(lines(d / "results.csv"), 1u + 2u * 3u * 2u);
  EXPECT_NE(csv.find("grid,2,2,,twisting,0.3,-0.2,"), std::string::npos) << csv;  // no mu
  EXPECT_EQ(csv.find("0.30000000000000004"), std::string::npos) << csv;
  for (const char* f : {"sweep.gp", "slip.gp", "sweep.png"}) EXPECT_FALSE(fs::exists(d / f)) << f;
  const std::string gp = slurp(d / "basin.gp");
  EXPECT_NE(gp.find("set xtics ('0' 0, '0.3' 1, '0.6' 2)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'kanayama: "), std::string::npos) << gp;
  EXPECT_EQ(slurp(d / "basin.png").rfind("\x89PNG", 0), 0u);  // drawn by skidpad
  const nlohmann::json r = nlohmann::json::parse(slurp(d / "results.json"));
  EXPECT_FALSE(r.contains("critical"));
  EXPECT_EQ(r["arguments"]["plant"], "paper");
  ASSERT_EQ(r["basin"]["controllers"].size(), 2u);
  EXPECT_EQ(r["basin"]["x"], "initial.theta");
  for (const nlohmann::json& c : r["basin"]["controllers"]) {
    std::size_t ok = 0;
    for (const nlohmann::json& row : r["rows"])
      ok += row["controller"] == c["controller"] && row["status"] == "ok";
    EXPECT_EQ(c["starts"], 6u);
    EXPECT_EQ(c["converging"], ok) << c.dump();
    EXPECT_DOUBLE_EQ(c["share"].get<double>(), ok / 6.0);
  }
  EXPECT_NE(o.out.find("converging starts (status ok)"), std::string::npos) << o.out;
  expect_bad_input("sweep circle.toml --plant paper --mu 0.5 --out other",
                   "--mu: the paper plant has no friction");
  // Sharded and merged, the paper plant's sweep is the same sweep.
  const std::string args = "sweep circle.toml --plant paper --controller twisting,kanayama"
                           " --vary initial.theta=0:0.6:3 --vary initial.x=-0.2,0.2";
  ASSERT_EQ(run(args + " --shard 1/2 --out p1").status, 0);
  ASSERT_EQ(run(args + " --shard 2/2 --out p2").status, 0);
  const Outcome merged = run("merge p1 p2 --out merged");
  ASSERT_EQ(merged.status, 0) << merged.err;
  expect_same_results("basin", "merged");
  EXPECT_EQ(slurp(d / "basin.gp"), slurp(dir_ / "merged" / "basin.gp"));
}

// --tol is metrics.tol_lost: the same runs and statuses either way.
TEST_F(SweepCli, TolIsAShorthandForMetricsTolLost) {
  ASSERT_EQ(run("sweep circle.toml --mu 0.05,0.5 --tol 0.02 --out a").status, 0);
  ASSERT_EQ(run("sweep circle.toml --mu 0.05,0.5 --set metrics.tol_lost=0.02 --out b").status, 0);
  EXPECT_EQ(slurp(dir_ / "a" / "results.csv"), slurp(dir_ / "b" / "results.csv"));
  EXPECT_NE(slurp(dir_ / "a" / "results.csv").find("0.02 m"), std::string::npos);
  expect_bad_input("sweep circle.toml --mu 0.5 --tol 0.02 --set metrics.tol_lost=0.02 --out c",
                   "also given as --tol");
}

TEST_F(SweepCli, BadInputGetsOneLineExitTwoAndNoDirectory) {
  const std::string s = "sweep circle.toml --out result";
  expect_bad_input(s + " --mu 0.5:0.1:3", "--mu 0.5:0.1:3: start must be below stop");
  expect_bad_input(s + " --mu -0.1,0.2", "friction must be >= 0 (-0.1)");
  expect_bad_input(s + " --mu 0.1:0.5:0", "count must be >= 2");
  expect_bad_input(s + " --mu 0.1,0.5 --vary robot.mm=20,30", "did you mean 'robot.m'");
  expect_bad_input(s + " --mu 0.1,0.5 --vary mujoco.mu=0.1,0.2", "give the frictions with --mu");
  expect_bad_input(s + " --mu 0.1,0.5 --controller twisting,nonesuch", "unknown controller");
  expect_bad_input(s + " --mu 0.1,0.5 --tol 0", "--tol: must be finite and > 0");
  expect_bad_input(s + " --mu 0.1,0.5 --set simulation.plant=paper",
                   "give the plant with --plant");
  expect_bad_input(s + " --mu 0.1,0.5 --set metrics.settle_time=5",
                   "must be below simulation.duration");
  expect_bad_input(s + " --mu 0.1,0.5 --shard 4/3", "--shard 4/3");
  expect_bad_input(s, "--mu is required");
  EXPECT_FALSE(fs::exists(dir_ / "result"));
  EXPECT_FALSE(fs::exists(dir_ / "sweeps"));
}

TEST_F(SweepCli, DryRunChecksEverythingAndWritesNothing) {
  const Outcome o = run("sweep circle.toml --mu 0.1,0.5,0.9 --controller twisting,qc3 "
                        "--vary robot.m=20,30 --shard 2/4 --out result --dry-run");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_EQ(o.out, "dry run: 3 grid runs (4 groups x 3 frictions, shard 2/4), arguments valid; "
                   "nothing run or written\n");
  expect_bad_input("sweep circle.toml --mu 0.1,0.5 --set metrics.settle_time=5 --dry-run",
                   "must be below simulation.duration");
  EXPECT_FALSE(fs::exists(dir_ / "result"));
  EXPECT_FALSE(fs::exists(dir_ / "sweeps"));
}

TEST_F(SweepCli, ADirectoryHoldingAnotherSweepIsRefusedUnlessForced) {
  ASSERT_EQ(run("sweep circle.toml --mu 0.3,0.5 --out result").status, 0);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(dir_ / "result"))
    before[e.path().filename().string()] = slurp(e.path());
  expect_bad_input(
      "sweep circle.toml --mu 0.3,0.6 --out result",
      "result: holds a sweep with other arguments (there vs here: mu: [0.3,0.5] vs [0.3,0.6])");
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(dir_ / "result"))
    after[e.path().filename().string()] = slurp(e.path());
  EXPECT_EQ(before, after);
  const Outcome forced = run("sweep circle.toml --mu 0.3,0.6 --out result --force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_NE(slurp(dir_ / "result" / "results.csv").find("grid,0,1,0.6,"), std::string::npos);
}

}  // namespace
