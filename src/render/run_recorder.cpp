#include "skidpad/render/run_recorder.hpp"

#include <stdexcept>

#include "skidpad/control/nominal_model.hpp"
#include "skidpad/mujoco/mujoco_plant.hpp"

namespace skidpad {
namespace {

void require_mujoco(const Scenario& scenario) {
  if (scenario.simulation.plant != PlantKind::mujoco) {
    throw std::invalid_argument(
        "render: rendering needs the MuJoCo plant (simulation.plant = \"mujoco\")");
  }
}

std::string controller_name(const Scenario& scenario) {
  return make_controller(scenario.controller, scenario.robot)->name();
}

}  // namespace

RunRecorder::RunRecorder(const Scenario& scenario, const RenderConfig& config,
                         std::ostream& log)
    : scenario_(scenario), config_(config), log_(log), controller_(controller_name(scenario)) {
  require_mujoco(scenario_);
  config_.validate();
}

RunHooks RunRecorder::hooks() {
  RunHooks hooks;
  hooks.on_start = [this](Plant& plant, ReferenceStream reference) {
    auto& mujoco = dynamic_cast<MujocoPlant&>(plant);
    recorder_ = std::make_unique<FrameRecorder>(mujoco.model(), config_,
                                                make_decor(std::move(reference), scenario_.mujoco),
                                                scenario_.simulation.duration, log_);
    recorder_->observe(mujoco.model(), mujoco.data());
    mujoco.set_step_observer(recorder_->observer());
  };
  return hooks;
}

void RunRecorder::begin(const std::vector<std::string>& columns, std::size_t) {
  frames_.emplace(columns, controller_);
}

void RunRecorder::append(std::span<const double> row) { recorder_->set_info(frames_->info(row)); }

void RunRecorder::finish() {
  if (recorder_) recorder_->finish();
}

std::size_t render_run_log(const Scenario& scenario, const std::filesystem::path& log_csv,
                           const RenderConfig& config, std::ostream& log) {
  require_mujoco(scenario);
  const RunLog run_log = RunLog::read_csv(log_csv);
  const MujocoPlant plant(scenario.mujoco, scenario.robot, scenario.initial,
                          scenario.controller.te);
  // The path the run followed: its reference uses the robot as the user models it.
  ReferenceStream reference(scenario.reference, nominal_robot(scenario.robot, scenario.nominal),
                            scenario.simulation.duration, scenario.controller.te);
  return render_log(plant.model(), run_log, controller_name(scenario), config,
                    make_decor(std::move(reference), scenario.mujoco), log);
}

}  // namespace skidpad
