// Closest-point transform by scan conversion of characteristic polyhedra. See
// closest_point_transform.h.
#include "closest_point_transform.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "half_edges.h"
#include "large_buffer.h"
#include "parallel_invoke.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/triangle_bvh.h"
#include "ssv/geometry/assert.h"

namespace ssv::approx::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Half-space n·x ≤ d.
struct Plane {
  Vec3 n;
  double d;
};

/// One characteristic polyhedron (built, scanned, then rebuilt in place for the next feature):
/// its half-spaces, points whose convex hull holds it (for the slice ranges), the triangles
/// evaluated in its cells and its feature (for the skip test).
struct Polyhedron {
  int kind = 0;  // 0 face, 1 edge (fa–fb), 2 vertex (fa)
  Vec3 fa = Vec3::Zero(), fb = Vec3::Zero();
  std::vector<Plane> planes;
  std::vector<Vec3> hull;
  std::vector<int> cands;
  double zlo = kInf, zhi = -kInf;
  double margin = 0.0;  // enlargement of every half-space (mesh units)

  void reset(int featureKind) {
    kind = featureKind;
    planes.clear();
    hull.clear();
    cands.clear();
    zlo = kInf;
    zhi = -kInf;
  }
  void plane(const Vec3& n, double d) { planes.push_back({n, d + margin * n.norm()}); }
  void point(const Vec3& x) {
    hull.push_back(x);
    zlo = std::min(zlo, x.z());
    zhi = std::max(zhi, x.z());
  }
  void cand(int t) { cands.push_back(t); }
  // The 8 corners of the box lo..hi (a hull for a polyhedron whose own hull is unbounded).
  void box(const Vec3& lo, const Vec3& hi) {
    for (int c = 0; c < 8; ++c)
      point(Vec3(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z()));
  }
};

// Per interior cell an upper bound of its centre's distance to the surface, in cells: the
// distance to the nearest exterior cell centre along the three axes (the segment to it
// crosses the surface).
std::vector<std::uint16_t> depthBounds(const GridSpec& g,
                                       const std::vector<std::int32_t>& interiorIndex,
                                       int interiorCount, int threads) {
  const int n[3] = {g.nx, g.ny, g.nz};
  constexpr int kMax = std::numeric_limits<std::uint16_t>::max();
  std::vector<std::uint16_t> run(static_cast<std::size_t>(interiorCount), std::uint16_t(kMax));
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    // Rows along the axis are independent: one plane of rows (fixed c[a2]) per task.
    parallelRows(n[a2], threads, [&](int r2) {
      std::vector<int> fwd(static_cast<std::size_t>(n[axis]));
      int c[3];
      c[a2] = r2;
      for (c[a1] = 0; c[a1] < n[a1]; ++c[a1]) {
        // Two sweeps along the axis: cells since the last exterior cell in each direction.
        int since = kMax;
        for (c[axis] = 0; c[axis] < n[axis]; ++c[axis]) {
          const bool in = interiorIndex[std::size_t(g.index(c[0], c[1], c[2]))] >= 0;
          since = in ? std::min(since + 1, kMax) : 0;
          fwd[std::size_t(c[axis])] = since;
        }
        since = kMax;
        for (c[axis] = n[axis] - 1; c[axis] >= 0; --c[axis]) {
          const std::int32_t id = interiorIndex[std::size_t(g.index(c[0], c[1], c[2]))];
          since = id >= 0 ? std::min(since + 1, kMax) : 0;
          if (id < 0) continue;
          const int m = std::min({int(run[std::size_t(id)]), since, fwd[std::size_t(c[axis])]});
          run[std::size_t(id)] = std::uint16_t(m);
        }
      }
    });
  }
  return run;
}

