#include "skidpad/app/scenario_io.hpp"

#include <algorithm>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "skidpad/app/reference_csv.hpp"

namespace skidpad {
namespace {

// A problem with one key; the caller adds the file name.
struct KeyError {
  std::string key, problem;
};

struct Pending {  // keys that only make sense together, applied after all keys are read
  const toml::array* segments = nullptr;
  double blend = 1.0;
  std::string csv;
  std::string velocity_key;  // reference.v_yr or reference.v_thetar when given
};

struct Context {
  std::filesystem::path base_dir;  // relative paths in the scenario are relative to this
  Pending pending;
};

using Setter = std::function<void(Scenario&, const toml::node&, Context&, const std::string&)>;

double number(const toml::node& n, const std::string& key) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  throw KeyError{key, "expected a number"};
}

// A library parser's std::invalid_argument ("key: problem") as this key's KeyError.
template <class Parse>
auto parsed(Parse parse, const std::string& value, const std::string& key) {
  try {
    return parse(value);
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    const auto colon = msg.find(": ");
    throw KeyError{key, colon == std::string::npos ? msg : msg.substr(colon + 2)};
  }
}

int whole(const toml::node& n, const std::string& key) {
  if (const auto* i = n.as_integer()) return static_cast<int>(std::clamp<std::int64_t>(i->get(), -1, 1 << 20));
  throw KeyError{key, "expected a whole number"};
}

Eigen::Vector3d vec3(const toml::node& n, const std::string& key) {
  const auto* a = n.as_array();
  if (!a || a->size() != 3) throw KeyError{key, "expected [x, y, z]"};
  return {number(*a->get(0), key), number(*a->get(1), key), number(*a->get(2), key)};
}

std::string text(const toml::node& n, const std::string& key) {
  if (const auto* s = n.as_string()) return s->get();
  throw KeyError{key, "expected a string"};
}

// One field of an inline table: its name and what reads it (node, "<key>.<name>").
struct Field {
  const char* name;
  std::function<void(const toml::node&, const std::string&)> read;
};
Field number_field(const char* name, double& into) {
  return {name, [&into](const toml::node& n, const std::string& k) { into = number(n, k); }};
}

// Reads the table `key` field by field; any other field is unknown to `what` ("a patch").
void read_fields(const toml::table& t, const std::string& key, const std::string& what,
                 std::initializer_list<Field> fields) {
  for (auto&& [k, v] : t) {
    const std::string_view name = k.str();
    const std::string sub = key + "." + std::string(name);
    const Field* f = std::find_if(fields.begin(), fields.end(),
                                  [name](const Field& f) { return name == f.name; });
    if (f == fields.end()) {
      std::string names;
      for (const Field& g : fields) names += (names.empty() ? "" : ", ") + std::string(g.name);
      throw KeyError{sub, "unknown key (" + what + " has " + names + ")"};
    }
    f->read(v, sub);
  }
}

// A profile: a number (constant) or an inline table {c, A, omega, phi} (sinusoid).
Profile profile(const toml::node& n, const std::string& key) {
  if (n.is_number()) return ConstantProfile{number(n, key)};
  const auto* t = n.as_table();
  if (!t) throw KeyError{key, "expected a number or a table {c, A, omega, phi}"};
  SinusoidProfile p;
  read_fields(*t, key, "a sinusoid", {number_field("c", p.c), number_field("A", p.A),
                                      number_field("omega", p.omega), number_field("phi", p.phi)});
  return p;
}

// A per-channel gain: one number for both channels, or [channel 1, channel 2].
template <class Field>
Setter pair(Field field) {
  return [field](Scenario& s, const toml::node& n, Context&, const std::string& key) {
    double v[2];
    if (const auto* a = n.as_array()) {
      if (a->size() != 2) throw KeyError{key, "expected a number or [channel 1, channel 2]"};
      v[0] = number(*a->get(0), key);
      v[1] = number(*a->get(1), key);
    } else {
      v[0] = v[1] = number(n, key);
    }
    for (int i = 0; i < 2; ++i) field(s, i) = v[i];
  };
}

template <class Member>
Setter num(Member member) {
  return [member](Scenario& s, const toml::node& n, Context&, const std::string& key) {
    std::invoke(member, s) = number(n, key);
  };
}

// Number keys of one part of the scenario: each key and the field of Part it sets.
template <class Part>
void numbers(std::map<std::string, Setter>& t, Part& (*part)(Scenario&),
             std::initializer_list<std::pair<const char*, double Part::*>> fields) {
  for (const auto& f : fields) {
    double Part::*field = f.second;
    t[f.first] = [part, field](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      part(s).*field = number(n, k);
    };
  }
}

// A path from the scenario: absolute as it is, relative from the scenario file's directory.
// Throws KeyError naming the path tried when no file is there.
std::filesystem::path relative_to_scenario(const std::string& value, const Context& c,
                                           const std::string& key) {
  const std::filesystem::path given(value);
  const std::filesystem::path path =
      given.is_absolute() ? given
      : c.base_dir.empty() ? (std::filesystem::current_path() / given).lexically_normal()
                           : (std::filesystem::absolute(c.base_dir) / given).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw KeyError{key, "no file '" + path.string() + "'" +
                            (given.is_absolute() ? "" : " ('" + value + "' from the scenario's directory)")};
  return path;
}

const std::map<std::string, Setter>& key_table() {
  static const std::map<std::string, Setter> table = [] {
    std::map<std::string, Setter> t;
    t["name"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.name = text(n, k);
    };
    // [robot]
    numbers<RobotParams>(t, [](Scenario& s) -> RobotParams& { return s.robot; },
            {{"robot.l", &RobotParams::l}, {"robot.d", &RobotParams::d},
             {"robot.r", &RobotParams::r}, {"robot.track", &RobotParams::track},
             {"robot.eps", &RobotParams::eps}, {"robot.m", &RobotParams::m},
             {"robot.Gx", &RobotParams::Gx}});
    // [reference]
    t["reference.v_yr"] = [](Scenario& s, const toml::node& n, Context& c, const std::string& k) {
      s.reference.v_yr = profile(n, k);
      c.pending.velocity_key = k;
    };
    t["reference.v_thetar"] = [](Scenario& s, const toml::node& n, Context& c,
                                 const std::string& k) {
      s.reference.v_thetar = profile(n, k);
      c.pending.velocity_key = k;
    };
    t["reference.segments"] = [](Scenario&, const toml::node& n, Context& c,
                                 const std::string& k) {
      c.pending.segments = n.as_array();
      if (!c.pending.segments) throw KeyError{k, "expected an array of tables"};
    };
    t["reference.blend"] = [](Scenario&, const toml::node& n, Context& c, const std::string& k) {
      c.pending.blend = number(n, k);
    };
    t["reference.csv"] = [](Scenario&, const toml::node& n, Context& c, const std::string& k) {
      c.pending.csv = text(n, k);
    };
    t["reference.x0"] = num([](Scenario& s) -> double& { return s.reference.p_WMr0.x(); });
    t["reference.y0"] = num([](Scenario& s) -> double& { return s.reference.p_WMr0.y(); });
    numbers<ReferenceSpec>(t, [](Scenario& s) -> ReferenceSpec& { return s.reference; },
            {{"reference.theta0", &ReferenceSpec::theta_r0},
             {"reference.v_xr0", &ReferenceSpec::v_xr0}});
    // [initial]
    t["initial.x"] = num([](Scenario& s) -> double& { return s.initial.p_WM.x(); });
    t["initial.y"] = num([](Scenario& s) -> double& { return s.initial.p_WM.y(); });
    numbers<BodyState>(t, [](Scenario& s) -> BodyState& { return s.initial; },
            {{"initial.theta", &BodyState::theta}, {"initial.v_x", &BodyState::v_x},
             {"initial.v_y", &BodyState::v_y}, {"initial.v_theta", &BodyState::v_theta},
             {"initial.a_y", &BodyState::a_y}, {"initial.a_theta", &BodyState::a_theta}});
    // [controller]
    t["controller.type"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.controller.type = text(n, k);
    };
    numbers<ControllerConfig>(t, [](Scenario& s) -> ControllerConfig& { return s.controller; },
            {{"controller.te", &ControllerConfig::te}});
    numbers<SlidingGains>(t, [](Scenario& s) -> SlidingGains& { return s.controller.sliding; },
            {{"controller.lambda1", &SlidingGains::lambda1},
             {"controller.lambda2", &SlidingGains::lambda2},
             {"controller.lambda3", &SlidingGains::lambda3}});
    numbers<TwistingGains>(t, [](Scenario& s) -> TwistingGains& { return s.controller.twisting1; },
            {{"controller.lambda_m1", &TwistingGains::lambda_m},
             {"controller.lambda_M1", &TwistingGains::lambda_M}});
    numbers<TwistingGains>(t, [](Scenario& s) -> TwistingGains& { return s.controller.twisting2; },
            {{"controller.lambda_m2", &TwistingGains::lambda_m},
             {"controller.lambda_M2", &TwistingGains::lambda_M}});
    t["controller.K1"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.controller.K1 = number(n, k);
    };
    t["controller.K2"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.controller.K2 = number(n, k);
    };
    t["controller.sdot"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v == "model") s.controller.sdot = SdotSource::model;
      else if (v == "sampled") s.controller.sdot = SdotSource::sampled;
      else throw KeyError{k, "expected \"model\" or \"sampled\", got \"" + v + "\""};
    };
    // [controller.qc3], [controller.super_twisting], [controller.smc1], [controller.kanayama]
    t["controller.qc3.alpha"] = pair([](Scenario& s, int i) -> double& { return s.controller.qc3[i].alpha; });
    t["controller.qc3.L"] = pair([](Scenario& s, int i) -> double& { return s.controller.qc3[i].diff.L; });
    t["controller.qc3.derivatives"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v != "model" && v != "differentiator")
        throw KeyError{k, "expected \"model\" or \"differentiator\", got \"" + v + "\""};
      for (Qc3Gains& g : s.controller.qc3) {
        g.derivatives = v == "model" ? Qc3Derivatives::model : Qc3Derivatives::differentiator;
        g.diff.n = v == "model" ? 1 : 2;  // the order each source needs
      }
    };
    t["controller.qc3.C"] = pair([](Scenario& s, int i) -> double& { return s.controller.qc3_C[i]; });
    t["controller.super_twisting.c"] = pair([](Scenario& s, int i) -> double& { return s.controller.super_twisting[i].c; });
    t["controller.super_twisting.L"] = pair([](Scenario& s, int i) -> double& { return s.controller.super_twisting[i].L; });
    t["controller.super_twisting.k1"] = pair([](Scenario& s, int i) -> double& { return s.controller.super_twisting[i].k1; });
    t["controller.super_twisting.k2"] = pair([](Scenario& s, int i) -> double& { return s.controller.super_twisting[i].k2; });
    t["controller.smc1.c"] = pair([](Scenario& s, int i) -> double& { return s.controller.smc1[i].c; });
    t["controller.smc1.k"] = pair([](Scenario& s, int i) -> double& { return s.controller.smc1[i].k; });
    t["controller.smc1.phi"] = pair([](Scenario& s, int i) -> double& { return s.controller.smc1[i].phi; });
    t["controller.smc1.K"] = pair([](Scenario& s, int i) -> double& { return s.controller.smc1_K[i]; });
    numbers<KanayamaGains>(t, [](Scenario& s) -> KanayamaGains& { return s.controller.kanayama; },
            {{"controller.kanayama.Kx", &KanayamaGains::Kx},
             {"controller.kanayama.Ky", &KanayamaGains::Ky},
             {"controller.kanayama.Ktheta", &KanayamaGains::Ktheta}});
    // [controller.cascade]; controller.mu_design
    t["controller.cascade.Kx"] = num([](Scenario& s) -> double& { return s.controller.cascade.outer.Kx; });
    t["controller.cascade.Ky"] = num([](Scenario& s) -> double& { return s.controller.cascade.outer.Ky; });
    t["controller.cascade.Ktheta"] = num([](Scenario& s) -> double& { return s.controller.cascade.outer.Ktheta; });
    t["controller.cascade.lambda_m"] = pair([](Scenario& s, int i) -> double& { return s.controller.cascade.twisting[i].lambda_m; });
    t["controller.cascade.lambda_M"] = pair([](Scenario& s, int i) -> double& { return s.controller.cascade.twisting[i].lambda_M; });
    t["controller.cascade.inner"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      std::string known;
      for (std::size_t i = 0; i < cascade_inner_names.size(); ++i) {
        if (v == cascade_inner_names[i]) return void(s.controller.cascade.inner = static_cast<CascadeInner>(i));
        known += (i ? ", " : "") + std::string("\"") + cascade_inner_names[i] + "\"";
      }
      throw KeyError{k, "expected one of " + known + ", got \"" + v + "\""};
    };
    t["controller.mu_design"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.controller.mu_design = AccelerationBound{number(n, k)};
    };
    // [simulation]
    numbers<SimulationConfig>(t, [](Scenario& s) -> SimulationConfig& { return s.simulation; },
            {{"simulation.duration", &SimulationConfig::duration},
             {"simulation.step", &SimulationConfig::step}});
    t["simulation.plant"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v == "paper") s.simulation.plant = PlantKind::paper;
      else if (v == "mujoco") s.simulation.plant = PlantKind::mujoco;
      else throw KeyError{k, "expected \"paper\" or \"mujoco\", got \"" + v + "\""};
    };
    // [render]
    numbers<RenderConfig>(t, [](Scenario& s) -> RenderConfig& { return s.render; },
            {{"render.fps", &RenderConfig::fps}, {"render.follow_tau", &RenderConfig::follow_tau}});
    t["render.width"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.width = whole(n, k);
    };
    t["render.height"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.height = whole(n, k);
    };
    t["render.camera"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.camera = parsed(parse_camera_mode, text(n, k), k);
    };
    t["render.quality"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.quality = parsed(parse_render_quality, text(n, k), k);
    };
    t["render.dir"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.dir = text(n, k);
    };
    t["render.fixed_pos"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.fixed_pos = vec3(n, k);
    };
    t["render.fixed_lookat"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.render.fixed_lookat = vec3(n, k);
    };
    t["render.video"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const auto* b = n.as_boolean();
      if (!b) throw KeyError{k, "expected true or false"};
      s.render.video = b->get();
    };
    // [metrics]
    numbers<MetricsConfig>(t, [](Scenario& s) -> MetricsConfig& { return s.metrics; },
            {{"metrics.settle_time", &MetricsConfig::settle_time},
             {"metrics.tol_pos", &MetricsConfig::tol_pos},
             {"metrics.tol_theta", &MetricsConfig::tol_theta},
             {"metrics.tol_lost", &MetricsConfig::tol_lost},
             {"metrics.runaway_pos", &MetricsConfig::runaway_pos},
             {"metrics.runaway_speed", &MetricsConfig::runaway_speed}});
    // [mujoco] keys
    t["mujoco.model"] = [](Scenario& s, const toml::node& n, Context& c, const std::string& k) {
      s.mujoco.model = relative_to_scenario(text(n, k), c, k).string();
    };
    numbers<MujocoConfig>(t, [](Scenario& s) -> MujocoConfig& { return s.mujoco; },
            {{"mujoco.timestep", &MujocoConfig::timestep}, {"mujoco.mu", &MujocoConfig::mu},
             {"mujoco.mu_torsional", &MujocoConfig::mu_torsional},
             {"mujoco.mu_rolling", &MujocoConfig::mu_rolling},
             {"mujoco.impratio", &MujocoConfig::impratio}, {"mujoco.slope", &MujocoConfig::slope},
             {"mujoco.slope_direction", &MujocoConfig::slope_direction},
             {"mujoco.torque_limit", &MujocoConfig::torque_limit},
             {"mujoco.wheel_kp", &MujocoConfig::wheel_kp},
             {"mujoco.wheel_ki", &MujocoConfig::wheel_ki}});
    auto array_of = [](double* out, std::size_t count) {  // an array of exactly count numbers
      return [out, count](const toml::node& n, const std::string& k) {
        const auto* a = n.as_array();
        if (!a || a->size() != count)
          throw KeyError{k, "expected an array of " + std::to_string(count) + " numbers"};
        for (std::size_t i = 0; i < count; ++i) out[i] = number(*a->get(i), k);
      };
    };
    t["mujoco.solref"] = [array_of](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      array_of(s.mujoco.solref.data(), s.mujoco.solref.size())(n, k);
    };
    t["mujoco.solimp"] = [array_of](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      array_of(s.mujoco.solimp.data(), s.mujoco.solimp.size())(n, k);
    };
    t["mujoco.cone"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v == "elliptic") s.mujoco.cone = ConeType::elliptic;
      else if (v == "pyramidal") s.mujoco.cone = ConeType::pyramidal;
      else throw KeyError{k, "expected \"elliptic\" or \"pyramidal\", got \"" + v + "\""};
    };
    t["mujoco.noslip_iterations"] = [](Scenario& s, const toml::node& n, Context&,
                                       const std::string& k) {
      const auto* i = n.as_integer();
      if (!i) throw KeyError{k, "expected an integer"};
      if (i->get() < 0 || i->get() > max_noslip_iterations)
        throw KeyError{k, "must be in [0, " + std::to_string(max_noslip_iterations) + "] (" +
                              std::to_string(i->get()) + ")"};
      s.mujoco.noslip_iterations = static_cast<int>(i->get());
    };
    numbers<SensorNoise>(t, [](Scenario& s) -> SensorNoise& { return s.mujoco.noise; },
            {{"mujoco.noise_position", &SensorNoise::position},
             {"mujoco.noise_angle", &SensorNoise::angle},
             {"mujoco.noise_velocity", &SensorNoise::velocity},
             {"mujoco.noise_gyro", &SensorNoise::gyro},
             {"mujoco.noise_wheel", &SensorNoise::wheel}});
    t["mujoco.noise_seed"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const auto* i = n.as_integer();
      if (!i || i->get() < 0) throw KeyError{k, "expected a non-negative integer"};
      s.mujoco.noise.seed = static_cast<std::uint64_t>(i->get());
    };
    // [[mujoco.patches]]: {shape = "rectangle"|"disc"|"split", x, y, theta, length, width,
    // radius, mu, mu_right}; later patches cover earlier ones.
    t["mujoco.patches"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const auto* a = n.as_array();
      if (!a) throw KeyError{k, "expected an array of tables ([[mujoco.patches]])"};
      s.mujoco.patches.clear();
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string key = k + "[" + std::to_string(i) + "]";
        const auto* tbl = a->get(i)->as_table();
        if (!tbl) throw KeyError{key, "expected a table"};
        FrictionPatch p;
        const Field shape{"shape", [&p](const toml::node& v, const std::string& sub) {
          const std::string shape = text(v, sub);
          if (shape == "rectangle") p.shape = PatchShape::rectangle;
          else if (shape == "disc") p.shape = PatchShape::disc;
          else if (shape == "split") p.shape = PatchShape::split;
          else throw KeyError{sub, "expected \"rectangle\", \"disc\" or \"split\", got \"" + shape + "\""};
        }};
        read_fields(*tbl, key, "a patch",
                    {shape, number_field("x", p.x), number_field("y", p.y),
                     number_field("theta", p.theta), number_field("length", p.length),
                     number_field("width", p.width), number_field("radius", p.radius),
                     number_field("mu", p.mu), number_field("mu_right", p.mu_right)});
        s.mujoco.patches.push_back(p);
      }
    };
    // [mujoco.traction]
    t["mujoco.traction.enabled"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const auto* b = n.as_boolean();
      if (!b) throw KeyError{k, "expected true or false"};
      s.mujoco.traction = b->get();
    };
    t["mujoco.traction.slip_max"] = num([](Scenario& s) -> double& { return s.mujoco.traction_gains.slip_max; });
    t["mujoco.traction.k"] = num([](Scenario& s) -> double& { return s.mujoco.traction_gains.k; });
    t["mujoco.traction.phi"] = num([](Scenario& s) -> double& { return s.mujoco.traction_gains.phi; });
    t["mujoco.traction.v_min"] = num([](Scenario& s) -> double& { return s.mujoco.traction_gains.v_min; });
    // end of [mujoco] keys
    // [sensors]: sensors.profile is applied first (apply()); the other keys override it.
    auto sensor = [](auto field) -> Setter {
      return [field](Scenario& s, const toml::node& n, Context&, const std::string& k) {
        if (s.sensors.profile == SensorProfile::oracle)
          throw KeyError{k, "the oracle profile has ideal sensors (set sensors.profile = \"lab\" or \"field\")"};
        field(s.sensors, n, k);
      };
    };
    auto sensor_num = [sensor](double SensorsConfig::*member) {
      return sensor([member](SensorsConfig& c, const toml::node& n, const std::string& k) {
        c.*member = number(n, k);
      });
    };
    t["sensors.profile"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      s.sensors = sensor_profile(parsed(parse_sensor_profile, text(n, k), k));
    };
    t["sensors.encoder_cpr"] = sensor([](SensorsConfig& c, const toml::node& n, const std::string& k) {
      c.encoder_cpr = whole(n, k);
    });
    for (const auto& [key, member] : std::initializer_list<std::pair<const char*, double SensorsConfig::*>>{
             {"encoder_rate", &SensorsConfig::encoder_rate},   {"imu_rate", &SensorsConfig::imu_rate},
             {"gyro_density", &SensorsConfig::gyro_density},   {"gyro_walk", &SensorsConfig::gyro_walk},
             {"gyro_bias", &SensorsConfig::gyro_bias},         {"accel_density", &SensorsConfig::accel_density},
             {"accel_walk", &SensorsConfig::accel_walk},       {"accel_bias", &SensorsConfig::accel_bias},
             {"fix_rate", &SensorsConfig::fix_rate},           {"fix_noise", &SensorsConfig::fix_noise},
             {"fix_latency", &SensorsConfig::fix_latency},     {"fix_heading_noise", &SensorsConfig::fix_heading_noise}})
      t[std::string("sensors.") + key] = sensor_num(member);
    t["sensors.fix_site"] = sensor([](SensorsConfig& c, const toml::node& n, const std::string& k) {
      c.fix_site = text(n, k);
    });
    t["sensors.fix_heading"] = sensor([](SensorsConfig& c, const toml::node& n, const std::string& k) {
      const auto* b = n.as_boolean();
      if (!b) throw KeyError{k, "expected true or false"};
      c.fix_heading = b->get();
    });
    t["sensors.seed"] = sensor([](SensorsConfig& c, const toml::node& n, const std::string& k) {
      const auto* i = n.as_integer();
      if (!i || i->get() < 0) throw KeyError{k, "expected a non-negative integer"};
      c.seed = static_cast<std::uint64_t>(i->get());
    });
    // [[sensors.dropouts]]: {start, duration} [s].
    t["sensors.dropouts"] = sensor([](SensorsConfig& c, const toml::node& n, const std::string& k) {
      const auto* a = n.as_array();
      if (!a) throw KeyError{k, "expected an array of tables ([[sensors.dropouts]])"};
      c.dropouts.clear();
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string key = k + "[" + std::to_string(i) + "]";
        const auto* tbl = a->get(i)->as_table();
        if (!tbl) throw KeyError{key, "expected a table {start, duration}"};
        FixDropout d;
        for (auto&& [f, v] : *tbl) {
          const std::string sub = key + "." + std::string(f.str());
          if (f == "start") d.start = number(v, sub);
          else if (f == "duration") d.duration = number(v, sub);
          else throw KeyError{sub, "unknown key (a dropout has start, duration)"};
        }
        c.dropouts.push_back(d);
      }
    });
    // [estimator]
    t["estimator.type"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v == "oracle") s.estimator.type = EstimatorType::oracle;
      else if (v == "ekf") s.estimator.type = EstimatorType::ekf;
      else throw KeyError{k, "expected \"oracle\" or \"ekf\", got \"" + v + "\""};
    };
    t["estimator.skid_model"] = [](Scenario& s, const toml::node& n, Context&, const std::string& k) {
      const std::string v = text(n, k);
      if (v == "skid") s.estimator.skid_model = SkidModel::skid;
      else if (v == "random_walk") s.estimator.skid_model = SkidModel::random_walk;
      else throw KeyError{k, "expected \"skid\" or \"random_walk\", got \"" + v + "\""};
    };
    t["estimator.vx_noise"] = num([](Scenario& s) -> double& { return s.estimator.vx_noise; });
    t["estimator.vy_noise"] = num([](Scenario& s) -> double& { return s.estimator.vy_noise; });
    t["estimator.pose_noise"] = num([](Scenario& s) -> double& { return s.estimator.pose_noise; });
    t["estimator.encoder_slip"] = num([](Scenario& s) -> double& { return s.estimator.encoder_slip; });
    t["estimator.encoder_period"] = num([](Scenario& s) -> double& { return s.estimator.encoder_period; });
    t["estimator.wheel_bandwidth"] = num([](Scenario& s) -> double& { return s.estimator.wheel_bandwidth; });
    t["estimator.gate"] = num([](Scenario& s) -> double& { return s.estimator.gate; });
    t["estimator.init_position"] = num([](Scenario& s) -> double& { return s.estimator.init_position; });
    t["estimator.init_theta"] = num([](Scenario& s) -> double& { return s.estimator.init_theta; });
    t["estimator.init_velocity"] = num([](Scenario& s) -> double& { return s.estimator.init_velocity; });
    t["estimator.init_encoder_scale"] = num([](Scenario& s) -> double& { return s.estimator.init_encoder_scale; });
    t["estimator.reset_after"] = num([](Scenario& s) -> double& { return s.estimator.reset_after; });
    t["estimator.reset_theta"] = num([](Scenario& s) -> double& { return s.estimator.reset_theta; });
    t["estimator.slide_noise"] = num([](Scenario& s) -> double& { return s.estimator.slide_noise; });
    // [nominal]: scale factors of the controller's and torque map's model
    t["nominal.mass"] = num([](Scenario& s) -> double& { return s.nominal.mass; });
    t["nominal.yaw_inertia"] = num([](Scenario& s) -> double& { return s.nominal.yaw_inertia; });
    t["nominal.wheel_radius"] = num([](Scenario& s) -> double& { return s.nominal.wheel_radius; });
    t["nominal.half_track"] = num([](Scenario& s) -> double& { return s.nominal.half_track; });
    t["nominal.d"] = num([](Scenario& s) -> double& { return s.nominal.d; });
    return t;
  }();
  return table;
}

