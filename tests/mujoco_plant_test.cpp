// The MuJoCo plant: estimator against ground truth, the nominal-model torque mapping,
// saturation and anti-windup, the wheel-speed loop, determinism, and bad input.

#include "skidpad/mujoco/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <span>
#include <sstream>

#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"
#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

constexpr double te = 0.01;  // controller period [s]

Command jerk(double u_y, double u_theta) { return {CommandLevel::jerk, {u_y, u_theta}}; }

// A smooth jerk command well inside the grip at mu = 0.8 [m/s^3].
Command gentle(double t) { return jerk(1.0 * std::sin(2.0 * t), 1.5 * std::cos(1.3 * t)); }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The model file with every occurrence of `from` replaced by `to`, written to a temporary file.
std::string edited_model(const std::string& from, const std::string& to, const std::string& name) {
  std::string xml = read_text(SKIDPAD_SOURCE_DIR "/models/unicycle.xml");
  for (std::size_t at; (at = xml.find(from)) != std::string::npos;) xml.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << xml;
  return path;
}

// The message of the std::invalid_argument that making the plant throws, or "".
std::string construction_error(const MujocoConfig& config, const RobotParams& robot = {},
                               double period = te) {
  try {
    MujocoPlant plant(config, robot, BodyState{}, period);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MujocoPlant, NominalModelComesFromTheCompiledModel) {
  const MujocoPlant plant(MujocoConfig{}, RobotParams{}, BodyState{}, te);
  const DriveParams& p = plant.drive();
  // The values documented in models/unicycle.xml.
  EXPECT_NEAR(p.mass, 30.0, 1e-12);
  EXPECT_NEAR(p.b, 26.0 * 0.2308 / 30.0, 1e-12);
  EXPECT_NEAR(p.I_N, 3.5533 + 26.0 * 0.2308 * 0.2308 + 2.0 * (0.06185 + 2.0 * 0.25), 1e-9);
  EXPECT_NEAR(p.I_w, 0.1225 + 0.01, 1e-12);
  EXPECT_NEAR(p.h, 0.5, 1e-12);
  EXPECT_NEAR(p.r, 0.35, 1e-12);
  EXPECT_NEAR(p.damping, 0.01, 1e-12);
}

// The traction control belongs to the torque map: it knows the wheels as the nominal model
// does (a 2% short radius under [nominal]), not as the MJCF builds them.
TEST(MujocoPlant, TractionControlKnowsTheNominalWheels) {
  MujocoConfig config;
  config.traction = true;
  NominalScale nominal;
  nominal.wheel_radius = 0.98;
  const MujocoPlant plant(config, RobotParams{}, BodyState{}, te, {}, {}, nominal);
  ASSERT_NE(plant.traction(), nullptr);
  EXPECT_NEAR(plant.traction()->r(), 0.98 * 0.35, 1e-12);
  EXPECT_EQ(plant.traction()->r(), plant.drive().r);
  EXPECT_EQ(plant.traction()->I_w(), plant.drive().I_w);
  EXPECT_EQ(MujocoPlant(MujocoConfig{}, RobotParams{}, BodyState{}, te).traction(), nullptr);
}

TEST(MujocoPlant, MassAndTrackedPointFollowRobotParams) {
  RobotParams robot;
  robot.m = 40.0, robot.d = 0.3;
  BodyState start;
  start.p_WM = {1.0, 2.0}, start.theta = 0.5;
  const MujocoPlant plant(MujocoConfig{}, robot, start, te);
  EXPECT_NEAR(plant.drive().mass, 40.0, 1e-12);
  EXPECT_NEAR(plant.drive().b, 36.0 * 0.2308 / 40.0, 1e-12);  // the chassis rescaled
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const double* N = d->site_xpos + 3 * mj_name2id(m, mjOBJ_SITE, "N");
  const double* M = d->site_xpos + 3 * mj_name2id(m, mjOBJ_SITE, "M");
  const Eigen::Vector2d expected_N = start.p_WM - 0.3 * e_l(start.theta);
  EXPECT_NEAR(M[0], 1.0, 1e-9);
  EXPECT_NEAR(M[1], 2.0, 1e-9);
  EXPECT_NEAR(N[0], expected_N.x(), 1e-6);  // the chassis rests a little tilted
  EXPECT_NEAR(N[1], expected_N.y(), 1e-6);
  EXPECT_NEAR(plant.truth().theta, 0.5, 1e-12);
}

// Issue 3, test 5 (the estimator on a known motion) is in estimator_test.cpp.

TEST(MujocoPlant, HeadingIsUnwrapped) {
  BodyState start;
  start.v_y = 1.0, start.v_theta = 1.5;
  MujocoPlant plant(MujocoConfig{}, RobotParams{}, start, te);
  double previous = 0.0;
  for (int k = 0; k < 500; ++k) {
    plant.advance(jerk(0.0, 0.0), te);
    EXPECT_LT(std::abs(plant.measure().theta - previous), 0.1);
    previous = plant.measure().theta;
  }
  EXPECT_GT(previous, 2.0 * std::numbers::pi);  // more than a full turn, continuously
  EXPECT_NEAR(plant.truth().theta, previous, 1e-9);
}

// Inverse then forward: commanded accelerations a_c, mapped to torques through the nominal
// model, are what MuJoCo realises when the wheels grip.
TEST(MujocoPlant, TorqueMappingRealisesCommandedAccelerations) {
  MujocoConfig config;
  config.mu = 1.0;
  BodyState start;
  start.v_y = 1.0;
  MujocoPlant plant(config, RobotParams{}, start, te);
  double error = 0.0, largest = 0.0;  // [m/s^2]
  for (int k = 0; k < 300; ++k) {
    plant.advance(gentle(plant.time()), te);
    EXPECT_FALSE(plant.realised_jerk().has_value());  // every command met
    const Eigen::Vector2d a_true(plant.truth().a_y, plant.truth().a_theta);
    error = std::max(error, (a_true - plant.commanded_acceleration()).cwiseAbs().maxCoeff());
    largest = std::max(largest, plant.commanded_acceleration().cwiseAbs().maxCoeff());
  }
  std::printf("torque mapping: max |a_true - a_c| = %.4f m/s^2 for |a_c| up to %.3f m/s^2\n",
              error, largest);
  EXPECT_GT(largest, 0.5);
  EXPECT_LT(error, 0.05 * largest);
}

TEST(MujocoPlant, SaturationHoldsTheLimitWithoutWindUp) {
  MujocoConfig config;
  config.mu = 1.0;
  MujocoPlant plant(config, RobotParams{}, BodyState{}, te);
  for (int k = 0; k < 50; ++k) plant.advance(jerk(50.0, 0.0), te);  // a_c would reach 25 m/s^2
  EXPECT_EQ(plant.torques().x(), config.torque_limit);
  EXPECT_EQ(plant.torques().y(), config.torque_limit);
  // a_c is what the saturated torques realise, about 2 * 20 / 0.35 / (30 + 2 * 0.1325 / 0.35^2).
  const DriveParams& p = plant.drive();
  const double a_limit = 2.0 * config.torque_limit / p.r / (p.mass + 2.0 * p.I_w / (p.r * p.r));
  std::printf("saturation: a_c = %.4f m/s^2, at the limit %.4f, realised %.4f\n",
              plant.commanded_acceleration().x(), a_limit, plant.truth().a_y);
  EXPECT_NEAR(plant.commanded_acceleration().x(), a_limit, 0.01);
  EXPECT_NEAR(plant.truth().a_y, a_limit, 0.05);
  // The controller is told: held at the limit, the jerk realised is about 0, not 50.
  ASSERT_TRUE(plant.realised_jerk().has_value());
  EXPECT_LT(std::abs(plant.realised_jerk()->x()), 1.0);
  // Reversing the command leaves the limit at once: no wound-up integrator to unwind.
  plant.advance(jerk(-50.0, 0.0), te);
  EXPECT_LT(plant.torques().x(), config.torque_limit - 1.0);
  EXPECT_LT(plant.torques().y(), config.torque_limit - 1.0);
}

TEST(MujocoPlant, VelocityLevelTracksWheelSpeedSetPoints) {
  MujocoPlant plant(MujocoConfig{}, RobotParams{}, BodyState{}, te);
  for (int k = 0; k < 300; ++k) plant.advance({CommandLevel::velocity, {1.0, 0.3}}, te);
  const BodyState t = plant.truth();
  std::printf("velocity loop: v_y %.5f m/s, v_theta %.5f m/s after 3 s\n", t.v_y, t.v_theta);
  EXPECT_NEAR(t.v_y, 1.0, 0.01);
  EXPECT_NEAR(t.v_theta, 0.3, 0.01);
}

TEST(MujocoPlant, ObserverSeesEveryPhysicsStep) {
  MujocoPlant plant(MujocoConfig{}, RobotParams{}, BodyState{}, te);
  int calls = 0;
  double last_time = -1.0;
  plant.set_step_observer([&](const mjModel* m, const mjData* d) {
    EXPECT_EQ(m, plant.model());
    EXPECT_GT(d->time, last_time);
    last_time = d->time;
    ++calls;
  });
  for (int k = 0; k < 5; ++k) plant.advance(jerk(0.0, 0.0), te);
  EXPECT_EQ(calls, 50);
  EXPECT_DOUBLE_EQ(last_time, plant.time());
}

// Issue 3, test 4 at the plant: the same inputs give bit-identical states.
TEST(MujocoPlant, IdenticalRunsAreBitIdentical) {
  MujocoConfig config;
  FrictionPatch ice;
  ice.shape = PatchShape::disc, ice.x = 0.3, ice.y = 1.0, ice.radius = 0.6, ice.mu = 0.05;
  config.patches = {ice};
  config.noise.position = 0.002, config.noise.gyro = 0.01;
  BodyState start;
  start.v_y = 1.0;
  auto run = [&] {
    auto plant = std::make_unique<MujocoPlant>(config, RobotParams{}, start, te);
    for (int k = 0; k < 200; ++k) plant->advance(gentle(plant->time()), te);
    return plant;
  };
  const auto a = run(), b = run();
  const mjModel* m = a->model();
  EXPECT_EQ(std::memcmp(a->data()->qpos, b->data()->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(a->data()->qvel, b->data()->qvel, sizeof(mjtNum) * m->nv), 0);
  std::vector<double> va, vb;
  a->extra_values(va);
  b->extra_values(vb);
  EXPECT_EQ(va, vb);
  EXPECT_EQ(a->measure().p_WM, b->measure().p_WM);
  EXPECT_EQ(a->measure().a_theta, b->measure().a_theta);
}

// The settled rest is computed once per model and pose; a state cached in another process
// (a sweep's worker) and imported gives the same run, bit for bit.
TEST(MujocoPlant, RestStateIsCachedPerModelAndPoseAcrossProcesses) {
  MujocoConfig config;
  BodyState start;
  start.p_WM = {0.123, -0.456};  // a pose no other test uses
  start.v_y = 1.0;
  export_rest_states();  // drop what earlier tests added
  auto qpos_after = [&](const MujocoConfig& c) {
    MujocoPlant plant(c, RobotParams{}, start, te);
    for (int k = 0; k < 100; ++k) plant.advance(gentle(plant.time()), te);
    const mjModel* m = plant.model();
    return std::vector<double>(plant.data()->qpos, plant.data()->qpos + m->nq);
  };
  const std::vector<double> first = qpos_after(config);
  EXPECT_FALSE(export_rest_states().empty()) << "the first plant settles and keeps its rest";
  EXPECT_EQ(qpos_after(config), first) << "the cached rest gives the same run";
  EXPECT_TRUE(export_rest_states().empty()) << "the second plant found it cached";
  MujocoConfig icy = config;
  icy.mu = 0.3;  // another model: friction is part of it
  qpos_after(icy);
  EXPECT_FALSE(export_rest_states().empty());

  // A child settles a new pose and sends its rest and its run; imported, the rest is a hit.
  start.p_WM = {0.789, 0.321};
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::vector<double> q = qpos_after(config);
    const std::string rest = export_rest_states();
    const std::uint64_t n = rest.size();
    const bool ok = ::write(fds[1], &n, sizeof n) == sizeof n &&
                    ::write(fds[1], rest.data(), n) == static_cast<ssize_t>(n) &&
                    ::write(fds[1], q.data(), q.size() * sizeof(double)) ==
                        static_cast<ssize_t>(q.size() * sizeof(double));
    ::_exit(ok ? 0 : 1);
  }
  ::close(fds[1]);
  std::string bytes;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) bytes.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::uint64_t n = 0;
  ASSERT_GE(bytes.size(), sizeof n);
  std::memcpy(&n, bytes.data(), sizeof n);
  ASSERT_GT(n, 0u);
  import_rest_states(std::string_view(bytes).substr(sizeof n, n));
  std::vector<double> child(first.size());
  ASSERT_EQ(bytes.size(), sizeof n + n + child.size() * sizeof(double));
  std::memcpy(child.data(), bytes.data() + sizeof n + n, child.size() * sizeof(double));
  EXPECT_EQ(qpos_after(config), child);
  EXPECT_TRUE(export_rest_states().empty()) << "the imported rest was used";
}

