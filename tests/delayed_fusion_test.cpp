// Late fixes: fusing a fix k steps after it was sampled, by re-propagation from the stored
// history (posteriors kept only where a fix was sampled), gives the same estimate as fusing it
// at its sampling time, to the bit.
#include <gtest/gtest.h>

#include <deque>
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
    if (on_time.tick() == fix.tick) on_time.keep(), late.keep(), apply(on_time);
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

// Each step is re-propagated in the slide mode it was made in: a fix sampled in slide mode
// and fused after the slide ended (end_slide between the two) equals the fix fused on time.
TEST(DelayedFusion, LateFixAcrossTheEndOfASlideEqualsFixOnTime) {
  const Inputs in = inputs(40);
  FixMeasurement far;  // gated: the reset that starts the slide, on time in both filters
  far.tick = 5, far.p = {1.5, -2.0}, far.sigma = 0.02;
  FixMeasurement fix;
  fix.tick = 20, fix.p = {1.5, -1.92}, fix.sigma = 0.02;  // 15 steps at ~1 m/s on from `far`
  DelayedFusion on_time(filter(), 16), late(filter(), 16);
  for (int k = 0; k < 40; ++k) {
    for (DelayedFusion* f : {&on_time, &late}) {
      f->step(in.u[k], 5e-3, in.enc[k]);
      if (f->tick() == far.tick) {
        f->keep();
        EXPECT_TRUE(f->reset(far, 0.05, 0.05, 1.0));
      }
      if (f->tick() == fix.tick) f->keep();
      if (f->tick() == 22) f->end_slide();
    }
    if (on_time.tick() == fix.tick) EXPECT_EQ(on_time.fuse(fix), FixOutcome::fused);
    if (late.tick() == 25) EXPECT_EQ(late.fuse(fix), FixOutcome::fused);
  }
  EXPECT_FALSE(late.ekf().sliding());
  EXPECT_EQ(on_time.ekf().x(), late.ekf().x());
  EXPECT_EQ(on_time.ekf().P(), late.ekf().P());
}

// Too old: past the history, or at a step whose posterior was not kept (no fix sampled there).
TEST(DelayedFusion, TooOldAndGatedFixesLeaveTheEstimate) {
  const Inputs in = inputs(30);
  DelayedFusion f(filter(), 8);
  for (int k = 0; k < 30; ++k) {
    f.step(in.u[k], 5e-3, in.enc[k]);
    if (f.tick() == 22 || f.tick() == 28) f.keep();
  }
  const EkfState x = f.ekf().x();
  const EkfCov P = f.ekf().P();
  FixMeasurement old;
  old.tick = 30 - 8;  // the history holds ticks 23 .. 30
  EXPECT_EQ(f.fuse(old), FixOutcome::too_old);
  FixMeasurement unkept;
  for (long long tick : {26, 30}) {  // 30 took the place in the history 22 was kept in
    unkept.tick = tick;
    EXPECT_EQ(f.fuse(unkept), FixOutcome::too_old) << tick;
    EXPECT_FALSE(f.reset(unkept, 0.05, 0.05, 1.0)) << tick;
  }
  FixMeasurement outlier;
  outlier.tick = 28;
  outlier.p = {100.0, 100.0};
  EXPECT_EQ(f.fuse(outlier), FixOutcome::gated);
  EXPECT_EQ(f.ekf().x(), x);
  EXPECT_EQ(f.ekf().P(), P);
  EXPECT_FALSE(f.ekf().sliding());
}

// The estimator's protocol on n inputs: fixes (sampled at their ticks, kept there) delivered
// `delay` steps later, before that step (at once when delay is 0: fused on time); a gated fix
// is reset to. Outcomes are counted in `fused` and `reset`.
DelayedFusion run_late(const Inputs& in, const std::vector<FixMeasurement>& fixes, int delay,
                       std::size_t capacity, int& fused, int& reset) {
  DelayedFusion f(filter(), capacity);
  std::deque<FixMeasurement> pending;
  const auto deliver = [&](long long by) {
    for (; !pending.empty() && pending.front().tick + delay <= by; pending.pop_front()) {
      const FixOutcome o = f.fuse(pending.front());
      fused += o == FixOutcome::fused;
      if (o == FixOutcome::gated) reset += f.reset(pending.front(), 0.05, 0.05, 1.0);
    }
  };
  std::size_t next = 0;
  for (std::size_t k = 0; k < in.u.size(); ++k) {
    deliver(f.tick() + 1);
    f.step(in.u[k], 5e-3, in.enc[k]);
    if (next < fixes.size() && fixes[next].tick == f.tick()) {
      f.keep();
      pending.push_back(fixes[next++]);
      deliver(f.tick());
    }
  }
  return f;
}

