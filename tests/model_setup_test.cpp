// Each step of turning the MJCF model into the plant's model, alone: finding the elements,
// the geometry check, the options, the mass rescaling, the contacts, the drive model.
#include "skidpad/mujoco/model_setup.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "skidpad/mujoco/model_io.hpp"

namespace skidpad {
namespace {

const std::string unicycle = SKIDPAD_SOURCE_DIR "/models/unicycle.xml";

// The model file with `from` replaced by `to` everywhere, written to a temporary file.
std::string edited_model(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(unicycle);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  for (std::size_t at; (at = xml.find(from)) != std::string::npos;) xml.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << xml;
  return path;
}

std::string find_error(const std::string& file) {
  const ModelPtr m = load_model(file);
  try {
    RobotElements::find(m.get(), file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

class ModelSetup : public ::testing::Test {
 protected:
  ModelPtr m_ = load_model(unicycle);
  DataPtr d_ = make_data(m_.get());
  RobotElements e_ = RobotElements::find(m_.get(), unicycle);
};

TEST_F(ModelSetup, FindsEveryElementByName) {
  const mjModel* m = m_.get();
  EXPECT_EQ(e_.chassis, mj_name2id(m, mjOBJ_BODY, "chassis"));
  EXPECT_EQ(e_.qpos, m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root")]);
  EXPECT_EQ(e_.dof, m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "root")]);
  EXPECT_EQ(e_.wheel_geom[0], mj_name2id(m, mjOBJ_GEOM, "left_wheel"));
  EXPECT_EQ(e_.wheel_geom[1], mj_name2id(m, mjOBJ_GEOM, "right_wheel"));
  EXPECT_EQ(e_.actuator[1], mj_name2id(m, mjOBJ_ACTUATOR, "right_motor"));
  EXPECT_EQ(e_.sensors.N_gyro, m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "N_gyro")]);
}

TEST_F(ModelSetup, SensorsMustBeAttachedWhereTheEstimatorAssumes) {
  const std::string moved = edited_model("<velocimeter name=\"N_vel\" site=\"N\"/>",
                                         "<velocimeter name=\"N_vel\" site=\"M\"/>", "vel_on_M.xml");
  EXPECT_EQ(find_error(moved), "mujoco.model: " + moved +
                                   ": sensor 'N_vel' must be attached to site 'N' (it is on site 'M')");
  const std::string wheel = edited_model("<jointvel name=\"left_omega\" joint=\"left_wheel\"/>",
                                         "<jointvel name=\"left_omega\" joint=\"right_wheel\"/>",
                                         "omega_swapped.xml");
  EXPECT_EQ(find_error(wheel),
            "mujoco.model: " + wheel +
                ": sensor 'left_omega' must be attached to joint 'left_wheel' (it is on joint "
                "'right_wheel')");
  const std::string framed = edited_model("<framepos name=\"M_pos\" objtype=\"site\" objname=\"M\"/>",
                                          "<framepos name=\"M_pos\" objtype=\"site\" objname=\"M\" "
                                          "reftype=\"site\" refname=\"N\"/>",
                                          "pos_in_N.xml");
  EXPECT_EQ(find_error(framed), "mujoco.model: " + framed +
                                    ": sensor 'M_pos' must measure in the world frame (remove its reftype)");
  const std::string wrong_type = edited_model("<gyro name=\"N_gyro\"", "<accelerometer name=\"N_gyro\"",
                                              "gyro_type.xml");
  EXPECT_EQ(find_error(wrong_type), "mujoco.model: " + wrong_type + ": no gyro sensor named 'N_gyro'");
}

TEST_F(ModelSetup, GeometryMustMatchTheRobot) {
  RobotParams robot;
  EXPECT_NO_THROW(check_geometry(m_.get(), e_, robot, unicycle));
  robot.track = 1.2;
  EXPECT_THROW(check_geometry(m_.get(), e_, robot, unicycle), std::invalid_argument);
  robot = RobotParams{};
  robot.r = 0.3;
  EXPECT_THROW(check_geometry(m_.get(), e_, robot, unicycle), std::invalid_argument);
}

TEST_F(ModelSetup, OptionsComeFromTheConfigAndRk4IsRefused) {
  MujocoConfig c;
  c.timestep = 5e-4, c.cone = ConeType::pyramidal, c.impratio = 3.0, c.noslip_iterations = 4;
  apply_options(m_.get(), c, unicycle);
  EXPECT_EQ(m_->opt.timestep, 5e-4);
  EXPECT_EQ(m_->opt.cone, mjCONE_PYRAMIDAL);
  EXPECT_EQ(m_->opt.impratio, 3.0);
  EXPECT_EQ(m_->opt.noslip_iterations, 4);
  m_->opt.integrator = mjINT_RK4;
  EXPECT_THROW(apply_options(m_.get(), c, unicycle), std::invalid_argument);
}

TEST_F(ModelSetup, MassRescalingKeepsTheWheelsAndTheInertiasShape) {
  const double wheels = m_->body_subtreemass[e_.chassis] - m_->body_mass[e_.chassis];
  const double I0 = m_->body_inertia[3 * e_.chassis], I2 = m_->body_inertia[3 * e_.chassis + 2];
  rescale_mass(m_.get(), d_.get(), e_, 50.0, unicycle);
  EXPECT_NEAR(m_->body_subtreemass[e_.chassis], 50.0, 1e-12);  // mj_setConst ran
  EXPECT_NEAR(m_->body_subtreemass[e_.chassis] - m_->body_mass[e_.chassis], wheels, 1e-12);
  EXPECT_NEAR(m_->body_inertia[3 * e_.chassis + 2] / m_->body_inertia[3 * e_.chassis], I2 / I0,
              1e-12);
  EXPECT_THROW(rescale_mass(m_.get(), d_.get(), e_, wheels, unicycle), std::invalid_argument);
}

TEST_F(ModelSetup, SiteMIsRobotDAheadOfN) {
  place_site_M(m_.get(), e_, 0.3);
  for (int k : {0, 2}) EXPECT_EQ(m_->site_pos[3 * e_.site_M + k], m_->site_pos[3 * e_.site_N + k]);
  EXPECT_NEAR(m_->site_pos[3 * e_.site_M + 1] - m_->site_pos[3 * e_.site_N + 1], 0.3, 1e-15);
}

TEST_F(ModelSetup, ContactsTakeTheConfigsFrictionAndSolver) {
  MujocoConfig c;
  c.mu_torsional = 0.01, c.solref = {0.03, 0.9}, c.torque_limit = 7.0;
  set_up_contacts(m_.get(), e_, c);
  for (int side = 0; side < 2; ++side) {
    const int g = e_.wheel_geom[side];
    EXPECT_EQ(m_->geom_condim[g], 4);
    EXPECT_EQ(m_->geom_friction[3 * g + 1], 0.01);
    EXPECT_EQ(m_->actuator_ctrlrange[2 * e_.actuator[side] + 1], 7.0);
    EXPECT_EQ(m_->actuator_forcerange[2 * e_.actuator[side]], -7.0);
  }
  EXPECT_EQ(m_->geom_solref[mjNREF * e_.caster_geom], 0.03);
  EXPECT_EQ(m_->geom_condim[e_.caster_geom], 1);  // the caster stays frictionless
  c.mu_rolling = 0.001;
  set_up_contacts(m_.get(), e_, c);
  EXPECT_EQ(m_->geom_condim[e_.wheel_geom[0]], 6);
}

TEST_F(ModelSetup, DriveModelIsReadOffTheCompiledModel) {
  const DriveParams p = extract_drive(m_.get(), d_.get(), e_, 1.0);
  // The values documented in models/unicycle.xml (chassis 26 kg, two 2 kg wheels).
  EXPECT_NEAR(p.mass, 30.0, 1e-12);
  EXPECT_NEAR(p.b, 26.0 * 0.2308 / 30.0, 1e-12);
  EXPECT_NEAR(p.I_w, 0.1225 + 0.01, 1e-12);
  EXPECT_NEAR(p.h, 0.5, 1e-12);
  EXPECT_NEAR(p.r, 0.35, 1e-12);
  EXPECT_NEAR(p.damping, 0.01, 1e-12);
  EXPECT_EQ(p.l, 1.0);
}

}  // namespace
}  // namespace skidpad
