#include "skidpad/control/controller_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "skidpad/control/sliding_mode_controllers.hpp"
#include "skidpad/control/twisting_controller.hpp"
#include "skidpad/core/checks.hpp"

namespace skidpad {
namespace {
// "controller.qc3" for channel 1, "controller.qc3[2]" for channel 2.
std::string channel_key(const char* key, int i) {
  return i == 0 ? std::string(key) : std::string(key) + "[2]";
}
}  // namespace

void ControllerConfig::validate() const { validate_as(type); }

void ControllerConfig::validate_as(const std::string& law) const {
  require_positive("controller.te", te);
  require_in("controller.te", te, min_te, max_te, "s");
  sliding.validate();
  if (mu_design) mu_design->validate();
  for (const auto& [K, name] : {std::pair{K1, "K1"}, std::pair{K2, "K2"}})
    if (K) require_positive(std::string("controller.") + name, *K);
  if (law == "twisting" || law == "twisting-implicit") {
    twisting1.validate("1", K1.value_or(0.0));
    twisting2.validate("2", K2.value_or(0.0));
  } else if (law == "qc3") {
    for (int i = 0; i < 2; ++i) qc3[i].validate(channel_key("controller.qc3", i), qc3_C[i]);
  } else if (law == "super-twisting") {
    for (int i = 0; i < 2; ++i) super_twisting[i].validate(channel_key("controller.super_twisting", i));
  } else if (law == "smc1") {
    for (int i = 0; i < 2; ++i) smc1[i].validate(channel_key("controller.smc1", i), te, smc1_K[i]);
  } else if (law == "kanayama") {
    kanayama.validate("controller.kanayama");
  } else if (type == "cascade") {
    cascade.validate("controller.cascade");
    if (cascade.inner == CascadeInner::qc3)
      for (int i = 0; i < 2; ++i) qc3[i].validate(channel_key("controller.qc3", i), qc3_C[i]);
    if (cascade.inner == CascadeInner::super_twisting)
      for (int i = 0; i < 2; ++i)
        super_twisting[i].validate(channel_key("controller.super_twisting", i));
  } else {
    std::string known;
    for (const char* t : controller_types) known += (known.empty() ? "" : ", ") + std::string(t);
    throw std::invalid_argument("controller.type: unknown controller '" + law + "' (known: " +
                                known + ")");
  }
}

namespace {
std::unique_ptr<Controller> make_law(const ControllerConfig& c, const RobotParams& robot) {
  if (c.type == "twisting") return std::make_unique<TwistingController>(c, robot);
  if (c.type == "twisting-implicit") return std::make_unique<TwistingImplicitController>(c, robot);
  if (c.type == "qc3") return std::make_unique<Qc3Controller>(c.sliding, c.qc3, c.te, robot);
  if (c.type == "super-twisting")
    return std::make_unique<SuperTwistingController>(c.sliding, c.super_twisting, c.te, robot);
  if (c.type == "smc1") return std::make_unique<Smc1Controller>(c.sliding, c.smc1, c.te, robot);
  if (c.type == "cascade")
    return std::make_unique<CascadeController>(c.cascade, c.qc3, c.super_twisting, c.te, robot);
  return std::make_unique<KanayamaController>(c.kanayama, robot);
}
}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerConfig& config,
                                            const RobotParams& robot) {
  config.validate();
  std::unique_ptr<Controller> law = make_law(config, robot);
  if (!config.mu_design) return law;
  return std::make_unique<AccelerationBounded>(std::move(law), *config.mu_design, config.te,
                                               robot);
}

}  // namespace skidpad
