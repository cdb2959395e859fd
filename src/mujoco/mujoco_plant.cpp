#include "skidpad/mujoco/mujoco_plant.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

constexpr double settle_time = 0.5;  // rest before t = 0, to find the rest height [s]

std::string show(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

Eigen::Quaterniond quat(const mjtNum* q) { return {q[0], q[1], q[2], q[3]}; }
Eigen::Vector3d vec(const mjtNum* v) { return {v[0], v[1], v[2]}; }

// Heading of a body whose forward axis is the second column of R_WB [rad], near theta_near.
double heading(const Eigen::Matrix3d& R_WB, double theta_near) {
  return theta_near + wrap_angle(std::atan2(-R_WB(0, 1), R_WB(1, 1)) - theta_near);
}

}  // namespace

MujocoPlant::MujocoPlant(const MujocoConfig& config, const RobotParams& robot,
                         const BodyState& initial, double te, const SensorsConfig& sensors,
                         const EstimatorConfig& estimator, const NominalScale& nominal)
    : config_(config),
      l_(robot.l),
      file_(resolve_model_path(config.model).string()),
      m_(load_model(file_)),
      d_(make_data(m_.get())),
      estimator_(start(robot, initial, te, sensors, estimator, nominal)) {}

Estimator MujocoPlant::start(const RobotParams& robot, const BodyState& initial, double te,
                             const SensorsConfig& sensors, const EstimatorConfig& estimator,
                             const NominalScale& nominal) {
  config_.validate();
  robot.validate();
  const double q = te / config_.timestep;
  if (!(te > 0.0) || std::abs(q - std::round(q)) > 1e-9 * std::max(1.0, q))
    throw std::invalid_argument("mujoco.timestep: must divide controller.te (timestep = " +
                                show(config_.timestep) + ", te = " + show(te) + ")");
  sensors.validate();
  estimator.validate(sensors);
  nominal.validate();
  find_elements();
  configure(robot);
  drive_ = nominal_drive(drive_, nominal);
  place(initial);
  if (estimator.resolved(sensors) == EstimatorType::ekf)
    start_ekf(robot, initial, sensors, estimator, nominal);
  return Estimator(config_.noise, l_, read_sensors(sensors_, d_.get()), initial);
}

void MujocoPlant::start_ekf(const RobotParams& robot, const BodyState& initial,
                            const SensorsConfig& sensors, const EstimatorConfig& estimator,
                            const NominalScale& nominal) {
  suite_.emplace(m_.get(), file_, sensors);
  suite_->start(d_.get());
  const RobotParams believed = nominal_robot(robot, nominal);
  EkfModel model;
  model.d = believed.d, model.l = believed.l;
  model.eps = believed.eps, model.m = believed.m, model.Gx = believed.Gx;
  model.skid = estimator.skid_model;
  // The fix site from the M the filter believes in, d ahead of N [m].
  model.fix_arm = suite_->fix_arm(m_.get(), site_N_) - Eigen::Vector2d(0.0, believed.d);
  const EncoderGeometry geometry{drive_.r, drive_.h, sensors.encoder_cpr};
  ekf_.emplace(estimator, sensors, model, geometry, suite_->imu_period(), initial,
               suite_->counts(), suite_->noise());
  measured_ = ekf_->current();
  measured_.a_y = initial.a_y, measured_.a_theta = initial.a_theta;
}