/// The preconditions: every triangle proper and not a sliver (twice its area above 1e-10 × its
/// longest edge², finite), every undirected edge in exactly two triangles, once in each
/// direction. Fills the unit normals; false outside the preconditions.
bool checkPreconditions(const TriangleMesh& mesh, const std::vector<HalfEdge>& he,
                        std::vector<Vec3>* normal) {
  const int T = mesh.numTriangles();
  const auto& V = mesh.vertices;
  auto vtx = [&](int t, int k) -> const Vec3& {
    return V[std::size_t(mesh.triangles[std::size_t(t)][std::size_t(k)])];
  };
  normal->resize(static_cast<std::size_t>(T));
  for (int t = 0; t < T; ++t) {
    const Vec3 cr = (vtx(t, 1) - vtx(t, 0)).cross(vtx(t, 2) - vtx(t, 0));
    const double len = cr.norm();
    // Slivers too: their normal, hence their prism, would be rounding.
    const double e2 =
        std::max({(vtx(t, 1) - vtx(t, 0)).squaredNorm(), (vtx(t, 2) - vtx(t, 1)).squaredNorm(),
                  (vtx(t, 0) - vtx(t, 2)).squaredNorm()});
    if (!(len > 1e-10 * e2) || !std::isfinite(len)) return false;
    (*normal)[std::size_t(t)] = cr / len;
  }
  for (const auto& tr : mesh.triangles)
    if (tr[0] == tr[1] || tr[1] == tr[2] || tr[2] == tr[0]) return false;
  for (std::size_t i = 0; i < he.size(); i += 2) {
    if (i + 1 >= he.size() || he[i].lo != he[i + 1].lo || he[i].hi != he[i + 1].hi ||
        he[i].forward == he[i + 1].forward ||
        (i + 2 < he.size() && he[i + 2].lo == he[i].lo && he[i + 2].hi == he[i].hi))
      return false;
  }
  return true;
}

