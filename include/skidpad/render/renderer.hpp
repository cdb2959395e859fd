#pragma once
// Draws one frame of a MuJoCo run off-screen: the model, the reference path on the ground
// (ahead of M_r bright, behind it dim), the robot's trail, a marker at M_r, the friction
// patches tinted, and a text overlay. Holds the OpenGL context, so it is used from one
// thread at a time (the context is bound to the calling thread on each frame).

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skidpad/core/reference.hpp"
#include "skidpad/mujoco/mujoco_config.hpp"
#include "skidpad/render/culling.hpp"
#include "skidpad/render/gl_context.hpp"
#include "skidpad/render/image.hpp"
#include "skidpad/render/polyline.hpp"
#include "skidpad/render/render_config.hpp"
#include "skidpad/render/text_overlay.hpp"

namespace skidpad {

// What stays fixed during a run.
struct SceneDecor {
  // The run's reference path: each sample's time [s] and M_r, world frame [m] (24 bytes a
  // sample, released once the renderer has thinned it).
  std::vector<double> t;
  std::vector<Eigen::Vector2d> p_WMr;
  std::vector<FrictionPatch> patches;  // friction regions to tint (MujocoConfig::patches)
  double mu = 0.8;  // friction outside the patches (MujocoConfig::mu), the tint's neutral [-]
};

// The decor of a run on the MuJoCo plant, from its reference's samples.
SceneDecor make_decor(const ReferenceTrajectory& reference, const MujocoConfig& mujoco);
SceneDecor make_decor(ReferenceStream reference, const MujocoConfig& mujoco);

// The text overlay's values, filled by the caller; NaN or empty shows "-".
struct OverlayInfo {
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  std::string controller;      // controller name
  double mu_left = none;       // friction under the left wheel [-]
  double mu_right = none;      // friction under the right wheel [-]
  double x_err = none;         // x~, lateral position error [m], robot frame
  double y_err = none;         // y~, longitudinal position error [m], robot frame
  double theta_err = none;     // theta~, heading error [rad]
  double slip = none;          // v_x, lateral (skid) velocity of N [m/s], body frame
};

// What changes from frame to frame besides mjData.
struct FrameInfo {
  double t = 0.0;                                  // simulated time [s]
  Eigen::Vector2d p_WM = Eigen::Vector2d::Zero();   // the robot's tracked point M, world [m]
  double theta = 0.0;                               // robot heading [rad]
  Eigen::Vector2d p_WMr = Eigen::Vector2d::Zero();  // reference point M_r at t, world [m]
  OverlayInfo overlay;
};

class Renderer {
 public:
  // `m` must outlive the renderer. Throws std::invalid_argument for a bad config.
  Renderer(const mjModel* m, const RenderConfig& config, SceneDecor decor);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `d` (with the decor and `info`) and reads it into `out`, top row first, resized
  // to the configured width x height. Frames must come in time order: the follow camera's
  // filter and the trail advance with info.t.
  void render(const mjData* d, const FrameInfo& info, Image& out);

  int width() const { return context_.width(); }    // [px]
  int height() const { return context_.height(); }  // [px]

 private:
  struct SceneDeleter {
    void operator()(mjvScene* scn) const;
  };
  struct PathPoint {
    double t;           // [s]
    Eigen::Vector2d p;  // world frame [m]
  };

  void update_camera(const FrameInfo& info);
  // Whether a sphere (centre world frame, radius [m]) may show in the frame about to be drawn
  // (false only when it lies wholly outside `view` and nothing casts shadows or reflects): a
  // decor geom that cannot show is left out, as each costs llvmpipe ~0.2-1.5M instructions a
  // frame however few pixels it covers.
  bool may_show(const Frustum& view, const Eigen::Vector3d& centre, double radius) const;
  void add_decor(const Frustum& view, const FrameInfo& info);
  void add_patch(const FrictionPatch& p, double z);
  mjvGeom* add_geom(int type, const mjtNum size[3], const mjtNum pos[3], const float rgba[4]);
  // The path and trail, as three batches of lines over mjr_render's frame, not a MuJoCo
  // line geom per segment (llvmpipe keeps about 10 KB a draw for the frame: memory would
  // grow with the path and trail drawn, so with the run's length).
  void draw_lines(const FrameInfo& info);
  void draw_overlay(const FrameInfo& info, Image& out) const;

  const mjModel* m_;
  RenderConfig config_;
  std::vector<PathPoint> path_;  // the reference path of M_r, thinned for drawing
  std::vector<FrictionPatch> patches_;
  double mu_ = 0.8;  // neutral friction for the tint [-]
  Eigen::Vector2d path_min_, path_max_;  // bounding box of the path [m], world frame

  GlContext context_;
  TextOverlay overlay_;  // after context_, which it reads the font from
  std::unique_ptr<mjvScene, SceneDeleter> scene_;
  mjvOption option_;
  mjvCamera camera_;

  // Mutable state, advanced frame by frame.
  bool started_ = false;
  double t_last_ = 0.0;                          // time of the last frame [s]
  Eigen::Vector3d lookat_ = Eigen::Vector3d::Zero();  // follow camera lookat, world [m]
  double heading_ = 0.0;                         // follow camera's filtered heading [rad]
  Trail trail_;  // past positions of M, world frame [m]
  std::array<LineBatch, 3> lines_;  // the path behind M_r, ahead of it, the trail

  std::optional<PlaneCuller> plane_culler_;  // at fast quality
};

}  // namespace skidpad
