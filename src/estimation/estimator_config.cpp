#include "skidpad/estimation/estimator_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skidpad {

EstimatorType EstimatorConfig::resolved(const SensorsConfig& sensors) const {
  if (type) return *type;
  return sensors.profile == SensorProfile::oracle ? EstimatorType::oracle : EstimatorType::ekf;
}

void EstimatorConfig::validate(const SensorsConfig& sensors) const {
  auto fail = [](const char* key, const char* problem, double value) {
    std::ostringstream msg;
    msg << "estimator." << key << ": " << problem << " (" << value << ")";
    throw std::invalid_argument(msg.str());
  };
  const EstimatorType t = resolved(sensors);
  if (t == EstimatorType::oracle && sensors.profile != SensorProfile::oracle)
    throw std::invalid_argument(std::string("estimator.type: \"oracle\" reads ideal sensors; "
                                            "sensors.profile is \"") +
                                profile_name(sensors.profile) + "\" (use \"ekf\")");
  if (t == EstimatorType::ekf && sensors.profile == SensorProfile::oracle)
    throw std::invalid_argument(
        "estimator.type: \"ekf\" needs real sensors; set sensors.profile = \"lab\" or \"field\"");
  const std::pair<const char*, double> positive[] = {
      {"vx_noise", vx_noise},         {"vy_noise", vy_noise},       {"pose_noise", pose_noise},
      {"encoder_slip", encoder_slip}, {"init_position", init_position},
      {"init_theta", init_theta},     {"init_velocity", init_velocity},
      {"init_encoder_scale", init_encoder_scale}, {"wheel_bandwidth", wheel_bandwidth},
      {"reset_theta", reset_theta}};
  for (const auto& [key, v] : positive)
    if (!std::isfinite(v) || v <= 0.0) fail(key, "must be finite and > 0", v);
  // A reading a second long is already far slower than the wheels: beyond that, a typo.
  if (!(encoder_period > 0.0 && encoder_period <= 1.0))
    fail("encoder_period", "must be > 0 and <= 1 [s]", encoder_period);
  if (!(gate > 0.0 && gate < 1.0)) fail("gate", "must be in (0, 1)", gate);
  if (!std::isfinite(reset_after) || reset_after < 0.0)
    fail("reset_after", "must be finite and >= 0 (0: never reset)", reset_after);
  if (!std::isfinite(slide_noise) || slide_noise < 0.0)
    fail("slide_noise", "must be finite and >= 0 (0: no slide mode)", slide_noise);
}

}  // namespace skidpad
