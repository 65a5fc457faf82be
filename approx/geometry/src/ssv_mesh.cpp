#include "ssv/geometry/ssv_mesh.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ring_stitching.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/mesh_primitives.h"

namespace ssv {
namespace {

using mesh_detail::addVertex;
using mesh_detail::piecesFor;
using mesh_detail::stitchRings;

/// A rectangle SSV's frame (see meshSSVSurface): centre, unit axes d0, d1, normal n, and the
/// edge lengths.
struct RectFrame {
  Vec3 center, d0, d1, n;
  double l0 = 0.0, l1 = 0.0;

  explicit RectFrame(const RectSSV& s) {
    l0 = s.edge0.norm();
    l1 = s.edge1.norm();
    d0 = l0 > 1e-12 ? Vec3(s.edge0 / l0) : Vec3(Vec3::UnitX());
    d1 = l1 > 1e-12 ? Vec3(s.edge1 / l1) : d0.unitOrthogonal();
    n = d0.cross(d1).normalized();
    d1 = n.cross(d0);
    center = s.origin + 0.5 * (s.edge0 + s.edge1);
  }

  /// The mesh built in the rectangle's local frame (XY plane, normal +Z), placed in the world.
  TriangleMesh place(TriangleMesh local) const {
    Mat3 R;
    R.col(0) = d0;
    R.col(1) = d1;
    R.col(2) = n;
    if (R == Mat3::Identity() && center == Vec3::Zero()) return local;
    for (Vec3& v : local.vertices) v = center + R * v;
    return local;
  }
};

/// The kWatertight rounded slab under construction: the flat-face grids g(i, j) at z = ±r
/// (i = 0..nx, j = 0..ny) and the rings of the rounded sides. The ring layout, counter-clockwise
/// seen from +z, starting at corner (+,−): arc (+,−) θ∈[−π/2,0], edge x=+ (y up), arc (+,+)
/// θ∈[0,π/2], edge y=+ (x down), arc (−,+) θ∈[π/2,π], edge x=− (y down), arc (−,−) θ∈[π,3π/2],
/// edge y=− (x up). A ring of offset ρ has for each slot its position; the face boundary
/// collapses each arc to its corner. `boundary(g)` is the collapsed ring on grid g.
class RoundedSlabMesher {
 public:
  RoundedSlabMesher(double sx, double sy, double radius, int segments)
      : sx_(sx), sy_(sy), q_(std::max(1, segments / 4)), hx_(0.5 * sx), hy_(0.5 * sy) {
    const double step = radius * 0.5 * kPi / q_;  // arc length of one step
    nx_ = piecesFor(sx, step);
    ny_ = piecesFor(sy, step);
  }

  int quarterSteps() const { return q_; }
  TriangleMesh& mesh() { return m; }

  /// A flat-face grid at height z (new vertices, row by row).
  std::vector<int> grid(double z) {
    const int nx = nx_, ny = ny_;
    const double sx = sx_, sy = sy_, hx = hx_, hy = hy_;
    std::vector<int> g((nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        const double x = i == nx ? hx : -hx + sx * i / nx;
        const double y = j == ny ? hy : -hy + sy * j / ny;
        g[j * (nx + 1) + i] = addVertex(m, Vec3(x, y, z));
      }
    }
    return g;
  }

  /// The collapsed ring on grid g: each arc collapsed to its corner.
  std::vector<int> boundary(const std::vector<int>& g) const {
    const int nx = nx_, ny = ny_, q = q_;
    std::vector<int> ring;
    const int ci[4] = {nx, nx, 0, 0}, cj[4] = {0, ny, ny, 0};
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k <= q; ++k) ring.push_back(at(g, ci[c], cj[c]));
      switch (c) {
        case 0:
          for (int j = 1; j < ny; ++j) ring.push_back(at(g, nx, j));
          break;
        case 1:
          for (int i = nx - 1; i >= 1; --i) ring.push_back(at(g, i, ny));
          break;
        case 2:
          for (int j = ny - 1; j >= 1; --j) ring.push_back(at(g, 0, j));
          break;
        case 3:
          for (int i = 1; i < nx; ++i) ring.push_back(at(g, i, 0));
          break;
      }
    }
    return ring;
  }