/// Builds the characteristic polyhedron of feature `it` (faces 0..T−1, then edges, then
/// vertices). The builders fill P and return 1, or return 2 for a feature without a
/// polyhedron, or 0 outside the preconditions. `depth[k]` < 0: compute the reach (and store
/// it), else use it.
class PolyhedronBuilder {
 public:
  PolyhedronBuilder(const TriangleMesh& mesh, const GridSpec& g,
                    const std::vector<std::int32_t>& interiorIndex,
                    const std::vector<std::uint16_t>& bound, const std::vector<Vec3>& normal,
                    const std::vector<HalfEdge>& he)
      : mesh_(mesh),
        V_(mesh.vertices),
        g_(g),
        interiorIndex_(interiorIndex),
        bound_(bound),
        normal_(normal),
        he_(he),
        h_(g.cellSize),
        T_(mesh.numTriangles()),
        E_(int(he.size() / 2)) {
    for (std::uint16_t b : bound) D_ = std::max(D_, double(b) * h_);
    D_ += h_;
    const Aabb box = mesh.bounds();
    const double scale = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff()) +
                         box.extent().maxCoeff();
    margin_ = 1e-9 * scale;
    // Vertex → incident triangles (CSR).
    const int nv = int(V_.size());
    start_.assign(static_cast<std::size_t>(nv) + 1, 0);
    for (const auto& tr : mesh.triangles)
      for (int v : tr) ++start_[std::size_t(v) + 1];
    for (int v = 0; v < nv; ++v) start_[std::size_t(v) + 1] += start_[std::size_t(v)];
    inc_.resize(static_cast<std::size_t>(start_[std::size_t(nv)]));
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int t = 0; t < T_; ++t)
      for (int v : mesh.triangles[std::size_t(t)]) inc_[std::size_t(fill[std::size_t(v)]++)] = t;
  }

  /// Per worker, reused from feature to feature.
  struct Scratch {
    Polyhedron P;
    std::vector<int> nbr;
    std::vector<Vec3> dirs, rays;
  };

  int items() const { return T_ + E_ + int(V_.size()); }
  double margin() const { return margin_; }
  const Vec3& vtx(int t, int k) const {
    return V_[std::size_t(mesh_.triangles[std::size_t(t)][std::size_t(k)])];
  }

  int build(Scratch& S, int it, double* depth) const {
    S.P.margin = margin_;
    if (it < T_) return addFace(S.P, it, depth);
    if (it < T_ + E_) return addEdge(S.P, 2 * std::size_t(it - T_), depth);
    return addVertex(S.P, it - T_ - E_, depth, S.nbr, S.dirs, S.rays);
  }

 private:
  /// How deep a feature's polyhedron must reach: its points at depth t (along `dir` from x0)
  /// lie within lateral0 + slope·t of x0 + t·dir and are at least t from the feature; a point
  /// y whose closest point is on the feature has distance d(y) ≥ t, while d(y) ≤ U(c) + |y − c|
  /// for any cell centre c with bound U(c). So once U(c) + lateral0 + slope·t + |x − c| < t at
  /// the cell c nearest x = x0 + t·dir, the cross-section at depth t holds no such point, nor
  /// does any deeper one (the segment from a point to its closest point stays in the region).
  double reach(const Vec3& x0, const Vec3& dir, double lateral0, double slope) const {
    const double cornerSlack = 0.5 * std::sqrt(3.0) * h_;
    for (double t = h_; t < D_; t += h_) {
      const Vec3 u = (x0 + t * dir - g_.origin) / h_;
      const int i = int(std::floor(u.x())), j = int(std::floor(u.y())), k = int(std::floor(u.z()));
      double U = 0.0;  // outside the grid: exterior
      if (i >= 0 && j >= 0 && k >= 0 && i < g_.nx && j < g_.ny && k < g_.nz)
        if (const std::int32_t id = interiorIndex_[std::size_t(g_.index(i, j, k))]; id >= 0)
          U = double(bound_[std::size_t(id)]) * h_;
      if (U + lateral0 + slope * t + cornerSlack < t) return t;
    }
    return D_;
  }

  /// Faces: prisms on both sides of the triangles.
  int addFace(Polyhedron& P, int t, double* depth) const {
    const Vec3& a = vtx(t, 0);
    const Vec3& b = vtx(t, 1);
    const Vec3& c = vtx(t, 2);
    const Vec3& n = normal_[std::size_t(t)];
    const Vec3 m0 = (a + b + c) / 3.0;
    const double r0 = std::sqrt(
        std::max({(a - m0).squaredNorm(), (b - m0).squaredNorm(), (c - m0).squaredNorm()}));
    // Both sides: with self-intersections an interior point can face a triangle's outer side
    // (for a clean closed mesh the outer prism stops within a cell or two).
    if (depth[0] < 0.0) depth[0] = reach(m0, -n, r0, 0.0);
    if (depth[1] < 0.0) depth[1] = reach(m0, n, r0, 0.0);
    const double Din = depth[0], Dout = depth[1];
    P.reset(0);
    P.plane(n, n.dot(a) + Dout);
    P.plane(-n, -n.dot(a) + Din);
    const Vec3* corner[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = *corner[k];
      const Vec3& q = *corner[(k + 1) % 3];
      const Vec3 m = n.cross(q - p).normalized();  // in-plane, into the triangle
      P.plane(-m, -m.dot(p));
    }
    for (const Vec3* p : corner) P.point(*p + Dout * n);
    for (const Vec3* p : corner) P.point(*p - Din * n);
    P.cand(t);
    return 1;
  }

  /// Non-flat edges: wedges.
  int addEdge(Polyhedron& P, std::size_t i, double* depth) const {
    const HalfEdge& h1 = he_[i].forward ? he_[i] : he_[i + 1];  // the triangle running lo → hi
    const HalfEdge& h2 = he_[i].forward ? he_[i + 1] : he_[i];
    const int t1 = h1.tri, t2 = h2.tri;
    const Vec3& u = V_[std::size_t(h1.lo)];
    const Vec3& v = V_[std::size_t(h1.hi)];
    const Vec3 e = (v - u).normalized();
    const Vec3& w1 = vtx(t1, (h1.k + 2) % 3);
    const Vec3& w2 = vtx(t2, (h2.k + 2) % 3);
    Vec3 g1 = (w1 - u) - (w1 - u).dot(e) * e;
    Vec3 g2 = (w2 - u) - (w2 - u).dot(e) * e;
    if (!(g1.norm() > 0.0) || !(g2.norm() > 0.0)) return 0;
    g1.normalize();
    g2.normalize();
    if (!((g1 + g2).norm() > 1e-9)) return 2;  // flat: the faces' prisms meet there
    // The wedge {d ⊥ e : d·g1 ≤ 0, d·g2 ≤ 0} (the points whose closest points on both faces lie
    // on the edge) is the cone of its boundary rays r1 ⊥ g1, r2 ⊥ g2: inside the solid at a
    // reflex edge, outside at a convex one (kept for self-intersecting meshes; its reach then
    // ends within a cell or two).
    Vec3 r1 = e.cross(g1), r2 = e.cross(g2);
    if (r1.dot(g2) > 0.0) r1 = -r1;
    if (r2.dot(g1) > 0.0) r2 = -r2;
    P.reset(1);
    P.fa = u;
    P.fb = v;
    P.plane(g1, g1.dot(u));
    P.plane(g2, g2.dot(u));
    P.plane(-e, -e.dot(u));
    P.plane(e, e.dot(v));
    const Vec3 sum = r1 + r2;
    const double sl = sum.norm();
    const double cosHalf = 0.5 * sl;
    if (cosHalf >= 0.05) {
      const Vec3 w = sum / sl;
      const double tanHalf = std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf)) / cosHalf;
      if (depth[0] < 0.0) depth[0] = reach(0.5 * (u + v), w, 0.5 * (v - u).norm(), tanHalf);
      const double De = depth[0];
      P.plane(w, w.dot(u) + De);
      const double sc = De / cosHalf;
      for (const Vec3* p : {&u, &v}) {
        P.point(*p);
        P.point(*p + sc * r1);
        P.point(*p + sc * r2);
      }
    } else {
      P.box(u.cwiseMin(v) - Vec3::Constant(D_), u.cwiseMax(v) + Vec3::Constant(D_));
    }
    P.cand(t1);
    P.cand(t2);
    return 1;
  }

  /// Vertices: cones of the points for which the vertex is the closest point of every
  /// incident triangle (empty or flat for convex and flat vertices, which are skipped).
  int addVertex(Polyhedron& P, int vi, double* depth, std::vector<int>& nbr,
                std::vector<Vec3>& dirs, std::vector<Vec3>& rays) const {
    const int b = start_[std::size_t(vi)], en = start_[std::size_t(vi) + 1];
    if (b == en) return 2;
    const Vec3& v = V_[std::size_t(vi)];
    nbr.clear();
    for (int s2 = b; s2 < en; ++s2)
      for (int w : mesh_.triangles[std::size_t(inc_[std::size_t(s2)])])
        if (w != vi) nbr.push_back(w);
    std::sort(nbr.begin(), nbr.end());
    nbr.erase(std::unique(nbr.begin(), nbr.end()), nbr.end());
    dirs.clear();
    for (int w : nbr) dirs.push_back((V_[std::size_t(w)] - v).normalized());
    rays.clear();
    for (std::size_t i = 0; i < dirs.size(); ++i)
      for (std::size_t j = i + 1; j < dirs.size(); ++j) {
        const Vec3 r = dirs[i].cross(dirs[j]);
        const double rn = r.norm();
        if (!(rn > 1e-12)) continue;
        for (double sign : {1.0, -1.0}) {
          const Vec3 rho = (sign / rn) * r;
          bool ok = true;
          for (std::size_t m = 0; m < dirs.size() && ok; ++m) ok = rho.dot(dirs[m]) <= 1e-9;
          if (ok) rays.push_back(rho);
        }
      }
    if (rays.size() < 3) return 2;  // empty, a ray or flat: no interior of its own
    Vec3 wsum = Vec3::Zero();
    for (const Vec3& r : rays) wsum += r;
    double minCos = 0.0;
    Vec3 w = Vec3::Zero();
    if (wsum.norm() > 1e-9) {
      w = wsum.normalized();
      minCos = kInf;
      for (const Vec3& r : rays) minCos = std::min(minCos, r.dot(w));
    }
    P.reset(2);
    P.fa = v;
    for (const Vec3& d : dirs) P.plane(d, d.dot(v));
    if (minCos >= 0.05) {
      const double tanMax = std::sqrt(std::max(0.0, 1.0 - minCos * minCos)) / minCos;
      if (depth[0] < 0.0) depth[0] = reach(v, w, 0.0, tanMax);
      const double Dv = depth[0];
      P.plane(w, w.dot(v) + Dv);
      P.point(v);
      for (const Vec3& r : rays) P.point(v + (Dv / r.dot(w)) * r);
    } else {
      P.box(v - Vec3::Constant(D_), v + Vec3::Constant(D_));
    }
    for (int s2 = b; s2 < en; ++s2) P.cand(inc_[std::size_t(s2)]);
    return 1;
  }

  const TriangleMesh& mesh_;
  const std::vector<Vec3>& V_;
  const GridSpec& g_;
  const std::vector<std::int32_t>& interiorIndex_;
  const std::vector<std::uint16_t>& bound_;
  const std::vector<Vec3>& normal_;
  const std::vector<HalfEdge>& he_;
  const double h_;
  const int T_, E_;
  double D_ = 0.0;  // bounds every interior cell's distance
  double margin_ = 0.0;
  std::vector<int> start_, inc_;
};

