#include "skidpad/mujoco/mujoco_plant.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <stdexcept>

#include "skidpad/core/checks.hpp"
#include "skidpad/core/frames.hpp"
#include "skidpad/mujoco/model_setup.hpp"

namespace skidpad {
namespace {

constexpr double settle_time = 0.5;  // rest before t = 0, to find the rest height [s]

// MuJoCo's warnings after which the simulation is wrong: a singular inertia matrix,
// dropped contacts or constraints (buffers full), a non-finite or huge state.
constexpr int fatal_warnings[] = {mjWARN_INERTIA, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL,
                                  mjWARN_BADQPOS, mjWARN_BADQVEL,     mjWARN_BADQACC};

Eigen::Quaterniond quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }
Eigen::Vector3d vec(const mjtNum* v) { return {v[0], v[1], v[2]}; }

// The orientation (w, x, y, z) of `site` in the world, its body's being q_WB.
Eigen::Vector4d site_orientation(const mjModel* m, int site, const Eigen::Quaterniond& q_WB) {
  const Eigen::Quaterniond q = q_WB * quat(m->site_quat + 4 * site);
  return {q.w(), q.x(), q.y(), q.z()};
}

// The torques the wheel observers (sensor_suite.hpp) take as input [N m], given the applied
// ones, the estimate s and the observers' speeds omega [rad/s], which resolve omega_res
// [rad/s]. A gripping wheel follows the body: the torque that gives it the wheel acceleration
// the applied torques give the body. A slipping one (seen slip beyond half the traction band)
// spins freely under tau.
Eigen::Vector2d observer_torques(const DriveParams& p, const SlipControlGains& g,
                                 const Eigen::Vector2d& tau, const DriveState& s,
                                 const Eigen::Vector2d& omega, double omega_res) {
  const Eigen::Vector2d a = body_accelerations(p, s, omega, tau);
  const Eigen::Vector2d grip =
      p.I_w * rolling_wheel_speeds(p, {0.0, a.x(), a.y()}) + p.damping * omega;
  const Eigen::Vector2d v_g = p.r * rolling_wheel_speeds(p, s);  // [m/s]
  Eigen::Vector2d out;
  for (int i = 0; i < 2; ++i) {
    const double band = g.band(v_g[i], p.r * omega_res);  // [m/s]
    out[i] = std::abs(p.r * omega[i] - v_g[i]) > 0.5 * band ? tau[i] : grip[i];
  }
  return out;
}

}  // namespace

MujocoPlant::MujocoPlant(const MujocoConfig& config, const RobotParams& robot,
                         const BodyState& initial, double te, const SensorsConfig& sensors,
                         const EstimatorConfig& estimator, const NominalScale& nominal)
    : config_(config),
      l_(robot.l),
      file_(resolve_model_path(config.model).string()),
      m_(load_model(file_)),
      d_(make_data(m_.get(), file_)),
      estimator_(start(robot, initial, te, sensors, estimator, nominal)) {}

Estimator MujocoPlant::start(const RobotParams& robot, const BodyState& initial, double te,
                             const SensorsConfig& sensors, const EstimatorConfig& estimator,
                             const NominalScale& nominal) {
  config_.validate();
  robot.validate();
  require_divides("mujoco.timestep", config_.timestep, "controller.te", te);
  sensors.validate();
  estimator.validate(sensors);
  nominal.validate();
  el_ = RobotElements::find(m_.get(), file_);
  if (estimator.resolved(sensors) == EstimatorType::ekf)  // before the traction control uses it
    wheel_resolution_ = speed_resolution(EncoderModel{sensors.encoder_cpr}.step(),
                                         estimator.wheel_bandwidth);
  WarningCapture warnings;
  try {
    configure(robot);
    drive_ = nominal_drive(drive_, nominal);
    // The traction control knows the wheels as the torque map does: nominal r and I_w.
    if (config_.traction.value_or(false))
      slip_.emplace(config_.traction_gains, drive_.r, drive_.I_w, wheel_resolution_);
    place(initial);
  } catch (const MujocoError& e) {
    throw std::invalid_argument("mujoco.model: " + file_ + ": at rest before t = 0: " + e.what());
  }
  if (const std::string w = new_fatal_warning(warnings); !w.empty())
    throw std::invalid_argument("mujoco.model: " + file_ + ": at rest before t = 0: " + w);
  if (estimator.resolved(sensors) == EstimatorType::ekf)
    start_ekf(robot, initial, sensors, estimator, nominal);
  return Estimator(config_.noise, l_, read_sensors(el_.sensors, d_.get()), initial);
}