void MujocoPlant::find_elements() {
  const mjModel* m = m_.get();
  auto id = [&](mjtObj type, const char* type_name, const char* name) {
    const int i = mj_name2id(m, type, name);
    if (i < 0)
      throw std::invalid_argument("mujoco.model: " + file_ + ": no " + type_name + " named '" +
                                  name + "'");
    return i;
  };
  auto require = [&](bool ok, const std::string& problem) {
    if (!ok) throw std::invalid_argument("mujoco.model: " + file_ + ": " + problem);
  };
  chassis_ = id(mjOBJ_BODY, "body", "chassis");
  const int root = id(mjOBJ_JOINT, "joint", "root");
  require(m->jnt_type[root] == mjJNT_FREE && m->jnt_bodyid[root] == chassis_,
          "joint 'root' must be the free joint of body 'chassis'");
  site_N_ = id(mjOBJ_SITE, "site", "N");
  site_M_ = id(mjOBJ_SITE, "site", "M");
  require(m->site_bodyid[site_N_] == chassis_ && m->site_bodyid[site_M_] == chassis_,
          "sites 'N' and 'M' must be on body 'chassis'");
  const char* joints[2] = {"left_wheel", "right_wheel"};
  const char* motors[2] = {"left_motor", "right_motor"};
  for (int side = 0; side < 2; ++side) {
    const int j = id(mjOBJ_JOINT, "joint", joints[side]);
    require(m->jnt_type[j] == mjJNT_HINGE, std::string("joint '") + joints[side] +
                                               "' must be a hinge");
    wheel_body_[side] = m->jnt_bodyid[j];
    wheel_dof_[side] = m->jnt_dofadr[j];
    require(m->body_parentid[wheel_body_[side]] == chassis_,
            std::string("the body of joint '") + joints[side] + "' must be a child of 'chassis'");
    wheel_geom_[side] = id(mjOBJ_GEOM, "geom", joints[side]);
    require(m->geom_type[wheel_geom_[side]] == mjGEOM_SPHERE &&
                m->geom_bodyid[wheel_geom_[side]] == wheel_body_[side],
            std::string("geom '") + joints[side] + "' must be a sphere on its wheel's body");
    actuator_[side] = id(mjOBJ_ACTUATOR, "actuator", motors[side]);
    require(m->actuator_trntype[actuator_[side]] == mjTRN_JOINT &&
                m->actuator_trnid[2 * actuator_[side]] == j,
            std::string("actuator '") + motors[side] + "' must drive joint '" + joints[side] + "'");
  }
  caster_geom_ = id(mjOBJ_GEOM, "geom", "caster");
  sensors_ = SensorLayout::find(m, file_);
}

void MujocoPlant::configure(const RobotParams& robot) {
  mjModel* m = m_.get();
  mjData* d = d_.get();
  if (m->opt.integrator == mjINT_RK4)
    throw std::invalid_argument("mujoco.model: " + file_ +
                                ": integrator RK4 is not supported (use Euler or implicit)");
  m->opt.timestep = config_.timestep;
  m->opt.cone = config_.cone == ConeType::elliptic ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m->opt.impratio = config_.impratio;
  m->opt.noslip_iterations = config_.noslip_iterations;

  // Geometry the controller relies on must match the model.
  const double r = m->geom_size[3 * wheel_geom_[0]];  // wheel (sphere) radius [m]
  const double track = (vec(m->body_pos + 3 * wheel_body_[1]) -
                        vec(m->body_pos + 3 * wheel_body_[0])).norm();  // [m]
  if (std::abs(r - robot.r) > 1e-9 || std::abs(m->geom_size[3 * wheel_geom_[1]] - r) > 1e-9)
    throw std::invalid_argument("robot.r: must equal the wheel radius of " + file_ + " (" +
                                show(r) + " m), got " + show(robot.r) + " m");
  if (std::abs(track - robot.track) > 1e-9)
    throw std::invalid_argument("robot.track: must equal the wheel spacing of " + file_ +
                                " (" + show(track) + " m), got " + show(robot.track) + " m");
  // M is robot.d ahead of N along the body's forward axis (+y).
  for (int k = 0; k < 3; ++k)
    m->site_pos[3 * site_M_ + k] = m->site_pos[3 * site_N_ + k] + (k == 1 ? robot.d : 0.0);

  // Total mass robot.m: rescale the chassis, keeping its inertia's shape.
  const double others = m->body_subtreemass[chassis_] - m->body_mass[chassis_];  // [kg]
  if (!(robot.m > others))
    throw std::invalid_argument("robot.m: must exceed the wheels' mass of " + file_ + " (" +
                                show(others) + " kg), got " + show(robot.m) + " kg");
  const double scale = (robot.m - others) / m->body_mass[chassis_];
  m->body_mass[chassis_] *= scale;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * chassis_ + k] *= scale;
  mj_setConst(m, d);

  // Contacts: the wheels decide (highest priority); the caster stays frictionless.
  const int condim = config_.mu_rolling > 0.0 ? 6 : config_.mu_torsional > 0.0 ? 4 : 3;
  for (int g : wheel_geom_) {
    m->geom_condim[g] = condim;
    m->geom_friction[3 * g + 1] = config_.mu_torsional;
    m->geom_friction[3 * g + 2] = config_.mu_rolling;
  }
  for (int g : {wheel_geom_[0], wheel_geom_[1], caster_geom_}) {
    std::copy(config_.solref.begin(), config_.solref.end(), m->geom_solref + mjNREF * g);
    std::copy(config_.solimp.begin(), config_.solimp.end(), m->geom_solimp + mjNIMP * g);
  }
  for (int a : actuator_) {
    m->actuator_ctrllimited[a] = 1;
    m->actuator_forcelimited[a] = 1;
    m->actuator_ctrlrange[2 * a] = m->actuator_forcerange[2 * a] = -config_.torque_limit;
    m->actuator_ctrlrange[2 * a + 1] = m->actuator_forcerange[2 * a + 1] = config_.torque_limit;
  }

  // The nominal model (wheel_torques.hpp) from the compiled model at qpos0.
  mj_resetData(m, d);
  mj_kinematics(m, d);
  const Eigen::Matrix3d R_WC = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(
      d->xmat + 9 * chassis_);
  const Eigen::Vector3d p_WN = vec(d->site_xpos + 3 * site_N_);
  double mass = 0.0, first_moment = 0.0, I_N = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != m->body_rootid[chassis_]) continue;
    const Eigen::Matrix3d R_CI =
        R_WC.transpose() *
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Eigen::Matrix3d I_C = R_CI * vec(m->body_inertia + 3 * b).asDiagonal() *
                                R_CI.transpose();  // about the body's CoM, chassis axes
    const Eigen::Vector3d c = R_WC.transpose() * (vec(d->xipos + 3 * b) - p_WN);  // from N
    mass += m->body_mass[b];
    first_moment += m->body_mass[b] * c.y();
    I_N += I_C(2, 2) + m->body_mass[b] * (c.x() * c.x() + c.y() * c.y());
  }
  double I_w = 0.0, damping = 0.0, h = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int b = wheel_body_[side], j = m->dof_jntid[wheel_dof_[side]];
    const Eigen::Matrix3d R_WI =
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Eigen::Vector3d axis = R_WI.transpose() * vec(d->xaxis + 3 * j);
    I_w += 0.5 * (axis.cwiseAbs2().dot(vec(m->body_inertia + 3 * b)) +
                  m->dof_armature[wheel_dof_[side]]);
    damping += 0.5 * m->dof_damping[wheel_dof_[side]];
    h += 0.5 * std::abs((R_WC.transpose() * (vec(d->xanchor + 3 * j) - p_WN)).x());
  }
  drive_ = DriveParams{mass, first_moment / mass, I_N, I_w, h, r, l_, damping};
  drive_.validate();
  if (config_.traction.value_or(false)) slip_.emplace(config_.traction_gains, r, I_w);
}

