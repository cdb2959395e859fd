#include "skidpad/render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include "render_support.hpp"
#include "skidpad/core/frames.hpp"
#include "skidpad/render/png_io.hpp"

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

// A patch outside the view is left out of the scene (it would cost llvmpipe its vertices);
// the follow camera pans towards one until it comes in. Were the frustum test too eager,
// the patch would first show well inside the frame: it must first touch the frame's border.
TEST_F(RendererTest, PatchLeftOutOfViewFirstShowsAtTheBorder) {
  config_.follow_tau = 0.0;  // the camera keeps up with the robot
  FrictionPatch ice;
  ice.shape = PatchShape::disc;
  ice.radius = 0.4;
  ice.mu = 0.05;
  const double azimuth = std::numbers::pi / 2.0 + 25.0 * std::numbers::pi / 180.0;  // [rad]
  const Eigen::Vector2d forward(std::cos(azimuth), std::sin(azimuth));  // the view, world
  const Eigen::Vector2d right(forward.y(), -forward.x());
  ice.x = 3.0 * forward.x() + 6.0 * right.x();  // 6 m right of the view's axis [m]
  ice.y = 3.0 * forward.y() + 6.0 * right.y();
  Renderer with(m_.get(), config_, decor({ice})), without(m_.get(), config_, decor());
  Image a, b;
  int first = -1;  // the first step at which the patch shows
  for (int k = 0; k <= 240; ++k) {
    const FrameInfo info = place(0.01 * k, 0.015 * k * right, 0.0);  // 1.5 cm a step
    with.render(d_.get(), info, a);
    without.render(d_.get(), info, b);
    if (a.rgb == b.rgb) {
      ASSERT_EQ(first, -1) << "the patch vanished again at step " << k;
      continue;
    }
    if (first >= 0) continue;
    first = k;
    int inner = 0;  // the changed pixel furthest from the border [px]
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        if (!std::equal(a.row(y) + 3 * x, a.row(y) + 3 * x + 3, b.row(y) + 3 * x)) {
          inner = std::max(inner, std::min({x, a.width - 1 - x, y, a.height - 1 - y}));
        }
      }
    }
    EXPECT_LE(inner, 3) << "step " << k;
  }
  EXPECT_GT(first, 0) << "the patch must start outside the view";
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

// A 40 s circle drawn with a long path and trail, against the frames the renderer drew when
// it made every path and trail segment a MuJoCo line geom (tests/data/renderer/, rendered by
// commit d51c625; SKIDPAD_WRITE_GOLDEN=<dir> writes this build's frames there instead).
TEST(RendererGolden, LongPathAndTrailLookAsBefore) {
  const ModelPtr m = test::unicycle_model();
  const DataPtr d = make_data(m.get());
  RobotParams robot;
  ReferenceSpec spec;
  spec.v_thetar = ConstantProfile{0.3};  // a circle of radius 3.3 m, 2 laps in 40 s
  const ReferenceTrajectory reference(spec, robot, 40.0, 0.01);
  const std::filesystem::path golden =
      std::filesystem::path(SKIDPAD_SOURCE_DIR) / "tests/data/renderer";
  const char* write = std::getenv("SKIDPAD_WRITE_GOLDEN");
  struct Case {
    const char* name;
    CameraMode camera;
    RenderQuality quality;
  };
  for (const Case& c : {Case{"top_fast", CameraMode::top, RenderQuality::fast},
                        Case{"follow_fast", CameraMode::follow, RenderQuality::fast},
                        Case{"follow_pretty", CameraMode::follow, RenderQuality::pretty}}) {
    RenderConfig config;
    config.width = 320;
    config.height = 240;
    config.camera = c.camera;
    config.quality = c.quality;
    Renderer renderer(m.get(), config, make_decor(reference, MujocoConfig{}));
    Image image;
    for (int k = 0; k <= 60; ++k) {  // every 0.5 s to t = 30 s: the trail grows with the run
      const double t = 0.5 * k;  // [s]
      const ReferenceSample r = reference.at(t);
      // The robot a little outside the circle, heading along it; M ahead of N by d.
      const Eigen::Vector2d p_WM = r.p_WMr + 0.05 * std::sin(0.7 * t) * e_t(r.theta_r);
      const Eigen::Vector2d p_WN = p_WM - 0.2 * e_l(r.theta_r);
      mj_resetData(m.get(), d.get());
      d->qpos[0] = p_WN.x();
      d->qpos[1] = p_WN.y();
      d->qpos[2] = 0.35;
      d->qpos[3] = std::cos(0.5 * r.theta_r);
      d->qpos[6] = std::sin(0.5 * r.theta_r);
      mj_forward(m.get(), d.get());
      FrameInfo info;
      info.t = t;
      info.p_WM = p_WM;
      info.theta = r.theta_r;
      info.p_WMr = r.p_WMr;
      info.overlay.controller = "twisting";
      renderer.render(d.get(), info, image);
    }
    const std::string file = std::string(c.name) + ".png";
    if (write) {
      std::vector<unsigned char> png;
      encode_png(image, png);
      write_file_atomic(std::filesystem::path(write) / file, png);
      continue;
    }
    const Image before = read_png(golden / file);
    ASSERT_EQ(before.width, image.width);
    ASSERT_EQ(before.height, image.height);
    std::size_t differ = 0, strong = 0;
    int largest = 0;  // [0..255]
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
      int delta = 0;
      for (int ch = 0; ch < 3; ++ch)
        delta = std::max(delta, std::abs(int(image.rgb[i + ch]) - int(before.rgb[i + ch])));
      differ += delta > 0;
      strong += delta > 64;
      largest = std::max(largest, delta);
    }
    const double pixels = static_cast<double>(image.rgb.size() / 3);
    std::cout << c.name << ": pixels differing " << differ / pixels << ", by more than 64/255 "
              << strong / pixels << ", largest difference " << largest << "/255\n";
    // Measured with the path and trail drawn as a few OpenGL lines over mjr_render's frame:
    // top 0, follow 0.55 % (fast) and 0.45 % (pretty) of the pixels differ, none by more
    // than 64/255 (the ends of segments, where a line geom's float transform rounds).
    EXPECT_LT(strong / pixels, 0.002) << c.name;
    EXPECT_LT(differ / pixels, 0.02) << c.name;
  }
}

}  // namespace
}  // namespace skidpad
