#include "skidpad/render/renderer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "skidpad/core/frames.hpp"
#include "skidpad/render/polyline.hpp"

namespace skidpad {
namespace {

constexpr double line_tol = 0.005;              // path and trail within this of the truth [m]
constexpr std::size_t max_path_vertices = 400;  // beyond, the path's tolerance doubles
constexpr std::size_t max_trail_vertices = 400; // beyond, the trail thins itself
constexpr double follow_distance = 4.0;         // follow camera to lookat [m]
constexpr double follow_elevation = -25.0;      // [deg], negative looks down
constexpr double follow_side = 25.0;            // azimuth offset from behind the robot [deg]
constexpr double follow_height = 0.3;           // lookat above the ground [m]
constexpr double top_margin = 1.5;              // ground shown around the path [m]
constexpr double line_z = 0.004;                // path and trail above the ground [m]
constexpr double patch_half_height = 0.001;     // tinted patch slabs [m]
constexpr double patch_z_step = 0.0005;         // later patches drawn higher, on top [m]
constexpr double marker_radius = 0.05;          // ball on the pole at M_r [m]
constexpr double marker_height = 0.9;           // pole at M_r, above the robot's top [m]
constexpr double pole_radius = 0.012;           // [m]

constexpr float path_ahead_rgba[4] = {1.0f, 0.85f, 0.1f, 1.0f};
constexpr float path_behind_rgba[4] = {0.55f, 0.55f, 0.6f, 1.0f};
constexpr float trail_rgba[4] = {0.1f, 0.55f, 1.0f, 1.0f};
constexpr float marker_rgba[4] = {0.1f, 0.9f, 0.3f, 1.0f};

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

const RenderConfig& validated(const RenderConfig& config) {
  config.validate();
  return config;
}

// Ice blue below the neutral friction, earth brown above it, more opaque the further off.
void tint(double mu, double mu_neutral, float rgba[4]) {
  const bool slippery = mu < mu_neutral;
  rgba[0] = slippery ? 0.55f : 0.6f;
  rgba[1] = slippery ? 0.8f : 0.4f;
  rgba[2] = slippery ? 1.0f : 0.2f;
  constexpr double floor = 1e-3;  // keeps mu = 0 finite [-]
  const double contrast = std::min(1.0, std::abs(std::log((mu + floor) / (mu_neutral + floor))));
  rgba[3] = static_cast<float>(0.3 + 0.5 * contrast);
}

std::string fixed(double v, const char* format) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void add_sample(SceneDecor& decor, const ReferenceSample& r) {
  decor.t.push_back(r.t);
  decor.p_WMr.push_back(r.p_WMr);
}

}  // namespace

SceneDecor make_decor(const ReferenceTrajectory& reference, const MujocoConfig& mujoco) {
  SceneDecor decor{{}, {}, mujoco.patches, mujoco.mu};
  for (const ReferenceSample& r : reference.samples()) add_sample(decor, r);
  return decor;
}

SceneDecor make_decor(ReferenceStream reference, const MujocoConfig& mujoco) {
  SceneDecor decor{{}, {}, mujoco.patches, mujoco.mu};
  decor.t.reserve(reference.size());
  decor.p_WMr.reserve(reference.size());
  while (!reference.done()) add_sample(decor, reference.next());
  return decor;
}

void Renderer::SceneDeleter::operator()(mjvScene* scn) const {
  mjv_freeScene(scn);
  delete scn;
}

Renderer::Renderer(const mjModel* m, const RenderConfig& config, SceneDecor decor)
    : m_(m),
      config_(validated(config)),
      patches_(std::move(decor.patches)),
      mu_(decor.mu),
      context_(m, config.width, config.height,
               config.quality == RenderQuality::pretty ? 4 : 0,
               config.height >= 1000 ? mjFONTSCALE_200
               : config.height >= 600 ? mjFONTSCALE_150
                                      : mjFONTSCALE_100),  // 2.2.2 has no smaller font
      overlay_(context_),
      trail_(line_tol, max_trail_vertices) {
  if (!(mu_ >= 0.0)) {
    throw std::invalid_argument("mujoco.mu: must be >= 0 (" + std::to_string(mu_) + ")");
  }
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    patches_[i].validate("mujoco.patches[" + std::to_string(i) + "]");
  }

