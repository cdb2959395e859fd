#include "skidpad/mujoco/sensor_suite.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "skidpad/mujoco/sensor_address.hpp"


namespace skidpad {
namespace {

// The address of the sensor of `type` on site `site`, or -1.
int adr_of_site(const mjModel* m, mjtSensor type, int site) {
  for (int i = 0; i < m->nsensor; ++i)
    if (m->sensor_type[i] == type && m->sensor_objtype[i] == mjOBJ_SITE &&
        m->sensor_objid[i] == site)
      return m->sensor_adr[i];
  return -1;
}

long long steps_of(const char* key, double rate, double dt) {
  const double steps = 1.0 / (rate * dt);
  if (steps < 1.0 - 1e-9) {
    std::ostringstream msg;
    msg << "sensors." << key << ": must not exceed the physics rate " << 1.0 / dt << " Hz ("
        << rate << ")";
    throw std::invalid_argument(msg.str());
  }
  return std::max<long long>(1, std::llround(steps));
}

}  // namespace

SensorSuite::SensorSuite(const mjModel* m, const std::string& file, const SensorsConfig& config)
    : config_(config),
      dt_(m->opt.timestep),
      encoder_{config.encoder_cpr},
      noise_(config.seed),
      gyro_(config.gyro_density, config.gyro_walk, config.gyro_bias),
      accel_(config.accel_density, config.accel_walk, config.accel_bias) {
  adr_angle_[0] = sensor_address(m, file, "left_angle", mjSENS_JOINTPOS, "jointpos");
  adr_angle_[1] = sensor_address(m, file, "right_angle", mjSENS_JOINTPOS, "jointpos");
  adr_gyro_ = sensor_address(m, file, "N_gyro", mjSENS_GYRO, "gyro");
  adr_acc_ = sensor_address(m, file, "N_acc", mjSENS_ACCELEROMETER, "accelerometer");
  fix_site_ = mj_name2id(m, mjOBJ_SITE, config.fix_site.c_str());
  if (fix_site_ < 0)
    throw std::invalid_argument("sensors.fix_site: no site named '" + config.fix_site + "' in " +
                                file);
  adr_fix_pos_ = adr_of_site(m, mjSENS_FRAMEPOS, fix_site_);
  adr_fix_quat_ = adr_of_site(m, mjSENS_FRAMEQUAT, fix_site_);
  if (adr_fix_pos_ < 0 || (config.fix_heading && adr_fix_quat_ < 0))
    throw std::invalid_argument("mujoco.model: " + file + ": no framepos" +
                                (config.fix_heading ? std::string(" and framequat") : "") +
                                " sensor of site '" + config.fix_site + "'");
  enc_steps_ = steps_of("encoder_rate", config.encoder_rate, dt_);
  imu_steps_ = steps_of("imu_rate", config.imu_rate, dt_);
  if (config.fix_rate > 0.0)
    fix_ticks_ = std::max<long long>(1, std::llround(config.imu_rate / config.fix_rate));
}

Eigen::Vector2d SensorSuite::fix_arm(const mjModel* m, int site_M) const {
  // Both sites are on the chassis, whose x axis is e_t and y axis e_l.
  return {m->site_pos[3 * fix_site_] - m->site_pos[3 * site_M],
          m->site_pos[3 * fix_site_ + 1] - m->site_pos[3 * site_M + 1]};
}

EncoderCounts SensorSuite::read_encoders(const mjData* d, double t) const {
  EncoderCounts c;
  for (int side = 0; side < 2; ++side)
    c.counts[static_cast<std::size_t>(side)] = encoder_.counts(d->sensordata[adr_angle_[side]]);
  c.t = t;
  return c;
}

void SensorSuite::start(const mjData* d, WheelObserverParams wheel, const Eigen::Vector2d& omega0) {
  counts_ = read_encoders(d, 0.0);
  wheel.period = static_cast<double>(enc_steps_) * dt_;
  wheel.step = encoder_.step();
  wheels_.clear();
  for (int side = 0; side < 2; ++side)
    wheels_.emplace_back(wheel, counts_.counts[static_cast<std::size_t>(side)], omega0[side]);
}

void SensorSuite::on_step(const mjData* d, long long step, double t, const Eigen::Vector2d& tau,
                          EkfEstimator& estimator) {
  for (int side = 0; side < 2; ++side) wheels_[side].predict(tau[side], dt_);
  if (step % enc_steps_ == 0) {
    counts_ = read_encoders(d, t);
    for (int side = 0; side < 2; ++side)
      wheels_[side].correct(counts_.counts[static_cast<std::size_t>(side)]);
  }
  if (step % imu_steps_ != 0) return;
  const double T = imu_period();
  ImuInput u;
  u.gyro_z = gyro_.read(d->sensordata[adr_gyro_ + 2], T, noise_);
  u.accel_y = accel_.read(d->sensordata[adr_acc_ + 1], T, noise_);
  estimator.on_imu(u, counts_);
  ++imu_ticks_;
  if (fix_ticks_ == 0 || imu_ticks_ % fix_ticks_ != 0 || config_.dropped(t)) return;
  FixMeasurement fix;
  const mjtNum* p = d->sensordata + adr_fix_pos_;
  fix.sigma = config_.fix_noise;
  fix.p = {p[0] + fix.sigma * noise_(), p[1] + fix.sigma * noise_()};
  if (config_.fix_heading) {
    const mjtNum* q = d->sensordata + adr_fix_quat_;
    const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    fix.heading_sigma = config_.fix_heading_noise;
    // The body's forward axis is the site frame's y (the filter wraps the innovation).
    fix.heading = std::atan2(-R(0, 1), R(1, 1)) + fix.heading_sigma * noise_();
  }
  estimator.on_fix(fix, config_.fix_latency);
}

}  // namespace skidpad
