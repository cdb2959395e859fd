#include "skidpad/mujoco/mujoco_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

namespace skidpad {
namespace {

std::string message(const MujocoConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string message_with(const std::function<void(MujocoConfig&)>& change) {
  MujocoConfig c;
  change(c);
  return message(c);
}

TEST(MujocoConfig, DefaultsAreValid) { EXPECT_EQ(message(MujocoConfig{}), ""); }

TEST(MujocoConfig, ValidateNamesKeyProblemAndValue) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.mu = -0.1; }),
            "mujoco.mu: must be finite and >= 0 (-0.1)");
  EXPECT_EQ(message_with([&](MujocoConfig& c) { c.mu = nan; }),
            "mujoco.mu: must be finite and >= 0 (nan)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.timestep = 0.0; }),
            "mujoco.timestep: must be finite and > 0 (0)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.impratio = 0.5; }),
            "mujoco.impratio: must be finite and >= 1 (0.5)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.noslip_iterations = -1; }),
            "mujoco.noslip_iterations: must be in [0, 1000] (-1)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.solimp[1] = 1.5; }),
            "mujoco.solimp[1]: must be in (0, 1) (1.5)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.slope = 2.0; }),
            "mujoco.slope: must be in [0, pi/3] rad (2)");
  EXPECT_EQ(message_with([](MujocoConfig& c) { c.torque_limit = 0.0; }),
            "mujoco.torque_limit: must be finite and > 0 (0)");
  EXPECT_EQ(message_with([](MujocoConfig& c) {
              c.patches.resize(2);
              c.patches[1].shape = PatchShape::disc;
              c.patches[1].radius = -1.0;
            }),
            "mujoco.patches[1].radius: must be finite and > 0 (-1)");
  EXPECT_EQ(message_with([](MujocoConfig& c) {
              c.patches.resize(1);
              c.patches[0].shape = PatchShape::split;
              c.patches[0].mu_right = -2.0;
            }),
            "mujoco.patches[0].mu_right: must be finite and >= 0 (-2)");
}

TEST(FrictionMap, UniformOutsideEveryPatch) {
  MujocoConfig c;
  c.mu = 0.7;
  EXPECT_EQ(c.mu_at(123.0, -45.0), 0.7);
}

TEST(FrictionMap, RectangleIsOrientedByItsHeading) {
  FrictionPatch p;  // 4 m along e_l(theta), 1 m along e_t(theta), centre (1, 2)
  p.x = 1.0, p.y = 2.0, p.length = 4.0, p.width = 1.0;
  p.theta = std::numbers::pi / 2;  // e_l = (-1, 0), e_t = (0, 1)
  EXPECT_TRUE(p.contains(1.0 - 1.9, 2.0));
  EXPECT_FALSE(p.contains(1.0 - 2.1, 2.0));
  EXPECT_TRUE(p.contains(1.0, 2.0 + 0.49));
  EXPECT_FALSE(p.contains(1.0, 2.0 + 0.51));
}

TEST(FrictionMap, DiscByDistance) {
  FrictionPatch p;
  p.shape = PatchShape::disc;
  p.x = -1.0, p.y = 1.0, p.radius = 2.0;
  EXPECT_TRUE(p.contains(-1.0 + 1.4, 1.0 + 1.4));
  EXPECT_FALSE(p.contains(-1.0 + 1.5, 1.0 + 1.5));
}

// contains() is the distance test (disc) or the test in the patch's axes (rectangle, split),
// its quick rejection of far points included: the same answer at every point, near the
// boundary and near where the quick rejection starts.
TEST(FrictionMap, ContainsIsTheGeometricTestEverywhere) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.05, 5.0);
  for (int n = 0; n < 200; ++n) {
    FrictionPatch p;
    const PatchShape shapes[] = {PatchShape::disc, PatchShape::rectangle, PatchShape::split};
    p.shape = shapes[n % 3];
    p.x = 10.0 * unit(rng), p.y = 10.0 * unit(rng), p.theta = 4.0 * unit(rng);
    p.length = size(rng), p.width = size(rng), p.radius = size(rng);
    const double reach = p.shape == PatchShape::disc ? p.radius : p.length + p.width;  // [m]
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    for (int k = 0; k < 500; ++k) {
      // Points up to 1.5 reach away along x and y, so some lie beyond the quick rejection.
      const double px = p.x + 1.5 * reach * unit(rng), py = p.y + 1.5 * reach * unit(rng);
      const double dx = px - p.x, dy = py - p.y;
      const bool inside = p.shape == PatchShape::disc
                              ? std::hypot(dx, dy) <= p.radius
                              : std::abs(-s * dx + c * dy) <= 0.5 * p.length &&
                                    std::abs(c * dx + s * dy) <= 0.5 * p.width;
      ASSERT_EQ(p.contains(px, py), inside) << n << " " << px << " " << py;
    }
  }
}

TEST(FrictionMap, SplitPatchLeftHalfHasMuRightHalfMuRight) {
  MujocoConfig c;
  FrictionPatch p;
  p.shape = PatchShape::split;
  p.length = 10.0, p.width = 2.0, p.mu = 0.1, p.mu_right = 0.9;  // theta = 0: along +y
  c.patches = {p};
  EXPECT_EQ(c.mu_at(-0.5, 3.0), 0.1);  // left of the heading: -x
  EXPECT_EQ(c.mu_at(+0.5, 3.0), 0.9);
  EXPECT_EQ(c.mu_at(+1.5, 3.0), c.mu);  // outside
}

TEST(FrictionMap, LaterPatchesCoverEarlierOnes) {
  MujocoConfig c;
  FrictionPatch ice, island;
  ice.length = ice.width = 10.0, ice.mu = 0.05;
  island.shape = PatchShape::disc, island.radius = 1.0, island.mu = 0.5;
  c.patches = {ice, island};
  EXPECT_EQ(c.mu_at(0.0, 0.0), 0.5);
  EXPECT_EQ(c.mu_at(3.0, 0.0), 0.05);
  c.patches = {island, ice};
  EXPECT_EQ(c.mu_at(0.0, 0.0), 0.05);
}

}  // namespace
}  // namespace skidpad
