#include "skidpad/mujoco/model_setup.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "skidpad/core/checks.hpp"

namespace skidpad {
namespace {

Eigen::Vector3d vec(const mjtNum* v) { return {v[0], v[1], v[2]}; }
Eigen::Matrix3d mat(const mjtNum* R) {
  return Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(R);
}

}  // namespace

RobotElements RobotElements::find(const mjModel* m, const std::string& file) {
  auto id = [&](mjtObj type, const char* type_name, const char* name) {
    const int i = mj_name2id(m, type, name);
    if (i < 0)
      throw std::invalid_argument("mujoco.model: " + file + ": no " + type_name + " named '" +
                                  name + "'");
    return i;
  };
  auto require = [&](bool ok, const std::string& problem) {
    if (!ok) throw std::invalid_argument("mujoco.model: " + file + ": " + problem);
  };
  RobotElements e;
  e.chassis = id(mjOBJ_BODY, "body", "chassis");
  const int root = id(mjOBJ_JOINT, "joint", "root");
  require(m->jnt_type[root] == mjJNT_FREE && m->jnt_bodyid[root] == e.chassis,
          "joint 'root' must be the free joint of body 'chassis'");
  e.qpos = m->jnt_qposadr[root];
  e.dof = m->jnt_dofadr[root];
  e.site_N = id(mjOBJ_SITE, "site", "N");
  e.site_M = id(mjOBJ_SITE, "site", "M");
  require(m->site_bodyid[e.site_N] == e.chassis && m->site_bodyid[e.site_M] == e.chassis,
          "sites 'N' and 'M' must be on body 'chassis'");
  const char* joints[2] = {"left_wheel", "right_wheel"};
  const char* motors[2] = {"left_motor", "right_motor"};
  for (int side = 0; side < 2; ++side) {
    const std::string joint = joints[side];
    const int j = e.wheel_joint[side] = id(mjOBJ_JOINT, "joint", joints[side]);
    require(m->jnt_type[j] == mjJNT_HINGE, "joint '" + joint + "' must be a hinge");
    e.wheel_body[side] = m->jnt_bodyid[j];
    e.wheel_dof[side] = m->jnt_dofadr[j];
    require(m->body_parentid[e.wheel_body[side]] == e.chassis,
            "the body of joint '" + joint + "' must be a child of 'chassis'");
    const int g = e.wheel_geom[side] = id(mjOBJ_GEOM, "geom", joints[side]);
    require(m->geom_type[g] == mjGEOM_SPHERE && m->geom_bodyid[g] == e.wheel_body[side],
            "geom '" + joint + "' must be a sphere on its wheel's body");
    const int a = e.actuator[side] = id(mjOBJ_ACTUATOR, "actuator", motors[side]);
    require(m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == j,
            std::string("actuator '") + motors[side] + "' must drive joint '" + joint + "'");
  }
  e.caster_geom = id(mjOBJ_GEOM, "geom", "caster");
  e.sensors = SensorLayout::find(m, file, {e.site_M, e.site_N, e.wheel_joint[0], e.wheel_joint[1]});
  return e;
}

void check_geometry(const mjModel* m, const RobotElements& e, const RobotParams& robot,
                    const std::string& file) {
  const double r = m->geom_size[3 * e.wheel_geom[0]];  // wheel (sphere) radius [m]
  const double track = (vec(m->body_pos + 3 * e.wheel_body[1]) -
                        vec(m->body_pos + 3 * e.wheel_body[0])).norm();  // [m]
  if (std::abs(r - robot.r) > 1e-9 || std::abs(m->geom_size[3 * e.wheel_geom[1]] - r) > 1e-9)
    throw std::invalid_argument("robot.r: must equal the wheel radius of " + file + " (" +
                                number_text(r) + " m), got " + number_text(robot.r) + " m");
  if (std::abs(track - robot.track) > 1e-9)
    throw std::invalid_argument("robot.track: must equal the wheel spacing of " + file + " (" +
                                number_text(track) + " m), got " + number_text(robot.track) +
                                " m");
}

void apply_options(mjModel* m, const MujocoConfig& config, const std::string& file) {
  if (m->opt.integrator == mjINT_RK4)
    throw std::invalid_argument("mujoco.model: " + file +
                                ": integrator RK4 is not supported (use Euler or implicit)");
  m->opt.timestep = config.timestep;
  m->opt.cone = config.cone == ConeType::elliptic ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m->opt.impratio = config.impratio;
  m->opt.noslip_iterations = config.noslip_iterations;
}

void place_site_M(mjModel* m, const RobotElements& e, double robot_d) {
  for (int k = 0; k < 3; ++k)
    m->site_pos[3 * e.site_M + k] = m->site_pos[3 * e.site_N + k] + (k == 1 ? robot_d : 0.0);
}

void rescale_mass(mjModel* m, mjData* d, const RobotElements& e, double robot_mass,
                  const std::string& file) {
  const double others = m->body_subtreemass[e.chassis] - m->body_mass[e.chassis];  // [kg]
  if (!(robot_mass > others))
    throw std::invalid_argument("robot.m: must exceed the wheels' mass of " + file + " (" +
                                number_text(others) + " kg), got " + number_text(robot_mass) +
                                " kg");
  const double scale = (robot_mass - others) / m->body_mass[e.chassis];
  m->body_mass[e.chassis] *= scale;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * e.chassis + k] *= scale;
  mj_setConst(m, d);
}

