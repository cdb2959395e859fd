#include "skidpad/render/culling.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include "render_support.hpp"

namespace skidpad {
namespace {

// A finite tilted plane with a texture, a box and a sphere: MuJoCo's other grid (size > 0).
constexpr const char* finite_plane_xml = R"(<mujoco>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.5 0.5 0.5"
             width="64" height="64"/>
    <material name="grid" texture="grid" texrepeat="3 2"/>
  </asset>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="6 4 0.07" material="grid" euler="0.1 -0.05 0.3"/>
    <geom type="box" pos="0.5 0 0.3" size="0.3 0.2 0.3" rgba="0.8 0.3 0.1 1"/>
    <geom type="sphere" pos="-1 1 0.4" size="0.4" rgba="0.1 0.6 0.2 1"/>
  </worldbody>
</mujoco>)";

ModelPtr finite_plane_model(const test::ScratchDir& dir) {
  const auto file = dir.path() / "finite_plane.xml";
  std::ofstream(file) << finite_plane_xml;
  return load_model(file);
}

struct SceneFree {
  void operator()(mjvScene* s) const {
    mjv_freeScene(s);
    delete s;
  }
};
using ScenePtr = std::unique_ptr<mjvScene, SceneFree>;

// The model at rest seen by a free camera, as the Renderer's scene at fast quality.
struct View {
  ScenePtr scn{new mjvScene};
  DataPtr d;
  mjvOption option;
  mjvCamera camera;

  explicit View(const mjModel* m) : d(make_data(m)) {
    mjv_defaultScene(scn.get());
    mjv_makeScene(m, scn.get(), 100);
    scn->flags[mjRND_SHADOW] = scn->flags[mjRND_REFLECTION] = 0;
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mj_forward(m, d.get());
  }

  // lookat (world [m]), azimuth and elevation [deg], distance [m].
  void look(const mjModel* m, Eigen::Vector3d at, double azimuth, double elevation,
            double distance) {
    for (int i = 0; i < 3; ++i) camera.lookat[i] = at[i];
    camera.azimuth = azimuth;
    camera.elevation = elevation;
    camera.distance = distance;
    mjv_updateScene(m, d.get(), &option, nullptr, &camera, mjCAT_ALL, scn.get());
  }

