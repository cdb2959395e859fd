// Value lists, --vary, shards and the grid's numbering.
#include "skidpad/study/sweep_grid.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "skidpad/app/scenario_io.hpp"

namespace {

using namespace skidpad;

double number(const std::string& s) {
  double x = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), x);
  return x;
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(SweepGrid, RangeHasCountPointsEvenlySpacedWithBothEndsExact) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> start(-10.0, 10.0), span(1e-3, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = start(rng), b = a + span(rng);
    const std::size_t n = 2 + trial % 40;
    const std::vector<std::string> v =
        parse_value_list(number_text(a) + ":" + number_text(b) + ":" + std::to_string(n), "--x");
    ASSERT_EQ(v.size(), n);
    EXPECT_EQ(number(v.front()), a);
    EXPECT_EQ(number(v.back()), b);
    // Each point within 1e-12 max(|a|, |b|) of a + i (b - a) / (n - 1).
    const double h = (b - a) / static_cast<double>(n - 1);
    for (std::size_t i = 1; i < n; ++i)
      EXPECT_NEAR(number(v[i]), a + static_cast<double>(i) * h,
                  1e-12 * std::max(std::abs(a), std::abs(b)) + 1e-15);
  }
  EXPECT_EQ(parse_friction_list("0.02:1.0:25").size(), 25u);
  EXPECT_EQ(parse_friction_list("0.02:1.0:25")[12], 0.51);
}

// The grid prints as a user writes it: the shortest decimal within 1e-12, not the
// rounding residue of floating point (0.1 + 0.2 = 0.30000000000000004).
TEST(SweepGrid, RangePointsAreTheShortestDecimalsNearThem) {
  EXPECT_EQ(parse_value_list("0:0.6:3", "--x"), (std::vector<std::string>{"0", "0.3", "0.6"}));
  EXPECT_EQ(parse_value_list("-1.2:1.2:9", "--x"),
            (std::vector<std::string>{"-1.2", "-0.9", "-0.6", "-0.3", "0", "0.3", "0.6", "0.9",
                                      "1.2"}));
  EXPECT_EQ(parse_value_list("0.1:0.7:4", "--x"),
            (std::vector<std::string>{"0.1", "0.3", "0.5", "0.7"}));
  EXPECT_EQ(parse_value_list("-2:2:5", "--x"),
            (std::vector<std::string>{"-2", "-1", "0", "1", "2"}));
  // A third is no short decimal: twelve digits put it within 1e-12.
  EXPECT_EQ(parse_value_list("0:1:4", "--x")[1], "0.333333333333");
}

TEST(SweepGrid, ListsKeepTheirOrderAndNumbersTheirShortestForm) {
  EXPECT_EQ(parse_value_list("0.5,0.1,0.30", "--x"),
            (std::vector<std::string>{"0.5", "0.1", "0.3"}));
  EXPECT_EQ(parse_value_list("30.0,4e1", "--x"), (std::vector<std::string>{"30", "40"}));
  EXPECT_EQ(parse_value_list("pyramidal,elliptic", "--x"),
            (std::vector<std::string>{"pyramidal", "elliptic"}));
  EXPECT_EQ(parse_value_list("0.3", "--x"), (std::vector<std::string>{"0.3"}));
  EXPECT_EQ(parse_value_list("[{x = 5, mu = 0.05}],[{x = 5, mu = 0.1}],\"a,b\"", "--x"),
            (std::vector<std::string>{"[{x = 5, mu = 0.05}]", "[{x = 5, mu = 0.1}]", "\"a,b\""}));
  EXPECT_EQ(parse_friction_list("0.1,0"), (std::vector<double>{0.1, 0.0}));
}

TEST(SweepGrid, MalformedListsSayWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"0.5:0.1:3", "start must be below stop"},
      {"0.1:0.1:3", "start must be below stop"},
      {"0.1:0.5:0", "count must be >= 2"},
      {"0.1:0.5:1", "count must be >= 2"},
      {"0.1:0.5:-3", "count must be a whole number"},
      {"0.1:0.5:2.5", "count must be a whole number"},
      {"a:0.5:3", "start and stop must be numbers"},
      {"0.1:0.5", "expected start:stop:count"},
      {"0.1:0.5:3:4", "expected start:stop:count"},
      {"[0.1,0.5", "unbalanced"},
      {"-0.1,0.2", "friction must be >= 0 (-0.1)"},
      {"-0.5:0.5:3", "friction must be >= 0 (-0.5)"},
      {"0.1,ice", "'ice' is not a number"},
      {"0.1,,0.2", "empty item"},
      {"0.1,0.10", "'0.1' is listed twice"},
      {"", "no values"},
  };
  for (const auto& [spec, what] : cases) {
    const std::string m = message([&] { parse_friction_list(spec); });
    EXPECT_NE(m.find(what), std::string::npos) << spec << ": " << m;
    EXPECT_EQ(m.rfind("--mu", 0), 0u) << m;
  }
}