// A hit leaves mjData as the rest left it, every byte of its buffer and counters, and a
// whole run with main's features on (cascade, traction control, field sensors and the EKF)
// is the same run bit for bit, mu_phys included, as the one that settled.
TEST(MujocoPlant, RestCacheHitIsTheSameRunBitForBit) {
  export_rest_states();  // drop what earlier tests added
  const Scenario s = load_scenario(
      SKIDPAD_SOURCE_DIR "/scenarios/paper-circle.toml",
      {"simulation.plant=\"mujoco\"", "controller.type=\"cascade\"",
       "mujoco.traction.enabled=true", "sensors.profile=\"field\"", "simulation.duration=4",
       "initial.x=0.0371", "initial.theta=0.05"});  // a pose no other test uses
  const RunResult settled = simulate(s);
  ASSERT_EQ(settled.status, RunStatus::ok) << settled.failure;
  EXPECT_FALSE(export_rest_states().empty()) << "the first run settles and keeps its rest";
  const RunResult cached = simulate(s);
  EXPECT_TRUE(export_rest_states().empty()) << "the second run found its rest cached";
  EXPECT_EQ(cached.status, settled.status);
  ASSERT_EQ(cached.log.columns(), settled.log.columns());
  ASSERT_EQ(cached.log.rows(), settled.log.rows());
  const std::span<const double> a = settled.log.values(), b = cached.log.values();
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size_bytes()), 0) << "the logs differ";
  ASSERT_TRUE(settled.mu_phys && cached.mu_phys);
  EXPECT_EQ(std::memcmp(&*settled.mu_phys, &*cached.mu_phys, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&settled.mu_req, &cached.mu_req, sizeof(double)), 0);

  // Straight after construction: the whole of mjData, every array and counter.
  BodyState start;
  start.p_WM = {-0.257, 0.613};  // another pose no other test uses
  start.theta = 0.3, start.v_y = 1.0;
  MujocoConfig traction;
  traction.traction = true;
  const MujocoPlant miss(traction, RobotParams{}, start, te);
  const MujocoPlant hit(traction, RobotParams{}, start, te);
  EXPECT_TRUE(export_rest_states().size() > 0);
  const mjData* x = miss.data();
  const mjData* y = hit.data();
  ASSERT_EQ(x->nbuffer, y->nbuffer);
  EXPECT_EQ(std::memcmp(x->buffer, y->buffer, static_cast<std::size_t>(x->nbuffer)), 0);
  EXPECT_EQ(std::memcmp(x->warning, y->warning, sizeof x->warning), 0);
  EXPECT_EQ(x->ncon, y->ncon);
  EXPECT_EQ(x->nefc, y->nefc);
  EXPECT_EQ(std::memcmp(&x->time, &y->time, sizeof x->time), 0);
  std::vector<double> vx, vy;
  miss.extra_values(vx);
  hit.extra_values(vy);
  EXPECT_EQ(vx, vy);
  EXPECT_EQ(std::memcmp(&miss.support()->height, &hit.support()->height, sizeof(double)), 0);
}