void MujocoPlant::start_ekf(const RobotParams& robot, const BodyState& initial,
                            const SensorsConfig& sensors, const EstimatorConfig& estimator,
                            const NominalScale& nominal) {
  suite_.emplace(m_.get(), file_, sensors);
  const WheelObserverParams wheel{drive_.I_w, drive_.damping, estimator.wheel_bandwidth, 0.0, 0.0};
  suite_->start(d_.get(), wheel,
                rolling_wheel_speeds(drive_, {initial.v_x, initial.v_y, initial.v_theta}));
  const RobotParams believed = nominal_robot(robot, nominal);
  EkfModel model;
  model.d = believed.d, model.l = believed.l;
  model.eps = believed.eps, model.m = believed.m, model.Gx = believed.Gx;
  model.skid = estimator.skid_model;
  // The fix site from the M the filter believes in, d ahead of N [m].
  model.fix_arm = suite_->fix_arm(m_.get(), el_.site_N) - Eigen::Vector2d(0.0, believed.d);
  const EncoderGeometry geometry{drive_.r, drive_.h, sensors.encoder_cpr};
  ekf_.emplace(estimator, sensors, model, geometry, suite_->imu_period(), initial,
               suite_->counts(), suite_->noise());
  measured_ = ekf_->current();
  measured_.a_y = initial.a_y, measured_.a_theta = initial.a_theta;
}

std::string MujocoPlant::new_fatal_warning(WarningCapture& warnings) {
  int count = 0;
  for (int w : fatal_warnings) count += d_->warning[w].number;
  if (count == fatal_warning_count_) {
    warnings.report();
    return "";
  }
  fatal_warning_count_ = count;
  std::string text;
  for (const std::string& m : warnings.messages()) text += (text.empty() ? "" : "; ") + m;
  return text.empty() ? "MuJoCo raised a warning" : text;
}

void MujocoPlant::configure(const RobotParams& robot) {
  mjModel* m = m_.get();
  apply_options(m, config_, file_);
  check_geometry(m, el_, robot, file_);
  place_site_M(m, el_, robot.d);
  rescale_mass(m, d_.get(), el_, robot.m, file_);
  set_up_contacts(m, el_, config_);
  drive_ = extract_drive(m, d_.get(), el_, l_);
}

