#include "skidpad/render/culling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <span>
#include <string>

namespace skidpad {

Frustum::Frustum(const mjvScene& scn, int width, int height) {
  const mjvGLCamera cam = mjv_averageCamera(&scn.camera[0], &scn.camera[1]);
  const Eigen::Vector3d eye(cam.pos[0], cam.pos[1], cam.pos[2]);  // world [m]
  // The eye's axes as mjr_lookAt makes them: s right, u up, f forward (world frame).
  const Eigen::Vector3d f = Eigen::Vector3d(cam.forward[0], cam.forward[1], cam.forward[2]).normalized();
  const Eigen::Vector3d up(cam.up[0], cam.up[1], cam.up[2]);
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f).normalized();

  const double half_width = 0.5 * width / height * (cam.frustum_top - cam.frustum_bottom);
  const double l = cam.frustum_center - half_width, r = cam.frustum_center + half_width;
  const double b = cam.frustum_bottom, t = cam.frustum_top;
  const double n = cam.frustum_near, far = cam.frustum_far;  // [m] along f
  // Inside when a . (x, y, z) + c >= 0 in eye coordinates (x along s, y along u, z along f).
  const std::array<std::pair<Eigen::Vector3d, double>, 6> eye_planes = {{
      {{n, 0.0, -l}, 0.0},   // left: x / z >= l / n
      {{-n, 0.0, r}, 0.0},   // right
      {{0.0, n, -b}, 0.0},   // bottom
      {{0.0, -n, t}, 0.0},   // top
      {{0.0, 0.0, 1.0}, -n},   // near
      {{0.0, 0.0, -1.0}, far},  // far
  }};
  for (std::size_t k = 0; k < planes_.size(); ++k) {
    const auto& [a, c] = eye_planes[k];
    const double norm = a.norm();
    const Eigen::Vector3d normal = (a.x() * s + a.y() * u + a.z() * f) / norm;  // world
    planes_[k] = {normal, c / norm - normal.dot(eye) + slack};
  }
}

bool Frustum::may_contain(const Eigen::Vector3d& centre, double radius) const {
  return std::all_of(planes_.begin(), planes_.end(), [&](const Plane& p) {
    return p.n.dot(centre) + p.c >= -radius;
  });
}

PlaneGrid plane_grid(const mjModel* m, int geom) {
  if (geom < 0 || geom >= m->ngeom || m->geom_type[geom] != mjGEOM_PLANE)
    throw std::invalid_argument("plane_grid: geom " + std::to_string(geom) + " is not a plane");
  // Written in MuJoCo's own arithmetic (double, float where the model's fields are float), so
  // that the edges, and the quads drawn from them, are bit for bit mjr_makeContext's.
  const mjtNum zfar = m->vis.map.zfar * m->stat.extent;
  const int matid = m->geom_matid[geom];
  PlaneGrid grid;
  for (int k = 0; k < 2; ++k) {
    std::vector<double>& edges = k == 0 ? grid.x : grid.y;
    const mjtNum size = m->geom_size[3 * geom + k];  // half-length [m]
    if (size > 0) {
      const mjtNum spacing = std::max(m->geom_size[3 * geom + 2], size / (mjMAXPLANEGRID - 2));
      int cells = static_cast<int>(std::floor(size / std::max(mjMINVAL, spacing)));
      cells -= cells % 2;
      const mjtNum pad = size - cells * spacing;
      cells += 2;
      edges.resize(cells + 1);
      for (int x = 0; x < cells; ++x) {
        const mjtNum left = x == 0 ? -size : -size + pad + (x - 1) * spacing * 2;
        const mjtNum right = x == 0 ? left + pad : left + (x == cells - 1 ? pad : spacing * 2);
        edges[x] = left;
        edges[x + 1] = std::max(left, right);
      }
    } else {
      const mjtNum step = matid >= 0 && m->mat_texrepeat[2 * matid + k] > 0
                              ? 2 / m->mat_texrepeat[2 * matid + k]  // float, as in MuJoCo
                              : 2.1 * zfar / (mjMAXPLANEGRID - 2);
      const mjtNum d = (2.1 * zfar + 2 * step) / mjMAXPLANEGRID;
      edges.resize(mjMAXPLANEGRID + 1);
      for (int x = 0; x <= mjMAXPLANEGRID; ++x) edges[x] = d * x - d * (mjMAXPLANEGRID / 2);
    }
  }
  return grid;
}

