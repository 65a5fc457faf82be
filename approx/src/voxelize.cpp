#include "ssv/approx/voxelize.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <variant>

#include "large_buffer.h"
#include "ssv/approx/parallel.h"
#include "ssv/approx/winding_number.h"
#include "ssv/geometry/assert.h"
#include "ssv/geometry/closest_point.h"
#include "ssv/geometry/mass_properties.h"

namespace ssv::approx {

namespace {

using i128 = __int128;

// Snapped lattice: 2^20 units per cell.
constexpr double kLatticePerCell = 1048576.0;
constexpr std::int64_t kHalfCell = 524288;

struct Q2 {
  std::int64_t y, z;
};

int sgn(i128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// Edge function E(a,b,p) = (b−a) × (p−a) (2D cross product), exact.
i128 edgeFunction(const Q2& a, const Q2& b, const Q2& p) {
  return i128(b.y - a.y) * i128(p.z - a.z) - i128(b.z - a.z) * i128(p.y - a.y);
}

// Sign of E(a,b,p') with p' = p + (δ, δ²), δ → 0⁺ (Simulation of Simplicity).
int perturbedSign(const Q2& a, const Q2& b, const Q2& p) {
  int s = sgn(edgeFunction(a, b, p));
  if (s != 0) return s;
  std::int64_t dz = b.z - a.z;
  if (dz != 0) return dz > 0 ? -1 : 1;
  std::int64_t dy = b.y - a.y;
  return dy > 0 ? 1 : (dy < 0 ? -1 : 0);
}

// Evaluates edge (ia→ib) canonically (lower vertex index first) so that two triangles sharing
// the edge see exactly opposite signs.
int edgeSign(int ia, int ib, const Q2& a, const Q2& b, const Q2& p) {
  if (ia < ib) return perturbedSign(a, b, p);
  return -perturbedSign(b, a, p);
}

// Vertices' (y,z) snapped to the lattice of `grid` (kLatticePerCell units per cell from its
// origin).
std::vector<Q2> snapYZ(const TriangleMesh& mesh, const GridSpec& grid) {
  const double scale = kLatticePerCell / grid.cellSize;
  std::vector<Q2> q(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3& p = mesh.vertices[v];
    q[v].y = std::llround((p.y() - grid.origin.y()) * scale);
    q[v].z = std::llround((p.z() - grid.origin.z()) * scale);
  }
  return q;
}

// Triangle t's contribution to the +x ray through the lattice point p: 0 when its (snapped)
// YZ projection does not contain p (symbolically perturbed), else the sign os of its
// projected orientation, with *x the ray's crossing (x coordinate in mesh units). Entering
// through a face with n_x < 0 (os < 0) raises the winding number by one.
// rayCrossing with the triangle's YZ orientation `orient` (≠ 0) and box given.
int rayCrossingOriented(const TriangleMesh& mesh, const std::vector<Q2>& q, int t, const Q2& p,
                        i128 orient, const Q2& lo, const Q2& hi, double* x) {
  const auto& tri = mesh.triangles[std::size_t(t)];
  const Q2 &a = q[std::size_t(tri[0])], &b = q[std::size_t(tri[1])], &c = q[std::size_t(tri[2])];
  const int os = orient > 0 ? 1 : -1;
  if (p.y < lo.y || p.y > hi.y || p.z < lo.z || p.z > hi.z) return 0;
  if (edgeSign(tri[0], tri[1], a, b, p) != os || edgeSign(tri[1], tri[2], b, c, p) != os ||
      edgeSign(tri[2], tri[0], c, a, p) != os)
    return 0;
  // Barycentric coordinates (exact numerators, rounded quotient) → crossing x.
  const double inv = 1.0 / double(orient);
  const double la = double(edgeFunction(b, c, p)) * inv;
  const double lb = double(edgeFunction(c, a, p)) * inv;
  const double lc = 1.0 - la - lb;
  *x = la * mesh.vertices[std::size_t(tri[0])].x() + lb * mesh.vertices[std::size_t(tri[1])].x() +
       lc * mesh.vertices[std::size_t(tri[2])].x();
  return os;
}

int rayCrossing(const TriangleMesh& mesh, const std::vector<Q2>& q, int t, const Q2& p, double* x) {
  const auto& tri = mesh.triangles[std::size_t(t)];
  const Q2 &a = q[std::size_t(tri[0])], &b = q[std::size_t(tri[1])], &c = q[std::size_t(tri[2])];
  const i128 orient = edgeFunction(a, b, c);
  if (orient == 0) return 0;  // projects to a segment: never strictly contains a point
  const Q2 lo{std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})};
  const Q2 hi{std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})};
  return rayCrossingOriented(mesh, q, t, p, orient, lo, hi, x);
}