/// The y-range of the polyhedron's slice at height z: over all pairs of hull points (the
/// hull's edges are among them and the other segments lie inside it). Empty: ylo > yhi.
void sliceYRange(const Polyhedron& poly, double z, double pad, double* ylo, double* yhi) {
  const Vec3* H = poly.hull.data();
  const int hulls = int(poly.hull.size());
  *ylo = kInf;
  *yhi = -kInf;
  for (int a = 0; a < hulls; ++a) {
    const Vec3& p = H[a];
    if (std::abs(p.z() - z) <= pad) {
      *ylo = std::min(*ylo, p.y());
      *yhi = std::max(*yhi, p.y());
    }
    for (int b = a + 1; b < hulls; ++b) {
      const Vec3& q = H[b];
      if ((p.z() - z) * (q.z() - z) >= 0.0) continue;
      const double y = p.y() + (z - p.z()) / (q.z() - p.z()) * (q.y() - p.y());
      *ylo = std::min(*ylo, y);
      *yhi = std::max(*yhi, y);
    }
  }
}

/// The x-interval of the polyhedron's planes on the line (·, y, z). False when empty.
bool rowXRange(const Polyhedron& poly, double y, double z, double* xlo, double* xhi) {
  *xlo = -kInf;
  *xhi = kInf;
  for (const Plane& pl : poly.planes) {
    const double rhs = pl.d - pl.n.y() * y - pl.n.z() * z;
    if (pl.n.x() > 0.0)
      *xhi = std::min(*xhi, rhs / pl.n.x());
    else if (pl.n.x() < 0.0)
      *xlo = std::max(*xlo, rhs / pl.n.x());
    else if (rhs < 0.0)
      return false;
  }
  return *xlo <= *xhi;
}

