#include "skidpad/control/nominal_model.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>
#include <sstream>
#include <stdexcept>

namespace skidpad {

void NominalScale::validate() const {
  const std::pair<const char*, double> fields[] = {{"mass", mass},
                                                   {"yaw_inertia", yaw_inertia},
                                                   {"wheel_radius", wheel_radius},
                                                   {"half_track", half_track},
                                                   {"d", d}};
  for (const auto& [key, v] : fields)
    if (!std::isfinite(v) || v <= 0.0) {
      std::ostringstream msg;
      msg << "nominal." << key << ": must be finite and > 0 (" << v << ")";
      throw std::invalid_argument(msg.str());
    }
}

namespace {

// p with each of its fields scaled by the factor beside it.
template <class P>
P scaled(P p, std::initializer_list<std::pair<double P::*, double>> factors) {
  for (const auto& [field, factor] : factors) p.*field *= factor;
  return p;
}

}  // namespace

RobotParams nominal_robot(const RobotParams& robot, const NominalScale& scale) {
  return scaled(robot, {{&RobotParams::m, scale.mass},
                        {&RobotParams::r, scale.wheel_radius},
                        {&RobotParams::track, scale.half_track},
                        {&RobotParams::d, scale.d}});
}

DriveParams nominal_drive(const DriveParams& drive, const NominalScale& scale) {
  return scaled(drive, {{&DriveParams::mass, scale.mass},
                        {&DriveParams::I_N, scale.yaw_inertia},
                        {&DriveParams::r, scale.wheel_radius},
                        {&DriveParams::h, scale.half_track},
                        {&DriveParams::b, scale.d}});
}

}  // namespace skidpad