void MujocoPlant::place(const BodyState& initial) {
  mjModel* m = m_.get();
  mjData* d = d_.get();
  const int qa = m->jnt_qposadr[m->body_jntadr[chassis_]];
  const int va = m->jnt_dofadr[m->body_jntadr[chassis_]];
  const double g = vec(m->opt.gravity).norm();  // [m/s^2]
  const double dt = m->opt.timestep;            // [s]
  // Moves the chassis horizontally so that M is at initial.p_WM.
  auto put_m_at_initial = [&] {
    mj_kinematics(m, d);
    for (int k = 0; k < 2; ++k) d->qpos[qa + k] += initial.p_WM[k] - d->site_xpos[3 * site_M_ + k];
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
  for (int i = 0, n = static_cast<int>(std::ceil(settle_time / dt)); i < n; ++i) mj_step(m, d);
  contact_force_[0] = contact_force_[1] = Eigen::Vector3d::Zero();
  add_contact_forces(contact_force_);

  // Keep the rest height and tilt; restore the exact heading and position.
  const Eigen::Quaterniond q_rest = quat(d->qpos + qa + 3);
  const double yaw = heading(q_rest.toRotationMatrix(), initial.theta);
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
  const Eigen::Vector3d r_NO = vec(d->xpos + 3 * chassis_) - vec(d->site_xpos + 3 * site_N_);
  const Eigen::Vector3d v_WO = v_WN + w_W.cross(r_NO), w_B = R_WB.transpose() * w_W;
  for (int k = 0; k < 3; ++k) d->qvel[va + k] = v_WO[k], d->qvel[va + 3 + k] = w_B[k];
  const Eigen::Vector2d wheel =
      rolling_wheel_speeds(drive_, {initial.v_x, initial.v_y, initial.v_theta});
  for (int side = 0; side < 2; ++side) d->qvel[wheel_dof_[side]] = wheel[side];

  // The slope: gravity tilted towards the downhill direction.
  const Eigen::Vector3d gravity(g * std::sin(config_.slope) * std::cos(config_.slope_direction),
                                g * std::sin(config_.slope) * std::sin(config_.slope_direction),
                                -g * std::cos(config_.slope));
  mju_copy3(m->opt.gravity, gravity.data());
  // The support geometry at rest (floor z = 0), for mu_phys.
  const Eigen::Vector3d p_WN = vec(d->site_xpos + 3 * site_N_);
  support_ = SupportModel{drive_.mass,
                          drive_.b,
                          d->subtree_com[3 * chassis_ + 2],
                          (vec(d->geom_xpos + 3 * caster_geom_) - p_WN).head<2>().dot(
                              e_l(initial.theta)),
                          drive_.h,
                          drive_.I_N - drive_.mass * drive_.b * drive_.b,
                          gravity.head<2>(),
                          -gravity.z()};
  d->time = 0.0;
  steps_ = 0;
  a_c_ = {initial.a_y, initial.a_theta};
  theta_truth_ = initial.theta;
  apply_friction_map();
  mj_step1(m, d);
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    bad_state_warnings_ += d->warning[w].number;
}

Eigen::Vector3d MujocoPlant::wheel_centre(int side) const {
  const int qa = m_->jnt_qposadr[m_->body_jntadr[chassis_]];
  Eigen::Vector3d offset;  // wheel centre from the chassis origin, world [m]
  mju_rotVecQuat(offset.data(), m_->body_pos + 3 * wheel_body_[side], d_->qpos + qa + 3);
  return vec(d_->qpos + qa) + offset;
}

void MujocoPlant::apply_friction_map() {
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d c = wheel_centre(side);  // contact point is below it [m]
    mu_[side] = config_.mu_at(c.x(), c.y());
    m_->geom_friction[3 * wheel_geom_[side]] = mu_[side];
  }
}