// Cells whose centre lies within one cell of a triangle's bounding box.
std::vector<std::uint8_t> nearSurfaceCells(const TriangleMesh& mesh, const GridSpec& g) {
  std::vector<std::uint8_t> near(std::size_t(g.cellCount()), 0);
  const int n[3] = {g.nx, g.ny, g.nz};
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    Aabb box;
    for (int v : mesh.triangles[std::size_t(t)]) box.extend(mesh.vertices[std::size_t(v)]);
    if (!box.min.allFinite() || !box.max.allFinite()) continue;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, int(std::floor((box.min[a] - g.origin[a]) / g.cellSize - 1.5)));
      hi[a] = std::min(n[a] - 1, int(std::ceil((box.max[a] - g.origin[a]) / g.cellSize + 0.5)));
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) near[std::size_t(g.index(i, j, k))] = 1;
  }
  return near;
}

// Occupancy by the generalized winding number (|w| ≥ ½) at the cell centres, for meshes that
// are not closed and consistent. Cells near a triangle are evaluated each; elsewhere w is
// harmonic and smooth, so it is sampled every kBlock cells and a block of cells away from the
// surface whose eight corner samples agree takes their side, the others are evaluated each.
VoxelGrid voxelizeBySoupWinding(const TriangleMesh& mesh, const GridSpec& g,
                                const FastWindingNumber& wn) {
  constexpr int kBlock = 4;
  VoxelGrid out;
  out.grid = g;
  out.inside.assign(std::size_t(g.cellCount()), 0);
  const std::vector<std::uint8_t> near = nearSurfaceCells(mesh, g);
  auto solid = [&](int i, int j, int k) {
    return std::uint8_t(std::abs(wn.at(g.center(i, j, k))) >= 0.5 ? 1 : 0);
  };
  const int n[3] = {g.nx, g.ny, g.nz};
  int blocks[3];  // blocks per axis; block b spans cells [b·kBlock, min((b+1)·kBlock, n−1)]
  for (int a = 0; a < 3; ++a) blocks[a] = std::max(1, (n[a] - 1 + kBlock - 1) / kBlock);
  auto corner = [&](int b, int a) { return std::min(b * kBlock, n[a] - 1); };
  const int sx = blocks[0] + 1, sy = blocks[1] + 1, sz = blocks[2] + 1;
  std::vector<std::uint8_t> sample(std::size_t(sx) * sy * sz);
  parallelRows(sy * sz, 0, [&](int row) {
    const int b = row % sy, c = row / sy;
    for (int a = 0; a < sx; ++a)
      sample[std::size_t(a + sx * row)] = solid(corner(a, 0), corner(b, 1), corner(c, 2));
  });
  // Per block: 0 or 1 when it takes that side, 2 when its cells are evaluated each.
  std::vector<std::uint8_t> side(std::size_t(blocks[0]) * blocks[1] * blocks[2], 2);
  parallelRows(blocks[1] * blocks[2], 0, [&](int row) {
    const int b = row % blocks[1], c = row / blocks[1];
    for (int a = 0; a < blocks[0]; ++a) {
      const std::uint8_t s0 = sample[std::size_t(a + sx * (b + sy * c))];
      bool uniform = true;
      for (int d = 1; d < 8 && uniform; ++d)
        uniform =
            sample[std::size_t((a + (d & 1)) + sx * ((b + (d >> 1 & 1)) + sy * (c + (d >> 2))))] ==
            s0;
      for (int k = corner(c, 2); uniform && k <= corner(c + 1, 2); ++k)
        for (int j = corner(b, 1); uniform && j <= corner(b + 1, 1); ++j)
          for (int i = corner(a, 0); uniform && i <= corner(a + 1, 0); ++i)
            uniform = !near[std::size_t(g.index(i, j, k))];
      if (uniform) side[std::size_t(a + blocks[0] * row)] = s0;
    }
  });
  parallelRows(g.ny * g.nz, 0, [&](int row) {
    const int j = row % g.ny, k = row / g.ny;
    const int b = std::min(j / kBlock, blocks[1] - 1), c = std::min(k / kBlock, blocks[2] - 1);
    std::uint8_t* cells = &out.inside[std::size_t(g.index(0, j, k))];
    for (int i = 0; i < g.nx; ++i) {
      const int a = std::min(i / kBlock, blocks[0] - 1);
      const std::uint8_t s = side[std::size_t(a + blocks[0] * (b + blocks[1] * c))];
      cells[i] = s < 2 ? s : solid(i, j, k);
    }
  });
  out.insideCount = std::count(out.inside.begin(), out.inside.end(), std::uint8_t(1));
  return out;
}