  // The path in as few segments as keep it within line_tol of the reference (coarser if
  // that takes more than max_path_vertices).
  if (decor.t.size() != decor.p_WMr.size())
    throw std::invalid_argument("SceneDecor: as many reference times as points");
  const std::vector<Eigen::Vector2d>& points = decor.p_WMr;
  path_min_ = path_max_ = points.empty() ? Eigen::Vector2d::Zero() : points.front();
  for (const Eigen::Vector2d& q : points) {
    path_min_ = path_min_.cwiseMin(q);
    path_max_ = path_max_.cwiseMax(q);
  }
  std::vector<std::size_t> kept = simplify(points, line_tol);
  for (double tol = 2.0 * line_tol; kept.size() > max_path_vertices; tol *= 2.0) {
    kept = simplify(points, tol);
  }
  for (std::size_t i : kept) path_.push_back({decor.t[i], points[i]});
  const float* colours[3] = {path_behind_rgba, path_ahead_rgba, trail_rgba};
  for (int i = 0; i < 3; ++i) std::copy(colours[i], colours[i] + 4, lines_[i].rgba);

  scene_.reset(new mjvScene);
  mjv_defaultScene(scene_.get());
  const int maxgeom = m->ngeom + m->nsite + m->njnt + m->ntendon +
                      static_cast<int>(2 * patches_.size()) + 64;
  mjv_makeScene(m, scene_.get(), maxgeom);
  const bool pretty = config_.quality == RenderQuality::pretty;
  scene_->flags[mjRND_SHADOW] = pretty;
  scene_->flags[mjRND_REFLECTION] = pretty;

  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_FREE;

  if (!pretty) plane_culler_.emplace(m, context_);  // at fast quality, the floor in view only
}

Renderer::~Renderer() = default;

void Renderer::update_camera(const FrameInfo& info) {
  const double dt = started_ ? std::max(0.0, info.t - t_last_) : 0.0;  // [s]
  switch (config_.camera) {
    case CameraMode::follow: {
      const Eigen::Vector3d target(info.p_WM.x(), info.p_WM.y(), follow_height);
      if (!started_) {
        lookat_ = target;
        heading_ = info.theta;
      } else {
        const double tau = config_.follow_tau;  // [s]
        const double a = tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
        const double a_heading = tau > 0.0 ? 1.0 - std::exp(-dt / (2.0 * tau)) : 1.0;
        lookat_ += a * (target - lookat_);
        heading_ += a_heading * wrap_angle(info.theta - heading_);
      }
      // The camera looks along e_l(heading) = (cos(heading + 90 deg), sin(heading + 90 deg)).
      camera_.azimuth = deg(heading_) + 90.0 + follow_side;
      camera_.elevation = follow_elevation;
      camera_.distance = follow_distance;
      break;
    }
    case CameraMode::top: {
      if (!started_) {
        path_min_ = path_min_.cwiseMin(info.p_WM);
        path_max_ = path_max_.cwiseMax(info.p_WM);
      }
      const Eigen::Vector2d extent =
          path_max_ - path_min_ + Eigen::Vector2d::Constant(2.0 * top_margin);  // [m]
      const Eigen::Vector2d centre = 0.5 * (path_min_ + path_max_);
      const double aspect = static_cast<double>(config_.width) / config_.height;
      const double tan_half = std::tan(0.5 * m_->vis.global.fovy * std::numbers::pi / 180.0);
      lookat_ = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
      camera_.distance = std::max(0.5 * extent.y(), 0.5 * extent.x() / aspect) / tan_half;
      camera_.azimuth = 90.0;  // image up = world +y, image right = world +x
      camera_.elevation = -90.0;
      break;
    }
    case CameraMode::fixed: {
      const Eigen::Vector3d v = config_.fixed_lookat - config_.fixed_pos;  // [m], world
      lookat_ = config_.fixed_lookat;
      camera_.distance = v.norm();
      camera_.azimuth = deg(std::atan2(v.y(), v.x()));
      camera_.elevation = deg(std::asin(v.z() / v.norm()));
      break;
    }
  }
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = lookat_[i];
}