  /// A ring of offset ρ at height z (new vertices).
  std::vector<int> offsetRing(double rho, double z) {
    const int nx = nx_, ny = ny_, q = q_;
    const double sx = sx_, sy = sy_, hx = hx_, hy = hy_;
    const double cx[4] = {hx, hx, -hx, -hx}, cy[4] = {-hy, hy, hy, -hy};
    const double theta0[4] = {-0.5 * kPi, 0.0, 0.5 * kPi, kPi};
    std::vector<int> ring;
    for (int c = 0; c < 4; ++c) {
      for (int k = 0; k <= q; ++k) {
        const double th = theta0[c] + 0.5 * kPi * k / q;
        // Exact axis-aligned directions at the arc ends keep edge points on the planes.
        double ct = std::cos(th), st = std::sin(th);
        if (k == 0 || k == q) {
          ct = std::round(ct);
          st = std::round(st);
        }
        ring.push_back(addVertex(m, Vec3(cx[c] + rho * ct, cy[c] + rho * st, z)));
      }
      switch (c) {
        case 0:
          for (int j = 1; j < ny; ++j)
            ring.push_back(addVertex(m, Vec3(hx + rho, -hy + sy * j / ny, z)));
          break;
        case 1:
          for (int i = nx - 1; i >= 1; --i)
            ring.push_back(addVertex(m, Vec3(-hx + sx * i / nx, hy + rho, z)));
          break;
        case 2:
          for (int j = ny - 1; j >= 1; --j)
            ring.push_back(addVertex(m, Vec3(-hx - rho, -hy + sy * j / ny, z)));
          break;
        case 3:
          for (int i = 1; i < nx; ++i)
            ring.push_back(addVertex(m, Vec3(-hx + sx * i / nx, -hy - rho, z)));
          break;
      }
    }
    return ring;
  }

  /// The two flat faces' triangles: bottom (normal −z) and top (normal +z).
  void flatFaces(const std::vector<int>& bottom, const std::vector<int>& top) {
    const int nx = nx_, ny = ny_;
    // Bottom face (normal −z): grid quads wound clockwise seen from +z.
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int a = at(bottom, i, j), b = at(bottom, i + 1, j), c = at(bottom, i + 1, j + 1),
                  d = at(bottom, i, j + 1);
        m.triangles.push_back({a, c, b});
        m.triangles.push_back({a, d, c});
      }
    }
    // Top face (normal +z).
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const int a = at(top, i, j), b = at(top, i + 1, j), c = at(top, i + 1, j + 1),
                  d = at(top, i, j + 1);
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
    }
  }

 private:
  int at(const std::vector<int>& g, int i, int j) const { return g[j * (nx_ + 1) + i]; }

  double sx_, sy_;
  int q_;  // steps per quarter arc
  double hx_, hy_;
  int nx_ = 0, ny_ = 0;
  TriangleMesh m;
};

/// kWatertight: the rectangle sx × sy centred in the XY plane swept by `radius`.
TriangleMesh watertightSlab(double sx, double sy, double radius, int segments) {
  SSV_ASSERT(sx > 0.0 && sy > 0.0 && radius > 0.0 && segments >= 4);
  RoundedSlabMesher slab(sx, sy, radius, segments);
  const std::vector<int> bottom = slab.grid(-radius);
  const std::vector<int> top = slab.grid(radius);
  slab.flatFaces(bottom, top);
  TriangleMesh& m = slab.mesh();
  const int q = slab.quarterSteps();
  // Rounded sides: latitude α_k = −π/2 + kπ/(2q), k = 1..2q−1, between the two face boundaries.
  std::vector<int> prev = slab.boundary(bottom);
  for (int k = 1; k < 2 * q; ++k) {
    const double alpha = -0.5 * kPi + kPi * k / (2 * q);
    const bool equator = k == q;
    const double rho = equator ? radius : radius * std::cos(alpha);
    const double z = equator ? 0.0 : radius * std::sin(alpha);
    std::vector<int> ring = slab.offsetRing(rho, z);
    stitchRings(prev, ring, m);
    prev = std::move(ring);
  }
  stitchRings(prev, slab.boundary(top), m);
  return std::move(m);
}