// A triangle's rows k of ray columns (centres (2k+1)·2^19 within its z-range, ± one row for
// safety), unclamped.
std::array<int, 2> voxelTriangleRows(const TriangleMesh& mesh, const std::vector<Q2>& q, int t) {
  const auto& tri = mesh.triangles[std::size_t(t)];
  const Q2 &a = q[std::size_t(tri[0])], &b = q[std::size_t(tri[1])], &c = q[std::size_t(tri[2])];
  const std::int64_t zlo = std::min({a.z, b.z, c.z}), zhi = std::max({a.z, b.z, c.z});
  return {int(std::floor(double(zlo) / kLatticePerCell - 0.5)),
          int(std::ceil(double(zhi) / kLatticePerCell - 0.5))};
}

// The triangles that reach each of `bands` z-bands of rows (band b: rows nz·b/bands …
// nz·(b+1)/bands − 1), ascending, in CSR form (band b's are triangles[start[b] … start[b+1]));
// those projecting to a segment never cross a ray and are left out.
struct VoxelBandTriangles {
  std::vector<int> start, triangles;
};

VoxelBandTriangles voxelBandTriangles(const TriangleMesh& mesh, const std::vector<Q2>& q, int nz,
                                      int bands) {
  std::vector<int> bandOfRow(static_cast<std::size_t>(nz));
  for (int band = 0; band < bands; ++band)
    for (int k = int(std::int64_t(nz) * band / bands);
         k <= int(std::int64_t(nz) * (band + 1) / bands) - 1; ++k)
      bandOfRow[std::size_t(k)] = band;
  const int T = mesh.numTriangles();
  std::vector<std::array<int, 2>> triBands(std::size_t(T), {1, 0});  // first, last (> : none)
  VoxelBandTriangles out;
  out.start.assign(std::size_t(bands) + 1, 0);
  for (int t = 0; t < T; ++t) {
    const auto& tri = mesh.triangles[std::size_t(t)];
    if (edgeFunction(q[std::size_t(tri[0])], q[std::size_t(tri[1])], q[std::size_t(tri[2])]) == 0)
      continue;
    const std::array<int, 2> rows = voxelTriangleRows(mesh, q, t);
    const int k0 = std::max(0, rows[0]), k1 = std::min(nz - 1, rows[1]);
    if (k0 > k1) continue;
    std::array<int, 2>& tb = triBands[std::size_t(t)];
    tb = {bandOfRow[std::size_t(k0)], bandOfRow[std::size_t(k1)]};
    for (int band = tb[0]; band <= tb[1]; ++band) ++out.start[std::size_t(band) + 1];
  }
  for (int band = 0; band < bands; ++band)
    out.start[std::size_t(band) + 1] += out.start[std::size_t(band)];
  out.triangles.resize(static_cast<std::size_t>(out.start[std::size_t(bands)]));
  std::vector<int> fill(out.start.begin(), out.start.end() - 1);
  for (int t = 0; t < T; ++t)
    for (int band = triBands[std::size_t(t)][0]; band <= triBands[std::size_t(t)][1]; ++band)
      out.triangles[std::size_t(fill[std::size_t(band)]++)] = t;
  return out;
}