/// Scans one polyhedron over the cells of z-layers [k0, k1): every interior cell centre
/// inside it takes the nearest of its candidate triangles where that is nearer (ties to the
/// smaller index) than what the cell has.
void scanPolyhedron(const PolyhedronBuilder& builder, const Polyhedron& poly, const GridSpec& g,
                    const std::vector<std::int32_t>& interiorIndex, int k0, int k1, double pad,
                    const ClosestPointOutput& out) {
  const double h = g.cellSize;
  auto vtx = [&](int t, int k) -> const Vec3& { return builder.vtx(t, k); };
  const int* C = poly.cands.data();
  const int cands = int(poly.cands.size());
  const int ka = std::max(k0, int(std::ceil((poly.zlo - pad - g.origin.z()) / h - 0.5)));
  const int kb = std::min(k1 - 1, int(std::floor((poly.zhi + pad - g.origin.z()) / h - 0.5)));
  for (int k = ka; k <= kb; ++k) {
    const double z = g.origin.z() + (k + 0.5) * h;
    double ylo, yhi;
    sliceYRange(poly, z, pad, &ylo, &yhi);
    if (!(ylo <= yhi)) continue;
    const int ja = std::max(0, int(std::ceil((ylo - pad - g.origin.y()) / h - 0.5)));
    const int jb = std::min(g.ny - 1, int(std::floor((yhi + pad - g.origin.y()) / h - 0.5)));
    for (int j = ja; j <= jb; ++j) {
      const double y = g.origin.y() + (j + 0.5) * h;
      double xlo, xhi;
      if (!rowXRange(poly, y, z, &xlo, &xhi)) continue;
      const double ia = std::max(0.0, std::ceil((xlo - g.origin.x()) / h - 0.5));
      const double ib = std::min(double(g.nx - 1), std::floor((xhi - g.origin.x()) / h - 0.5));
      if (!(ia <= ib)) continue;
      for (int i = int(ia); i <= int(ib); ++i) {
        const std::int32_t id = interiorIndex[std::size_t(g.index(i, j, k))];
        if (id < 0) continue;
        const Vec3 p = g.center(i, j, k);
        double& best = out.distanceSquared[id];
        std::int32_t& bt = out.triangle[id];
        // Edges and vertices come after all faces (items in order): if the feature itself
        // is farther than the best face, no point of it is the closest point (with room
        // for rounding: a tie must still be evaluated).
        if (poly.kind == 1) {
          const Vec3 w = p - poly.fa, e = poly.fb - poly.fa;
          const double s2 = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
          if ((w - s2 * e).squaredNorm() > best * (1.0 + 1e-9)) continue;
        } else if (poly.kind == 2) {
          if ((p - poly.fa).squaredNorm() > best * (1.0 + 1e-9)) continue;
        }
        for (int c = 0; c < cands; ++c) {
          const int t = C[c];
          if (t == bt) continue;
          const Vec3 q = closestPointOnTriangle(p, vtx(t, 0), vtx(t, 1), vtx(t, 2));
          const double d2 = (q - p).squaredNorm();
          if (d2 < best || (d2 == best && t < bt)) {
            best = d2;
            bt = t;
            out.point[id] = q;
          }
        }
      }
    }
  }
}

}  // namespace