/// kConvexHull: four quarter-sphere grids (one per corner, `rings` latitude steps from pole to
/// pole, `steps` longitude steps per quarter) joined by strips (the half-cylinder sides) and the
/// two flat rectangles, around the rectangle sx × sy centred in the XY plane (normal +Z);
/// 8 + 4·(rings−1)·(steps+1) vertices.
TriangleMesh hullSlab(double sx, double sy, double radius, int rings, int steps) {
  SSV_ASSERT(rings >= 2 && steps >= 1);
  const double hx = 0.5 * sx, hy = 0.5 * sy, r = radius;
  TriangleMesh m;
  const double cx[4] = {hx, -hx, -hx, hx}, cy[4] = {hy, hy, -hy, -hy};
  auto add = [&](const Vec3& p) {
    m.vertices.push_back(p);
    return m.numVertices() - 1;
  };
  int top[4], bottom[4];
  std::vector<int> grid[4];  // (rings - 1) x (steps + 1), row-major
  for (int q = 0; q < 4; ++q) {
    const Vec3 c(cx[q], cy[q], 0.0);
    top[q] = add(c + Vec3(0, 0, r));
    bottom[q] = add(c - Vec3(0, 0, r));
    for (int i = 1; i < rings; ++i) {
      const double th = kPi * i / rings;
      for (int j = 0; j <= steps; ++j) {
        const double ph = 0.5 * kPi * (q + static_cast<double>(j) / steps);
        grid[q].push_back(add(
            c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th))));
      }
    }
  }
  auto V = [&](int q, int i, int j) {
    if (i == 0) return top[q];
    if (i == rings) return bottom[q];
    return grid[q][static_cast<size_t>((i - 1) * (steps + 1) + j)];
  };
  auto quad = [&](int a, int b, int c, int d) {  // a (i,j) b (i+1,j) c (i+1,j+1) d (i,j+1)
    if (b != c) m.triangles.push_back({a, b, c});
    if (a != d) m.triangles.push_back({a, c, d});
  };
  for (int q = 0; q < 4; ++q) {
    const int q2 = (q + 1) % 4;
    for (int i = 0; i < rings; ++i) {
      for (int j = 0; j < steps; ++j)
        quad(V(q, i, j), V(q, i + 1, j), V(q, i + 1, j + 1), V(q, i, j + 1));
      // side strip to the next corner
      const int a = V(q, i, steps), b = V(q, i + 1, steps), c = V(q2, i + 1, 0), d = V(q2, i, 0);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  }
  m.triangles.push_back({top[0], top[1], top[2]});
  m.triangles.push_back({top[0], top[2], top[3]});
  m.triangles.push_back({bottom[0], bottom[2], bottom[1]});
  m.triangles.push_back({bottom[0], bottom[3], bottom[2]});
  return m;
}

/// kShaded capsule around [a,b] (sphere if a == b): rings of latitude from the bottom pole to
/// the top pole; the lower hemisphere is centred at a, the upper at b, the equator duplicated
/// (the cylinder), the seam meridian duplicated.
SSVSurfaceMesh shadedCapsule(const Vec3& a, const Vec3& b, double r, int seg) {
  SSVSurfaceMesh out;
  TriangleMesh& m = out.mesh;
  Vec3 w = b - a;
  if (w.norm() < 1e-12) w = Vec3::UnitZ();
  w.normalize();
  const Vec3 t = std::abs(w.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = w.cross(t).normalized();
  const Vec3 v = w.cross(u);
  const int half = std::max(2, seg / 4);
  // Latitudes: −π/2..0 around a, 0..π/2 around b.
  std::vector<std::pair<double, Vec3>> lats;
  for (int i = 0; i <= half; ++i) lats.push_back({-0.5 * kPi + 0.5 * kPi * i / half, a});
  for (int i = 0; i <= half; ++i) lats.push_back({0.5 * kPi * i / half, b});
  const int rings = static_cast<int>(lats.size());
  for (int i = 0; i < rings; ++i) {
    const double phi = lats[i].first;
    for (int j = 0; j <= seg; ++j) {
      const double th = 2.0 * kPi * (j % seg) / seg;
      const Vec3 n = std::cos(phi) * (std::cos(th) * u + std::sin(th) * v) + std::sin(phi) * w;
      m.vertices.push_back(lats[i].second + r * n);
      out.normals.push_back(n);
    }
  }
  const int stride = seg + 1;
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const int p = i * stride + j, q = p + 1, p2 = p + stride, q2 = q + stride;
      m.triangles.push_back({p, q, q2});
      m.triangles.push_back({p, q2, p2});
    }
  return out;
}

