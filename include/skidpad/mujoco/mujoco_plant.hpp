#pragma once
// The physical plant: models/unicycle.xml stepped by MuJoCo, slip from contact friction.
//
// Command levels (held over advance()):
//  - jerk: u = (d2v_y/dt2, d2v_theta/dt2) [m/s^3]. The plant integrates the commanded body
//    accelerations a_c, da_c/dt = u, and maps a_c to wheel torques through the nominal
//    rigid-body model (control/wheel_torques.hpp) every physics step, so the torque ramps
//    with a_c as the paper's v'' = w makes the acceleration ramp. Torques saturate at the
//    actuator limit; a_c is then reset to what the saturated torques realise (anti-windup).
//  - velocity: u = (v_y, v_theta) set-points [m/s] -> rolling wheel speeds, a PI on each
//    wheel's measured speed to torque, with conditional integration as anti-windup.
// The physics loop is mj_step2 / friction map / mj_step1 (equal to mj_step for Euler), so
// that between calls the sensors describe the current state.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "skidpad/control/slip_control.hpp"
#include "skidpad/control/nominal_model.hpp"
#include "skidpad/control/wheel_torques.hpp"
#include "skidpad/core/robot.hpp"
#include "skidpad/estimation/ekf_estimator.hpp"
#include "skidpad/mujoco/estimator.hpp"
#include "skidpad/mujoco/model_io.hpp"
#include "skidpad/mujoco/model_setup.hpp"
#include "skidpad/mujoco/mujoco_config.hpp"
#include "skidpad/mujoco/sensor_suite.hpp"
#include "skidpad/plant/plant.hpp"

namespace skidpad {

class MujocoPlant final : public Plant {
 public:
  // Loads and configures the model; places the robot at `initial` (M's position, heading,
  // v_x, v_y, v_theta; a_y, a_theta start a_c) on the ground at its rest height, wheels
  // rolling at v_y, v_theta. te: controller period [s], a multiple of config.timestep.
  // Throws std::invalid_argument("<section>.<key>: ...") for bad configuration, a model
  // that cannot load or lacks a named element, a geometry that disagrees with `robot`, or a
  // MuJoCo error or run-ending warning while the robot settles at rest.
  // sensors, estimator: what the controller and the torque map see (the oracle profile and
  // estimator by default: today's ideal sensors); nominal: the torque map's model error.
  MujocoPlant(const MujocoConfig& config, const RobotParams& robot, const BodyState& initial,
              double te, const SensorsConfig& sensors = {}, const EstimatorConfig& estimator = {},
              const NominalScale& nominal = {});

  double time() const override { return static_cast<double>(steps_) * m_->opt.timestep; }
  BodyState measure() const override { return ekf_ ? measured_ : estimator_.state(); }
  // From qpos, qvel; a_y, a_theta from qacc of the last physics step (computed once per
  // advance).
  BodyState truth() const override { return truth_; }
  // Throws PlantDiverged on a MuJoCo error or a warning after which the simulation is wrong
  // (bad qpos, qvel or qacc; contact or constraint buffer full; singular inertia).
  void advance(const Command& command, double duration) override;

  // Per sample, from the true state: slip_lat_mps (v_x of N); per wheel slip_long_*_mps
  // (rim speed r omega minus the ground speed of the wheel centre along e_l; free rolling
  // reads +0.05 % of the speed: the soft contact sinks the wheel 0.36 mm) and slip_ratio_*
  // (that over the larger of the two speeds, floored at 0.01 m/s); mu_used_* (|tangential| /
  // normal contact force, each averaged over the sample period) beside mu_* (the friction
  // map there); fn_*_N (mean normal force); tau_*_Nm; omega_*_radps; z_N_m (height of N);
  // tilt_rad (chassis z axis from vertical); qpos_0 .. qpos_<nq-1> for re-rendering.
  // With the EKF also est_* (the estimate the controller saw), est_err_* (estimate minus
  // truth), sd_* (its one-sigma), the true and estimated IMU biases, the
  // estimated encoder scale error, nees (normalised
  // estimation error squared of (x, y, theta, v_x, v_y), 5 degrees of freedom) and the
  // counts of fused and gated fixes and gated encoder readings.
  std::vector<std::string> extra_columns() const override;
  void extra_values(std::vector<double>& out) const override;

  const mjModel* model() const { return m_.get(); }
  const mjData* data() const { return d_.get(); }
  // Called after every physics step with the model and the data of the new state.
  void set_step_observer(std::function<void(const mjModel*, const mjData*)> observer) {
    observer_ = std::move(observer);
  }

