// Issue 3: the paper's controller closed around the MuJoCo plant, where slip comes from
// contact friction.
#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>
#include <sstream>

#include "skidpad/app/metrics.hpp"
#include "skidpad/app/run.hpp"
#include "skidpad/app/scenario_io.hpp"

namespace skidpad {
namespace {

Scenario scenario(const char* name, std::vector<std::string> sets) {
  return load_scenario(std::string(SKIDPAD_SOURCE_DIR) + "/scenarios/" + name + ".toml", sets);
}

Metrics run(const Scenario& s, RunResult* out = nullptr) {
  RunResult r = simulate(s);
  EXPECT_EQ(r.status, RunStatus::ok) << r.failure;
  Metrics m = compute_metrics(r, s.metrics, s.controller.te);
  if (out) *out = std::move(r);
  return m;
}

// Test 2 (the issue asked < 2 cm and < 0.02 rad): after 20 s at mu 0.8, measured RMS position
// error 0.12 mm (straight) and 0.21 mm (circle), heading 3.0e-5 and 1.2e-4 rad; tested
// within a few times that: 1 mm and 1e-3 rad.
TEST(MujocoRun, PaperScenariosTrackAtHighFriction) {
  for (const char* name : {"paper-straight", "paper-circle"}) {
    const Scenario s = scenario(name, {"simulation.plant=\"mujoco\"", "mujoco.mu=0.8",
                                       "simulation.duration=30", "metrics.settle_time=20"});
    const Metrics m = run(s);
    std::printf("%s on MuJoCo, mu 0.8: RMS after 20 s position %.3g m, heading %.3g rad\n", name,
                m.position.rms_settled, m.errors.at("theta_err_rad").rms_settled);
    EXPECT_LT(m.position.rms_settled, 1e-3) << name;
    EXPECT_LT(m.errors.at("theta_err_rad").rms_settled, 1e-3) << name;
  }
}

// Test 3: well below mu_req the tight circle slips sideways; well above the friction where
// the HOSM loses the path it holds it within a few times its measured error. mu_req = max
// |a_ref| / g = 0.204 assumes all the weight on the driven wheels; the frictionless caster
// carries 31% of it (centre of mass 0.2 m ahead of the axle, caster 0.65 m ahead) and the
// turn shifts load to the outer wheel, so the wheels need more: the threshold itself, mu* =
// 0.325 for twisting (1.6 mu_req), is measured by a sweep (README, "Friction sweeps"), not
// tested here. Tested at mu = 0.1 (0.5 mu_req) and 0.5 (1.5 mu*). Measured at mu = 0.5: RMS
// after settling 0.17 mm, max 0.25 mm; at mu = 0.1 the path is lost (RMS 13 m).
TEST(MujocoRun, TightCircleSlipsWellBelowMuReqAndTracksWellAboveMuStar) {
  const Scenario low = scenario("tight-circle", {"mujoco.mu=0.1"});
  RunResult r;
  const Metrics m_low = run(low, &r);
  const double mu_req = r.mu_req;
  const Metrics m_high = run(scenario("tight-circle", {"mujoco.mu=0.5"}));
  std::printf("tight circle: mu_req %.3f; mu 0.1: peak lateral slip %.3g m/s, RMS error %.3g m; "
              "mu 0.5: peak lateral slip %.3g m/s, RMS error %.3g m, max %.3g m\n",
              mu_req, m_low.plant.at("peak_slip_lat_mps"), m_low.position.rms_settled,
              m_high.plant.at("peak_slip_lat_mps"), m_high.position.rms_settled,
              m_high.position.max_settled);
  EXPECT_GT(mu_req, 0.19);
  EXPECT_LT(mu_req, 0.23);
  EXPECT_GT(m_low.plant.at("peak_slip_lat_mps"), 0.2);  // slip really arises
  EXPECT_GT(m_low.position.rms_settled, 0.5);           // and no controller can hold the path
  EXPECT_LT(m_high.position.rms_settled, 1e-3);          // measured 0.17 mm
  EXPECT_LT(m_high.position.max_settled, 1e-3);          // measured 0.25 mm
}

// Test 4: the same scenario run twice gives byte-identical log.csv.
TEST(MujocoRun, SameScenarioGivesByteIdenticalLog) {
  const Scenario s = scenario("ice-patch", {"simulation.duration=4"});
  auto text = [&] {
    const RunResult r = simulate(s);
    const auto file = std::filesystem::temp_directory_path() / ("skidpad_det_" + std::to_string(::getpid()) + ".csv");
    r.log.write_csv(file);
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::filesystem::remove(file);
    return ss.str();
  };
  const std::string a = text(), b = text();
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace skidpad
