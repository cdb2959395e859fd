#include "skidpad/render/replay.hpp"

#include <stdexcept>

#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/render/frame_recorder.hpp"

namespace skidpad {
namespace {

int find(const std::vector<std::string>& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

// The value in `column`, or `missing` when the log has no such column (column < 0).
double value(std::span<const double> row, int column, double missing = OverlayInfo::none) {
  return column < 0 ? missing : row[static_cast<std::size_t>(column)];
}

}  // namespace

LogFrames::LogFrames(const std::vector<std::string>& columns, std::string controller)
    : controller_(std::move(controller)),
      t_(find(columns, "t_s")),
      x_(find(columns, "x_m")),
      y_(find(columns, "y_m")),
      theta_(find(columns, "theta_rad")),
      x_ref_(find(columns, "x_ref_m")),
      y_ref_(find(columns, "y_ref_m")),
      x_err_(find(columns, "x_err_m")),
      y_err_(find(columns, "y_err_m")),
      theta_err_(find(columns, "theta_err_rad")),
      slip_(find(columns, "slip_lat_mps") >= 0 ? find(columns, "slip_lat_mps")
                                               : find(columns, "v_x_mps")),
      mu_left_(find(columns, "mu_left")),
      mu_right_(find(columns, "mu_right")) {
  for (int i = 0;; ++i) {
    const int c = find(columns, "qpos_" + std::to_string(i));
    if (c < 0) break;
    qpos_.push_back(c);
  }
}

FrameInfo LogFrames::info(std::span<const double> row) const {
  FrameInfo f;
  f.t = value(row, t_, 0.0);
  f.p_WM = {value(row, x_, 0.0), value(row, y_, 0.0)};
  f.theta = value(row, theta_, 0.0);
  f.p_WMr = {value(row, x_ref_, 0.0), value(row, y_ref_, 0.0)};
  f.overlay.controller = controller_;
  f.overlay.mu_left = value(row, mu_left_);
  f.overlay.mu_right = value(row, mu_right_);
  f.overlay.x_err = value(row, x_err_);
  f.overlay.y_err = value(row, y_err_);
  f.overlay.theta_err = value(row, theta_err_);
  f.overlay.slip = value(row, slip_);
  return f;
}

void LogFrames::qpos(std::span<const double> row, mjtNum* qpos) const {
  for (std::size_t i = 0; i < qpos_.size(); ++i) {
    qpos[i] = row[static_cast<std::size_t>(qpos_[i])];
  }
}

std::size_t render_log(const mjModel* m, const RunLog& log, const std::string& controller,
                       const RenderConfig& config, SceneDecor decor, std::ostream& out) {
  const LogFrames frames(log.columns(), controller);
  const int t = log.index("t_s");
  if (t < 0) throw std::invalid_argument("render: the log has no t_s column");
  if (frames.nq() != m->nq) {
    throw std::invalid_argument("render: the log has " + std::to_string(frames.nq()) +
                                " qpos columns, the model needs " + std::to_string(m->nq) +
                                " (was it a MuJoCo run?)");
  }
  const double duration = log.rows() > 0 ? log.at(log.rows() - 1, static_cast<std::size_t>(t)) : 0.0;
  FrameRecorder recorder(m, config, std::move(decor), duration, out);
  const DataPtr d = make_data(m);
  for (std::size_t row = 0; row < log.rows(); ++row) {
    frames.qpos(log.row(row), d->qpos);
    const FrameInfo info = frames.info(log.row(row));
    d->time = info.t;
    recorder.observe(m, d.get());
    recorder.set_info(info);
  }
  recorder.finish();
  return recorder.frames();
}

}  // namespace skidpad