void MujocoPlant::place(const BodyState& initial) {
  mjModel* m = m_.get();
  mjData* d = d_.get();
  const int qa = el_.qpos, va = el_.dof;
  const double g = vec(m->opt.gravity).norm();  // [m/s^2]
  const double dt = m->opt.timestep;            // [s]
  // Moves the chassis horizontally so that M is at initial.p_WM.
  auto put_m_at_initial = [&] {
    mj_kinematics(m, d);
    for (int k = 0; k < 2; ++k)
      d->qpos[qa + k] += initial.p_WM[k] - d->site_xpos[3 * el_.site_M + k];
  };
  auto set_orientation = [&](const Eigen::Quaterniond& q) {
    const Eigen::Quaterniond n = q.normalized();
    d->qpos[qa + 3] = n.w(), d->qpos[qa + 4] = n.x(), d->qpos[qa + 5] = n.y(),
                 d->qpos[qa + 6] = n.z();
  };

  // Rest at the initial pose, under the part of gravity normal to the ground.
  mj_resetData(m, d);
  set_orientation(Eigen::AngleAxisd(initial.theta, Eigen::Vector3d::UnitZ()) *
                  quat(m->qpos0 + qa + 3));
  put_m_at_initial();
  mju_copy3(m->opt.gravity, Eigen::Vector3d(0.0, 0.0, -g * std::cos(config_.slope)).data());
  apply_friction_map();
  // The rest cache's key: the configured model (its sizes, options and every array but the
  // texture pixels, which no physics reads: 786 of its 800 KB) and the pose, in a buffer kept
  // per thread so that its pages are not mapped afresh per run.
  thread_local std::string key;
  key.clear();
  const char* buffer = static_cast<const char*>(m->buffer);
  const char* texture = reinterpret_cast<const char*>(m->tex_rgb);
  key.append(reinterpret_cast<const char*>(m), offsetof(mjModel, buffer));
  key.append(buffer, texture);
  key.append(texture + m->ntexdata, buffer + m->nbuffer);
  key.append(reinterpret_cast<const char*>(d->qpos),
             sizeof(mjtNum) * static_cast<std::size_t>(m->nq));
  if (!restore_rest(key)) {
    for (int i = 0, n = static_cast<int>(std::ceil(settle_time / dt)); i < n; ++i) mj_step(m, d);
    contact_force_[0] = contact_force_[1] = Eigen::Vector3d::Zero();
    add_contact_forces(contact_force_);
    keep_rest(key);
  }

  // Keep the rest height and tilt; restore the exact heading and position.
  const Eigen::Quaterniond q_rest = quat(d->qpos + qa + 3);
  const double yaw = heading(q_rest.toRotationMatrix().col(1), initial.theta);
  set_orientation(Eigen::AngleAxisd(initial.theta - yaw, Eigen::Vector3d::UnitZ()) * q_rest);
  put_m_at_initial();
  mj_kinematics(m, d);

  // Velocities: N moves at (v_x, v_y) in the body frame, the robot yaws at v_theta / l, the
  // wheels roll at the matching speeds.
  mju_zero(d->qvel, m->nv);
  const Eigen::Matrix3d R_WB = quat(d->qpos + qa + 3).toRotationMatrix();
  const Eigen::Vector3d w_W(0.0, 0.0, initial.v_theta / l_);  // [rad/s]
  Eigen::Vector3d v_WN = Eigen::Vector3d::Zero();              // [m/s]
  v_WN.head<2>() = initial.v_x * e_t(initial.theta) + initial.v_y * e_l(initial.theta);
  const Eigen::Vector3d r_NO = vec(d->xpos + 3 * el_.chassis) - vec(d->site_xpos + 3 * el_.site_N);
  const Eigen::Vector3d v_WO = v_WN + w_W.cross(r_NO), w_B = R_WB.transpose() * w_W;
  for (int k = 0; k < 3; ++k) d->qvel[va + k] = v_WO[k], d->qvel[va + 3 + k] = w_B[k];
  const Eigen::Vector2d wheel =
      rolling_wheel_speeds(drive_, {initial.v_x, initial.v_y, initial.v_theta});
  for (int side = 0; side < 2; ++side) d->qvel[el_.wheel_dof[side]] = wheel[side];

  // The slope: gravity tilted towards the downhill direction.
  const Eigen::Vector3d gravity(g * std::sin(config_.slope) * std::cos(config_.slope_direction),
                                g * std::sin(config_.slope) * std::sin(config_.slope_direction),
                                -g * std::cos(config_.slope));
  mju_copy3(m->opt.gravity, gravity.data());
  // The support geometry at rest (floor z = 0), for mu_phys.
  const Eigen::Vector3d p_WN = vec(d->site_xpos + 3 * el_.site_N);
  support_ = SupportModel{drive_.mass,
                          drive_.b,
                          d->subtree_com[3 * el_.chassis + 2],
                          (vec(d->geom_xpos + 3 * el_.caster_geom) - p_WN).head<2>().dot(
                              e_l(initial.theta)),
                          drive_.h,
                          drive_.I_N - drive_.mass * drive_.b * drive_.b,
                          gravity.head<2>(),
                          -gravity.z()};
  d->time = 0.0;
  steps_ = 0;
  a_c_ = {initial.a_y, initial.a_theta};
  realised_jerk_.reset();
  theta_truth_ = initial.theta;
  apply_friction_map();
  mj_step1(m, d);
  truth_ = true_state(theta_truth_);
}