/// kShaded rounded slab: for a direction on the unit sphere the surface point is the core point
/// selected by the direction's signs along d0, d1 plus r times the direction. Each quadrant's
/// azimuths run over [0, π/2] inclusive (the quadrant borders appear twice, once per adjacent
/// corner) and the pole rings outline the flat faces, which are fans from their centres: the
/// straight edges and the flat faces are exact.
SSVSurfaceMesh shadedSlab(const RectSSV& s, int seg) {
  SSVSurfaceMesh out;
  TriangleMesh& m = out.mesh;
  const RectFrame f(s);
  const Vec3 &d0 = f.d0, &d1 = f.d1, &nrm = f.n, &c = f.center;
  const double l0 = f.l0, l1 = f.l1;
  const int q = std::max(2, seg / 4);
  struct Az {
    double th;
    double sx, sy;  // which corner: ±1
  };
  std::vector<Az> az;
  const double sxs[4] = {1, -1, -1, 1}, sys[4] = {1, 1, -1, -1};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i <= q; ++i) az.push_back({0.5 * kPi * (k + double(i) / q), sxs[k], sys[k]});
  // Elevations φ from −π/2 to π/2; the φ = ±π/2 rings are the outlines of the flat faces.
  std::vector<double> el;
  for (int i = 0; i <= 2 * q; ++i) el.push_back(-0.5 * kPi + kPi * i / (2 * q));
  const int na = static_cast<int>(az.size());
  for (double phi : el)
    for (const Az& a : az) {
      const Vec3 n =
          std::cos(phi) * (std::cos(a.th) * d0 + std::sin(a.th) * d1) + std::sin(phi) * nrm;
      const Vec3 corner = c + a.sx * 0.5 * l0 * d0 + a.sy * 0.5 * l1 * d1;
      m.vertices.push_back(corner + s.radius * n);
      out.normals.push_back(n);
    }
  const int ne = static_cast<int>(el.size());
  for (int i = 0; i + 1 < ne; ++i)
    for (int j = 0; j < na; ++j) {
      const int jn = (j + 1) % na;
      const int p = i * na + j, p1 = i * na + jn, p2 = (i + 1) * na + j, p3 = (i + 1) * na + jn;
      m.triangles.push_back({p, p1, p3});
      m.triangles.push_back({p, p3, p2});
    }
  const int bottom = m.numVertices();
  m.vertices.push_back(c - s.radius * nrm);
  out.normals.push_back(-nrm);
  m.vertices.push_back(c + s.radius * nrm);
  out.normals.push_back(nrm);
  const int topRing = (ne - 1) * na;
  for (int j = 0; j < na; ++j) {
    const int jn = (j + 1) % na;
    m.triangles.push_back({bottom, jn, j});
    m.triangles.push_back({bottom + 1, topRing + j, topRing + jn});
  }
  return out;
}

SSVSurfaceMesh shaded(const SSV& ssv, int segments) {
  const int seg = std::max(8, segments);
  if (const auto* p = std::get_if<PointSSV>(&ssv))
    return shadedCapsule(p->center, p->center, p->radius, seg);
  if (const auto* l = std::get_if<LineSSV>(&ssv)) return shadedCapsule(l->a, l->b, l->radius, seg);
  return shadedSlab(std::get<RectSSV>(ssv), seg);
}

}  // namespace

SSVSurfaceMesh meshSSVSurface(const SSV& ssv, const SSVMeshDetail& detail) {
  if (detail.layout == SSVMeshLayout::kShaded) return shaded(ssv, detail.segments);
  SSVSurfaceMesh out;
  if (const auto* p = std::get_if<PointSSV>(&ssv)) {
    out.mesh = makeCapsule(p->center, p->center, p->radius, detail.segments, detail.rings);
  } else if (const auto* l = std::get_if<LineSSV>(&ssv)) {
    out.mesh = makeCapsule(l->a, l->b, l->radius, detail.segments, detail.rings);
  } else {
    const auto& r = std::get<RectSSV>(ssv);
    const RectFrame f(r);
    out.mesh = f.place(detail.layout == SSVMeshLayout::kConvexHull
                           ? hullSlab(f.l0, f.l1, r.radius, 2 * detail.rings, detail.segments / 4)
                           : watertightSlab(f.l0, f.l1, r.radius, detail.segments));
  }
  return out;
}

}  // namespace ssv
