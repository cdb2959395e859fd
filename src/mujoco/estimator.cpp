#include "skidpad/mujoco/estimator.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "skidpad/core/checks.hpp"
#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

// "site 'N'", "joint 'left_wheel'", "body 'chassis'": an element for messages.
std::string element(const mjModel* m, int type, int id) {
  const char* kind = type == mjOBJ_SITE ? "site" : type == mjOBJ_JOINT ? "joint"
                   : type == mjOBJ_BODY ? "body" : type == mjOBJ_GEOM ? "geom" : "object";
  const char* name = id >= 0 ? mj_id2name(m, type, id) : nullptr;
  return std::string(kind) + " '" + (name ? name : "#" + std::to_string(id)) + "'";
}

// The sensor `name` of `type` on element (obj_type, obj_id), measured in the world frame.
int sensor_adr(const mjModel* m, const std::string& file, const char* name, mjtSensor type,
               const char* type_name, int obj_type, int obj_id) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name);
  const std::string where = "mujoco.model: " + file + ": ";
  if (id < 0 || m->sensor_type[id] != type)
    throw std::invalid_argument(where + "no " + type_name + " sensor named '" + name + "'");
  if (m->sensor_objtype[id] != obj_type || m->sensor_objid[id] != obj_id)
    throw std::invalid_argument(where + "sensor '" + name + "' must be attached to " +
                                element(m, obj_type, obj_id) + " (it is on " +
                                element(m, m->sensor_objtype[id], m->sensor_objid[id]) + ")");
  if (m->sensor_refid[id] != -1)
    throw std::invalid_argument(where + "sensor '" + name +
                                "' must measure in the world frame (remove its reftype)");
  return m->sensor_adr[id];
}

Eigen::Quaterniond quat(const Eigen::Vector4d& q) { return {q[0], q[1], q[2], q[3]}; }

// A framequat reading (w, x, y, z) as a rotation matrix.
Eigen::Matrix3d rotation(const Eigen::Vector4d& q) {
  return quat(q).normalized().toRotationMatrix();
}

}  // namespace

SensorLayout SensorLayout::find(const mjModel* m, const std::string& file,
                                const SensorMounts& on) {
  SensorLayout s;
  s.M_pos = sensor_adr(m, file, "M_pos", mjSENS_FRAMEPOS, "framepos", mjOBJ_SITE, on.site_M);
  s.M_quat = sensor_adr(m, file, "M_quat", mjSENS_FRAMEQUAT, "framequat", mjOBJ_SITE, on.site_M);
  s.N_vel = sensor_adr(m, file, "N_vel", mjSENS_VELOCIMETER, "velocimeter", mjOBJ_SITE, on.site_N);
  s.N_gyro = sensor_adr(m, file, "N_gyro", mjSENS_GYRO, "gyro", mjOBJ_SITE, on.site_N);
  s.left_omega =
      sensor_adr(m, file, "left_omega", mjSENS_JOINTVEL, "jointvel", mjOBJ_JOINT, on.left_joint);
  s.right_omega = sensor_adr(m, file, "right_omega", mjSENS_JOINTVEL, "jointvel", mjOBJ_JOINT,
                             on.right_joint);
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

double sensed_heading(const Eigen::Vector4d& q_WM, double theta_near) {
  return heading(rotation(q_WM).col(1), theta_near);
}

BodyState body_state(const SensorReading& reading, double l, double theta_near) {
  const Eigen::Matrix3d R_WB = rotation(reading.q_WM);
  BodyState b;
  b.p_WM = reading.p_WM.head<2>();
  b.theta = heading(R_WB.col(1), theta_near);  // column 1: the body's forward axis, world
  const Eigen::Vector2d v_WN = (R_WB * reading.v_N_B).head<2>();  // [m/s]
  b.v_x = v_WN.dot(e_t(b.theta));
  b.v_y = v_WN.dot(e_l(b.theta));
  b.v_theta = l * (R_WB * reading.w_B).z();
  return b;
}

Estimator::Estimator(const SensorNoise& noise, double l, const SensorReading& first,
                     const BodyState& initial)
    : noise_(noise), l_(l), rng_(noise.seed) {
  require_positive("estimator: l", l);
  for (const double sigma : {noise.position, noise.angle, noise.velocity, noise.gyro, noise.wheel})
    require_non_negative("estimator: noise standard deviation", sigma);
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