// The Levenshtein distance of a and b if below `limit`, else `limit`: only the cells within
// limit - 1 of the diagonal can be below it, so the work is |a| (2 limit - 1), not |a| |b|.
std::size_t edit_distance(const std::string& a, const std::string& b, std::size_t limit) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) >= limit) return limit;
  std::vector<std::size_t> row(b.size() + 1);  // the previous row, each cell at most limit
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = std::min(j, limit);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t lo = i >= limit ? i - limit + 1 : 1, hi = std::min(b.size(), i + limit - 1);
    std::size_t diag = row[lo - 1], least = limit;
    row[lo - 1] = lo == 1 ? std::min(i, limit) : limit;
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1] ? 1u : 0u), limit});
      least = std::min(least, row[j]);
      diag = up;
    }
    if (least >= limit) return limit;
  }
  return row[b.size()];
}

KeyError unknown(const std::string& key) {
  const std::string near = closest_key(key);
  return {key, near.empty() ? "unknown key" : "unknown key (did you mean '" + near + "'?)"};
}

void apply(Scenario& s, const toml::table& tbl, const std::string& prefix, Context& c) {
  const auto& table = key_table();
  const bool sensors = prefix == "sensors.";  // the profile first: the other keys override it
  if (sensors)
    if (const toml::node* profile = tbl.get("profile"))
      table.at("sensors.profile")(s, *profile, c, "sensors.profile");
  for (auto&& [k, v] : tbl) {
    if (sensors && k == "profile") continue;
    const std::string key = prefix + std::string(k.str());
    if (auto it = table.find(key); it != table.end()) {
      it->second(s, v, c, key);
    } else if (const auto* sub = v.as_table()) {
      apply(s, *sub, key + ".", c);
    } else {
      throw unknown(key);
    }
  }
}

