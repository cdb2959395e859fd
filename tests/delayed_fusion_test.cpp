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

// When a late fix is applied: after the step of its arrival tick, or before it (the step is
// then made from the fix's posterior instead of re-propagated).
enum class Arrival { after_step, before_step };

// Two filters on the same n inputs: `apply` acts on the first at fix.tick, on the second at
// tick fix.tick + delay, before or after that tick's step.
template <class Apply>
std::pair<DelayedFusion, DelayedFusion> on_time_and_late(const Inputs& in,
                                                         const FixMeasurement& fix, int delay,
                                                         Arrival arrival, Apply apply) {
  DelayedFusion on_time(filter(), 16), late(filter(), 16);
  for (std::size_t k = 0; k < in.u.size(); ++k) {
    const bool due = late.tick() + 1 == fix.tick + delay;
    if (due && arrival == Arrival::before_step) apply(late);
    on_time.step(in.u[k], 5e-3, in.enc[k]);
    late.step(in.u[k], 5e-3, in.enc[k]);
    if (on_time.tick() == fix.tick) apply(on_time);
    if (due && arrival == Arrival::after_step) apply(late);
  }
  return {on_time, late};
}

// The same operations in the same order: equal to the bit, whenever the fix arrives (the next
// tick, before its step, has nothing to re-propagate).
TEST(DelayedFusion, LateFixEqualsFixAtItsSamplingTime) {
  const int n = 40;
  const Inputs in = inputs(n);
  FixMeasurement fix;
  fix.tick = 20;
  fix.p = {0.03, -0.08};  // near the site (M moved ~0.1 m along +y; the site is 0.2 m behind)
  fix.sigma = 0.02;
  const auto fuse = [&](DelayedFusion& f) { EXPECT_EQ(f.fuse(fix), FixOutcome::fused); };
  for (Arrival arrival : {Arrival::after_step, Arrival::before_step})
    for (int delay : {1, 2, 8, 15}) {
      const auto [on_time, late] = on_time_and_late(in, fix, delay, arrival, fuse);
      EXPECT_EQ(on_time.ekf().x(), late.ekf().x()) << delay;
      EXPECT_EQ(on_time.ekf().P(), late.ekf().P()) << delay;
    }
  const DelayedFusion late = on_time_and_late(in, fix, 8, Arrival::before_step, fuse).second;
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
  const auto reset = [&](DelayedFusion& f) {
    EXPECT_EQ(f.fuse(fix), FixOutcome::gated);
    EXPECT_TRUE(f.reset(fix, 0.05, 0.05, 1.0));
  };
  for (Arrival arrival : {Arrival::after_step, Arrival::before_step}) {
    const auto [on_time, late] = on_time_and_late(in, fix, 3, arrival, reset);
    EXPECT_EQ(on_time.ekf().x(), late.ekf().x());
    EXPECT_EQ(on_time.ekf().P(), late.ekf().P());
  }
  auto [on_time, late] = on_time_and_late(in, fix, 8, Arrival::after_step, reset);
  EXPECT_TRUE(late.ekf().sliding());
  EXPECT_EQ(on_time.ekf().x(), late.ekf().x());
  EXPECT_EQ(on_time.ekf().P(), late.ekf().P());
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
