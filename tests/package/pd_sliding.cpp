// A controller of one's own on both of skidpad's plants, through the installed public API:
// a continuous PD law on the paper's sliding variables, w~ = -kp s - kd ds/dt (each s is a
// double integrator of w~, (5)), at the jerk level as the twisting law is.
//
//   pd_sliding SCENARIO   runs SCENARIO (default scenarios/paper-circle.toml, found in the
//                         installed share/skidpad) on the paper plant and on MuJoCo
#include <cstdio>
#include <string>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/app/version.hpp"
#include "skidpad/control/controller.hpp"
#include "skidpad/core/sliding.hpp"
#include "skidpad/mujoco/model_io.hpp"

namespace {

class PdSliding final : public skidpad::Controller {
 public:
  PdSliding(const skidpad::RobotParams& robot, const skidpad::SlidingGains& gains)
      : robot_(robot), gains_(gains) {}
  std::string name() const override { return "pd-sliding"; }

 private:
  skidpad::ControllerOutput do_step(const skidpad::ControllerInput& in) override {
    skidpad::ControllerOutput out;
    out.sliding = skidpad::sliding_state(robot_, gains_, in.body, in.ref);
    out.w_tilde = -kp * out.sliding.s - kd * out.sliding.ds;  // [m/s^3]
    out.command.level = skidpad::CommandLevel::jerk;  // w = w~ + d2v_r/dt2 (5)
    out.command.u = out.w_tilde + Eigen::Vector2d(in.ref.ddv_yr, in.ref.ddv_thetar);
    return out;
  }

  static constexpr double kp = 4.0;  // [1/s^2]
  static constexpr double kd = 4.0;  // [1/s]
  const skidpad::RobotParams robot_;
  const skidpad::SlidingGains gains_;
};

}  // namespace

int main(int argc, char** argv) {
  // Relative paths not in the working directory: skidpad's data (the installed share/skidpad).
  const auto file = skidpad::resolve_data_path(argc > 1 ? argv[1] : "scenarios/paper-circle.toml");
  std::printf("%s\n", skidpad::version_line().c_str());
  std::printf("scenario %s\nmodel %s\n", file.c_str(),
              skidpad::resolve_model_path(skidpad::Scenario{}.mujoco.model).c_str());
  for (const char* plant : {"paper", "mujoco"}) {
    try {
      const skidpad::Scenario s =
          skidpad::load_scenario(file, {std::string("simulation.plant=") + plant});
      PdSliding law(s.robot, s.controller.sliding);
      const skidpad::RunResult run = skidpad::simulate(s, law);
      const skidpad::Metrics m = skidpad::compute_metrics(run, s.metrics, s.controller.te);
      std::printf("%s %s %s rms_settled_m %.6g\n", plant, run.controller.c_str(),
                  skidpad::status_name(m.verdict.status).c_str(), m.position.rms_settled);
    } catch (const skidpad::InputError& e) {
      std::fprintf(stderr, "pd_sliding: %s\n", e.what());
      return 2;
    }
  }
  return 0;
}
