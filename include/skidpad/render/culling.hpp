#pragma once
// What the camera cannot see, found before llvmpipe pays for it: the view frustum mjr_render
// sets, and the cells of a plane geom's grid that may show in it. For fast quality only (no
// shadows, no reflections), where a geom or a cell wholly outside the frustum leaves no pixel.
//
// Why the floor: MuJoCo 2.2.2 draws a plane geom from a display list that mjr_makeContext
// compiles once, a grid of quads (per-vertex lighting needs the vertices). An infinite plane
// is mjMAXPLANEGRID^2 = 40,000 quads spanning 2.1 zfar, re-centred under the camera by
// mjv_updateScene, and llvmpipe transforms every vertex of it on the calling thread whatever
// the camera sees: at 640x480 the floor was 21.8M of the 26.6M instructions of mjr_render.

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "skidpad/render/gl_context.hpp"

namespace skidpad {

// The view volume of mjr_render's camera for a width x height viewport (mono: the mean of
// the scene's two eyes, as mjv_averageCamera), world frame, widened by `slack` on every side
// so that float rounding in OpenGL never loses a pixel.
class Frustum {
 public:
  static constexpr double slack = 0.01;  // [m]

  // The planes of glFrustum(centre -+ half width, bottom, top, near, far) seen from the
  // eye's pose, the half width from the viewport's aspect as mjr_render computes it.
  Frustum(const mjvScene& scn, int width, int height);

  // A bounding plane: p is inside when n . p + c >= 0 (|n| = 1, world frame, c [m]).
  struct Plane {
    Eigen::Vector3d n;
    double c;
  };
  const std::array<Plane, 6>& planes() const { return planes_; }

  // Whether a sphere (centre, world frame [m]; radius [m]) may have a point inside.
  bool may_contain(const Eigen::Vector3d& centre, double radius) const;

 private:
  std::array<Plane, 6> planes_;  // left, right, bottom, top, near, far
};

// The grid of quads a plane geom is drawn with, as MuJoCo 2.2.2's mjr_makeContext builds its
// display list: an infinite dimension has mjMAXPLANEGRID cells of (2.1 zfar + 2 sX) /
// mjMAXPLANEGRID, sX = 2 / texrepeat (or 2.1 zfar / (mjMAXPLANEGRID - 2) without one), centred
// on 0; a finite one cells of twice max(size[2], size / (mjMAXPLANEGRID - 2)), an even count,
// plus a padding cell at each end.
struct PlaneGrid {
  std::vector<double> x, y;  // cell edges along the plane's x and y, ascending, plane frame [m]
};

// The grid of m's geom `geom`, which must be a plane.
PlaneGrid plane_grid(const mjModel* m, int geom);

// The cells of one column of a plane's grid, between x edges i and i + 1: y cells [begin, end).
struct CellRange {
  int begin = 0;
  int end = 0;
  bool operator==(const CellRange&) const = default;
};

// Sets `columns` to, per column of `grid`, the cells that may show in `view` when the plane is
// placed as `plane` (its pos and mat, world frame). A cell is left out when its four corners
// lie beyond one bounding plane (by more than Frustum::slack); as the view is convex, what
// is left of a column is one range.
void visible_cells(const PlaneGrid& grid, const mjvGeom& plane, const Frustum& view,
                   std::vector<CellRange>& columns);

// Draws each plane geom of a model with only the cells of its grid in view, the same quads
// in the same order as mjr_makeContext's list, so the same pixels. The plane's own list
// (con()->basePlane + 1 + plane id) only calls one list a column of its grid, and a column's
// list is compiled anew when its cells in view change (compiling all of them each frame
// cost llvmpipe as much as drawing them).
class PlaneCuller {
 public:
  // Takes over the plane lists of `context`, which must have been made from `m`; until the
  // first cull() they draw nothing.
  PlaneCuller(const mjModel* m, GlContext& context);

  // Compiles the columns of each plane geom of `scn` to its cells in `view`.
  void cull(const mjvScene& scn, const Frustum& view);

 private:
  struct Plane {
    PlaneGrid grid;
    unsigned first_column;          // the display list of column 0; the others follow
    std::vector<CellRange> compiled;  // the cells each column's list holds
  };
  GlContext& context_;
  std::vector<Plane> planes_;       // by plane id (mjvGeom::dataid)
  std::vector<CellRange> columns_;  // scratch of cull()
};

}  // namespace skidpad