// The CSV of reference samples (app/reference_csv.hpp).
void load_reference_csv(Scenario& s, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (!in.is_open() || in.bad())
    throw KeyError{"reference.csv", "cannot read '" + path.string() + "'"};
  ReferenceSamples r;
  try {
    r = parse_reference_csv(text);
  } catch (const std::invalid_argument& e) {
    throw KeyError{"reference.csv", "'" + path.string() + "' " + e.what()};
  }
  s.reference.v_yr = make_spline(r.t, std::move(r.v_yr));
  s.reference.v_thetar = make_spline(std::move(r.t), std::move(r.v_thetar));
}

void finish(Scenario& s, Context& c) {
  if (c.pending.segments && !c.pending.csv.empty())
    throw KeyError{"reference.csv", "give either reference.segments or reference.csv"};
  for (const auto& [given, key] : {std::pair{c.pending.segments != nullptr, "reference.segments"},
                                   std::pair{!c.pending.csv.empty(), "reference.csv"}})
    if (given && !c.pending.velocity_key.empty())
      throw KeyError{key, std::string("give either ") + key + " or " + c.pending.velocity_key +
                              " (both set the reference velocities)"};
  if (c.pending.segments) {
    SegmentsProfile vy, vt;
    vy.blend = vt.blend = c.pending.blend;
    double start = 0.0;
    std::size_t i = 0;
    for (const auto& node : *c.pending.segments) {
      const std::string key = "reference.segments[" + std::to_string(i++) + "]";
      const auto* seg = node.as_table();
      if (!seg) throw KeyError{key, "expected a table {duration, v_yr, v_thetar}"};
      double duration = 0.0, y = 0.0, th = 0.0;
      read_fields(*seg, key, "a segment", {number_field("duration", duration),
                                            number_field("v_yr", y), number_field("v_thetar", th)});
      if (!(duration > 0.0)) throw KeyError{key + ".duration", "must be > 0"};
      vy.starts.push_back(start);
      vt.starts.push_back(start);
      vy.levels.push_back(y);
      vt.levels.push_back(th);
      start += duration;
    }
    if (vy.levels.empty()) throw KeyError{"reference.segments", "no segments"};
    s.reference.v_yr = vy;
    s.reference.v_thetar = vt;
  }
  if (!c.pending.csv.empty())
    load_reference_csv(s, relative_to_scenario(c.pending.csv, c, "reference.csv"));
}