TEST(SweepGrid, VaryTakesKnownKeysAndSuggestsForUnknownOnes) {
  const SweepAxis a = parse_vary("robot.m=20:40:3");
  EXPECT_EQ(a.key, "robot.m");
  EXPECT_EQ(a.values, (std::vector<std::string>{"20", "30", "40"}));
  EXPECT_NE(message([] { parse_vary("robot.mm=1,2"); }).find("did you mean 'robot.m'"),
            std::string::npos);
  EXPECT_NE(message([] { parse_vary("nothing.like.it=1,2"); }).find("unknown key"),
            std::string::npos);
  EXPECT_NE(message([] { parse_vary("mujoco.mu=0.1,0.2"); }).find("--mu"), std::string::npos);
  EXPECT_NE(message([] { parse_vary("controller.type=a,b"); }).find("--controller"),
            std::string::npos);
  EXPECT_NE(message([] { parse_vary("simulation.plant=paper"); }).find("--plant"),
            std::string::npos);
  EXPECT_NE(message([] { parse_vary("robot.m"); }).find("section.key=LIST"), std::string::npos);
  EXPECT_NE(message([] { parse_vary("robot.m=3:1:2"); }).find("--vary robot.m 3:1:2"),
            std::string::npos);
}

TEST(SweepGrid, ShardsAreOneBasedAndSlurmTasksMapOntoThem) {
  const Shard s = parse_shard("2/8");
  EXPECT_EQ(s.k, 2);
  EXPECT_EQ(s.n, 8);
  for (const char* bad : {"0/3", "4/3", "1/0", "1-3", "a/3", "2/"})
    EXPECT_NE(message([&] { parse_shard(bad); }).find("--shard"), std::string::npos) << bad;
  EXPECT_FALSE(shard_from_slurm(nullptr, nullptr, nullptr));
  EXPECT_FALSE(shard_from_slurm("3", "1", nullptr));
  const std::optional<Shard> one_based = shard_from_slurm("3", "1", "4");
  ASSERT_TRUE(one_based);
  EXPECT_EQ(one_based->text(), "3/4");
  const std::optional<Shard> zero_based = shard_from_slurm("0", "0", "4");  // --array=0-3
  ASSERT_TRUE(zero_based);
  EXPECT_EQ(zero_based->text(), "1/4");
  EXPECT_EQ(shard_from_slurm("4", nullptr, "4")->text(), "4/4");
  EXPECT_NE(message([] { shard_from_slurm("5", "1", "4"); }).find("1 <= K <= N"),
            std::string::npos);
  EXPECT_NE(message([] { shard_from_slurm("x", "1", "4"); }).find("SLURM_ARRAY_TASK_ID"),
            std::string::npos);
}

TEST(SweepGrid, FrictionRunsFastestAndShardsPartitionThePoints) {
  const SweepGrid grid({0.1, 0.2, 0.3},
                       {{"controller.type", {"a", "b"}}, {"robot.m", {"20", "30", "40"}}});
  EXPECT_EQ(grid.size(), 18u);
  EXPECT_EQ(grid.groups(), 6u);
  EXPECT_EQ(grid.mu_of(4), 0.2);
  EXPECT_EQ(grid.group_of(4), 1u);
  EXPECT_EQ(grid.values(1), (std::vector<std::string>{"b", "20"}));
  EXPECT_EQ(grid.values(2), (std::vector<std::string>{"a", "30"}));
  std::set<std::vector<std::string>> distinct;
  for (std::size_t g = 0; g < grid.groups(); ++g) distinct.insert(grid.values(g));
  EXPECT_EQ(distinct.size(), grid.groups());
  for (int n = 1; n <= 7; ++n) {
    std::vector<int> seen(grid.size(), 0);
    for (int k = 1; k <= n; ++k)
      for (std::size_t p : grid.points({k, n})) {
        ++seen[p];
        EXPECT_EQ(p % static_cast<std::size_t>(n), static_cast<std::size_t>(k - 1));
      }
    for (int c : seen) EXPECT_EQ(c, 1) << n;
  }
}

}  // namespace