// A fix due at the next step, two pending at once, a reset through the kept posteriors (and
// the re-propagation refreshing those of fixes still pending).
TEST(DelayedFusion, PendingFixesEqualFixesAtTheirSamplingTimes) {
  const Inputs in = inputs(40);
  std::vector<FixMeasurement> fixes(3);
  fixes[0].tick = 20, fixes[0].p = {0.03, -0.08};
  fixes[1].tick = 22, fixes[1].p = {1.5, -2.0};  // gated: reset to
  fixes[2].tick = 23, fixes[2].p = {1.5, -1.95};
  for (FixMeasurement& f : fixes) f.sigma = 0.02;
  int fused = 0, reset = 0;
  const DelayedFusion on_time = run_late(in, fixes, 0, 16, fused, reset);
  EXPECT_EQ(fused, 2);
  EXPECT_EQ(reset, 1);
  EXPECT_GT(on_time.ekf().x().head<2>().norm(), 1.0);
  for (int delay : {1, 2, 4, 9}) {
    int f = 0, r = 0;
    const DelayedFusion late = run_late(in, fixes, delay, delay, f, r);
    EXPECT_EQ(late.ekf().x(), on_time.ekf().x()) << delay;
    EXPECT_EQ(late.ekf().P(), on_time.ekf().P()) << delay;
    EXPECT_EQ(f, fused);
    EXPECT_EQ(r, reset);
  }
  int f = 0, r = 0;  // a history one step too short: every fix is too old
  const DelayedFusion short_history = run_late(in, fixes, 4, 3, f, r);
  EXPECT_EQ(f + r, 0);
  DelayedFusion none(filter(), 16);
  for (std::size_t k = 0; k < in.u.size(); ++k) none.step(in.u[k], 5e-3, in.enc[k]);
  EXPECT_EQ(short_history.ekf().x(), none.ekf().x());
}

// Property test: random fix schedules (every 1-6 steps, a fifth of them outliers the gate
// rejects and the filter resets to), random delays (1-12 steps, up to 12 fixes pending) and
// histories just long enough: equal to the bit to fusing each fix at its sampling time.
TEST(DelayedFusion, RandomSchedulesEqualFixesAtTheirSamplingTimes) {
  const Inputs in = inputs(125);  // fixes up to tick 110: all delivered by 122
  DelayedFusion truth(filter(), 1);
  std::vector<Eigen::Vector2d> site;  // the fix site along the fix-free estimate, by tick
  site.push_back(fix_position(truth.ekf().model(), truth.ekf().x()));
  for (std::size_t k = 0; k < in.u.size(); ++k) {
    truth.step(in.u[k], 5e-3, in.enc[k]);
    site.push_back(fix_position(truth.ekf().model(), truth.ekf().x()));
  }
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  int all_fused = 0, all_reset = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int every = std::uniform_int_distribution<int>(1, 6)(rng);
    const int delay = std::uniform_int_distribution<int>(1, 12)(rng);
    std::vector<FixMeasurement> fixes;
    for (long long t = 1 + trial % every; t <= 110; t += every) {
      FixMeasurement f;
      f.tick = t;
      f.sigma = 0.02;
      const bool outlier = std::uniform_int_distribution<int>(0, 4)(rng) == 0;
      f.p = site[static_cast<std::size_t>(t)] + Eigen::Vector2d(noise(rng), noise(rng)) +
            (outlier ? Eigen::Vector2d(2.0, -1.0) : Eigen::Vector2d::Zero());
      fixes.push_back(f);
    }
    int fused = 0, reset = 0, f = 0, r = 0;
    const DelayedFusion on_time = run_late(in, fixes, 0, 16, fused, reset);
    const DelayedFusion late = run_late(in, fixes, delay, static_cast<std::size_t>(delay), f, r);
    EXPECT_EQ(late.ekf().x(), on_time.ekf().x()) << trial;
    EXPECT_EQ(late.ekf().P(), on_time.ekf().P()) << trial;
    EXPECT_EQ(f, fused);
    EXPECT_EQ(r, reset);
    all_fused += fused, all_reset += reset;
  }
  EXPECT_GT(all_fused, 100);
  EXPECT_GT(all_reset, 10);
}

}  // namespace
}  // namespace skidpad