Eigen::Vector2d MujocoPlant::torques_for(const Command& command, const DriveState& s,
                                         const Eigen::Vector2d& omega, double dt) {
  if (command.level == CommandLevel::jerk) {
    // a_c at the middle of the step: the torque realises the step's mean acceleration.
    const Eigen::Vector2d tau =
        wheel_torques(drive_, s, omega, a_c_ + 0.5 * dt * command.u);
    const Eigen::Vector2d held = realisable(tau, s, omega, dt);
    if (held == tau)
      a_c_ += dt * command.u;
    else
      a_c_ = body_accelerations(drive_, s, omega, held);  // anti-windup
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
  const double q = duration / dt;
  const long long n = std::llround(q);
  if (n < 1 || std::abs(q - static_cast<double>(n)) > 1e-9 * std::max(1.0, q))
    throw std::invalid_argument("mujoco plant: advance by " + show(duration) +
                                " s is not a whole number of MuJoCo steps (" + show(dt) + " s)");
  Eigen::Vector3d force[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (long long k = 0; k < n; ++k) {
    Eigen::Vector2d tau;
    if (ekf_) {  // the estimate now and the encoders' speeds
      const BodyState b = ekf_->current();
      tau = torques_for(command, {b.v_x, b.v_y, b.v_theta}, suite_->wheel_speeds(), dt);
    } else {  // the oracle's ideal sensors
      const SensorReading reading = read_sensors(sensors_, d);
      const BodyState b = body_state(reading, l_, estimator_.state().theta);
      tau = torques_for(command, {b.v_x, b.v_y, b.v_theta}, reading.omega, dt);
    }
    for (int side = 0; side < 2; ++side) d->ctrl[actuator_[side]] = tau[side];
    mj_step2(m, d);
    add_contact_forces(force);
    ++steps_;
    d->time = static_cast<double>(steps_) * dt;
    apply_friction_map();
    mj_step1(m, d);
    if (suite_) suite_->on_step(d, steps_, time(), *ekf_);
    if (observer_) observer_(m, d);
  }
  int bad = 0;
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) bad += d->warning[w].number;
  if (bad > bad_state_warnings_)
    throw PlantDiverged("mujoco: the simulation diverged (bad qpos, qvel or qacc) before t = " +
                             show(time()) + " s");
  for (int side = 0; side < 2; ++side) contact_force_[side] = force[side] / static_cast<double>(n);
  if (ekf_)
    measured_ = ekf_->sample(duration);
  else
    estimator_.update(read_sensors(sensors_, d), duration);
  theta_truth_ = truth().theta;
}

void MujocoPlant::add_contact_forces(Eigen::Vector3d (&sum)[2]) const {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    for (int side = 0; side < 2; ++side) {
      if (c.geom1 != wheel_geom_[side] && c.geom2 != wheel_geom_[side]) continue;
      mjtNum f[6];  // in the contact frame: normal, then tangential
      mj_contactForce(m_.get(), d_.get(), i, f);
      for (int k = 0; k < 3; ++k) sum[side] += f[k] * vec(c.frame + 3 * k);
    }
  }
}

