// Late fixes: fusing a fix k steps after it was sampled, by re-propagation from the stored
// history, gives the same estimate as fusing it at its sampling time.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "skidpad/estimation/delayed_fusion.hpp"

namespace skidpad {
namespace {

PlanarEkf filter() {
  EkfModel m;
  m.fix_arm = {0.0, -0.2};
  EkfState x0 = EkfState::Zero();
  x0[4] = 1.0;
  return PlanarEkf(m, EkfProcessNoise{}, 0.9999, x0, EkfCov::Identity() * 1e-3);
}

struct Inputs {
  std::vector<ImuInput> u;
  std::vector<EncoderMeasurement> enc;
};

Inputs inputs(int n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  Inputs in;
  for (int k = 0; k < n; ++k) {
    in.u.push_back({0.3 + 0.01 * g(rng), 0.1 * g(rng)});
    EncoderMeasurement e;
    e.z = {1.0 + 0.01 * g(rng), 0.3 + 0.01 * g(rng)};
    e.R = Eigen::Matrix2d::Identity() * 1e-4;
    in.enc.push_back(e);
  }
  return in;
}

// Two filters on the same n inputs: `apply` acts on the first at fix.tick, on the second
// `delay` steps later.
template <class Apply>
std::pair<DelayedFusion, DelayedFusion> on_time_and_late(const Inputs& in, const FixMeasurement& fix,
                                                         int delay, Apply apply) {
  DelayedFusion on_time(filter(), 16), late(filter(), 16);
  for (std::size_t k = 0; k < in.u.size(); ++k) {
    on_time.step(in.u[k], 5e-3, in.enc[k]);
    late.step(in.u[k], 5e-3, in.enc[k]);
    if (on_time.tick() == fix.tick) apply(on_time);
    if (late.tick() == fix.tick + delay) apply(late);
  }
  return {on_time, late};
}

TEST(DelayedFusion, LateFixEqualsFixAtItsSamplingTime) {
  const int n = 40;
  const Inputs in = inputs(n);
  FixMeasurement fix;
  fix.tick = 20;
  fix.p = {0.03, -0.08};  // near the site (M moved ~0.1 m along +y; the site is 0.2 m behind)
  fix.sigma = 0.02;
  const auto [on_time, late] =
      on_time_and_late(in, fix, 8, [&](DelayedFusion& f) { EXPECT_EQ(f.fuse(fix), FixOutcome::fused); });
  EXPECT_LT((on_time.ekf().x() - late.ekf().x()).norm(), 1e-12);
  EXPECT_LT((on_time.ekf().P() - late.ekf().P()).norm(), 1e-14);
  // And it changed the estimate against a filter without the fix.
  DelayedFusion none(filter(), 16);
  for (int k = 0; k < n; ++k) none.step(in.u[k], 5e-3, in.enc[k]);
  EXPECT_GT((none.ekf().x() - late.ekf().x()).norm(), 1e-3);
}

// A gate reset to a late fix is applied at its sampling step and re-propagated: the same as
// resetting on time; too old a fix resets nothing.
TEST(DelayedFusion, LateResetEqualsResetAtItsSamplingTime) {
  const int n = 40;
  const Inputs in = inputs(n);
  FixMeasurement fix;
  fix.tick = 20;
  fix.p = {1.5, -2.0};  // metres off: a fix the gate rejects
  fix.sigma = 0.02;
  auto [on_time, late] = on_time_and_late(in, fix, 8, [&](DelayedFusion& f) {
    EXPECT_EQ(f.fuse(fix), FixOutcome::gated);
    EXPECT_TRUE(f.reset(fix, 0.05, 0.05, 1.0));
  });
  EXPECT_TRUE(late.ekf().sliding());
  EXPECT_LT((on_time.ekf().x() - late.ekf().x()).norm(), 1e-12);
  EXPECT_LT((on_time.ekf().P() - late.ekf().P()).norm(), 1e-14);
  EXPECT_GT(late.ekf().x().head<2>().norm(), 1.0);  // it moved to the fix
  FixMeasurement old = fix;
  old.tick = n - 16;
  const EkfState x = late.ekf().x();
  EXPECT_FALSE(late.reset(old, 0.05, 0.05, 1.0));
  EXPECT_EQ(late.ekf().x(), x);
  late.end_slide();
  EXPECT_FALSE(late.ekf().sliding());
}

TEST(DelayedFusion, TooOldAndGatedFixesLeaveTheEstimate) {
  const Inputs in = inputs(30);
  DelayedFusion f(filter(), 8);
  for (int k = 0; k < 30; ++k) f.step(in.u[k], 5e-3, in.enc[k]);
  const EkfState x = f.ekf().x();
  FixMeasurement old;
  old.tick = 30 - 8;  // the history holds ticks 23 .. 30
  EXPECT_EQ(f.fuse(old), FixOutcome::too_old);
  FixMeasurement outlier;
  outlier.tick = 28;
  outlier.p = {100.0, 100.0};
  EXPECT_EQ(f.fuse(outlier), FixOutcome::gated);
  EXPECT_EQ(f.ekf().x(), x);
}

}  // namespace
}  // namespace skidpad