mjvGeom* Renderer::add_geom(int type, const mjtNum size[3], const mjtNum pos[3],
                            const float rgba[4]) {
  mjvScene* scn = scene_.get();
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  mjvGeom* g = scn->geoms + scn->ngeom;
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = scn->ngeom;
  ++scn->ngeom;
  return g;
}

void Renderer::add_patch(const FrictionPatch& p, double z) {
  float rgba[4];
  if (p.shape == PatchShape::disc) {
    tint(p.mu, mu_, rgba);
    const mjtNum size[3] = {p.radius, patch_half_height, 0.0};  // radius, half-height
    const mjtNum pos[3] = {p.x, p.y, z};
    add_geom(mjGEOM_CYLINDER, size, pos, rgba);
    return;
  }
  // A slab with its x axis along e_t(theta) (width) and y along e_l(theta) (length): a
  // rotation by theta about z. A split patch is two slabs, mu on the -e_t half.
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  const float mat[9] = {float(c), float(-s), 0, float(s), float(c), 0, 0, 0, 1};
  const bool split = p.shape == PatchShape::split;
  const double half_width = split ? 0.25 * p.width : 0.5 * p.width;  // [m]
  for (int half = 0; half < (split ? 2 : 1); ++half) {
    const double offset = split ? (half == 0 ? -half_width : half_width) : 0.0;  // along e_t
    tint(half == 0 ? p.mu : p.mu_right, mu_, rgba);
    const mjtNum size[3] = {half_width, 0.5 * p.length, patch_half_height};
    const mjtNum pos[3] = {p.x + offset * c, p.y + offset * s, z};
    if (mjvGeom* g = add_geom(mjGEOM_BOX, size, pos, rgba)) std::copy(mat, mat + 9, g->mat);
  }
}

bool Renderer::may_show(const Frustum& view, const Eigen::Vector3d& centre, double radius) const {
  // With shadows or reflections a geom outside the view can still change pixels.
  return scene_->flags[mjRND_SHADOW] || scene_->flags[mjRND_REFLECTION] ||
         view.may_contain(centre, radius);
}

void Renderer::add_decor(const Frustum& view, const FrameInfo& info) {
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    const FrictionPatch& p = patches_[i];
    const double z = patch_half_height + static_cast<double>(i) * patch_z_step;  // [m]
    const double reach = p.shape == PatchShape::disc
                             ? p.radius
                             : 0.5 * std::hypot(p.width, p.length);  // from the centre [m]
    if (may_show(view, {p.x, p.y, z}, std::hypot(reach, patch_half_height))) add_patch(p, z);
  }

  // M_r: a pole with a ball on top, seen over the robot when it hides the ground point.
  const double half_height = 0.5 * marker_height;  // [m]
  if (!may_show(view, {info.p_WMr.x(), info.p_WMr.y(), half_height},
                half_height + marker_radius))
    return;
  if (mjvGeom* g = add_geom(mjGEOM_CAPSULE, nullptr, nullptr, marker_rgba)) {
    mjv_makeConnector(g, mjGEOM_CAPSULE, pole_radius, info.p_WMr.x(), info.p_WMr.y(), 0.0,
                      info.p_WMr.x(), info.p_WMr.y(), marker_height);
  }
  const mjtNum size[3] = {marker_radius, 0, 0};
  const mjtNum pos[3] = {info.p_WMr.x(), info.p_WMr.y(), marker_height};
  add_geom(mjGEOM_SPHERE, size, pos, marker_rgba);
}

