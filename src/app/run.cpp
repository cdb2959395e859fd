#include "skidpad/app/run.hpp"

#include <algorithm>
#include <optional>
#include <cmath>
#include <sstream>

#include "skidpad/app/number_text.hpp"
#include "skidpad/app/run_status.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/core/errors.hpp"
#include "skidpad/core/friction_limit.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"
#include "skidpad/plant/paper_plant.hpp"

namespace skidpad {
namespace {

constexpr double g = 9.81;  // gravity [m/s^2]

const std::vector<std::string> base_columns = {
    "t_s",           "x_m",          "y_m",           "theta_rad",     "x_ref_m",
    "y_ref_m",       "theta_ref_rad", "x_err_m",      "y_err_m",       "theta_err_rad",
    "vx_err_mps",    "vy_err_mps",   "vtheta_err_mps", "v_x_mps",      "v_y_mps",
    "v_theta_mps",   "v_xr_mps",     "v_yr_mps",      "v_thetar_mps",  "s1_mps",
    "s2_mps",        "ds1_mps2",     "ds2_mps2",      "w1_tilde_mps3", "w2_tilde_mps3"};

// The first non-finite field of the state, or nullptr.
const char* non_finite(const BodyState& b) {
  const std::pair<const char*, double> fields[] = {
      {"x", b.p_WM.x()}, {"y", b.p_WM.y()}, {"theta", b.theta}, {"v_x", b.v_x},
      {"v_y", b.v_y},    {"v_theta", b.v_theta}, {"a_y", b.a_y}, {"a_theta", b.a_theta}};
  for (const auto& [name, value] : fields)
    if (!std::isfinite(value)) return name;
  return nullptr;
}

}  // namespace

std::unique_ptr<Plant> make_plant(const Scenario& s) {
  if (s.simulation.plant == PlantKind::mujoco) {
    try {  // a model that cannot load or lacks a named element is bad input
      MujocoConfig mujoco = s.mujoco;  // traction on by default for the cascade tracker
      mujoco.traction = mujoco.traction.value_or(s.controller.type == "cascade");
      return std::make_unique<MujocoPlant>(mujoco, s.robot, s.initial, s.controller.te,
                                           s.sensors, s.estimator, s.nominal);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  return std::make_unique<PaperPlant>(s.robot, s.initial, s.simulation.step);
}

RunOutcome simulate(const Scenario& scenario, LogSink& sink, const RunHooks& hooks) {
  // The controller uses the robot as the user models it ([nominal]).
  const std::unique_ptr<Controller> own =
      make_controller(scenario.controller, nominal_robot(scenario.robot, scenario.nominal));
  return simulate(scenario, *own, sink, hooks);
}

RunOutcome simulate(const Scenario& scenario, Controller& law, LogSink& sink,
                    const RunHooks& hooks) {
  const double te = scenario.controller.te;
  // The reference uses the robot as the user models it ([nominal]).
  const RobotParams believed = nominal_robot(scenario.robot, scenario.nominal);
  ReferenceStream reference(scenario.reference, believed, scenario.simulation.duration, te);
  std::unique_ptr<Plant> plant = make_plant(scenario);
  Controller* const controller = &law;

  std::vector<std::string> columns = base_columns;
  if (controller->command_level() == CommandLevel::jerk)
    columns.insert(columns.end(), {"w1_mps3", "w2_mps3"});
  else
    columns.insert(columns.end(), {"v_y_cmd_mps", "v_theta_cmd_mps"});
  for (auto& c : plant->extra_columns()) columns.push_back(std::move(c));
  RunOutcome result;
  result.controller = controller->name();
  // mu_req and mu_phys are over the whole path: taken from every sample of the stream.
  const std::optional<SupportModel> support = plant->support();
  double mu_phys = 0.0;
  auto next_sample = [&] {
    const ReferenceSample ref = reference.next();
    if (support) mu_phys = std::max(mu_phys, sample_friction(*support, ref, scenario.robot.l));
    return ref;
  };
  if (hooks.on_start)  // the whole path from its start, for a renderer's decor
    hooks.on_start(*plant, ReferenceStream(scenario.reference, believed,
                                           scenario.simulation.duration, te));

  const auto samples = reference.size();
  sink.begin(columns, samples);
  std::vector<double> row, extra;
  for (std::size_t k = 0; k < samples; ++k) {
    const ReferenceSample ref = next_sample();
    const BodyState truth = plant->truth();
    if (const char* bad = non_finite(truth)) {
      std::ostringstream msg;
      msg << "state became non-finite: " << bad << " at t = " << ref.t << " s";
      result.status = RunStatus::diverged;
      result.failure = msg.str();
      break;
    }
    const TrackingErrors e = tracking_errors(truth, ref);
    if (const auto away = runaway(truth, e, scenario.metrics)) {
      result.status = RunStatus::diverged;
      result.failure = *away + " at t = " + decimal_text(ref.t, 1e-9) + " s";
      break;
    }
    const ControllerOutput out =
        controller->step({ref.t, plant->measure(), ref, plant->realised_jerk()});
    row = {ref.t,          truth.p_WM.x(),      truth.p_WM.y(),      truth.theta,
           ref.p_WMr.x(),  ref.p_WMr.y(),       ref.theta_r,         e.x,
           e.y,            e.theta,             e.v_x,               e.v_y,
           e.v_theta,      truth.v_x,           truth.v_y,           truth.v_theta,
           ref.v_xr,       ref.v_yr,            ref.v_thetar,        out.sliding.s(0),
           out.sliding.s(1), out.sliding.ds(0), out.sliding.ds(1),   out.w_tilde(0),
           out.w_tilde(1), out.command.u(0),    out.command.u(1)};
    extra.clear();
    plant->extra_values(extra);
    row.insert(row.end(), extra.begin(), extra.end());
    sink.append(row);
    if (k + 1 >= samples) break;
    try {
      plant->advance(out.command, te);
    } catch (const PlantDiverged& e) {
      result.status = RunStatus::diverged;
      result.failure = std::string(e.what()) + " after t = " + std::to_string(ref.t) + " s";
      break;
    }
  }
  while (!reference.done()) next_sample();
  result.mu_req = reference.max_acceleration() / g;
  if (support) result.mu_phys = mu_phys;
  return result;
}

RunResult simulate(const Scenario& scenario, const RunHooks& hooks) {
  RunResult result;
  static_cast<RunOutcome&>(result) = simulate(scenario, result.log, hooks);
  return result;
}

RunResult simulate(const Scenario& scenario, Controller& controller, const RunHooks& hooks) {
  RunResult result;
  static_cast<RunOutcome&>(result) = simulate(scenario, controller, result.log, hooks);
  return result;
}

}  // namespace skidpad