// Triangle t's ray crossings in rows kBand0 … kBand1 as winding-number increments in `diff`
// (per column nx+1 slots; slot i affects cells ≥ i).
void addColumnCrossings(const TriangleMesh& mesh, const std::vector<Q2>& q, const GridSpec& grid,
                        int t, int kBand0, int kBand1, std::vector<std::int32_t>* diff) {
  const std::array<int, 2> rows = voxelTriangleRows(mesh, q, t);
  const int k0 = std::max(kBand0, rows[0]);
  const int k1 = std::min(kBand1, rows[1]);
  if (k0 > k1) return;
  const auto& tri = mesh.triangles[std::size_t(t)];
  const Q2 &a = q[std::size_t(tri[0])], &b = q[std::size_t(tri[1])], &c = q[std::size_t(tri[2])];
  const Q2 lo{std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})};
  const Q2 hi{std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})};
  const i128 orient = edgeFunction(a, b, c);
  const int nx = grid.nx, ny = grid.ny;
  const std::int64_t stride = nx + 1;
  // Column centres (2j+1)·2^19 within [ylo, yhi] (± one column for safety).
  const int j0 = std::max(0, int(std::floor(double(lo.y) / kLatticePerCell - 0.5)));
  const int j1 = std::min(ny - 1, int(std::ceil(double(hi.y) / kLatticePerCell - 0.5)));
  for (int k = k0; k <= k1; ++k) {
    for (int j = j0; j <= j1; ++j) {
      const Q2 p{(2 * std::int64_t(j) + 1) * kHalfCell, (2 * std::int64_t(k) + 1) * kHalfCell};
      double x = 0.0;
      const int os = rayCrossingOriented(mesh, q, t, p, orient, lo, hi, &x);
      if (os == 0) continue;
      // First cell whose centre lies beyond the crossing.
      double fi = std::floor((x - grid.origin.x()) / grid.cellSize - 0.5) + 1.0;
      int i0 = fi < 0.0 ? 0 : (fi > double(nx) ? nx : int(fi));
      (*diff)[std::size_t((std::int64_t(j) + std::int64_t(ny) * k) * stride + i0)] += -os;
    }
  }
}

// Rows kBand0 … kBand1: the running winding number of `diff` along x into `inside` (non-zero:
// inside); returns the inside cells' count.
std::int64_t windingRowsToCells(const GridSpec& grid, const std::vector<std::int32_t>& diff,
                                int kBand0, int kBand1, std::vector<std::uint8_t>* inside) {
  const int nx = grid.nx, ny = grid.ny;
  const std::int64_t stride = nx + 1;
  std::int64_t count = 0;
  for (int k = kBand0; k <= kBand1; ++k) {
    for (int j = 0; j < ny; ++j) {
      const std::int32_t* d = &diff[std::size_t((std::int64_t(j) + std::int64_t(ny) * k) * stride)];
      std::int32_t w = 0;
      std::uint8_t* row = &(*inside)[std::size_t(grid.index(0, j, k))];
      for (int i = 0; i < nx; ++i) {
        w += d[i];
        row[i] = w != 0 ? 1 : 0;
        count += row[i];
      }
    }
  }
  return count;
}

}  // namespace

GridSpec makeGridSpec(const Aabb& box, int cellsAlongLongest, int padCells) {
  SSV_ASSERT(!box.empty());
  SSV_ASSERT(cellsAlongLongest >= 1 && padCells >= 0);
  const Vec3 ext = box.extent();
  double longest = ext.maxCoeff();
  if (!(longest > 0.0)) longest = 1.0;
  GridSpec g;
  g.cellSize = longest / cellsAlongLongest;
  int n[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = std::max(1, int(std::ceil(ext[a] / g.cellSize - 1e-9))) + 2 * padCells;
  }
  g.nx = n[0];
  g.ny = n[1];
  g.nz = n[2];
  const Vec3 size = g.cellSize * Vec3(g.nx, g.ny, g.nz);
  g.origin = box.center() - 0.5 * size;
  return g;
}

MeshSolid::MeshSolid(const TriangleMesh& mesh) : mesh_(mesh), closed_(isClosedConsistent(mesh)) {}

MeshSolid::~MeshSolid() = default;

const FastWindingNumber& MeshSolid::winding() const {
  std::call_once(built_, [this] { winding_ = std::make_unique<FastWindingNumber>(mesh_); });
  return *winding_;
}

std::shared_ptr<const VoxelGrid> MeshSolid::sharedInterior(const GridSpec& grid) const {
  const std::lock_guard<std::mutex> lock(interiorMutex_);
  if (interior_) {
    const GridSpec& g = interior_->grid;
    if (g.nx == grid.nx && g.ny == grid.ny && g.nz == grid.nz && g.cellSize == grid.cellSize &&
        g.origin == grid.origin)
      return interior_;
  }
  interior_ = std::make_shared<const VoxelGrid>(voxelizeInterior(*this, grid));
  return interior_;
}

