#include "skidpad/mujoco/estimator.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "skidpad/core/frames.hpp"
#include "skidpad/mujoco/sensor_address.hpp"

namespace skidpad {
namespace {

Eigen::Quaterniond quat(const Eigen::Vector4d& q) { return {q[0], q[1], q[2], q[3]}; }

}  // namespace

SensorLayout SensorLayout::find(const mjModel* m, const std::string& file) {
  SensorLayout s;
  s.M_pos = sensor_address(m, file, "M_pos", mjSENS_FRAMEPOS, "framepos");
  s.M_quat = sensor_address(m, file, "M_quat", mjSENS_FRAMEQUAT, "framequat");
  s.N_vel = sensor_address(m, file, "N_vel", mjSENS_VELOCIMETER, "velocimeter");
  s.N_gyro = sensor_address(m, file, "N_gyro", mjSENS_GYRO, "gyro");
  s.left_omega = sensor_address(m, file, "left_omega", mjSENS_JOINTVEL, "jointvel");
  s.right_omega = sensor_address(m, file, "right_omega", mjSENS_JOINTVEL, "jointvel");
  return s;
}

SensorReading read_sensors(const SensorLayout& layout, const mjData* d) {
  const mjtNum* s = d->sensordata;
  SensorReading r;
  r.p_WM = Eigen::Map<const Eigen::Vector3d>(s + layout.M_pos);
  r.q_WM = Eigen::Map<const Eigen::Vector4d>(s + layout.M_quat);
  r.v_N_B = Eigen::Map<const Eigen::Vector3d>(s + layout.N_vel);
  r.w_B = Eigen::Map<const Eigen::Vector3d>(s + layout.N_gyro);
  r.omega = {s[layout.left_omega], s[layout.right_omega]};
  return r;
}

BodyState body_state(const SensorReading& reading, double l, double theta_near) {
  const Eigen::Matrix3d R_WB = quat(reading.q_WM).normalized().toRotationMatrix();
  const Eigen::Vector3d e_l_W = R_WB.col(1);  // the body's forward axis, world
  BodyState b;
  b.p_WM = reading.p_WM.head<2>();
  b.theta = theta_near + wrap_angle(std::atan2(-e_l_W.x(), e_l_W.y()) - theta_near);
  const Eigen::Vector2d v_WN = (R_WB * reading.v_N_B).head<2>();  // [m/s]
  b.v_x = v_WN.dot(e_t(b.theta));
  b.v_y = v_WN.dot(e_l(b.theta));
  b.v_theta = l * (R_WB * reading.w_B).z();
  return b;
}

Estimator::Estimator(const SensorNoise& noise, double l, const SensorReading& first,
                     const BodyState& initial)
    : noise_(noise), l_(l), rng_(noise.seed) {
  const double theta0 = initial.theta;
  state_ = body_state(noisy(first), l_, theta0);
  state_.a_y = initial.a_y;
  state_.a_theta = initial.a_theta;
}

void Estimator::update(const SensorReading& reading, double dt) {
  const BodyState previous = state_;
  state_ = body_state(noisy(reading), l_, previous.theta);
  state_.a_y = (state_.v_y - previous.v_y) / dt;
  state_.a_theta = (state_.v_theta - previous.v_theta) / dt;
}

SensorReading Estimator::noisy(SensorReading r) {
  auto add = [this](auto& v, double sigma) {
    if (sigma <= 0.0) return;
    std::normal_distribution<double> n(0.0, sigma);
    for (auto& x : v) x += n(rng_);
  };
  add(r.p_WM, noise_.position);
  add(r.v_N_B, noise_.velocity);
  add(r.w_B, noise_.gyro);
  add(r.omega, noise_.wheel);
  if (noise_.angle > 0.0) {
    const double yaw = std::normal_distribution<double>(0.0, noise_.angle)(rng_);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) * quat(r.q_WM);
    r.q_WM = {q.w(), q.x(), q.y(), q.z()};
  }
  return r;
}

}  // namespace skidpad