namespace {

// The rest states: key -> the bytes of a rest's value, oldest dropped first when full.
struct RestCache {
  static constexpr std::size_t capacity = 64;  // entries (each ~250 KB: mjData's buffer)
  struct Entry {
    std::string value;
    bool exported = false;  // by export_rest_states, or imported
  };
  using Map = std::map<std::string, Entry, std::less<>>;
  std::mutex mutex;
  Map entries;
  std::deque<Map::iterator> order;  // oldest first

  void insert(std::string_view key, std::string value, bool exported) {
    if (entries.find(key) != entries.end()) return;
    while (entries.size() >= capacity) {
      entries.erase(order.front());
      order.pop_front();
    }
    order.push_back(entries.emplace(std::string(key), Entry{std::move(value), exported}).first);
  }
};

RestCache& rest_cache() {
  static RestCache cache;
  return cache;
}

// A rest's value: mjData's scalars (pstack up to the buffer pointer: warnings, counts, time,
// solver statistics), its whole buffer (every array: state, warm start, derived quantities,
// contacts and constraints), then the rest's contact forces. The buffer holds no pointers;
// its layout follows the model, which is in the key.
constexpr std::size_t head_begin = offsetof(mjData, pstack), head_end = offsetof(mjData, buffer);

std::size_t rest_value_size(const mjData* d) {
  return (head_end - head_begin) + static_cast<std::size_t>(d->nbuffer) + 2 * 3 * sizeof(double);
}

void append_bytes(std::string& out, const void* p, std::size_t n) {
  out.append(static_cast<const char*>(p), n);
}

}  // namespace

bool MujocoPlant::restore_rest(std::string_view key) {
  RestCache& cache = rest_cache();
  const std::lock_guard lock(cache.mutex);
  const auto it = cache.entries.find(key);
  if (it == cache.entries.end() || it->second.value.size() != rest_value_size(d_.get()))
    return false;
  const char* v = it->second.value.data();
  std::memcpy(reinterpret_cast<char*>(d_.get()) + head_begin, v, head_end - head_begin);
  v += head_end - head_begin;
  std::memcpy(d_->buffer, v, static_cast<std::size_t>(d_->nbuffer));
  v += d_->nbuffer;
  for (Eigen::Vector3d& f : contact_force_) {
    std::memcpy(f.data(), v, 3 * sizeof(double));
    v += 3 * sizeof(double);
  }
  return true;
}

void MujocoPlant::keep_rest(std::string_view key) {
  std::string value;
  value.reserve(rest_value_size(d_.get()));
  append_bytes(value, reinterpret_cast<const char*>(d_.get()) + head_begin, head_end - head_begin);
  append_bytes(value, d_->buffer, static_cast<std::size_t>(d_->nbuffer));
  for (const Eigen::Vector3d& f : contact_force_) append_bytes(value, f.data(), 3 * sizeof(double));
  RestCache& cache = rest_cache();
  const std::lock_guard lock(cache.mutex);
  cache.insert(key, std::move(value), false);
}