VoxelGrid voxelizeInterior(const TriangleMesh& mesh, const GridSpec& grid) {
  return voxelizeInterior(MeshSolid(mesh), grid);
}

VoxelGrid voxelizeInterior(const MeshSolid& solid, const GridSpec& grid) {
  const TriangleMesh& mesh = solid.mesh();
  VoxelGrid out;
  out.grid = grid;
  const std::int64_t cells = grid.cellCount();
  out.inside = detail::largeVector<std::uint8_t>(std::size_t(cells), 0);
  if (cells == 0) return out;
  if (!solid.closedConsistent()) return voxelizeBySoupWinding(mesh, grid, solid.winding());
  const int nx = grid.nx, ny = grid.ny, nz = grid.nz;

  const std::vector<Q2> q = snapYZ(mesh, grid);

  // Winding-number increments per column, nx+1 slots (slot i affects cells ≥ i).
  const std::int64_t stride = nx + 1;
  std::vector<std::int32_t> diff =
      detail::largeVector<std::int32_t>(std::size_t(stride) * ny * nz, 0);

  // z-bands of columns in parallel: each band takes the crossings of the triangles reaching
  // it into its own columns (integer sums: the same for any split), then its cells' count.
  const int bands = std::max(1, std::min(nz, 4 * workerCount(0)));
  std::vector<std::int64_t> bandCount(std::size_t(bands), 0);
  const VoxelBandTriangles reach = voxelBandTriangles(mesh, q, nz, bands);
  parallelRows(bands, 0, [&](int band) {
    const int kBand0 = int(std::int64_t(nz) * band / bands);
    const int kBand1 = int(std::int64_t(nz) * (band + 1) / bands) - 1;
    for (int s = reach.start[std::size_t(band)]; s < reach.start[std::size_t(band) + 1]; ++s)
      addColumnCrossings(mesh, q, grid, reach.triangles[std::size_t(s)], kBand0, kBand1, &diff);
    bandCount[std::size_t(band)] = windingRowsToCells(grid, diff, kBand0, kBand1, &out.inside);
  });
  std::int64_t count = 0;
  for (std::int64_t c : bandCount) count += c;
  out.insideCount = count;
  return out;
}

std::vector<int> windingNumbers(const TriangleMesh& mesh, const GridSpec& grid,
                                const std::vector<Vec3>& points) {
  if (points.empty() || mesh.triangles.empty() || grid.ny <= 0 || grid.nz <= 0)
    return std::vector<int>(points.size(), 0);
  return windingNumbers(MeshSolid(mesh), grid, points);
}

std::vector<int> windingNumbers(const MeshSolid& solid, const GridSpec& grid,
                                const std::vector<Vec3>& points) {
  const TriangleMesh& mesh = solid.mesh();
  std::vector<int> w(points.size(), 0);
  if (points.empty() || mesh.triangles.empty() || grid.ny <= 0 || grid.nz <= 0) return w;
  if (!solid.closedConsistent()) return soupWindingNumbers(solid.winding(), points);
  const std::vector<Q2> q = snapYZ(mesh, grid);
  const int ny = grid.ny, nz = grid.nz;
  // Triangles per (y,z) column cell of the grid, by their snapped YZ boxes (CSR).
  auto cellOf = [](std::int64_t v, int n) {
    return int(std::clamp<std::int64_t>(v >= 0 ? v / std::int64_t(kLatticePerCell) : -1, -1, n));
  };
  const int T = mesh.numTriangles();
  std::vector<int> start(std::size_t(ny) * nz + 1, 0);
  auto forCells = [&](int t, auto&& f) {
    const auto& tri = mesh.triangles[std::size_t(t)];
    const Q2 &a = q[std::size_t(tri[0])], &b = q[std::size_t(tri[1])], &c = q[std::size_t(tri[2])];
    const int j0 = std::max(0, cellOf(std::min({a.y, b.y, c.y}), ny));
    const int j1 = std::min(ny - 1, cellOf(std::max({a.y, b.y, c.y}), ny));
    const int k0 = std::max(0, cellOf(std::min({a.z, b.z, c.z}), nz));
    const int k1 = std::min(nz - 1, cellOf(std::max({a.z, b.z, c.z}), nz));
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j) f(std::size_t(j) + std::size_t(ny) * std::size_t(k));
  };
  for (int t = 0; t < T; ++t) forCells(t, [&](std::size_t col) { ++start[col + 1]; });
  for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  std::vector<int> tris(std::size_t(start.back()));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int t = 0; t < T; ++t)
      forCells(t, [&](std::size_t col) { tris[std::size_t(fill[col]++)] = t; });
  }
  const double scale = kLatticePerCell / grid.cellSize;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& x = points[i];
    if (!x.allFinite()) continue;
    const Q2 p{std::llround((x.y() - grid.origin.y()) * scale),
               std::llround((x.z() - grid.origin.z()) * scale)};
    const int j = cellOf(p.y, ny), k = cellOf(p.z, nz);
    if (j < 0 || j >= ny || k < 0 || k >= nz) continue;  // beyond the grid: outside the mesh
    const std::size_t col = std::size_t(j) + std::size_t(ny) * std::size_t(k);
    int sum = 0;
    for (int s = start[col]; s < start[col + 1]; ++s) {
      double cx = 0.0;
      const int os = rayCrossing(mesh, q, tris[std::size_t(s)], p, &cx);
      if (os != 0 && cx < x.x()) sum -= os;
    }
    w[i] = sum;
  }
  return w;
}

