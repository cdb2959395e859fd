#include "scenario_values.hpp"

#include <pybind11/stl.h>

#include <functional>
#include <map>
#include <stdexcept>

namespace skidpad::python {
namespace {

namespace py = pybind11;
using Getter = std::function<py::object(const Scenario&)>;

template <class F>
Getter get(F f) {
  return [f](const Scenario& s) { return py::cast(f(s)); };
}

// A per-channel gain: (channel 1, channel 2).
template <class F>
Getter channels(F f) {
  return [f](const Scenario& s) { return py::make_tuple(f(s, 0), f(s, 1)); };
}

py::object profile(const Profile& p) {
  if (const auto* c = std::get_if<ConstantProfile>(&p)) return py::float_(c->c);
  if (const auto* q = std::get_if<SinusoidProfile>(&p)) {
    py::dict d;
    d["c"] = q->c, d["A"] = q->A, d["omega"] = q->omega, d["phi"] = q->phi;
    return d;
  }
  return py::none();  // segments and splines: see reference.segments, reference.csv
}

py::object segments(const Scenario& s) {  // {duration, v_yr, v_thetar} each
  const auto* vy = std::get_if<SegmentsProfile>(&s.reference.v_yr);
  const auto* vt = std::get_if<SegmentsProfile>(&s.reference.v_thetar);
  if (!vy || !vt) return py::none();
  py::list out;
  for (std::size_t k = 0; k < vy->levels.size(); ++k) {
    py::dict d;
    // The last level holds to the end: its duration is not kept (None).
    d["duration"] = k + 1 < vy->starts.size() ? py::object(py::float_(vy->starts[k + 1] - vy->starts[k]))
                                              : py::object(py::none());
    d["v_yr"] = vy->levels[k], d["v_thetar"] = vt->levels[k];
    out.append(d);
  }
  return out;
}

py::object csv_samples(const Scenario& s) {  // the samples of reference.csv
  const auto* vy = std::get_if<SplineProfile>(&s.reference.v_yr);
  const auto* vt = std::get_if<SplineProfile>(&s.reference.v_thetar);
  if (!vy || !vt) return py::none();
  py::dict d;
  d["t"] = vy->t, d["v_yr"] = vy->v, d["v_thetar"] = vt->v;
  return d;
}

py::object patches(const Scenario& s) {
  static const char* shapes[] = {"rectangle", "disc", "split"};
  py::list out;
  for (const FrictionPatch& p : s.mujoco.patches) {
    py::dict d;
    d["shape"] = shapes[static_cast<int>(p.shape)];
    d["x"] = p.x, d["y"] = p.y, d["theta"] = p.theta, d["length"] = p.length;
    d["width"] = p.width, d["radius"] = p.radius, d["mu"] = p.mu, d["mu_right"] = p.mu_right;
    out.append(d);
  }
  return out;
}

py::object vec3(const Eigen::Vector3d& v) { return py::make_tuple(v.x(), v.y(), v.z()); }

const std::map<std::string, Getter>& getters() {
  static const std::map<std::string, Getter> t = [] {
    std::map<std::string, Getter> t;
    t["name"] = get([](const Scenario& s) { return s.name; });
    t["robot.l"] = get([](const Scenario& s) { return s.robot.l; });
    t["robot.d"] = get([](const Scenario& s) { return s.robot.d; });
    t["robot.r"] = get([](const Scenario& s) { return s.robot.r; });
    t["robot.track"] = get([](const Scenario& s) { return s.robot.track; });
    t["robot.eps"] = get([](const Scenario& s) { return s.robot.eps; });
    t["robot.m"] = get([](const Scenario& s) { return s.robot.m; });
    t["robot.Gx"] = get([](const Scenario& s) { return s.robot.Gx; });
    t["reference.v_yr"] = [](const Scenario& s) { return profile(s.reference.v_yr); };
    t["reference.v_thetar"] = [](const Scenario& s) { return profile(s.reference.v_thetar); };
    t["reference.segments"] = segments;
    t["reference.blend"] = [](const Scenario& s) -> py::object {
      const auto* p = std::get_if<SegmentsProfile>(&s.reference.v_yr);
      return py::float_(p ? p->blend : SegmentsProfile{}.blend);
    };
    t["reference.csv"] = csv_samples;
    t["reference.x0"] = get([](const Scenario& s) { return s.reference.p_WMr0.x(); });
    t["reference.y0"] = get([](const Scenario& s) { return s.reference.p_WMr0.y(); });
    t["reference.theta0"] = get([](const Scenario& s) { return s.reference.theta_r0; });
    t["reference.v_xr0"] = get([](const Scenario& s) { return s.reference.v_xr0; });
    t["initial.x"] = get([](const Scenario& s) { return s.initial.p_WM.x(); });
    t["initial.y"] = get([](const Scenario& s) { return s.initial.p_WM.y(); });
    t["initial.theta"] = get([](const Scenario& s) { return s.initial.theta; });
    t["initial.v_x"] = get([](const Scenario& s) { return s.initial.v_x; });
    t["initial.v_y"] = get([](const Scenario& s) { return s.initial.v_y; });
    t["initial.v_theta"] = get([](const Scenario& s) { return s.initial.v_theta; });
    t["initial.a_y"] = get([](const Scenario& s) { return s.initial.a_y; });
    t["initial.a_theta"] = get([](const Scenario& s) { return s.initial.a_theta; });
    const auto& c = [](const Scenario& s) -> const ControllerConfig& { return s.controller; };
    t["controller.type"] = get([c](const Scenario& s) { return c(s).type; });
    t["controller.te"] = get([c](const Scenario& s) { return c(s).te; });
    t["controller.lambda1"] = get([c](const Scenario& s) { return c(s).sliding.lambda1; });
    t["controller.lambda2"] = get([c](const Scenario& s) { return c(s).sliding.lambda2; });
    t["controller.lambda3"] = get([c](const Scenario& s) { return c(s).sliding.lambda3; });
    t["controller.lambda_m1"] = get([c](const Scenario& s) { return c(s).twisting1.lambda_m; });
    t["controller.lambda_M1"] = get([c](const Scenario& s) { return c(s).twisting1.lambda_M; });
    t["controller.lambda_m2"] = get([c](const Scenario& s) { return c(s).twisting2.lambda_m; });
    t["controller.lambda_M2"] = get([c](const Scenario& s) { return c(s).twisting2.lambda_M; });
    t["controller.K1"] = get([c](const Scenario& s) { return c(s).K1; });
    t["controller.K2"] = get([c](const Scenario& s) { return c(s).K2; });
    t["controller.sdot"] = get([c](const Scenario& s) {
      return std::string(c(s).sdot == SdotSource::model ? "model" : "sampled");
    });
    t["controller.qc3.alpha"] = channels([c](const Scenario& s, int i) { return c(s).qc3[i].alpha; });
    t["controller.qc3.L"] = channels([c](const Scenario& s, int i) { return c(s).qc3[i].diff.L; });
    t["controller.qc3.derivatives"] = get([c](const Scenario& s) {
      return std::string(c(s).qc3[0].derivatives == Qc3Derivatives::model ? "model" : "differentiator");
    });
    t["controller.qc3.C"] = channels([c](const Scenario& s, int i) { return c(s).qc3_C[i]; });
    t["controller.super_twisting.c"] = channels([c](const Scenario& s, int i) { return c(s).super_twisting[i].c; });
    t["controller.super_twisting.L"] = channels([c](const Scenario& s, int i) { return c(s).super_twisting[i].L; });
    t["controller.super_twisting.k1"] = channels([c](const Scenario& s, int i) { return c(s).super_twisting[i].k1; });
    t["controller.super_twisting.k2"] = channels([c](const Scenario& s, int i) { return c(s).super_twisting[i].k2; });
    t["controller.smc1.c"] = channels([c](const Scenario& s, int i) { return c(s).smc1[i].c; });
    t["controller.smc1.k"] = channels([c](const Scenario& s, int i) { return c(s).smc1[i].k; });
    t["controller.smc1.phi"] = channels([c](const Scenario& s, int i) { return c(s).smc1[i].phi; });
    t["controller.smc1.K"] = channels([c](const Scenario& s, int i) { return c(s).smc1_K[i]; });
    t["controller.kanayama.Kx"] = get([c](const Scenario& s) { return c(s).kanayama.Kx; });
    t["controller.kanayama.Ky"] = get([c](const Scenario& s) { return c(s).kanayama.Ky; });
    t["controller.kanayama.Ktheta"] = get([c](const Scenario& s) { return c(s).kanayama.Ktheta; });
    t["controller.cascade.Kx"] = get([c](const Scenario& s) { return c(s).cascade.outer.Kx; });
    t["controller.cascade.Ky"] = get([c](const Scenario& s) { return c(s).cascade.outer.Ky; });
    t["controller.cascade.Ktheta"] = get([c](const Scenario& s) { return c(s).cascade.outer.Ktheta; });
    t["controller.cascade.lambda_m"] = channels([c](const Scenario& s, int i) { return c(s).cascade.twisting[i].lambda_m; });
    t["controller.cascade.lambda_M"] = channels([c](const Scenario& s, int i) { return c(s).cascade.twisting[i].lambda_M; });
    t["controller.cascade.inner"] = get([c](const Scenario& s) {
      return std::string(cascade_inner_names[static_cast<int>(c(s).cascade.inner)]);
    });
    t["controller.mu_design"] = [c](const Scenario& s) {
      return c(s).mu_design ? py::object(py::float_(c(s).mu_design->mu_design)) : py::object(py::none());
    };
    t["simulation.duration"] = get([](const Scenario& s) { return s.simulation.duration; });
    t["simulation.step"] = get([](const Scenario& s) { return s.simulation.step; });
    t["simulation.plant"] = get([](const Scenario& s) {
      return std::string(s.simulation.plant == PlantKind::paper ? "paper" : "mujoco");
    });
    t["render.fps"] = get([](const Scenario& s) { return s.render.fps; });
    t["render.width"] = get([](const Scenario& s) { return s.render.width; });
    t["render.height"] = get([](const Scenario& s) { return s.render.height; });
    t["render.camera"] = get([](const Scenario& s) { return std::string(to_string(s.render.camera)); });
    t["render.quality"] = get([](const Scenario& s) { return std::string(to_string(s.render.quality)); });
    t["render.dir"] = get([](const Scenario& s) { return s.render.dir; });
    t["render.fixed_pos"] = [](const Scenario& s) { return vec3(s.render.fixed_pos); };
    t["render.fixed_lookat"] = [](const Scenario& s) { return vec3(s.render.fixed_lookat); };
    t["render.follow_tau"] = get([](const Scenario& s) { return s.render.follow_tau; });
    t["render.video"] = get([](const Scenario& s) { return s.render.video; });
    t["metrics.settle_time"] = get([](const Scenario& s) { return s.metrics.settle_time; });
    t["metrics.tol_pos"] = get([](const Scenario& s) { return s.metrics.tol_pos; });
    t["metrics.tol_theta"] = get([](const Scenario& s) { return s.metrics.tol_theta; });
    t["metrics.tol_lost"] = get([](const Scenario& s) { return s.metrics.tol_lost; });
    t["metrics.runaway_pos"] = get([](const Scenario& s) { return s.metrics.runaway_pos; });
    t["metrics.runaway_speed"] = get([](const Scenario& s) { return s.metrics.runaway_speed; });
    const auto& m = [](const Scenario& s) -> const MujocoConfig& { return s.mujoco; };
    t["mujoco.model"] = get([m](const Scenario& s) { return m(s).model; });
    t["mujoco.timestep"] = get([m](const Scenario& s) { return m(s).timestep; });
    t["mujoco.mu"] = get([m](const Scenario& s) { return m(s).mu; });
    t["mujoco.mu_torsional"] = get([m](const Scenario& s) { return m(s).mu_torsional; });
    t["mujoco.mu_rolling"] = get([m](const Scenario& s) { return m(s).mu_rolling; });
    t["mujoco.solref"] = [m](const Scenario& s) { return py::make_tuple(m(s).solref[0], m(s).solref[1]); };
    t["mujoco.solimp"] = [m](const Scenario& s) {
      const auto& v = m(s).solimp;
      return py::make_tuple(v[0], v[1], v[2], v[3], v[4]);
    };
    t["mujoco.cone"] = get([m](const Scenario& s) {
      return std::string(m(s).cone == ConeType::elliptic ? "elliptic" : "pyramidal");
    });
    t["mujoco.impratio"] = get([m](const Scenario& s) { return m(s).impratio; });
    t["mujoco.noslip_iterations"] = get([m](const Scenario& s) { return m(s).noslip_iterations; });
    t["mujoco.slope"] = get([m](const Scenario& s) { return m(s).slope; });
    t["mujoco.slope_direction"] = get([m](const Scenario& s) { return m(s).slope_direction; });
    t["mujoco.torque_limit"] = get([m](const Scenario& s) { return m(s).torque_limit; });
    t["mujoco.wheel_kp"] = get([m](const Scenario& s) { return m(s).wheel_kp; });
    t["mujoco.wheel_ki"] = get([m](const Scenario& s) { return m(s).wheel_ki; });
    t["mujoco.noise_position"] = get([m](const Scenario& s) { return m(s).noise.position; });
    t["mujoco.noise_angle"] = get([m](const Scenario& s) { return m(s).noise.angle; });
    t["mujoco.noise_velocity"] = get([m](const Scenario& s) { return m(s).noise.velocity; });
    t["mujoco.noise_gyro"] = get([m](const Scenario& s) { return m(s).noise.gyro; });
    t["mujoco.noise_wheel"] = get([m](const Scenario& s) { return m(s).noise.wheel; });
    t["mujoco.noise_seed"] = get([m](const Scenario& s) { return m(s).noise.seed; });
    t["mujoco.patches"] = patches;
    t["mujoco.traction.enabled"] = [m](const Scenario& s) {  // None: on for cascade only
      return m(s).traction ? py::object(py::bool_(*m(s).traction)) : py::object(py::none());
    };
    t["mujoco.traction.slip_max"] = get([m](const Scenario& s) { return m(s).traction_gains.slip_max; });
    t["mujoco.traction.k"] = get([m](const Scenario& s) { return m(s).traction_gains.k; });
    t["mujoco.traction.phi"] = get([m](const Scenario& s) { return m(s).traction_gains.phi; });
    t["mujoco.traction.v_min"] = get([m](const Scenario& s) { return m(s).traction_gains.v_min; });
    // [sensors], [estimator], [nominal]
    t["sensors.profile"] = get([](const Scenario& s) { return std::string(profile_name(s.sensors.profile)); });
    t["sensors.encoder_cpr"] = get([](const Scenario& s) { return s.sensors.encoder_cpr; });
    t["sensors.encoder_rate"] = get([](const Scenario& s) { return s.sensors.encoder_rate; });
    t["sensors.imu_rate"] = get([](const Scenario& s) { return s.sensors.imu_rate; });
    t["sensors.gyro_density"] = get([](const Scenario& s) { return s.sensors.gyro_density; });
    t["sensors.gyro_walk"] = get([](const Scenario& s) { return s.sensors.gyro_walk; });
    t["sensors.gyro_bias"] = get([](const Scenario& s) { return s.sensors.gyro_bias; });
    t["sensors.accel_density"] = get([](const Scenario& s) { return s.sensors.accel_density; });
    t["sensors.accel_walk"] = get([](const Scenario& s) { return s.sensors.accel_walk; });
    t["sensors.accel_bias"] = get([](const Scenario& s) { return s.sensors.accel_bias; });
    t["sensors.fix_site"] = get([](const Scenario& s) { return s.sensors.fix_site; });
    t["sensors.fix_rate"] = get([](const Scenario& s) { return s.sensors.fix_rate; });
    t["sensors.fix_noise"] = get([](const Scenario& s) { return s.sensors.fix_noise; });
    t["sensors.fix_latency"] = get([](const Scenario& s) { return s.sensors.fix_latency; });
    t["sensors.fix_heading"] = get([](const Scenario& s) { return s.sensors.fix_heading; });
    t["sensors.fix_heading_noise"] = get([](const Scenario& s) { return s.sensors.fix_heading_noise; });
    t["sensors.seed"] = get([](const Scenario& s) { return s.sensors.seed; });
    t["sensors.dropouts"] = [](const Scenario& s) {
      py::list out;
      for (const FixDropout& d : s.sensors.dropouts) {
        py::dict e;
        e["start"] = d.start, e["duration"] = d.duration;
        out.append(e);
      }
      return py::object(out);
    };
    t["estimator.type"] = [](const Scenario& s) {  // None: follows the profile
      if (!s.estimator.type) return py::object(py::none());
      return py::object(py::str(*s.estimator.type == EstimatorType::ekf ? "ekf" : "oracle"));
    };
    t["estimator.skid_model"] = get([](const Scenario& s) {
      return std::string(s.estimator.skid_model == SkidModel::skid ? "skid" : "random_walk");
    });
    t["estimator.vx_noise"] = get([](const Scenario& s) { return s.estimator.vx_noise; });
    t["estimator.vy_noise"] = get([](const Scenario& s) { return s.estimator.vy_noise; });
    t["estimator.pose_noise"] = get([](const Scenario& s) { return s.estimator.pose_noise; });
    t["estimator.encoder_slip"] = get([](const Scenario& s) { return s.estimator.encoder_slip; });
    t["estimator.encoder_period"] = get([](const Scenario& s) { return s.estimator.encoder_period; });
    t["estimator.wheel_bandwidth"] = get([](const Scenario& s) { return s.estimator.wheel_bandwidth; });
    t["estimator.gate"] = get([](const Scenario& s) { return s.estimator.gate; });
    t["estimator.init_position"] = get([](const Scenario& s) { return s.estimator.init_position; });
    t["estimator.init_theta"] = get([](const Scenario& s) { return s.estimator.init_theta; });
    t["estimator.init_velocity"] = get([](const Scenario& s) { return s.estimator.init_velocity; });
    t["estimator.init_encoder_scale"] = get([](const Scenario& s) { return s.estimator.init_encoder_scale; });
    t["estimator.reset_after"] = get([](const Scenario& s) { return s.estimator.reset_after; });
    t["estimator.reset_theta"] = get([](const Scenario& s) { return s.estimator.reset_theta; });
    t["estimator.slide_noise"] = get([](const Scenario& s) { return s.estimator.slide_noise; });
    t["nominal.mass"] = get([](const Scenario& s) { return s.nominal.mass; });
    t["nominal.yaw_inertia"] = get([](const Scenario& s) { return s.nominal.yaw_inertia; });
    t["nominal.wheel_radius"] = get([](const Scenario& s) { return s.nominal.wheel_radius; });
    t["nominal.half_track"] = get([](const Scenario& s) { return s.nominal.half_track; });
    t["nominal.d"] = get([](const Scenario& s) { return s.nominal.d; });
    return t;
  }();
  return t;
}

}  // namespace

py::object scenario_value(const Scenario& s, const std::string& key) {
  const auto it = getters().find(key);
  if (it == getters().end())  // a key added to scenario_io.cpp needs its getter here too
    throw std::out_of_range("python/src/scenario_values.cpp has no getter for the scenario key '" +
                            key + "': add one beside the others");
  return it->second(s);
}

}  // namespace skidpad::python
