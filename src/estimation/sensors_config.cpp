#include "skidpad/estimation/sensors_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skidpad {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& problem, double value) {
  std::ostringstream msg;
  msg << "sensors." << key << ": " << problem << " (" << value << ")";
  throw std::invalid_argument(msg.str());
}

void positive(const char* key, double v) {
  if (!std::isfinite(v) || v <= 0.0) fail(key, "must be finite and > 0", v);
}

void non_negative(const char* key, double v) {
  if (!std::isfinite(v) || v < 0.0) fail(key, "must be finite and >= 0", v);
}

}  // namespace

void SensorsConfig::validate() const {
  if (encoder_cpr < 1) fail("encoder_cpr", "must be >= 1", encoder_cpr);
  positive("encoder_rate", encoder_rate);
  positive("imu_rate", imu_rate);
  non_negative("gyro_density", gyro_density);
  non_negative("gyro_walk", gyro_walk);
  if (!std::isfinite(gyro_bias)) fail("gyro_bias", "must be finite", gyro_bias);
  non_negative("accel_density", accel_density);
  non_negative("accel_walk", accel_walk);
  if (!std::isfinite(accel_bias)) fail("accel_bias", "must be finite", accel_bias);
  if (fix_site.empty()) throw std::invalid_argument("sensors.fix_site: must name a site ()");
  non_negative("fix_rate", fix_rate);
  positive("fix_noise", fix_noise);
  non_negative("fix_latency", fix_latency);
  positive("fix_heading_noise", fix_heading_noise);
  for (std::size_t i = 0; i < dropouts.size(); ++i) {
    const std::string key = "dropouts[" + std::to_string(i) + "]";
    if (!std::isfinite(dropouts[i].start) || dropouts[i].start < 0.0)
      fail(key + ".start", "must be finite and >= 0", dropouts[i].start);
    if (!std::isfinite(dropouts[i].duration) || dropouts[i].duration <= 0.0)
      fail(key + ".duration", "must be finite and > 0", dropouts[i].duration);
  }
}

bool SensorsConfig::dropped(double t) const {
  for (const FixDropout& d : dropouts)
    if (t >= d.start && t < d.start + d.duration) return true;
  return false;
}

SensorsConfig sensor_profile(SensorProfile profile) {
  SensorsConfig s;  // the defaults are the field profile's values
  s.profile = profile;
  if (profile == SensorProfile::lab) {
    // Kalibr's IMU noise model page, ADIS16448 datasheet figures.
    s.imu_rate = 500.0;
    s.gyro_density = 1.87e-4;  // [rad/s/sqrt(Hz)]
    s.gyro_walk = 2.66e-5;     // [rad/s^2/sqrt(Hz)]
    s.gyro_bias = 5.0e-5;      // about 10 deg/h, after calibration at start-up [rad/s]
    s.accel_density = 1.86e-3;  // [m/s^2/sqrt(Hz)]
    s.accel_walk = 4.33e-4;     // [m/s^3/sqrt(Hz)]
    s.accel_bias = 0.01;        // [m/s^2]
    s.fix_site = "antenna";
    s.fix_rate = 100.0;
    s.fix_noise = 0.001;
    s.fix_latency = 0.005;
    s.fix_heading = true;
    s.fix_heading_noise = 1e-3;
  }
  return s;
}

SensorProfile parse_sensor_profile(const std::string& name) {
  if (name == "oracle") return SensorProfile::oracle;
  if (name == "lab") return SensorProfile::lab;
  if (name == "field") return SensorProfile::field;
  throw std::invalid_argument("sensors.profile: expected \"oracle\", \"lab\" or \"field\", got \"" +
                              name + "\"");
}

const char* profile_name(SensorProfile profile) {
  switch (profile) {
    case SensorProfile::oracle: return "oracle";
    case SensorProfile::lab: return "lab";
    case SensorProfile::field: return "field";
  }
  return "oracle";
}

}  // namespace skidpad