std::string export_rest_states() {
  RestCache& cache = rest_cache();
  const std::lock_guard lock(cache.mutex);
  std::string out;
  for (const RestCache::Map::iterator& it : cache.order) {
    if (it->second.exported) continue;
    it->second.exported = true;
    const std::uint64_t sizes[2] = {it->first.size(), it->second.value.size()};
    append_bytes(out, sizes, sizeof sizes);
    append_bytes(out, it->first.data(), it->first.size());
    append_bytes(out, it->second.value.data(), it->second.value.size());
  }
  return out;
}

void import_rest_states(std::string_view bytes) {
  RestCache& cache = rest_cache();
  const std::lock_guard lock(cache.mutex);
  while (bytes.size() >= 2 * sizeof(std::uint64_t)) {
    std::uint64_t sizes[2];
    std::memcpy(sizes, bytes.data(), sizeof sizes);
    bytes.remove_prefix(sizeof sizes);
    if (bytes.size() < sizes[0] + sizes[1]) return;  // truncated: ignored
    cache.insert(bytes.substr(0, sizes[0]), std::string(bytes.substr(sizes[0], sizes[1])), true);
    bytes.remove_prefix(sizes[0] + sizes[1]);
  }
}

Eigen::Vector3d MujocoPlant::wheel_centre(int side) const {
  const int qa = el_.qpos;
  Eigen::Vector3d offset;  // wheel centre from the chassis origin, world [m]
  mju_rotVecQuat(offset.data(), m_->body_pos + 3 * el_.wheel_body[side], d_->qpos + qa + 3);
  return vec(d_->qpos + qa) + offset;
}

void MujocoPlant::apply_friction_map() {
  for (int side = 0; side < 2; ++side) {
    if (config_.patches.empty()) {  // mujoco.mu everywhere
      mu_[side] = config_.mu;
    } else {
      const Eigen::Vector3d c = wheel_centre(side);  // contact point is below it [m]
      mu_[side] = config_.mu_at(c.x(), c.y());
    }
    m_->geom_friction[3 * el_.wheel_geom[side]] = mu_[side];
  }
}

Eigen::Vector2d MujocoPlant::torques_for(const Command& command, const DriveState& s,
                                         const Eigen::Vector2d& omega, double dt) {
  if (command.level == CommandLevel::jerk) {
    // a_c at the middle of the step: the torque realises the step's mean acceleration.
    const Eigen::Vector2d tau =
        wheel_torques(drive_, s, omega, a_c_ + 0.5 * dt * command.u);
    const Eigen::Vector2d held = realisable(tau, s, omega, dt);
    if (held == tau) {
      a_c_ += dt * command.u;
    } else {
      a_c_ = body_accelerations(drive_, s, omega, held);  // anti-windup
      jerk_limited_ = true;
    }
    return held;
  }
  const Eigen::Vector2d error =
      rolling_wheel_speeds(drive_, {0.0, command.u.x(), command.u.y()}) - omega;  // [rad/s]
  const Eigen::Vector2d tau = config_.wheel_kp * error + config_.wheel_ki * pi_integral_;
  const Eigen::Vector2d held = realisable(tau, s, omega, dt);
  for (int side = 0; side < 2; ++side)  // integrate unless it would deepen the saturation
    if (held[side] == tau[side] || error[side] * tau[side] < 0.0)
      pi_integral_[side] += dt * error[side];
  return held;
}

Eigen::Vector2d MujocoPlant::realisable(const Eigen::Vector2d& tau, const DriveState& s,
                                        const Eigen::Vector2d& omega, double dt) {
  const double limit = config_.torque_limit;  // [N m]
  if (!slip_) return tau.cwiseMax(-limit).cwiseMin(limit);
  // Ground speed of each wheel centre along the heading, from the sensors (never the truth).
  const Eigen::Vector2d v_g = drive_.r * rolling_wheel_speeds(drive_, s);  // [m/s]
  const Eigen::Vector2d sigma = drive_.r * omega - v_g;                    // slip [m/s]
  const Eigen::Vector2d held =
      slip_->limit(tau, sigma, v_g, dt).cwiseMax(-limit).cwiseMin(limit);
  slip_->record(held, sigma);
  return held;
}

