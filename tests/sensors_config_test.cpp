// Sensor profiles and their validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "skidpad/estimation/estimator_config.hpp"
#include "skidpad/estimation/sensors_config.hpp"

namespace skidpad {
namespace {

TEST(SensorsConfig, ProfilesHaveTheIssuesFigures) {
  const SensorsConfig lab = sensor_profile(SensorProfile::lab);
  EXPECT_EQ(lab.fix_rate, 100.0);
  EXPECT_EQ(lab.fix_noise, 0.001);
  EXPECT_EQ(lab.fix_latency, 0.005);
  EXPECT_TRUE(lab.fix_heading);
  EXPECT_EQ(lab.encoder_cpr, 4096);
  const SensorsConfig field = sensor_profile(SensorProfile::field);
  EXPECT_EQ(field.fix_rate, 10.0);
  EXPECT_EQ(field.fix_noise, 0.02);
  EXPECT_EQ(field.fix_latency, 0.05);
  EXPECT_FALSE(field.fix_heading);
  EXPECT_NEAR(field.gyro_density, 0.005 * 3.14159265 / 180.0, 1e-6);  // 0.005 deg/s/sqrt(Hz)
  EXPECT_EQ(field.encoder_cpr, 4096);
  lab.validate();
  field.validate();
  EXPECT_EQ(parse_sensor_profile("field"), SensorProfile::field);
  EXPECT_THROW(parse_sensor_profile("perfect"), std::invalid_argument);
}

TEST(SensorsConfig, BadValuesNameTheKey) {
  auto message = [](SensorsConfig c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SensorsConfig c = sensor_profile(SensorProfile::field);
  c.imu_rate = 0.0;
  EXPECT_EQ(message(c).rfind("sensors.imu_rate: ", 0), 0u) << message(c);
  c = sensor_profile(SensorProfile::field);
  c.dropouts = {{1.0, -2.0}};
  EXPECT_EQ(message(c).rfind("sensors.dropouts[0].duration: ", 0), 0u) << message(c);
  c = sensor_profile(SensorProfile::field);
  c.encoder_cpr = 0;
  EXPECT_EQ(message(c).rfind("sensors.encoder_cpr: ", 0), 0u) << message(c);
}

TEST(SensorsConfig, DropoutsCoverHalfOpenIntervals) {
  SensorsConfig c;
  c.dropouts = {{2.0, 3.0}};
  EXPECT_FALSE(c.dropped(1.999));
  EXPECT_TRUE(c.dropped(2.0));
  EXPECT_TRUE(c.dropped(4.999));
  EXPECT_FALSE(c.dropped(5.0));
}

TEST(EstimatorConfig, TypeFollowsTheProfileAndMustMatchIt) {
  EstimatorConfig e;
  const SensorsConfig oracle, field = sensor_profile(SensorProfile::field);
  EXPECT_EQ(e.resolved(oracle), EstimatorType::oracle);
  EXPECT_EQ(e.resolved(field), EstimatorType::ekf);
  e.validate(oracle);
  e.validate(field);
  e.type = EstimatorType::oracle;
  EXPECT_THROW(e.validate(field), std::invalid_argument);
  e.type = EstimatorType::ekf;
  EXPECT_THROW(e.validate(oracle), std::invalid_argument);
  e.validate(field);
  e.gate = 1.0;
  EXPECT_THROW(e.validate(field), std::invalid_argument);
  e.gate = 0.9999;
  e.reset_after = 0.0;  // never reset
  e.slide_noise = 0.0;  // no slide mode
  e.validate(field);
  for (double bad : {-1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    EstimatorConfig r = e, s = e, t = e, p = e;
    r.reset_after = bad, s.slide_noise = bad, t.reset_theta = bad, p.encoder_period = bad;
    EXPECT_THROW(r.validate(field), std::invalid_argument);
    EXPECT_THROW(s.validate(field), std::invalid_argument);
    EXPECT_THROW(t.validate(field), std::invalid_argument);
    EXPECT_THROW(p.validate(field), std::invalid_argument);
  }
  e.encoder_period = 0.0;
  EXPECT_THROW(e.validate(field), std::invalid_argument);
  e.encoder_period = 1.5;  // longer than a second: refused
  EXPECT_THROW(e.validate(field), std::invalid_argument);
  e.encoder_period = 1.0;
  e.validate(field);
  e.encoder_period = 1e-4;  // below the IMU period: every sample
  e.validate(field);
}

}  // namespace
}  // namespace skidpad