  // Masses, centre-of-mass height and caster position of the robot at rest at t = 0.
  std::optional<SupportModel> support() const override { return support_; }
  const DriveParams& drive() const { return drive_; }  // the nominal model's
  // [mujoco.traction]'s controller, when on.
  const SlipController* traction() const { return slip_ ? &*slip_ : nullptr; }
  Eigen::Vector2d commanded_acceleration() const { return a_c_; }  // a_c [m/s^2]
  std::optional<Eigen::Vector2d> realised_jerk() const override { return realised_jerk_; }
  Eigen::Vector2d torques() const;                 // applied (left, right) [N m]
  Eigen::Vector2d wheel_mu() const { return mu_; }  // friction map at the wheels [-]

 private:
  // Called once from the constructor's initialiser list, before the estimator exists:
  // finds the elements, configures the model, places the robot; returns the estimator.
  Estimator start(const RobotParams& robot, const BodyState& initial, double te,
                  const SensorsConfig& sensors, const EstimatorConfig& estimator,
                  const NominalScale& nominal);
  void start_ekf(const RobotParams& robot, const BodyState& initial, const SensorsConfig& sensors,
                 const EstimatorConfig& estimator, const NominalScale& nominal);
  void estimation_values(const BodyState& truth, std::vector<double>& out) const;
  void configure(const RobotParams& robot);  // the steps of model_setup.hpp, in order
  void place(const BodyState& initial);
  // What MuJoCo said if a warning that ends a run was raised since the last call ("" if
  // none); the other warnings are reported on stderr.
  std::string new_fatal_warning(WarningCapture& warnings);
  // The rest cache (see export_rest_states): restores the state after the rest for `key`
  // (false when not cached); keeps the state after a rest just computed.
  bool restore_rest(std::string_view key);
  void keep_rest(std::string_view key);
  void apply_friction_map();
  // The torque map (1 kHz) on measured signals: velocities s and wheel speeds omega [rad/s].
  Eigen::Vector2d torques_for(const Command& command, const DriveState& s,
                              const Eigen::Vector2d& omega, double dt);
  // tau through the slip controller (when on) and the torque limit [N m].
  Eigen::Vector2d realisable(const Eigen::Vector2d& tau, const DriveState& s,
                             const Eigen::Vector2d& omega, double dt);
  // Adds each wheel's contact force (world frame [N]) of the last mj_step2 to sum[side].
  void add_contact_forces(Eigen::Vector3d (&sum)[2]) const;
  Eigen::Vector3d wheel_centre(int side) const;  // world [m], side 0 left, 1 right
  // The true state from qpos, qvel and qacc, its heading unwrapped to lie within pi of
  // theta_near [rad]; true_heading is its heading alone.
  BodyState true_state(double theta_near) const;
  double true_heading(double theta_near) const;

  const MujocoConfig config_;
  const double l_;            // [m]
  std::string file_;          // resolved MJCF path
  ModelPtr m_;
  DataPtr d_;
  RobotElements el_;  // model element ids
  DriveParams drive_;
  SupportModel support_;
  // State beyond MuJoCo's.
  long long steps_ = 0;
  Eigen::Vector2d a_c_ = Eigen::Vector2d::Zero();          // commanded accelerations [m/s^2]
  bool jerk_limited_ = false;  // a jerk command was limited in this advance
  std::optional<Eigen::Vector2d> realised_jerk_;           // of the last advance [m/s^3]
  Eigen::Vector2d pi_integral_ = Eigen::Vector2d::Zero();  // velocity PI [rad]
  Eigen::Vector2d mu_ = Eigen::Vector2d::Zero();           // friction at the wheels [-]
  // Mean ground force on each wheel over the last advance, world [N].
  Eigen::Vector3d contact_force_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int fatal_warning_count_ = 0;  // of MuJoCo's warnings that end a run, so far
  double theta_truth_ = 0.0;  // last true heading, to unwrap the next [rad]
  BodyState truth_;           // true_state(theta_truth_) after the last advance
  std::optional<SlipController> slip_;  // [mujoco.traction], when on
  // The finest wheel speed the torque map's omega resolves [rad/s]: 0 with the oracle's
  // sensors, the observers' speed_resolution (wheel_observer.hpp) on encoders.
  double wheel_resolution_ = 0.0;
  // With the EKF (set up by start(), so declared before estimator_): the real sensors.
  std::optional<SensorSuite> suite_;
  std::optional<EkfEstimator> ekf_;
  BodyState measured_;                   // the EKF's last sample
  Estimator estimator_;                 // the oracle estimator
  std::function<void(const mjModel*, const mjData*)> observer_;
};

// The settled rest before t = 0 is cached per process, keyed by the whole configured model
// (its sizes, options and arrays, friction and gravity included; not the texture pixels, which
// no physics reads) and the initial pose: a plant built again for
// the same model and pose starts from the cached state (the whole of mjData after the rest:
// every array and counter; and the rest's contact forces), bit for bit what the 0.5 s rest
// would give. At most 64 entries, the oldest dropped first.
// export_rest_states() gives the entries this process added since its last export, as bytes
// for import_rest_states() in another process (a process forked after the import inherits
// them).
std::string export_rest_states();
void import_rest_states(std::string_view bytes);

}  // namespace skidpad
