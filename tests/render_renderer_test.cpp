#include "skidpad/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "render_support.hpp"
#include "skidpad/core/frames.hpp"

namespace skidpad {
namespace {

using test::pixel_variance;

// The unicycle's chassis is orange (0.85, 0.35, 0.1); nothing else drawn is.
bool is_chassis(const unsigned char* p) {
  return p[0] > 120 && p[0] - p[1] > 70 && p[1] - p[2] > 20;
}

// Mean (column, row) of the pixels that pass, or nullopt when none does [px].
template <class Pred>
std::optional<Eigen::Vector2d> centroid(const Image& image, Pred pass) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (pass(image.row(y) + 3 * x)) {
        sum += Eigen::Vector2d(x, y);
        ++n;
      }
    }
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

class RendererTest : public ::testing::Test {
 protected:
  RendererTest() : m_(test::unicycle_model()), d_(make_data(m_.get())) {
    RobotParams robot;
    ReferenceSpec spec;  // v_yr = 1 m/s from the origin along +y
    reference_.emplace(spec, robot, 4.0, 0.01);
    config_.width = 320;
    config_.height = 240;
  }

  // The robot with M at p_WM and heading theta; the frame's values to match.
  FrameInfo place(double t, const Eigen::Vector2d& p_WM, double theta) {
    mj_resetData(m_.get(), d_.get());
    const double d = 0.2;  // M ahead of N in the model [m]
    const Eigen::Vector2d p_WN = p_WM - d * e_l(theta);
    d_->qpos[0] = p_WN.x();
    d_->qpos[1] = p_WN.y();
    d_->qpos[2] = 0.35;
    d_->qpos[3] = std::cos(0.5 * theta);
    d_->qpos[4] = d_->qpos[5] = 0.0;
    d_->qpos[6] = std::sin(0.5 * theta);
    mj_forward(m_.get(), d_.get());
    FrameInfo info;
    info.t = t;
    info.p_WM = p_WM;
    info.theta = theta;
    info.p_WMr = reference_->at(t).p_WMr;
    info.overlay.controller = "twisting";
    return info;
  }

  SceneDecor decor(std::vector<FrictionPatch> patches = {}) const {
    MujocoConfig mujoco;
    mujoco.patches = std::move(patches);
    return make_decor(*reference_, mujoco);
  }

  ModelPtr m_;
  DataPtr d_;
  std::optional<ReferenceTrajectory> reference_;
  RenderConfig config_;
};

TEST_F(RendererTest, FrameHasTheSizeAndIsNotBlank) {
  for (CameraMode camera : {CameraMode::follow, CameraMode::top, CameraMode::fixed}) {
    config_.camera = camera;
    Renderer renderer(m_.get(), config_, decor());
    Image image;
    renderer.render(d_.get(), place(0.0, {0.0, 0.0}, 0.0), image);
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 240);
    EXPECT_EQ(image.rgb.size(), 320u * 240u * 3u);
    EXPECT_GT(pixel_variance(image), 100.0) << to_string(camera);
    EXPECT_TRUE(centroid(image, is_chassis)) << "robot not seen by " << to_string(camera);
  }
}

TEST_F(RendererTest, SameInputsGiveIdenticalFrames) {
  config_.quality = RenderQuality::pretty;
  Renderer a(m_.get(), config_, decor());
  Renderer b(m_.get(), config_, decor());
  Image image_a, image_b;
  for (int k = 0; k < 4; ++k) {
    const double t = 0.25 * k;  // [s]
    const FrameInfo info = place(t, {0.1 * std::sin(3.0 * t), t}, 0.2 * t);
    a.render(d_.get(), info, image_a);
    b.render(d_.get(), info, image_b);
    ASSERT_EQ(image_a.rgb, image_b.rgb) << "frame " << k;
  }
}

// Top camera: image right is world +x, image up is world +y. Moving the robot by 1 m in
// any direction moves its colour's centroid the same way in the image.
TEST_F(RendererTest, TopCameraShowsTheRobotWhereTheWorldHasIt) {
  config_.camera = CameraMode::top;
  config_.width = 640;  // the robot stays clear of the text overlay in the top left
  config_.height = 480;
  Renderer renderer(m_.get(), config_, decor());  // frames the path once, on the first frame
  const Eigen::Vector2d start(0.0, 2.0);  // [m], mid-path
  Image before, after;
  for (int k = 0; k < 8; ++k) {
    const double phi = k * std::numbers::pi / 4.0;  // direction of the move [rad]
    const Eigen::Vector2d move(std::cos(phi), std::sin(phi));
    renderer.render(d_.get(), place(0.0, start, 0.0), before);
    renderer.render(d_.get(), place(0.0, start + move, 0.0), after);
    const auto c0 = centroid(before, is_chassis), c1 = centroid(after, is_chassis);
    ASSERT_TRUE(c0 && c1);
    const Eigen::Vector2d shift(c1->x() - c0->x(), c0->y() - c1->y());  // [px], y up
    const double angle = std::atan2(shift.y(), shift.x());
    EXPECT_LT(std::abs(wrap_angle(angle - phi)), 5.0 * std::numbers::pi / 180.0)
        << "move " << k * 45 << " deg, image shift " << shift.transpose();
    EXPECT_GT(shift.norm(), 40.0);
  }
}

