#pragma once
// The [sensors] section: what a real robot measures, and how badly. Plain data.
//
// Profiles (sensors.profile) set every value; any key given beside the profile overrides it:
//  - oracle: today's ideal sensors (exact pose of M, a velocimeter giving v_x itself, exact
//    wheel speeds, 1 kHz); no other key applies.
//  - lab: motion capture at 100 Hz, 1 mm, 5 ms late, with heading; an industrial IMU
//    (the ADIS16448 figures of Kalibr's IMU noise model page) at 500 Hz; 4096-count encoders.
//  - field: RTK-GNSS at 10 Hz, 2 cm, 50 ms late, no heading; a MEMS IMU (MPU-6000 class:
//    gyro 0.005 deg/s/sqrt(Hz), bias stability 4.6 deg/h) at 200 Hz; 4096-count encoders.
// The IMU sits at N (the gyro and accelerometer of site N); the planar estimator reads the
// gyro's z axis and the accelerometer's forward (y) axis, which are the ones given noise.

#include <cstdint>
#include <string>
#include <vector>

namespace skidpad {

enum class SensorProfile { oracle, lab, field };

// Position fixes are lost over [start, start + duration) (a tunnel, an occluded marker).
struct FixDropout {
  double start = 0.0;     // [s]
  double duration = 1.0;  // [s], > 0
};

struct SensorsConfig {
  SensorProfile profile = SensorProfile::oracle;
  // Wheel encoders (jointpos of each wheel, quantised).
  int encoder_cpr = 4096;        // counts per wheel revolution [-]
  double encoder_rate = 1000.0;  // [Hz]
  // IMU (Kalibr's model per axis: white noise of density sigma, sampled sigma / sqrt(dt);
  // a bias doing a random walk of density sigma_b, sampled sigma_b * sqrt(dt); a constant
  // initial bias).
  double imu_rate = 200.0;         // [Hz]
  double gyro_density = 8.7e-5;    // white noise [rad/s/sqrt(Hz)]
  double gyro_walk = 1.0e-6;       // bias random walk [rad/s^2/sqrt(Hz)]
  double gyro_bias = 1.0e-3;       // initial bias [rad/s]
  double accel_density = 4.0e-3;   // white noise [m/s^2/sqrt(Hz)]
  double accel_walk = 1.2e-5;      // bias random walk [m/s^3/sqrt(Hz)]
  double accel_bias = 0.05;        // initial bias [m/s^2]
  // Position fix of a site (framepos/framequat sensors of that site in the MJCF).
  std::string fix_site = "antenna";
  double fix_rate = 10.0;          // [Hz]; 0: no fixes (dead reckoning)
  double fix_noise = 0.02;         // each horizontal axis [m]
  double fix_latency = 0.05;       // from sampling to delivery [s]
  bool fix_heading = false;        // the fix also gives the heading
  double fix_heading_noise = 1e-3; // [rad]
  std::vector<FixDropout> dropouts;
  std::uint64_t seed = 1;          // of every noise generator

  // Throws std::invalid_argument("sensors.<key>: problem (value)").
  void validate() const;
  // True when fixes are lost at time t [s].
  bool dropped(double t) const;
};

// A profile's values. Throws std::invalid_argument for an unknown name.
SensorsConfig sensor_profile(SensorProfile profile);
SensorProfile parse_sensor_profile(const std::string& name);  // "oracle", "lab", "field"
const char* profile_name(SensorProfile profile);

}  // namespace skidpad