void set_up_contacts(mjModel* m, const RobotElements& e, const MujocoConfig& config) {
  const int condim = config.mu_rolling > 0.0 ? 6 : config.mu_torsional > 0.0 ? 4 : 3;
  for (int g : e.wheel_geom) {
    m->geom_condim[g] = condim;
    m->geom_friction[3 * g + 1] = config.mu_torsional;
    m->geom_friction[3 * g + 2] = config.mu_rolling;
  }
  for (int g : {e.wheel_geom[0], e.wheel_geom[1], e.caster_geom}) {
    std::copy(config.solref.begin(), config.solref.end(), m->geom_solref + mjNREF * g);
    std::copy(config.solimp.begin(), config.solimp.end(), m->geom_solimp + mjNIMP * g);
  }
  for (int a : e.actuator) {
    m->actuator_ctrllimited[a] = 1;
    m->actuator_forcelimited[a] = 1;
    m->actuator_ctrlrange[2 * a] = m->actuator_forcerange[2 * a] = -config.torque_limit;
    m->actuator_ctrlrange[2 * a + 1] = m->actuator_forcerange[2 * a + 1] = config.torque_limit;
  }
}

DriveParams extract_drive(const mjModel* m, mjData* d, const RobotElements& e, double l) {
  mj_resetData(m, d);
  mj_kinematics(m, d);
  const Eigen::Matrix3d R_WC = mat(d->xmat + 9 * e.chassis);
  const Eigen::Vector3d p_WN = vec(d->site_xpos + 3 * e.site_N);
  double mass = 0.0, first_moment = 0.0, I_N = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != m->body_rootid[e.chassis]) continue;
    const Eigen::Matrix3d R_CI = R_WC.transpose() * mat(d->ximat + 9 * b);
    const Eigen::Matrix3d I_C = R_CI * vec(m->body_inertia + 3 * b).asDiagonal() *
                                R_CI.transpose();  // about the body's CoM, chassis axes
    const Eigen::Vector3d c = R_WC.transpose() * (vec(d->xipos + 3 * b) - p_WN);  // from N
    mass += m->body_mass[b];
    first_moment += m->body_mass[b] * c.y();
    I_N += I_C(2, 2) + m->body_mass[b] * (c.x() * c.x() + c.y() * c.y());
  }
  double I_w = 0.0, damping = 0.0, h = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int b = e.wheel_body[side], j = e.wheel_joint[side], dof = e.wheel_dof[side];
    const Eigen::Vector3d axis = mat(d->ximat + 9 * b).transpose() * vec(d->xaxis + 3 * j);
    I_w += 0.5 * (axis.cwiseAbs2().dot(vec(m->body_inertia + 3 * b)) + m->dof_armature[dof]);
    damping += 0.5 * m->dof_damping[dof];
    h += 0.5 * std::abs((R_WC.transpose() * (vec(d->xanchor + 3 * j) - p_WN)).x());
  }
  const double r = m->geom_size[3 * e.wheel_geom[0]];
  DriveParams drive{mass, first_moment / mass, I_N, I_w, h, r, l, damping};
  drive.validate();
  return drive;
}

}  // namespace skidpad