bool scanConvertClosestPoints(const TriangleMesh& mesh, const GridSpec& g,
                              const std::vector<std::int32_t>& interiorIndex, int interiorCount,
                              int threads, const ClosestPointOutput& out) {
  const int T = mesh.numTriangles();
  if (T == 0 || interiorCount == 0) return false;
  std::vector<Vec3> normal;
  std::vector<HalfEdge> he;
  bool proper = false;
  std::vector<std::uint16_t> bound;
  // The edge pairing (serial) beside the depth bounds (parallel): independent steps.
  parallelInvoke(
      threads,
      [&] {
        he = sortedHalfEdges(mesh);
        proper = checkPreconditions(mesh, he, &normal);
      },
      [&] { bound = depthBounds(g, interiorIndex, interiorCount, threads); });
  if (!proper) return false;
  const PolyhedronBuilder builder(mesh, g, interiorIndex, bound, normal, he);
  // Every feature once: its depth and z-range (the polyhedra themselves are rebuilt where
  // they are scanned: storing them costs more in memory traffic than building them twice).
  const int items = builder.items();
  using Scratch = PolyhedronBuilder::Scratch;
  std::vector<double> depth = largeVector<double>(2 * static_cast<std::size_t>(items), -1.0);
  std::vector<float> zlo(static_cast<std::size_t>(items)), zhi(static_cast<std::size_t>(items));
  std::vector<char> state(static_cast<std::size_t>(items), 0);
  parallelRanges(items, 4096, threads, [&](int, int begin, int end) {
    Scratch S;
    for (int it = begin; it < end; ++it) {
      const int st = builder.build(S, it, &depth[2 * std::size_t(it)]);
      state[std::size_t(it)] = char(st);
      if (st == 1) {  // z-range rounded outward to float
        zlo[std::size_t(it)] =
            std::nextafter(float(S.P.zlo), -std::numeric_limits<float>::infinity());
        zhi[std::size_t(it)] =
            std::nextafter(float(S.P.zhi), std::numeric_limits<float>::infinity());
      }
    }
  });
  for (char st : state)
    if (st == 0) return false;
  // Scan conversion, z-bands in parallel (a band writes only its own cells).
  std::fill(out.distanceSquared, out.distanceSquared + interiorCount, kInf);
  std::fill(out.triangle, out.triangle + interiorCount, -1);
  const double h = g.cellSize;
  const double pad = builder.margin();
  const int bands = std::min(g.nz, 4 * workerCount(threads));
  parallelRows(bands, threads, [&](int band) {
    const int k0 = int(std::int64_t(g.nz) * band / bands);
    const int k1 = int(std::int64_t(g.nz) * (band + 1) / bands);
    const double bz0 = g.origin.z() + (k0 + 0.5) * h - pad;
    const double bz1 = g.origin.z() + (k1 - 0.5) * h + pad;
    Scratch S;
    for (int it = 0; it < items; ++it) {
      if (state[std::size_t(it)] != 1 || double(zhi[std::size_t(it)]) < bz0 ||
          double(zlo[std::size_t(it)]) > bz1)
        continue;
      double dep[2] = {depth[2 * std::size_t(it)], depth[2 * std::size_t(it) + 1]};
      builder.build(S, it, dep);
      scanPolyhedron(builder, S.P, g, interiorIndex, k0, k1, pad, out);
    }
  });
  return true;
}

}  // namespace ssv::approx::detail