BodyState MujocoPlant::truth() const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  const int qa = m->jnt_qposadr[m->body_jntadr[chassis_]];
  const int va = m->jnt_dofadr[m->body_jntadr[chassis_]];
  const Eigen::Quaterniond q_WB = quat(d->qpos + qa + 3).normalized();
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  const Eigen::Quaterniond q_BN = quat(m->site_quat + 4 * site_N_);
  const Eigen::Vector3d r_ON = R_WB * vec(m->site_pos + 3 * site_N_);  // world [m]
  const Eigen::Vector3d w_B = vec(d->qvel + va + 3), w_W = R_WB * w_B;  // [rad/s]
  const Eigen::Vector3d v_WN = vec(d->qvel + va) + w_W.cross(r_ON);     // [m/s]

  SensorReading exact;  // what ideal sensors would read, from qpos and qvel
  exact.p_WM = vec(d->qpos + qa) + R_WB * vec(m->site_pos + 3 * site_M_);
  const Eigen::Quaterniond q_WM = q_WB * quat(m->site_quat + 4 * site_M_);
  exact.q_WM = {q_WM.w(), q_WM.x(), q_WM.y(), q_WM.z()};
  exact.v_N_B = (q_WB * q_BN).toRotationMatrix().transpose() * v_WN;
  exact.w_B = q_BN.toRotationMatrix().transpose() * w_B;
  BodyState b = body_state(exact, l_, theta_truth_);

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
  return {d_->ctrl[actuator_[0]], d_->ctrl[actuator_[1]]};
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
              "est_encoder_scale", "nees",             "fixes_fused",       "fixes_gated",        "encoders_gated"});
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
  const double nees = err.dot(P5.ldlt().solve(err));
  const FusionCounters& n = ekf_->counters();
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
                           nees,
                           static_cast<double>(n.fixes_fused),
                           static_cast<double>(n.fixes_gated),
                           static_cast<double>(n.encoders_gated)};
  out.insert(out.end(), std::begin(values), std::end(values));
}

void MujocoPlant::extra_values(std::vector<double>& out) const {
  const mjModel* m = m_.get();
  const mjData* d = d_.get();
  const int qa = m->jnt_qposadr[m->body_jntadr[chassis_]];
  const int va = m->jnt_dofadr[m->body_jntadr[chassis_]];
  const BodyState b = truth();
  const Eigen::Matrix3d R_WB = quat(d->qpos + qa + 3).normalized().toRotationMatrix();
  const Eigen::Vector3d w_W = R_WB * vec(d->qvel + va + 3);  // [rad/s]
  double slip[2], ratio[2];  // rim speed minus ground speed of the wheel centre [m/s], [-]
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d r_OC = wheel_centre(side) - vec(d->qpos + qa);
    const double ground = (vec(d->qvel + va) + w_W.cross(r_OC)).head<2>().dot(e_l(b.theta));
    const double rim = drive_.r * d->qvel[wheel_dof_[side]];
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
                           d->ctrl[actuator_[0]],
                           d->ctrl[actuator_[1]],
                           d->qvel[wheel_dof_[0]],
                           d->qvel[wheel_dof_[1]],
                           d->qpos[qa + 2] + (R_WB * vec(m->site_pos + 3 * site_N_)).z(),
                           std::acos(std::clamp(R_WB(2, 2), -1.0, 1.0))};
  out.insert(out.end(), std::begin(values), std::end(values));
  out.insert(out.end(), d->qpos, d->qpos + m->nq);
  if (ekf_) estimation_values(b, out);
}

}  // namespace skidpad