void visible_cells(const PlaneGrid& grid, const mjvGeom& plane, const Frustum& view,
                   std::vector<CellRange>& columns) {
  const int nx = static_cast<int>(grid.x.size()) - 1, ny = static_cast<int>(grid.y.size()) - 1;
  columns.assign(static_cast<std::size_t>(std::max(nx, 0)), CellRange{0, std::max(ny, 0)});
  // Bounding plane k's signed distance at the plane's point (x, y) is (a x + c) + b y, world =
  // pos + mat (x, y, 0). Over a cell's corners its largest value is the sum of the largest of
  // each term: rounding is monotonic, so this is the corners' own test, without the corners.
  const Eigen::Vector3d pos(plane.pos[0], plane.pos[1], plane.pos[2]);
  const Eigen::Vector3d ex(plane.mat[0], plane.mat[3], plane.mat[6]);  // the plane's x, world
  const Eigen::Vector3d ey(plane.mat[1], plane.mat[4], plane.mat[7]);
  for (const Frustum::Plane& p : view.planes()) {
    const double c = p.n.dot(pos) + p.c, a = p.n.dot(ex), b = p.n.dot(ey);
    const auto reach = [&](int j) { return std::max(b * grid.y[j], b * grid.y[j + 1]); };
    for (int i = 0; i < nx; ++i) {
      CellRange& cells = columns[i];
      if (cells.begin >= cells.end) continue;
      const double ax = std::max(a * grid.x[i] + c, a * grid.x[i + 1] + c);
      const auto shows = [&](int j) { return ax + reach(j) >= 0.0; };
      // reach(j) is monotonic in j, so the cells that show are a prefix or a suffix.
      int lo = cells.begin, hi = cells.end;
      if (b >= 0.0) {  // a suffix: the first that shows
        while (lo < hi) {
          const int mid = lo + (hi - lo) / 2;
          shows(mid) ? hi = mid : lo = mid + 1;
        }
        cells.begin = lo;
      } else {  // a prefix: one past the last that shows
        while (lo < hi) {
          const int mid = lo + (hi - lo) / 2;
          shows(mid) ? lo = mid + 1 : hi = mid;
        }
        cells.end = lo;
      }
      if (cells.begin >= cells.end) cells = {};
    }
  }
}

PlaneCuller::PlaneCuller(const mjModel* m, GlContext& context) : context_(context) {
  context_.make_current();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE) continue;
    Plane plane{plane_grid(m, g), 0, {}};
    const int columns = static_cast<int>(plane.grid.x.size()) - 1;
    plane.first_column = context_.gen_lists(columns);
    for (int i = 0; i < columns; ++i) {
      context_.compile_plane_column(plane.first_column + static_cast<unsigned>(i), 0.0, 0.0, {});
    }
    plane.compiled.assign(static_cast<std::size_t>(columns), CellRange{});
    const auto id = static_cast<unsigned>(planes_.size());
    context_.compile_calls(context_.con()->basePlane + 1 + id, plane.first_column, columns);
    planes_.push_back(std::move(plane));
  }
}

void PlaneCuller::cull(const mjvScene& scn, const Frustum& view) {
  for (int g = 0; g < scn.ngeom; ++g) {
    const mjvGeom& geom = scn.geoms[g];
    if (geom.type != mjGEOM_PLANE || geom.objtype != mjOBJ_GEOM || geom.dataid < 0) continue;
    Plane& plane = planes_.at(static_cast<std::size_t>(geom.dataid));
    visible_cells(plane.grid, geom, view, columns_);
    const std::span<const double> y(plane.grid.y);
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const CellRange cells = columns_[i];
      if (cells == plane.compiled[i]) continue;
      context_.compile_plane_column(
          plane.first_column + static_cast<unsigned>(i), plane.grid.x[i], plane.grid.x[i + 1],
          cells.end > cells.begin ? y.subspan(cells.begin, cells.end - cells.begin + 1) : y.first(0));
      plane.compiled[i] = cells;
    }
  }
}

}  // namespace skidpad
