#pragma once
// Rendering a scenario's run on the MuJoCo plant, for the CLI: hooks for simulate() that
// record frames as the run goes, and re-rendering a finished run from its log.csv.

#include <cstddef>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario.hpp"
#include "skidpad/render/frame_recorder.hpp"
#include "skidpad/render/render_config.hpp"
#include "skidpad/render/replay.hpp"

namespace skidpad {

class RunRecorder final : public LogSink {
 public:
  // Throws std::invalid_argument if the scenario does not run on the MuJoCo plant or the
  // config is bad.
  RunRecorder(const Scenario& scenario, const RenderConfig& config,
              std::ostream& log = std::cerr);

  // For simulate(): on_start attaches a FrameRecorder to the plant's step observer, and
  // the recorder, as the run's LogSink (or one of them), gives it each logged sample's
  // values. RenderWriteError escapes simulate() when a frame cannot be written (the CLI:
  // exit status 4).
  RunHooks hooks();
  void begin(const std::vector<std::string>& columns, std::size_t max_rows) override;
  void append(std::span<const double> row) override;
  // After simulate(): the last frames, the video. Throws RenderWriteError.
  void finish();
  std::size_t frames() const { return recorder_ ? recorder_->frames() : 0; }

 private:
  Scenario scenario_;
  RenderConfig config_;
  std::ostream& log_;
  std::string controller_;  // the controller's name, for the overlay
  std::unique_ptr<FrameRecorder> recorder_;
  std::optional<LogFrames> frames_;
};

// Re-renders a finished MuJoCo run of `scenario` from its log.csv without simulating (the
// model is the plant's, as configured for the scenario). Returns the number of frames.
// Throws std::invalid_argument for a log without qpos columns, std::runtime_error for an
// unreadable log, RenderWriteError for a failed write.
std::size_t render_run_log(const Scenario& scenario, const std::filesystem::path& log_csv,
                           const RenderConfig& config, std::ostream& log = std::cerr);

}  // namespace skidpad