std::vector<int> soupWindingNumbers(const FastWindingNumber& winding,
                                    const std::vector<Vec3>& points) {
  std::vector<int> w(points.size(), 0);
  parallelRanges(int(points.size()), 256, 0, [&](int, int begin, int end) {
    for (int i = begin; i < end; ++i)
      w[std::size_t(i)] = int(std::lround(winding.at(points[std::size_t(i)])));
  });
  return w;
}

double volumeIoU(const TriangleMesh& mesh, const std::vector<SSV>& ssvs, int gridCells) {
  return volumeOverlap(mesh, ssvs, gridCells).iou;
}

VoxelGrid voxelizeSSVs(const std::vector<SSV>& ssvs, const GridSpec& g) {
  VoxelGrid v;
  v.grid = g;
  v.inside.assign(std::size_t(g.cellCount()), 0);
  const double h = g.cellSize;
  for (const SSV& s : ssvs) {
    const Aabb b = ssvBounds(s);
    // The cells whose centre o + (i + ½)h lies in [b.min, b.max] along each axis.
    auto lo = [&](int a) {
      return std::max(0, int(std::floor((b.min[a] - g.origin[a]) / h - 0.5)));
    };
    auto hi = [&](int a, int n) {
      return std::min(n - 1, int(std::ceil((b.max[a] - g.origin[a]) / h - 0.5)));
    };
    const int i0 = lo(0), i1 = hi(0, g.nx), j0 = lo(1), j1 = hi(1, g.ny), k0 = lo(2),
              k1 = hi(2, g.nz);
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          std::uint8_t& c = v.inside[std::size_t(g.index(i, j, k))];
          if (!c && signedDistance(s, g.center(i, j, k)) <= 0.0) c = 1;
        }
  }
  for (std::uint8_t c : v.inside) v.insideCount += c;
  return v;
}

VolumeOverlap volumeOverlap(const TriangleMesh& mesh, const std::vector<SSV>& ssvs, int gridCells) {
  Aabb box = mesh.bounds();
  for (const SSV& s : ssvs) box.extend(ssvBounds(s));
  if (box.empty()) return {};
  const GridSpec g = makeGridSpec(box, std::max(1, gridCells), 1);
  const VoxelGrid vox = voxelizeInterior(mesh, g);
  const std::vector<std::uint8_t> covered = voxelizeSSVs(ssvs, g).inside;
  std::int64_t inter = 0, uni = 0, ssvCells = 0;
  for (std::size_t c = 0; c < covered.size(); ++c) {
    inter += (covered[c] & vox.inside[c]);
    uni += (covered[c] | vox.inside[c]);
    ssvCells += covered[c];
  }
  VolumeOverlap v;
  v.iou = uni == 0 ? 0.0 : double(inter) / double(uni);
  v.outsideFraction = ssvCells == 0 ? 0.0 : double(ssvCells - inter) / double(ssvCells);
  return v;
}

}  // namespace ssv::approx
