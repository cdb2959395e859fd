// [sensors], [estimator], [nominal] through the real binary: bad input is one line naming
// the key, exit 2, nothing written; an EKF run logs its estimate and metrics.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace skidpad::test {
namespace {

class SensorsCli : public CliTest {};

TEST_F(SensorsCli, BadSensorAndEstimatorKeys) {
  const std::string circle = "run " + scenario_path("paper-circle") + " --plant mujoco";
  expect_bad_input(circle + " --set sensors.profile=perfect", {"--set", "sensors.profile", "perfect"});
  expect_bad_input(circle + " --set sensors.fix_noise=0.01", {"sensors.fix_noise", "oracle profile"});
  expect_bad_input(circle + " --set sensors.profile=field --set sensors.fix_nois=0.01",
                   {"sensors.fix_nois", "did you mean 'sensors.fix_noise'"});
  expect_bad_input(circle + " --set sensors.profile=field --set sensors.imu_rate=-5",
                   {"sensors.imu_rate", "> 0"});
  expect_bad_input(circle + " --set sensors.profile=field --set sensors.imu_rate=5000",
                   {"sensors.imu_rate", "physics rate"});
  expect_bad_input(circle + " --set sensors.profile=field --set sensors.fix_site=\"nowhere\"",
                   {"sensors.fix_site", "nowhere"});
  expect_bad_input(circle + " --set sensors.profile=field --set estimator.type=oracle",
                   {"estimator.type", "ekf"});
  expect_bad_input(circle + " --set estimator.type=ekf", {"estimator.type", "lab"});
  expect_bad_input(circle + " --set sensors.profile=lab --set estimator.skid_model=magic",
                   {"estimator.skid_model", "random_walk"});
  expect_bad_input(circle + " --set sensors.profile=field --set estimator.reset_after=-1",
                   {"estimator.reset_after", ">= 0"});
  expect_bad_input(circle + " --set sensors.profile=lab --set estimator.encoder_period=0",
                   {"estimator.encoder_period", "> 0"});
  expect_bad_input(circle + " --set nominal.mass=-1", {"nominal.mass", "> 0"});
  expect_bad_input("run " + scenario_path("paper-circle") + " --set sensors.profile=field",
                   {"sensors.profile", "MuJoCo plant"});
  expect_bad_input(circle + " --set sensors.profile=field --set sensors.dropouts=[{start=1,duration=0}]",
                   {"sensors.dropouts[0].duration", "> 0"});
}

TEST_F(SensorsCli, EkfRunLogsEstimateAndMetrics) {
  const Outcome o = run("run " + scenario_path("paper-circle") +
                        " --plant mujoco --set simulation.duration=3 --set sensors.profile=field"
                        " --set sensors.dropouts=[{start=1,duration=0.5}] --out r");
  ASSERT_EQ(o.status, 0) << o.err;
  const std::string header = slurp(dir_ / "r" / "log.csv").substr(0, 4000);
  for (const char* c : {"est_x_m", "est_err_vx_mps", "sd_theta_rad", "nees", "fixes_fused"})
    EXPECT_NE(header.find(c), std::string::npos) << c;
  const std::string metrics = slurp(dir_ / "r" / "metrics.json");
  for (const char* k : {"\"estimation\"", "rms_position_m", "rms_skid_mps", "nees_mean"})
    EXPECT_NE(metrics.find(k), std::string::npos) << k;
}

// The friction study with real sensors: mu* of twisting and of cascade (traction on) on the
// tight circle with the field sensors and the EKF within 5% of the oracle's (a sweep varies
// sensors.* keys like any other). Measured: twisting +1.0%, cascade +1.0% (seeds 1-8: <= +1.9%;
// +7.6% for seed 1 before the traction band had the encoders' resolution as its floor).
TEST_F(SensorsCli, CriticalFrictionWithFieldSensorsIsTheOraclesWithinFivePercent) {
  auto mu_star = [&](const std::string& sets, const char* out) {
    const Outcome o = run("sweep " + scenario_path("tight-circle") +
                          " --mu 0.25:0.45:5 --controller twisting,cascade"
                          " --set simulation.duration=12 " + sets + " --jobs 2 --out " + out);
    EXPECT_EQ(o.status, 0) << o.err;
    const nlohmann::json r = nlohmann::json::parse(slurp(dir_ / out / "results.json"));
    std::map<std::string, double> by_law;
    for (const nlohmann::json& c : r["critical"])
      by_law[c["controller"].get<std::string>()] = c["mu_star"].get<double>();
    return by_law;
  };
  const auto oracle = mu_star("", "oracle"), field = mu_star("--set sensors.profile=field", "field");
  for (const char* law : {"twisting", "cascade"}) {
    ASSERT_EQ(oracle.count(law) + field.count(law), 2u) << law;
    std::printf("[          ] tight circle, %s: mu* oracle %.4g, field %.4g (%+.1f%%)\n", law,
                oracle.at(law), field.at(law), 100.0 * (field.at(law) / oracle.at(law) - 1.0));
    EXPECT_NEAR(field.at(law), oracle.at(law), 0.05 * oracle.at(law)) << law;
  }
}

}  // namespace
}  // namespace skidpad::test