void MujocoPlant::advance(const Command& command, double duration) {
  mjModel* m = m_.get();
  mjData* d = d_.get();
  const double dt = m->opt.timestep;
  if (!divides(dt, duration) || duration / dt > 1e12)
    throw std::invalid_argument("mujoco plant: advance by " + number_text(duration) +
                                " s is not a whole number of MuJoCo steps (" + number_text(dt) +
                                " s)");
  const long long n = std::llround(duration / dt);
  Eigen::Vector3d force[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const Eigen::Vector2d a_start = a_c_;  // [m/s^2]
  jerk_limited_ = false;
  WarningCapture warnings;
  try {
    for (long long k = 0; k < n; ++k) {
      Eigen::Vector2d tau;
      if (ekf_) {  // the estimate now and the encoders' speeds
        const BodyState b = ekf_->current();
        tau = torques_for(command, {b.v_x, b.v_y, b.v_theta}, suite_->wheel_speeds(), dt);
      } else {  // the oracle's ideal sensors
        const SensorReading reading = read_sensors(el_.sensors, d);
        const BodyState b = body_state(reading, l_, estimator_.state().theta);
        tau = torques_for(command, {b.v_x, b.v_y, b.v_theta}, reading.omega, dt);
      }
      for (int side = 0; side < 2; ++side) d->ctrl[el_.actuator[side]] = tau[side];
      mj_step2(m, d);
      add_contact_forces(force);
      ++steps_;
      d->time = static_cast<double>(steps_) * dt;
      apply_friction_map();
      mj_step1(m, d);
      if (suite_) {
        const BodyState b = ekf_->current();
        suite_->on_step(d, steps_, time(),
                        observer_torques(drive_, config_.traction_gains, tau,
                                         {b.v_x, b.v_y, b.v_theta}, suite_->wheel_speeds(),
                                         wheel_resolution_),
                        *ekf_);
      }
      if (observer_) observer_(m, d);
    }
  } catch (const MujocoError& e) {
    throw PlantDiverged(std::string("mujoco: ") + e.what());
  }
  if (const std::string w = new_fatal_warning(warnings); !w.empty())
    throw PlantDiverged("mujoco: the simulation is no longer valid: " + w);
  for (int side = 0; side < 2; ++side) contact_force_[side] = force[side] / static_cast<double>(n);
  realised_jerk_.reset();
  if (jerk_limited_) realised_jerk_ = (a_c_ - a_start) / duration;
  if (ekf_)
    measured_ = ekf_->sample(duration);
  else
    estimator_.update(read_sensors(el_.sensors, d), duration);
  // Unwrapped twice, as truth() was before it was kept: the heading near the last one, then
  // the state near that heading (the oracle logs' bits).
  theta_truth_ = true_heading(theta_truth_);
  truth_ = true_state(theta_truth_);
}

void MujocoPlant::add_contact_forces(Eigen::Vector3d (&sum)[2]) const {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    for (int side = 0; side < 2; ++side) {
      if (c.geom1 != el_.wheel_geom[side] && c.geom2 != el_.wheel_geom[side]) continue;
      mjtNum f[6];  // in the contact frame: normal, then tangential
      mj_contactForce(m_.get(), d_.get(), i, f);
      for (int k = 0; k < 3; ++k) sum[side] += f[k] * vec(c.frame + 3 * k);
    }
  }
}

double MujocoPlant::true_heading(double theta_near) const {
  const Eigen::Quaterniond q_WB = quat(d_->qpos + el_.qpos + 3).normalized();
  return sensed_heading(site_orientation(m_.get(), el_.site_M, q_WB), theta_near);
}

