// The sliding-mode laws beyond the paper as Controllers on the paper plant: each tracks the
// paper's line and circle from the paper's start, and its w~ varies far less than the explicit
// twisting's.

#include "skidpad/control/sliding_mode_controllers.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "paper_loop.hpp"
#include "skidpad/control/kanayama.hpp"
#include "skidpad/control/twisting_controller.hpp"

namespace skidpad {
namespace {

const RobotParams kRobot;
const ControllerConfig kConfig;  // the paper's gains, te = 0.01 s

std::unique_ptr<Controller> make(const std::string& type) {
  if (type == "twisting") return std::make_unique<TwistingController>(kConfig, kRobot);
  if (type == "twisting-implicit")
    return std::make_unique<TwistingImplicitController>(kConfig, kRobot);
  if (type == "qc3")
    return std::make_unique<Qc3Controller>(kConfig.sliding, std::array{Qc3Gains{}, Qc3Gains{}},
                                           kConfig.te, kRobot);
  if (type == "super-twisting")
    return std::make_unique<SuperTwistingController>(
        kConfig.sliding, std::array{SuperTwistingGains{}, SuperTwistingGains{}}, kConfig.te,
        kRobot);
  return std::make_unique<Smc1Controller>(kConfig.sliding, std::array{Smc1Gains{}, Smc1Gains{}},
                                          kConfig.te, kRobot);
}

TEST(SlidingModeControllers, TrackTheLineAndTheCircleWithoutTwistingsChattering) {
  // Measured at te = 0.01 s over [15, 30] s, line / circle: max |M - M_r| [mm] and TV(w~) per
  // second [m/s^4] (both channels):
  //   twisting           1.33 / 1.57   2743 / 2846
  //   twisting-implicit  1.16 / 1.57   1.5e-5 / 1.4e-5   (|s| <= 7e-9 once there)
  //   qc3                1.25 / 1.14     65 / 65   (derivatives = model, alpha 40, L 80)
  //   super-twisting     3.74 / 4.15     90 / 90
  //   smc1               3.98 / 2.43   1.0e-4 / 8.7e-5
  for (double v_thetar : {0.0, 0.1}) {
    const auto twisting = make("twisting");
    const double tv_twisting =
        test::run_paper_loop(*twisting, v_thetar, kConfig.te, 30.0).w_tilde_variation_rate(15.0);
    for (const std::string type : {"twisting-implicit", "qc3", "super-twisting", "smc1"}) {
      const auto controller = make(type);
      EXPECT_EQ(controller->name(), type);
      const auto loop = test::run_paper_loop(*controller, v_thetar, kConfig.te, 30.0);
      const double e_max = loop.max_position_error(15.0), tv = loop.w_tilde_variation_rate(15.0);
      std::cout << type << ", v_thetar = " << v_thetar << ": max |M - M_r| after 15 s " << e_max
                << " m, TV(w~) " << tv << " per s (twisting " << tv_twisting << ")\n";
      EXPECT_LT(e_max, 0.01) << type;  // the scenarios' tolerance ball
      EXPECT_LT(tv, tv_twisting / 20.0) << type;
    }
  }
}

TEST(SlidingModeControllers, ConstructorsRejectBadGains) {
  Qc3Gains qc3;
  qc3.diff.L = qc3.alpha;  // L >= alpha holds with C = 0
  EXPECT_NO_THROW(Qc3Controller(kConfig.sliding, {qc3, qc3}, kConfig.te, kRobot));
  qc3.diff.L = 0.5 * qc3.alpha;
  EXPECT_THROW(Qc3Controller(kConfig.sliding, {Qc3Gains{}, qc3}, kConfig.te, kRobot),
               std::invalid_argument);
  SuperTwistingGains st;
  st.k2 = st.L;
  EXPECT_THROW(SuperTwistingController(kConfig.sliding, {st, st}, kConfig.te, kRobot),
               std::invalid_argument);
  // smc1's defaults (k = 5, phi = 0.1) need te < 0.04 s.
  EXPECT_THROW(Smc1Controller(kConfig.sliding, {Smc1Gains{}, Smc1Gains{}}, 0.05, kRobot),
               std::invalid_argument);
  // Every law checks its period, sliding gains and robot, not only make_controller.
  EXPECT_THROW(Qc3Controller(kConfig.sliding, {Qc3Gains{}, Qc3Gains{}}, 0.0, kRobot),
               std::invalid_argument);
  SlidingGains no_decay = kConfig.sliding;
  no_decay.lambda1 = 0.0;
  EXPECT_THROW(SuperTwistingController(no_decay, {SuperTwistingGains{}, SuperTwistingGains{}},
                                       kConfig.te, kRobot),
               std::invalid_argument);
  RobotParams flat = kRobot;
  flat.l = 0.0;
  EXPECT_THROW(KanayamaController(KanayamaGains{}, flat), std::invalid_argument);
  // The twisting laws validate their gains even when built directly (h = 0 divides by 0).
  ControllerConfig bad = kConfig;
  bad.twisting1.lambda_M = bad.twisting1.lambda_m;
  EXPECT_THROW(TwistingController(bad, kRobot), std::invalid_argument);
  EXPECT_THROW(TwistingImplicitController(bad, kRobot), std::invalid_argument);
  ControllerConfig no_period = kConfig;
  no_period.te = 0.0;
  EXPECT_THROW(TwistingImplicitController(no_period, kRobot), std::invalid_argument);
}

TEST(SlidingModeControllers, Qc3KeepsWTildeLipschitz) {
  const auto qc3 = make("qc3");
  const auto loop = test::run_paper_loop(*qc3, 0.1, kConfig.te, 10.0);
  const double bound = Qc3Gains{}.alpha * kConfig.te * (1.0 + 1e-12);
  for (std::size_t k = 1; k < loop.t.size(); ++k) {
    ASSERT_LE((loop.out[k].w_tilde - loop.out[k - 1].w_tilde).cwiseAbs().maxCoeff(), bound)
        << "t = " << loop.t[k];
  }
}

}  // namespace
}  // namespace skidpad
