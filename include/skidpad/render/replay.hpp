#pragma once
// Frames from a run's log: what the overlay shows at a logged sample, and re-rendering a
// finished MuJoCo run from its log.csv without simulating it again.

#include <mujoco/mujoco.h>

#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include "skidpad/app/run_log.hpp"
#include "skidpad/render/render_config.hpp"
#include "skidpad/render/renderer.hpp"

namespace skidpad {

// Finds the columns frames need in a log with run.cpp's columns (t_s, x_m, y_m, theta_rad,
// x_ref_m, y_ref_m, x_err_m, y_err_m, theta_err_rad, v_x_mps) and MujocoPlant's (mu_left,
// mu_right, slip_lat_mps, qpos_0 ... qpos_<nq-1>). A missing value shows as "-".
class LogFrames {
 public:
  LogFrames(const std::vector<std::string>& columns, std::string controller);

  // The frame values of `row` (log has the columns given to the constructor).
  FrameInfo info(std::span<const double> row) const;
  int nq() const { return static_cast<int>(qpos_.size()); }  // qpos_i columns found
  // Copies row's qpos_0 ... into `qpos` (nq() values).
  void qpos(std::span<const double> row, mjtNum* qpos) const;

 private:
  std::string controller_;
  int t_, x_, y_, theta_, x_ref_, y_ref_, x_err_, y_err_, theta_err_, slip_, mu_left_,
      mu_right_;
  std::vector<int> qpos_;
};

// Renders a finished run from its log: for each row in time order, its qpos are set and
// every frame due by its time t_s is drawn with that row's values (frame k at the first
// row with t_s >= k / fps; a live recording takes it at the first physics step from k / fps
// on, so the two agree when frame times are sample times). Writes through FrameRecorder,
// so into config.dir with video and progress as configured.
// Returns the number of frames. Throws std::invalid_argument if the log has no t_s or not
// m->nq qpos columns, RenderWriteError when a write fails.
std::size_t render_log(const mjModel* m, const RunLog& log, const std::string& controller,
                       const RenderConfig& config, SceneDecor decor,
                       std::ostream& out = std::cerr);

}  // namespace skidpad