// Pixels that differ between two renders, and the mean colour they change to [0..255].
struct Change {
  int pixels = 0;
  Eigen::Vector3d mean_after = Eigen::Vector3d::Zero();
};

Change change(const Image& before, const Image& after) {
  Change c;
  for (std::size_t i = 0; i < before.rgb.size(); i += 3) {
    if (std::equal(&before.rgb[i], &before.rgb[i] + 3, &after.rgb[i])) continue;
    ++c.pixels;
    c.mean_after += Eigen::Vector3d(after.rgb[i], after.rgb[i + 1], after.rgb[i + 2]);
  }
  if (c.pixels > 0) c.mean_after /= c.pixels;
  return c;
}

TEST_F(RendererTest, IceIsTintedBlueAndGripBrown) {
  config_.camera = CameraMode::top;
  const FrameInfo info = place(0.0, {0.0, 0.0}, 0.0);
  FrictionPatch ice;
  ice.shape = PatchShape::disc;
  ice.x = 1.5;
  ice.y = 2.0;
  ice.radius = 0.6;
  ice.mu = 0.05;
  FrictionPatch grip = ice;
  grip.shape = PatchShape::rectangle;
  grip.mu = 1.6;
  Image bare, iced, gripped;
  Renderer(m_.get(), config_, decor()).render(d_.get(), info, bare);
  Renderer(m_.get(), config_, decor({ice})).render(d_.get(), info, iced);
  Renderer(m_.get(), config_, decor({grip})).render(d_.get(), info, gripped);
  const Change to_ice = change(bare, iced), to_grip = change(bare, gripped);
  EXPECT_GT(to_ice.pixels, 200);
  EXPECT_GT(to_grip.pixels, 200);
  EXPECT_GT(to_ice.mean_after.z(), to_ice.mean_after.x() + 40.0) << to_ice.mean_after.transpose();
  EXPECT_GT(to_grip.mean_after.x(), to_grip.mean_after.z() + 40.0)
      << to_grip.mean_after.transpose();
}

TEST_F(RendererTest, PathTrailAndMarkerAreDrawn) {
  config_.camera = CameraMode::top;
  Image with, without;
  Renderer(m_.get(), config_, decor()).render(d_.get(), place(2.0, {0.5, 2.0}, 0.0), with);
  Renderer(m_.get(), config_, SceneDecor{}).render(d_.get(), place(2.0, {0.5, 2.0}, 0.0),
                                                   without);
  // The marker is the only green: the path (grey behind, yellow ahead) and it differ.
  const auto green = [](const unsigned char* p) {
    return p[1] > 150 && p[1] - p[0] > 80 && p[1] - p[2] > 40;
  };
  EXPECT_TRUE(centroid(with, green));
  const auto yellow = [](const unsigned char* p) {
    return p[0] > 200 && p[1] > 170 && p[2] < 90;
  };
  const auto ahead = centroid(with, yellow);
  ASSERT_TRUE(ahead);
  const auto marker = centroid(with, green);
  EXPECT_LT(ahead->y(), marker->y()) << "the path ahead (+y) is above the marker";
  EXPECT_GT(change(without, with).pixels, 300);
}

TEST_F(RendererTest, TrailFollowsTheRobot) {
  config_.camera = CameraMode::top;
  Renderer renderer(m_.get(), config_, SceneDecor{});
  Image image;
  const auto blue = [](const unsigned char* p) {
    return p[2] > 180 && p[2] - p[0] > 100 && p[1] > 80;
  };
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;  // [s]
    renderer.render(d_.get(), place(t, {-1.0 + t, 1.0}, -std::numbers::pi / 2), image);
    if (k == 0) {
      EXPECT_FALSE(centroid(image, blue)) << "no trail yet";
    }
  }
  const auto trail = centroid(image, blue), robot = centroid(image, is_chassis);
  ASSERT_TRUE(trail && robot);
  EXPECT_LT(trail->x(), robot->x()) << "the trail lies behind (-x of) the robot";
}

}  // namespace
}  // namespace skidpad