TEST(MujocoPlant, SensorNoiseHasTheStatedSizeAndSeed) {
  auto position_errors = [](std::uint64_t seed) {
    MujocoConfig config;
    config.noise.position = 0.01, config.noise.seed = seed;
    MujocoPlant plant(config, RobotParams{}, BodyState{}, te);
    std::vector<double> errors;
    for (int k = 0; k < 400; ++k) {
      plant.advance(jerk(0.0, 0.0), te);
      errors.push_back(plant.measure().p_WM.x() - plant.truth().p_WM.x());
    }
    return errors;
  };
  const auto e = position_errors(7);
  double sum_sq = 0.0;
  for (double x : e) sum_sq += x * x;
  const double rms = std::sqrt(sum_sq / static_cast<double>(e.size()));
  std::printf("noise: rms position error %.5f m for sigma 0.01 m\n", rms);
  EXPECT_NEAR(rms, 0.01, 0.0015);  // 400 samples: relative standard error 3.5 %
  EXPECT_EQ(position_errors(7), e);
  EXPECT_NE(position_errors(8), e);
}

TEST(MujocoPlant, BadInputIsNamed) {
  MujocoConfig missing;
  missing.model = "/nonexistent/robot.xml";
  EXPECT_EQ(construction_error(missing).rfind("mujoco.model: /nonexistent/robot.xml: ", 0), 0u)
      << construction_error(missing);

  MujocoConfig malformed;
  malformed.model = ::testing::TempDir() + "malformed.xml";
  std::ofstream(malformed.model) << "<mujoco><worldbody><body></mujoco>";
  const std::string parse = construction_error(malformed);
  EXPECT_EQ(parse.rfind("mujoco.model: " + malformed.model + ": ", 0), 0u) << parse;
  EXPECT_GT(parse.size(), ("mujoco.model: " + malformed.model + ": ").size());  // MuJoCo's words

  MujocoConfig no_site;
  no_site.model = edited_model("\"M\"", "\"Q\"", "no_site.xml");
  EXPECT_EQ(construction_error(no_site),
            "mujoco.model: " + no_site.model + ": no site named 'M'");

  MujocoConfig no_motor;
  no_motor.model = edited_model("right_motor", "motor2", "no_motor.xml");
  EXPECT_EQ(construction_error(no_motor),
            "mujoco.model: " + no_motor.model + ": no actuator named 'right_motor'");

  MujocoConfig no_sensor;
  no_sensor.model = edited_model("N_gyro", "gyro", "no_sensor.xml");
  EXPECT_EQ(construction_error(no_sensor),
            "mujoco.model: " + no_sensor.model + ": no gyro sensor named 'N_gyro'");

  MujocoConfig nan_mu;
  nan_mu.mu = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(construction_error(nan_mu), "mujoco.mu: must be finite and >= 0 (nan)");

  MujocoConfig coarse;
  coarse.timestep = 0.003;
  EXPECT_EQ(construction_error(coarse),
            "mujoco.timestep: must divide controller.te (timestep = 0.003, te = 0.01)");

  RobotParams small_wheels;
  small_wheels.r = 0.3;
  EXPECT_EQ(construction_error(MujocoConfig{}, small_wheels).rfind("robot.r: must equal", 0), 0u);

  MujocoPlant plant(MujocoConfig{}, RobotParams{}, BodyState{}, te);
  EXPECT_THROW(plant.advance(jerk(0.0, 0.0), 0.0105), std::invalid_argument);
}

}  // namespace
}  // namespace skidpad