BodyState MujocoPlant::true_state(double theta_near) const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  const int qa = el_.qpos, va = el_.dof;
  const Eigen::Quaterniond q_WB = quat(d->qpos + qa + 3).normalized();
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  const Eigen::Quaterniond q_BN = quat(m->site_quat + 4 * el_.site_N);
  const Eigen::Vector3d r_ON = R_WB * vec(m->site_pos + 3 * el_.site_N);  // world [m]
  const Eigen::Vector3d w_B = vec(d->qvel + va + 3), w_W = R_WB * w_B;  // [rad/s]
  const Eigen::Vector3d v_WN = vec(d->qvel + va) + w_W.cross(r_ON);     // [m/s]

  SensorReading exact;  // what ideal sensors would read, from qpos and qvel
  exact.p_WM = vec(d->qpos + qa) + R_WB * vec(m->site_pos + 3 * el_.site_M);
  exact.q_WM = site_orientation(m, el_.site_M, q_WB);
  exact.v_N_B = (q_WB * q_BN).toRotationMatrix().transpose() * v_WN;
  exact.w_B = q_BN.toRotationMatrix().transpose() * w_B;
  BodyState b = body_state(exact, l_, theta_near);

  // Accelerations of the last physics step: qacc holds the free joint's linear acceleration
  // (world) and angular acceleration (body); dv_y/dt = a_N . e_l - yaw rate * v_x.
  const Eigen::Vector3d alpha_W = R_WB * vec(d->qacc + va + 3);
  const Eigen::Vector3d a_WN =
      vec(d->qacc + va) + alpha_W.cross(r_ON) + w_W.cross(w_W.cross(r_ON));
  b.a_y = a_WN.head<2>().dot(e_l(b.theta)) - w_W.z() * b.v_x;
  b.a_theta = l_ * alpha_W.z();
  return b;
}

Eigen::Vector2d MujocoPlant::torques() const {
  return {d_->ctrl[el_.actuator[0]], d_->ctrl[el_.actuator[1]]};
}

std::vector<std::string> MujocoPlant::extra_columns() const {
  std::vector<std::string> c = {
      "slip_lat_mps",    "slip_long_left_mps", "slip_long_right_mps", "slip_ratio_left",
      "slip_ratio_right", "mu_used_left",      "mu_used_right",       "mu_left",
      "mu_right",        "fn_left_N",          "fn_right_N",          "tau_left_Nm",
      "tau_right_Nm",    "omega_left_radps",   "omega_right_radps",   "z_N_m",
      "tilt_rad"};
  for (int i = 0; i < m_->nq; ++i) c.push_back("qpos_" + std::to_string(i));
  if (ekf_)
    c.insert(c.end(),
             {"est_x_m",          "est_y_m",           "est_theta_rad",      "est_vx_mps",
              "est_vy_mps",       "est_vtheta_mps",    "est_ay_mps2",        "est_atheta_mps2",
              "est_err_pos_m",    "est_err_x_m",       "est_err_y_m",        "est_err_theta_rad",
              "est_err_vx_mps",   "est_err_vy_mps",    "est_err_vtheta_mps", "sd_x_m",
              "sd_y_m",           "sd_theta_rad",      "sd_vx_mps",          "sd_vy_mps",
              "gyro_bias_radps",  "est_gyro_bias_radps", "accel_bias_mps2",  "est_accel_bias_mps2",
              "est_encoder_scale", "est_slip_left_mps", "est_slip_right_mps", "nees",
              "fixes_fused",      "fixes_gated",       "encoders_gated"});
  return c;
}

