#include "skidpad/control/kanayama.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skidpad {

void KanayamaGains::validate(std::string_view key) const {
  for (const auto& [name, value] : {std::pair{"Kx", Kx}, {"Ky", Ky}, {"Ktheta", Ktheta}}) {
    if (!(std::isfinite(value) && value > 0.0)) {
      std::ostringstream os;
      os << key << '.' << name << ": " << name << " > 0 violated: Kanayama's Lyapunov function"
         << " needs every gain positive (" << name << " = " << value << ")";
      throw std::invalid_argument(os.str());
    }
  }
}

Eigen::Vector2d kanayama(const KanayamaGains& g, const RobotParams& robot, const TrackingErrors& e,
                         const ReferenceSample& ref) {
  // Kanayama's error posture of N (reference minus robot, robot frame: ahead, left).
  const double e_x = -(e.y - robot.d * (1.0 - std::cos(e.theta)));
  const double e_y = e.x + robot.d * std::sin(e.theta);
  const double e_theta = -e.theta;
  const double v_r = ref.v_yr;                    // [m/s]
  const double omega_r = ref.v_thetar / robot.l;  // [rad/s]

  const double v = v_r * std::cos(e_theta) + g.Kx * e_x;
  const double omega = omega_r + v_r * (g.Ky * e_y + g.Ktheta * std::sin(e_theta));
  return {v, robot.l * omega};
}

namespace {
const KanayamaGains& validated(const KanayamaGains& gains) {
  gains.validate("controller.kanayama");
  return gains;
}
}  // namespace

KanayamaController::KanayamaController(const KanayamaGains& gains, const RobotParams& robot)
    : gains_(validated(gains)), robot_(robot.validated()) {}

ControllerOutput KanayamaController::do_step(const ControllerInput& in) {
  ControllerOutput out;
  out.command.level = CommandLevel::velocity;
  out.command.u = kanayama(gains_, robot_, tracking_errors(in.body, in.ref), in.ref);
  return out;
}

}  // namespace skidpad