// "a.b=value" -> inserted into the table, parsing value as TOML (a bare word as a string).
std::string insert_override(toml::table& root, const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + item + ": expected section.key=value");
  const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
  toml::table* tbl = &root;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
    const std::string part = key.substr(start, dot - start);
    if (!tbl->contains(part)) tbl->insert(part, toml::table{});
    tbl = (*tbl)[part].as_table();
    if (!tbl) throw InputError("--set " + key + ": '" + part + "' is not a section");
  }
  const std::string leaf = key.substr(start);
  try {
    toml::table parsed = toml::parse("v = " + value);
    tbl->insert_or_assign(leaf, std::move(*parsed.get("v")));
  } catch (const toml::parse_error&) {
    tbl->insert_or_assign(leaf, value);
  }
  return key;
}

}  // namespace

std::vector<std::string> scenario_keys() {
  std::vector<std::string> keys;
  for (const auto& [k, _] : key_table()) keys.push_back(k);
  return keys;
}

std::string closest_key(const std::string& key) {
  std::string best;
  std::size_t best_d = 4;  // suggest only within three edits
  for (const auto& [k, _] : key_table()) {
    const std::size_t d = edit_distance(key, k, best_d);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec))
    throw InputError(file.string() + ": cannot open the scenario file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(file.string() + ": cannot read the scenario file");
  return parse_scenario(text, file, overrides);
}

Scenario parse_scenario(std::string_view toml_text, const std::filesystem::path& file,
                        const std::vector<std::string>& overrides) {
  const std::string where = file.string();
  toml::table root;
  try {
    root = toml::parse(toml_text, where);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(where + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) + ": " +
                     std::string(e.description()));
  }
  std::set<std::string> overridden;
  for (const auto& o : overrides) overridden.insert(insert_override(root, o));

  auto source = [&](const std::string& key) {
    return overridden.count(key) ? std::string("--set") : where;
  };
  Scenario s;
  s.name = file.stem().string();
  Context c{file.parent_path(), {}};
  try {
    apply(s, root, "", c);
    finish(s, c);
  } catch (const KeyError& e) {
    throw InputError(source(e.key) + ": " + e.key + ": " + e.problem);
  }
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    std::string key = msg.substr(0, msg.find(':'));
    if (const auto b = key.find('['); b != std::string::npos)  // "controller.qc3[2].alpha"
      key.erase(b, key.find(']', b) - b + 1);
    throw InputError(source(key) + ": " + msg);
  }
  return s;
}

}  // namespace skidpad