void MujocoPlant::estimation_values(const BodyState& truth, std::vector<double>& out) const {
  const EkfState& x = ekf_->x();
  const EkfCov& P = ekf_->P();
  const BodyState& e = measured_;
  Eigen::Matrix<double, 5, 1> err;
  err << e.p_WM.x() - truth.p_WM.x(), e.p_WM.y() - truth.p_WM.y(),
      wrap_angle(e.theta - truth.theta), e.v_x - truth.v_x, e.v_y - truth.v_y;
  const Eigen::Matrix<double, 5, 5> P5 = P.topLeftCorner<5, 5>();
  const Eigen::LLT<Eigen::Matrix<double, 5, 5>> llt(P5);
  // A P5 that is not positive definite is a failed filter: NaN, counted by the metrics.
  const double nees = llt.info() == Eigen::Success ? err.dot(llt.solve(err))
                                                   : std::numeric_limits<double>::quiet_NaN();
  const FusionCounters& n = ekf_->counters();
  const BodyState now = ekf_->current();  // what the torque map's next step sees
  const Eigen::Vector2d slip_seen =       // rim minus ground speed [m/s]
      drive_.r *
      (suite_->wheel_speeds() - rolling_wheel_speeds(drive_, {now.v_x, now.v_y, now.v_theta}));
  const double values[] = {e.p_WM.x(),
                           e.p_WM.y(),
                           e.theta,
                           e.v_x,
                           e.v_y,
                           e.v_theta,
                           e.a_y,
                           e.a_theta,
                           err.head<2>().norm(),
                           err[0],
                           err[1],
                           err[2],
                           err[3],
                           err[4],
                           e.v_theta - truth.v_theta,
                           std::sqrt(P(0, 0)),
                           std::sqrt(P(1, 1)),
                           std::sqrt(P(2, 2)),
                           std::sqrt(P(3, 3)),
                           std::sqrt(P(4, 4)),
                           suite_->gyro_bias(),
                           x[5],
                           suite_->accel_bias(),
                           x[6],
                           x[7],
                           slip_seen[0],
                           slip_seen[1],
                           nees,
                           static_cast<double>(n.fixes_fused),
                           static_cast<double>(n.fixes_gated),
                           static_cast<double>(n.encoders_gated)};
  out.insert(out.end(), std::begin(values), std::end(values));
}

void MujocoPlant::extra_values(std::vector<double>& out) const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  const int qa = el_.qpos, va = el_.dof;
  const BodyState b = truth();
  const Eigen::Matrix3d R_WB = quat(d->qpos + qa + 3).normalized().toRotationMatrix();
  const Eigen::Vector3d w_W = R_WB * vec(d->qvel + va + 3);  // [rad/s]
  double slip[2], ratio[2];  // rim speed minus ground speed of the wheel centre [m/s], [-]
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d r_OC = wheel_centre(side) - vec(d->qpos + qa);
    const double ground = (vec(d->qvel + va) + w_W.cross(r_OC)).head<2>().dot(e_l(b.theta));
    const double rim = drive_.r * d->qvel[el_.wheel_dof[side]];
    slip[side] = rim - ground;
    // Ratio against the larger speed, floored at 0.01 m/s so a robot at rest reads 0.
    ratio[side] = slip[side] / std::max({std::abs(rim), std::abs(ground), 0.01});
  }
  double normal[2], used[2];  // the floor is the plane z = 0
  for (int side = 0; side < 2; ++side) {
    normal[side] = std::abs(contact_force_[side].z());
    used[side] = normal[side] > 0.0 ? contact_force_[side].head<2>().norm() / normal[side] : 0.0;
  }
  const double values[] = {b.v_x,
                           slip[0],
                           slip[1],
                           ratio[0],
                           ratio[1],
                           used[0],
                           used[1],
                           mu_[0],
                           mu_[1],
                           normal[0],
                           normal[1],
                           d->ctrl[el_.actuator[0]],
                           d->ctrl[el_.actuator[1]],
                           d->qvel[el_.wheel_dof[0]],
                           d->qvel[el_.wheel_dof[1]],
                           d->qpos[qa + 2] + (R_WB * vec(m->site_pos + 3 * el_.site_N)).z(),
                           std::acos(std::clamp(R_WB(2, 2), -1.0, 1.0))};
  out.insert(out.end(), std::begin(values), std::end(values));
  out.insert(out.end(), d->qpos, d->qpos + m->nq);
  if (ekf_) estimation_values(b, out);
}

}  // namespace skidpad