  const mjvGeom& plane() const {
    for (int g = 0; g < scn->ngeom; ++g)
      if (scn->geoms[g].type == mjGEOM_PLANE) return scn->geoms[g];
    throw std::logic_error("no plane in the scene");
  }
};

// Seeded random cameras over the floor: near and far, looking down, at the horizon and up, and
// from below it.
struct CameraPose {
  Eigen::Vector3d at;
  double azimuth, elevation, distance;
};
std::vector<CameraPose> poses(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<CameraPose> out = {
      {{0.0, 0.0, 0.3}, 115.0, -25.0, 4.0},   // the follow camera
      {{0.0, 0.0, 0.0}, 90.0, -90.0, 12.0},   // the top camera
      {{3.0, -2.0, 1.0}, 10.0, -2.0, 2.0},    // grazing the floor towards the horizon
      {{0.0, 0.0, -1.0}, 40.0, 30.0, 3.0},    // from below, looking up through it
  };
  while (static_cast<int>(out.size()) < n) {
    out.push_back({{20.0 * u(rng) - 10.0, 20.0 * u(rng) - 10.0, 2.0 * u(rng) - 0.5},
                   360.0 * u(rng), 170.0 * u(rng) - 85.0, 0.5 + 30.0 * u(rng)});
  }
  return out;
}

TEST(PlaneGrid, InfinitePlaneHasMujocosFortyThousandCellsCentredOnZero) {
  const ModelPtr m = test::unicycle_model();
  const PlaneGrid grid = plane_grid(m.get(), 0);
  const double zfar = m->vis.map.zfar * m->stat.extent;  // [m]
  for (const std::vector<double>* edges : {&grid.x, &grid.y}) {
    ASSERT_EQ(edges->size(), mjMAXPLANEGRID + 1u);
    const double step = (2.1 * zfar + 2 * 2.0) / mjMAXPLANEGRID;  // texrepeat 1: sX = 2 m
    for (std::size_t i = 0; i < edges->size(); ++i) {
      EXPECT_NEAR((*edges)[i], step * (static_cast<double>(i) - mjMAXPLANEGRID / 2), 1e-9);
      EXPECT_NEAR((*edges)[i], -(*edges)[edges->size() - 1 - i], 1e-9);
    }
  }
}

TEST(PlaneGrid, FinitePlaneSpansItsSizeWithAPaddingCellAtEachEnd) {
  const test::ScratchDir dir;
  const ModelPtr m = finite_plane_model(dir);
  const PlaneGrid grid = plane_grid(m.get(), 0);
  for (const auto& [edges, half] : {std::pair{&grid.x, 6.0}, std::pair{&grid.y, 4.0}}) {
    ASSERT_GE(edges->size(), 4u);
    EXPECT_EQ(edges->front(), -half);
    EXPECT_NEAR(edges->back(), half, 1e-12);
    EXPECT_EQ((edges->size() - 1) % 2, 0u) << "an even count of inner cells, plus two pads";
    for (std::size_t i = 2; i + 2 < edges->size(); ++i)
      EXPECT_NEAR((*edges)[i] - (*edges)[i - 1], 2 * 0.07, 1e-12);  // twice the grid spacing
  }
  EXPECT_THROW(plane_grid(m.get(), 1), std::invalid_argument);  // the box
}

// The world point of pixel (u, v) (0..1 across the viewport, v up) at depth `z` along the
// view, by the same glFrustum as mjr_render.
Eigen::Vector3d pixel_point(const mjvScene& scn, double aspect, double u, double v, double z) {
  const mjvGLCamera c = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  const Eigen::Vector3d eye(c.pos[0], c.pos[1], c.pos[2]);
  const Eigen::Vector3d f = Eigen::Vector3d(c.forward[0], c.forward[1], c.forward[2]).normalized();
  const Eigen::Vector3d s = f.cross(Eigen::Vector3d(c.up[0], c.up[1], c.up[2])).normalized();
  const Eigen::Vector3d up = s.cross(f);
  const double half_width = 0.5 * aspect * (c.frustum_top - c.frustum_bottom);
  const double x = c.frustum_center - half_width + 2.0 * half_width * u;  // on the near plane
  const double y = c.frustum_bottom + (c.frustum_top - c.frustum_bottom) * v;
  return eye + (z / c.frustum_near) * (x * s + y * up + c.frustum_near * f);
}

// Property: every plane point that a pixel shows lies in a cell that is kept, and every cell
// left out has its four corners beyond one bounding plane.
void expect_conservative(const mjModel* m, unsigned seed) {
  View view(m);
  const PlaneGrid grid = plane_grid(m, 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<CellRange> columns;
  int shown = 0, left_out = 0;
  for (const CameraPose& pose : poses(seed, 40)) {
    view.look(m, pose.at, pose.azimuth, pose.elevation, pose.distance);
    const Frustum frustum(*view.scn, 640, 480);
    const mjvGeom& plane = view.plane();
    visible_cells(grid, plane, frustum, columns);
    ASSERT_EQ(columns.size(), grid.x.size() - 1);
    const Eigen::Vector3d pos(plane.pos[0], plane.pos[1], plane.pos[2]);
    Eigen::Matrix3d mat;
    for (int i = 0; i < 9; ++i) mat(i / 3, i % 3) = plane.mat[i];
    const mjvGLCamera c = mjv_averageCamera(&view.scn->camera[0], &view.scn->camera[1]);
    const Eigen::Vector3d eye(c.pos[0], c.pos[1], c.pos[2]);
    const Eigen::Vector3d forward =
        Eigen::Vector3d(c.forward[0], c.forward[1], c.forward[2]).normalized();
    const Eigen::Vector3d normal = mat.col(2);
    for (int k = 0; k < 2000; ++k) {  // rays from the eye through random pixels, cut with the plane
      const Eigen::Vector3d dir =
          (pixel_point(*view.scn, 640.0 / 480.0, u01(rng), u01(rng), c.frustum_near) - eye)
              .normalized();
      if (std::abs(dir.dot(normal)) < 1e-9) continue;
      const double t = (pos - eye).dot(normal) / dir.dot(normal);
      const Eigen::Vector3d hit = eye + t * dir;
      const double depth = (hit - eye).dot(forward);
      if (t <= 0.0 || depth < c.frustum_near || depth > c.frustum_far) continue;
      const Eigen::Vector3d local = mat.transpose() * (hit - pos);
      const auto i = std::upper_bound(grid.x.begin(), grid.x.end(), local.x()) - grid.x.begin() - 1;
      const auto j = std::upper_bound(grid.y.begin(), grid.y.end(), local.y()) - grid.y.begin() - 1;
      if (i < 0 || j < 0 || i + 1 >= static_cast<long>(grid.x.size()) ||
          j + 1 >= static_cast<long>(grid.y.size()))
        continue;  // beyond the plane's grid
      ++shown;
      EXPECT_TRUE(columns[i].begin <= j && j < columns[i].end)
          << "cell (" << i << ", " << j << ") shows at " << hit.transpose();
    }
    for (std::size_t i = 0; i < columns.size(); ++i) {
      for (int j = 0; j + 1 < static_cast<int>(grid.y.size()); ++j) {
        if (columns[i].begin <= j && j < columns[i].end) continue;
        ++left_out;
        bool beyond_one = false;
        for (const Frustum::Plane& p : frustum.planes()) {
          bool all = true;
          for (double x : {grid.x[i], grid.x[i + 1]})
            for (double y : {grid.y[j], grid.y[j + 1]})
              all = all && p.n.dot(pos + mat * Eigen::Vector3d(x, y, 0.0)) + p.c < 1e-9;
          beyond_one = beyond_one || all;
        }
        ASSERT_TRUE(beyond_one) << "cell (" << i << ", " << j << ") was left out";
      }
    }
  }
  EXPECT_GT(shown, 10000);
  EXPECT_GT(left_out, 0);
}

TEST(VisibleCells, KeepEveryCellAPixelShowsAndLeaveOutOnlyCellsBeyondThePlanes) {
  expect_conservative(test::unicycle_model().get(), 7);
  const test::ScratchDir dir;
  expect_conservative(finite_plane_model(dir).get(), 11);
}

TEST(VisibleCells, TheFollowCameraSeesAFewPercentOfTheInfiniteFloor) {
  const ModelPtr m = test::unicycle_model();
  View view(m.get());
  view.look(m.get(), {0.0, 0.0, 0.3}, 115.0, -25.0, 4.0);
  std::vector<CellRange> columns;
  visible_cells(plane_grid(m.get(), 0), view.plane(), Frustum(*view.scn, 640, 480), columns);
  int cells = 0;
  for (const CellRange& c : columns) cells += c.end - c.begin;
  EXPECT_GT(cells, 100);
  EXPECT_LT(cells, 4000) << "of 40,000";
}

TEST(Frustum, ContainsWhatThePixelsShowAndNotWhatIsBehindTheEye) {
  const ModelPtr m = test::unicycle_model();
  View view(m.get());
  view.look(m.get(), {1.0, 2.0, 0.3}, 60.0, -20.0, 5.0);
  const Frustum frustum(*view.scn, 1280, 720);
  const mjvGLCamera c = mjv_averageCamera(&view.scn->camera[0], &view.scn->camera[1]);
  for (double u : {0.0, 0.5, 1.0})
    for (double v : {0.0, 0.3, 1.0})
      for (double z : {double(c.frustum_near), 3.0, 0.999 * c.frustum_far})
        EXPECT_TRUE(frustum.may_contain(pixel_point(*view.scn, 16.0 / 9.0, u, v, z), 0.0));
  const Eigen::Vector3d behind = pixel_point(*view.scn, 16.0 / 9.0, 0.5, 0.5, -1.0);
  EXPECT_FALSE(frustum.may_contain(behind, 0.5));
  EXPECT_TRUE(frustum.may_contain(behind, 1.1));
  // Just outside the left edge: kept within the slack, left out beyond it.
  const Eigen::Vector3d left = pixel_point(*view.scn, 16.0 / 9.0, -0.001, 0.5, 3.0);
  EXPECT_TRUE(frustum.may_contain(left, 0.0));
  EXPECT_FALSE(frustum.may_contain(pixel_point(*view.scn, 16.0 / 9.0, -0.2, 0.5, 3.0), 0.0));
}

// The same scene drawn with MuJoCo's own plane lists and with a PlaneCuller's: byte for byte
// the same frame, from every camera.
void expect_same_pixels(const mjModel* m, unsigned seed) {
  View view(m);
  GlContext own(m, 320, 240, 0, mjFONTSCALE_100);
  GlContext culled(m, 320, 240, 0, mjFONTSCALE_100);
  PlaneCuller culler(m, culled);
  Image a, b;
  int differing = 0, n = 0;
  for (const CameraPose& pose : poses(seed, 24)) {
    view.look(m, pose.at, pose.azimuth, pose.elevation, pose.distance);
    own.make_current();
    mjr_render(own.viewport(), view.scn.get(), own.con());
    own.read_pixels(a);
    culled.make_current();
    culler.cull(*view.scn, Frustum(*view.scn, 320, 240));
    mjr_render(culled.viewport(), view.scn.get(), culled.con());
    culled.read_pixels(b);
    ++n;
    if (a.rgb != b.rgb) {
      ++differing;
      ADD_FAILURE() << "camera " << n << " at (" << pose.at.transpose() << ") azimuth "
                    << pose.azimuth << " elevation " << pose.elevation;
    }
    EXPECT_GT(test::pixel_variance(a), 1.0) << "camera " << n << " shows something";
  }
  EXPECT_EQ(differing, 0) << "of " << n;
}

TEST(PlaneCuller, DrawsTheInfiniteFloorPixelForPixelAsMujoco) {
  expect_same_pixels(test::unicycle_model().get(), 3);
}

TEST(PlaneCuller, DrawsAFiniteTiltedTexturedPlanePixelForPixelAsMujoco) {
  const test::ScratchDir dir;
  expect_same_pixels(finite_plane_model(dir).get(), 5);
}

}  // namespace
}  // namespace skidpad
