#include "skidpad/control/nominal_model.hpp"

#include <cmath>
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

RobotParams nominal_robot(const RobotParams& robot, const NominalScale& scale) {
  RobotParams r = robot;
  r.m *= scale.mass;
  r.r *= scale.wheel_radius;
  r.track *= scale.half_track;
  r.d *= scale.d;
  return r;
}

DriveParams nominal_drive(const DriveParams& drive, const NominalScale& scale) {
  DriveParams p = drive;
  p.mass *= scale.mass;
  p.I_N *= scale.yaw_inertia;
  p.r *= scale.wheel_radius;
  p.h *= scale.half_track;
  p.b *= scale.d;
  return p;
}

}  // namespace skidpad