void Renderer::draw_lines(const FrameInfo& info) {
  for (LineBatch& b : lines_) b.xyz.clear();
  const auto segment = [](LineBatch& b, const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                          double z) {
    for (const Eigen::Vector2d* e : {&p, &q})
      b.xyz.insert(b.xyz.end(), {float(e->x()), float(e->y()), float(z)});
  };
  // The path behind M_r dim, ahead of it bright, split at M_r itself; then the trail.
  const auto ahead = std::upper_bound(path_.begin(), path_.end(), info.t,
                                      [](double t, const PathPoint& q) { return t < q.t; });
  for (auto q = path_.begin(); q != path_.end() && std::next(q) != path_.end(); ++q) {
    const auto next = std::next(q);
    if (next == ahead) {
      segment(lines_[0], q->p, info.p_WMr, line_z);
      segment(lines_[1], info.p_WMr, next->p, line_z);
    } else {
      segment(lines_[next < ahead ? 0 : 1], q->p, next->p, line_z);
    }
  }
  const std::vector<Eigen::Vector2d>& trail = trail_.vertices();
  for (std::size_t i = 1; i < trail.size(); ++i)
    segment(lines_[2], trail[i - 1], trail[i], 2.0 * line_z);
  context_.draw_lines(lines_, scene_->flags[mjRND_SHADOW]);
}

void Renderer::draw_overlay(const FrameInfo& info, Image& out) const {
  const OverlayInfo& o = info.overlay;
  const std::string values =
      fixed(info.t, "%.2f s") + "\n" + (o.controller.empty() ? "-" : o.controller) + "\n" +
      fixed(o.mu_left, "%.2f") + " / " + fixed(o.mu_right, "%.2f") + "\n" +
      fixed(o.x_err, "%+.3f") + " / " + fixed(o.y_err, "%+.3f m") + "\n" +
      fixed(o.theta_err * 180.0 / std::numbers::pi, "%+.2f deg") + "\n" +
      fixed(o.slip, "%+.3f m/s");
  overlay_.draw("time\ncontroller\nmu L / R\nx~ / y~\ntheta~\nslip v_x", values, out);
}

void Renderer::render(const mjData* d, const FrameInfo& info, Image& out) {
  context_.make_current();
  update_camera(info);
  trail_.add(info.p_WM);
  started_ = true;
  t_last_ = info.t;

  // mjv_updateScene takes mjData* only to borrow its scratch stack; it leaves d unchanged.
  mjv_updateScene(m_, const_cast<mjData*>(d), &option_, nullptr, &camera_, mjCAT_ALL,
                  scene_.get());
  // Far enough for the top camera over a long path (the model's zfar scales with its extent).
  const float far = static_cast<float>(camera_.distance + (path_max_ - path_min_).norm() +
                                       10.0 * top_margin);
  for (mjvGLCamera& eye : scene_->camera) eye.frustum_far = std::max(eye.frustum_far, far);
  if (config_.camera == CameraMode::top) {
    // From straight above, the headlight's highlight on every flat top face washes the
    // colours out; keep its diffuse light only.
    for (int i = 0; i < scene_->nlight; ++i) {
      if (scene_->lights[i].headlight) std::fill_n(scene_->lights[i].specular, 3, 0.0f);
    }
  }
  const Frustum view(*scene_, config_.width, config_.height);
  add_decor(view, info);
  if (plane_culler_) plane_culler_->cull(*scene_, view);

  const mjrRect viewport = context_.viewport();
  mjr_render(viewport, scene_.get(), context_.con());
  draw_lines(info);
  context_.read_pixels(out);
  draw_overlay(info, out);
}

}  // namespace skidpad
