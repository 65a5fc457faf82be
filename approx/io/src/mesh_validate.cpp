// Mesh validation and repair for the approximation pipeline.
//
// Topology is computed on the "proper" triangles (three distinct, in-range vertex indices);
// triangles with a repeated or out-of-range index are counted as degenerate and take no part in
// edges, components, orientation, volume or area. Edges are found by sorting the 3F directed
// half-edges by their undirected key, so every result is deterministic and O(F log F).
//
// prepareMesh policy (documented in mesh_validate.h):
//  * triangles with a repeated vertex index and exact duplicates (same vertex set as an earlier
//    triangle, in either orientation) are dropped with a warning;
//  * zero-area triangles with three distinct vertices (needles/caps, often from fan-triangulated
//    polygons with collinear vertices) are part of the surface's topology: they are dropped
//    (with a warning) only when dropping all of them creates no boundary edge; otherwise all are
//    kept (with a warning), since removing them would open the mesh;
//  * open, non-manifold, non-finite and empty meshes are refused;
//  * each component is re-oriented by breadth-first search over its edges (keeping the majority
//    orientation of the input), and closed components with negative volume are flipped.
#include "ssv/io/mesh_validate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

namespace ssv::io {

namespace {

/// One directed edge of triangle `tri`: from `a` to `b` (a, b in the triangle's order).
struct HalfEdge {
  int lo, hi;  // undirected key (lo < hi)
  int tri;
  bool forward;  // a == lo
};

struct Topology {
  std::vector<char> proper;    // per triangle: 3 distinct in-range indices
  std::vector<HalfEdge> half;  // sorted by (lo, hi, tri)
  int boundaryEdges = 0, nonManifoldEdges = 0, inconsistentEdges = 0, edges = 0;
};

bool properTriangle(const TriangleMesh& m, int t) {
  const auto& f = m.triangles[static_cast<size_t>(t)];
  const int n = m.numVertices();
  for (int c : f) {
    if (c < 0 || c >= n) return false;
  }
  return f[0] != f[1] && f[1] != f[2] && f[0] != f[2];
}

/// Sorts half-edges made in increasing triangle order by (lo, hi, tri): a stable counting sort
/// by hi, then one by lo (LSD radix over vertex indices < `vertices`). Linear, where a
/// comparison sort was most of the analysis time of a mesh (keys are unique: a proper
/// triangle has three distinct edges, so the order is the same).
void sortByEdge(std::vector<HalfEdge>& half, int vertices) {
  std::vector<HalfEdge> tmp(half.size());
  std::vector<int> start(static_cast<size_t>(vertices) + 1);
  auto pass = [&](const std::vector<HalfEdge>& in, std::vector<HalfEdge>& out, auto key) {
    std::fill(start.begin(), start.end(), 0);
    for (const HalfEdge& h : in) ++start[static_cast<size_t>(key(h)) + 1];
    for (size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
    for (const HalfEdge& h : in) out[static_cast<size_t>(start[static_cast<size_t>(key(h))]++)] = h;
  };
  pass(half, tmp, [](const HalfEdge& h) { return h.hi; });
  pass(tmp, half, [](const HalfEdge& h) { return h.lo; });
}

Topology buildTopology(const TriangleMesh& m, const std::vector<char>* keep = nullptr) {
  Topology topo;
  const int nt = m.numTriangles();
  topo.proper.assign(static_cast<size_t>(nt), 0);
  topo.half.reserve(static_cast<size_t>(3 * nt));
  for (int t = 0; t < nt; ++t) {
    if (keep && !(*keep)[static_cast<size_t>(t)]) continue;
    if (!properTriangle(m, t)) continue;
    topo.proper[static_cast<size_t>(t)] = 1;
    const auto& f = m.triangles[static_cast<size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      const int a = f[static_cast<size_t>(k)], b = f[static_cast<size_t>((k + 1) % 3)];
      topo.half.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  }
  sortByEdge(topo.half, m.numVertices());
  for (size_t i = 0; i < topo.half.size();) {
    size_t j = i + 1;
    while (j < topo.half.size() && topo.half[j].lo == topo.half[i].lo &&
           topo.half[j].hi == topo.half[i].hi) {
      ++j;
    }
    ++topo.edges;
    const size_t n = j - i;
    if (n == 1) ++topo.boundaryEdges;
    if (n > 2) ++topo.nonManifoldEdges;
    if (n == 2 && topo.half[i].forward == topo.half[i + 1].forward) ++topo.inconsistentEdges;
    i = j;
  }
  return topo;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
  }
};

/// Component id per proper triangle (-1 otherwise), numbered by lowest triangle index.
std::vector<int> triangleComponents(const TriangleMesh& m, const Topology& topo, int& count) {
  const int nt = m.numTriangles();
  UnionFind uf(nt);
  for (size_t i = 0; i + 1 < topo.half.size(); ++i) {
    if (topo.half[i].lo == topo.half[i + 1].lo && topo.half[i].hi == topo.half[i + 1].hi) {
      uf.unite(topo.half[i].tri, topo.half[i + 1].tri);
    }
  }
  std::vector<int> comp(static_cast<size_t>(nt), -1), rootId(static_cast<size_t>(nt), -1);
  count = 0;
  for (int t = 0; t < nt; ++t) {
    if (!topo.proper[static_cast<size_t>(t)]) continue;
    const int r = uf.find(t);
    if (rootId[static_cast<size_t>(r)] < 0) rootId[static_cast<size_t>(r)] = count++;
    comp[static_cast<size_t>(t)] = rootId[static_cast<size_t>(r)];
  }
  return comp;
}

/// The proper triangles of each component, ascending: component c's are
/// tris[start[c]] .. tris[start[c + 1] - 1] (two allocations, not one list per component).
struct ComponentTriangles {
  std::vector<int> start, tris;
  std::span<const int> of(int c) const {
    const auto b = static_cast<size_t>(start[static_cast<size_t>(c)]);
    return {tris.data() + b, static_cast<size_t>(start[static_cast<size_t>(c) + 1]) - b};
  }
};

ComponentTriangles groupByComponent(const std::vector<int>& comp, int components) {
  ComponentTriangles g;
  g.start.assign(static_cast<size_t>(components) + 1, 0);
  for (int c : comp) {
    if (c >= 0) ++g.start[static_cast<size_t>(c) + 1];
  }
  for (size_t c = 0; c < static_cast<size_t>(components); ++c) g.start[c + 1] += g.start[c];
  g.tris.resize(static_cast<size_t>(g.start.back()));
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (size_t t = 0; t < comp.size(); ++t) {
    if (comp[t] < 0) continue;
    g.tris[static_cast<size_t>(fill[static_cast<size_t>(comp[t])]++)] = static_cast<int>(t);
  }
  return g;
}

/// Vertices whose incident proper triangles do not form one edge-connected fan. The corners
/// (3 t + k: triangle t's k-th vertex) of each vertex are joined across every edge at it (the
/// half-edges are sorted by edge, so triangles sharing an edge are adjacent in topo.half); a
/// vertex whose corners stay in more than one group is non-manifold. O(F α(F)), no per-vertex
/// sorting or lists.
int countNonManifoldVertices(const TriangleMesh& m, const Topology& topo) {
  const int nt = m.numTriangles();
  std::vector<int> groups(static_cast<size_t>(m.numVertices()), 0);  // corners minus joins
  for (int t = 0; t < nt; ++t) {
    if (!topo.proper[static_cast<size_t>(t)]) continue;
    for (int c : m.triangles[static_cast<size_t>(t)]) ++groups[static_cast<size_t>(c)];
  }
  auto corner = [&](int t, int v) {
    const auto& f = m.triangles[static_cast<size_t>(t)];
    return 3 * t + (f[0] == v ? 0 : f[1] == v ? 1 : 2);
  };
  UnionFind corners(3 * nt);
  for (size_t i = 0; i + 1 < topo.half.size(); ++i) {
    const HalfEdge& x = topo.half[i];
    const HalfEdge& y = topo.half[i + 1];
    if (x.lo != y.lo || x.hi != y.hi) continue;
    for (int v : {x.lo, x.hi}) {
      const int a = corners.find(corner(x.tri, v)), b = corners.find(corner(y.tri, v));
      if (a == b) continue;
      corners.unite(a, b);
      --groups[static_cast<size_t>(v)];
    }
  }
  return static_cast<int>(std::count_if(groups.begin(), groups.end(), [](int g) { return g > 1; }));
}

bool zeroArea(const TriangleMesh& m, int t) {
  const auto& f = m.triangles[static_cast<size_t>(t)];
  const Vec3& a = m.vertices[static_cast<size_t>(f[0])];
  const Vec3& b = m.vertices[static_cast<size_t>(f[1])];
  const Vec3& c = m.vertices[static_cast<size_t>(f[2])];
  const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  // Twice the area below 1e-12 of the longest edge squared: an altitude of < 1e-12 edges.
  return (b - a).cross(c - a).norm() <= 1e-12 * l2;
}

/// Sorted vertex triple of each proper triangle, for duplicate detection; returns for every
/// proper triangle whether an earlier proper triangle has the same vertex set.
std::vector<char> duplicateFlags(const TriangleMesh& m, const std::vector<char>& proper) {
  const int nt = m.numTriangles();
  std::vector<std::pair<std::array<int, 3>, int>> keys;
  keys.reserve(static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    if (!proper[static_cast<size_t>(t)]) continue;
    auto k = m.triangles[static_cast<size_t>(t)];
    std::sort(k.begin(), k.end());
    keys.emplace_back(k, t);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> dup(static_cast<size_t>(nt), 0);
  for (size_t i = 1; i < keys.size(); ++i) {
    if (keys[i].first == keys[i - 1].first) dup[static_cast<size_t>(keys[i].second)] = 1;
  }
  return dup;
}

double signedVolumeOf(const TriangleMesh& m, std::span<const int> tris, const Vec3& origin) {
  double v = 0.0;
  for (int t : tris) {
    const auto& f = m.triangles[static_cast<size_t>(t)];
    const Vec3 a = m.vertices[static_cast<size_t>(f[0])] - origin;
    const Vec3 b = m.vertices[static_cast<size_t>(f[1])] - origin;
    const Vec3 c = m.vertices[static_cast<size_t>(f[2])] - origin;
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

/// Generalised winding number of the closed triangle set `tris` at `p` (van Oosterom and
/// Strackee's solid angle per triangle, summed, over 4π): ±1 inside, 0 outside.
double windingNumber(const TriangleMesh& m, std::span<const int> tris, const Vec3& p) {
  double omega = 0.0;
  for (int t : tris) {
    const auto& f = m.triangles[static_cast<size_t>(t)];
    const Vec3 a = m.vertices[static_cast<size_t>(f[0])] - p;
    const Vec3 b = m.vertices[static_cast<size_t>(f[1])] - p;
    const Vec3 c = m.vertices[static_cast<size_t>(f[2])] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    omega += 2.0 * std::atan2(num, den);
  }
  return omega / (4.0 * M_PI);
}

/// Neighbours of each triangle across its manifold edges (edges with exactly two triangles):
/// up to three (triangle, sameDirection) pairs; sameDirection means one of the two must flip
/// for a consistent orientation.
struct Adjacency {
  std::vector<std::array<std::pair<int, bool>, 3>> nb;
  std::vector<unsigned char> count;
};

Adjacency manifoldAdjacency(int triangles, const Topology& topo) {
  Adjacency a;
  a.nb.resize(static_cast<size_t>(triangles));
  a.count.assign(static_cast<size_t>(triangles), 0);
  for (size_t i = 0; i < topo.half.size();) {
    size_t j = i + 1;
    while (j < topo.half.size() && topo.half[j].lo == topo.half[i].lo &&
           topo.half[j].hi == topo.half[i].hi)
      ++j;
    if (j - i == 2) {
      const HalfEdge& x = topo.half[i];
      const HalfEdge& y = topo.half[i + 1];
      const bool same = x.forward == y.forward;
      const size_t tx = static_cast<size_t>(x.tri), ty = static_cast<size_t>(y.tri);
      if (a.count[tx] < 3) a.nb[tx][a.count[tx]++] = {y.tri, same};
      if (a.count[ty] < 3) a.nb[ty][a.count[ty]++] = {x.tri, same};
    }
    i = j;
  }
  return a;
}

/// Breadth-first 2-colouring from `seed`: flip[t] = 1 when t must be reversed to agree with the
/// seed. Returns false when a conflict shows the component is not orientable. `queue` is
/// scratch space (a FIFO kept across calls, so a mesh of many components allocates it once).
bool orientFrom(int seed, const Adjacency& adj, std::vector<int>& flip, std::vector<int>& queue) {
  bool ok = true;
  queue.clear();
  flip[static_cast<size_t>(seed)] = 0;
  queue.push_back(seed);
  for (size_t head = 0; head < queue.size(); ++head) {
    const int t = queue[head];
    for (int k = 0; k < adj.count[static_cast<size_t>(t)]; ++k) {
      const auto [u, same] = adj.nb[static_cast<size_t>(t)][static_cast<size_t>(k)];
      const int want = flip[static_cast<size_t>(t)] ^ (same ? 1 : 0);
      if (flip[static_cast<size_t>(u)] < 0) {
        flip[static_cast<size_t>(u)] = want;
        queue.push_back(u);
      } else if (flip[static_cast<size_t>(u)] != want) {
        ok = false;
      }
    }
  }
  return ok;
}

std::string plural(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

MeshReport analyzeMesh(const TriangleMesh& mesh) {
  MeshReport r;
  r.vertices = mesh.numVertices();
  r.triangles = mesh.numTriangles();
  for (const Vec3& p : mesh.vertices) {
    if (!p.allFinite()) ++r.nonFiniteVertices;
  }
  const Topology topo = buildTopology(mesh);
  r.boundaryEdges = topo.boundaryEdges;
  r.nonManifoldEdges = topo.nonManifoldEdges;
  r.inconsistentEdges = topo.inconsistentEdges;
  std::vector<char> referenced(static_cast<size_t>(r.vertices), 0);
  Aabb box;
  for (int t = 0; t < r.triangles; ++t) {
    if (!topo.proper[static_cast<size_t>(t)]) {
      ++r.degenerateTriangles;
      continue;
    }
    for (int c : mesh.triangles[static_cast<size_t>(t)]) {
      if (!referenced[static_cast<size_t>(c)]) {
        referenced[static_cast<size_t>(c)] = 1;
        if (mesh.vertices[static_cast<size_t>(c)].allFinite())
          box.extend(mesh.vertices[static_cast<size_t>(c)]);
      }
    }
  }
  for (char c : referenced) r.unreferencedVertices += c ? 0 : 1;
  r.bboxDiagonal = box.diagonal();
  const std::vector<char> dup = duplicateFlags(mesh, topo.proper);
  for (char d : dup) r.duplicateTriangles += d;
  int components = 0;
  const std::vector<int> comp = triangleComponents(mesh, topo, components);
  r.components = components;
  r.nonManifoldVertices = countNonManifoldVertices(mesh, topo);

  // Geometry (only meaningful with finite coordinates).
  const Vec3 origin = box.empty() ? Vec3::Zero() : box.center();
  const ComponentTriangles compTris = groupByComponent(comp, components);
  if (r.nonFiniteVertices == 0) {
    for (int t = 0; t < r.triangles; ++t) {
      if (!topo.proper[static_cast<size_t>(t)]) continue;
      if (zeroArea(mesh, t)) ++r.zeroAreaTriangles;
      r.area += mesh.triangleArea(t);
    }
    for (int c = 0; c < components; ++c) r.volume += signedVolumeOf(mesh, compTris.of(c), origin);
  }
  r.degenerateTriangles += r.zeroAreaTriangles;

  // Orientability (2-colouring of triangles over manifold edges) and genus per component.
  std::vector<int> flip(static_cast<size_t>(r.triangles), -1);
  r.orientable = true;
  {
    const Adjacency adj = manifoldAdjacency(r.triangles, topo);
    std::vector<int> queue;
    queue.reserve(static_cast<size_t>(r.triangles));
    for (int seed = 0; seed < r.triangles; ++seed) {
      if (!topo.proper[static_cast<size_t>(seed)] || flip[static_cast<size_t>(seed)] >= 0) continue;
      if (!orientFrom(seed, adj, flip, queue)) r.orientable = false;
    }
  }
  if (r.closed() && r.manifold() && r.orientable && components > 0) {
    // χ = V − E + F per component; genus g = (2 − χ) / 2; the report sums over components.
    std::vector<int> compV(static_cast<size_t>(components), 0),
        compE(static_cast<size_t>(components), 0), compF(static_cast<size_t>(components), 0);
    std::vector<int> vComp(static_cast<size_t>(r.vertices), -1);
    for (int t = 0; t < r.triangles; ++t) {
      const int c = comp[static_cast<size_t>(t)];
      if (c < 0) continue;
      ++compF[static_cast<size_t>(c)];
      for (int v : mesh.triangles[static_cast<size_t>(t)]) {
        if (vComp[static_cast<size_t>(v)] < 0) {
          vComp[static_cast<size_t>(v)] = c;
          ++compV[static_cast<size_t>(c)];
        }
      }
    }
    for (size_t i = 0; i < topo.half.size(); i += 2)
      ++compE[static_cast<size_t>(comp[static_cast<size_t>(topo.half[i].tri)])];
    int genus = 0;
    bool ok = true;
    r.componentGenus.clear();
    for (int c = 0; c < components; ++c) {
      const int chi = compV[static_cast<size_t>(c)] - compE[static_cast<size_t>(c)] +
                      compF[static_cast<size_t>(c)];
      if ((2 - chi) % 2 != 0 || chi > 2) ok = false;
      r.componentGenus.push_back((2 - chi) / 2);
      genus += (2 - chi) / 2;
    }
    r.genus = ok ? genus : -1;
  }
  return r;
}

TopologyDefects countTopologyDefects(const TriangleMesh& mesh) {
  const Topology topo = buildTopology(mesh);
  return {topo.boundaryEdges, topo.nonManifoldEdges, countNonManifoldVertices(mesh, topo)};
}

namespace {

using R = Result<PreparedMesh>;

/// Every triangle's indices in range and every referenced vertex finite.
Status checkIndicesAndCoordinates(const TriangleMesh& mesh, const MeshReport& in,
                                  const std::string& path) {
  for (int t = 0; t < in.triangles; ++t) {
    for (int c : mesh.triangles[static_cast<size_t>(t)]) {
      if (c < 0 || c >= in.vertices) {
        return Status::failure(path + ": triangle " + std::to_string(t) + " references vertex " +
                               std::to_string(c) + " but the mesh has " +
                               std::to_string(in.vertices));
      }
    }
  }
  // Non-finite coordinates on any referenced vertex.
  for (int t = 0; t < in.triangles; ++t) {
    for (int c : mesh.triangles[static_cast<size_t>(t)]) {
      if (!mesh.vertices[static_cast<size_t>(c)].allFinite()) {
        return Status::failure(path + ": " +
                               plural(in.nonFiniteVertices, "vertex has", "vertices have") +
                               " a non-finite coordinate (first used by triangle " +
                               std::to_string(t) + "); fix the mesh");
      }
    }
  }

  return {};
}

/// Steps 1 and 2: which input triangles to keep (warnings into out.warnings).
std::vector<char> keptTriangles(const TriangleMesh& mesh, const MeshReport& in,
                                const std::string& path, PreparedMesh& out) {
  // 1. Drop triangles with repeated indices and exact duplicates.
  const int nt = in.triangles;
  std::vector<char> keep(static_cast<size_t>(nt), 1);
  int repeated = 0, duplicates = 0;
  std::vector<char> proper(static_cast<size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    proper[static_cast<size_t>(t)] = properTriangle(mesh, t) ? 1 : 0;
    if (!proper[static_cast<size_t>(t)]) keep[static_cast<size_t>(t)] = 0, ++repeated;
  }
  const std::vector<char> dup = duplicateFlags(mesh, proper);
  for (int t = 0; t < nt; ++t) {
    if (dup[static_cast<size_t>(t)]) keep[static_cast<size_t>(t)] = 0, ++duplicates;
  }
  if (repeated > 0) {
    out.warnings.push_back(path + ": dropped " +
                           plural(repeated, "degenerate triangle", "degenerate triangles") +
                           " (repeated vertex index)");
  }
  if (duplicates > 0) {
    out.warnings.push_back(path + ": dropped " +
                           plural(duplicates, "duplicate triangle", "duplicate triangles") +
                           " (same vertices as an earlier triangle)");
  }
  // 2. Zero-area triangles: drop them all only if that opens nothing.
  {
    std::vector<char> trial = keep;
    int zero = 0;
    for (int t = 0; t < nt; ++t) {
      if (keep[static_cast<size_t>(t)] && zeroArea(mesh, t))
        trial[static_cast<size_t>(t)] = 0, ++zero;
    }
    if (zero > 0) {
      // Without duplicates `keep` is exactly the proper triangles analyzeMesh counted edges of.
      const int boundaryBefore =
          duplicates == 0 ? in.boundaryEdges : buildTopology(mesh, &keep).boundaryEdges;
      if (buildTopology(mesh, &trial).boundaryEdges <= boundaryBefore) {
        keep = trial;
        out.warnings.push_back(path + ": dropped " +
                               plural(zero, "zero-area triangle", "zero-area triangles"));
      } else {
        out.warnings.push_back(path + ": kept " +
                               plural(zero, "zero-area triangle", "zero-area triangles") +
                               " (removing them would open the mesh)");
      }
    }
  }
  return keep;
}

/// Step 3, compact: the kept triangles and their vertices (in input order) into out.mesh, with
/// originalVertex / originalTriangle.
Status compactKept(const TriangleMesh& mesh, const MeshReport& in, const std::vector<char>& keep,
                   const std::string& path, PreparedMesh& out) {
  const int nt = in.triangles;
  std::vector<int> newIndex(static_cast<size_t>(in.vertices), -1);
  size_t keptTriangles = 0;
  for (int t = 0; t < nt; ++t) {
    if (!keep[static_cast<size_t>(t)]) continue;
    ++keptTriangles;
    for (int c : mesh.triangles[static_cast<size_t>(t)]) newIndex[static_cast<size_t>(c)] = 0;
  }
  const auto keptVertices = static_cast<size_t>(std::count(newIndex.begin(), newIndex.end(), 0));
  out.mesh.vertices.reserve(keptVertices);
  out.originalVertex.reserve(keptVertices);
  out.mesh.triangles.reserve(keptTriangles);
  out.originalTriangle.reserve(keptTriangles);
  for (int v = 0; v < in.vertices; ++v) {
    if (newIndex[static_cast<size_t>(v)] == 0) {
      newIndex[static_cast<size_t>(v)] = static_cast<int>(out.mesh.vertices.size());
      out.mesh.vertices.push_back(mesh.vertices[static_cast<size_t>(v)]);
      out.originalVertex.push_back(v);
    }
  }
  if (out.mesh.numVertices() < in.vertices) {
    out.warnings.push_back(path + ": dropped " +
                           plural(in.vertices - out.mesh.numVertices(), "unreferenced vertex",
                                  "unreferenced vertices"));
  }
  for (int t = 0; t < nt; ++t) {
    if (!keep[static_cast<size_t>(t)]) continue;
    auto f = mesh.triangles[static_cast<size_t>(t)];
    for (int& c : f) c = newIndex[static_cast<size_t>(c)];
    out.mesh.triangles.push_back(f);
    out.originalTriangle.push_back(t);
  }
  if (out.mesh.triangles.empty()) {
    return Status::failure(path + ": mesh has no triangles left after dropping degenerate ones");
  }

  return {};
}

/// Step 4: refuse what cannot be fixed (open unless allowed, non-manifold edges or vertices).
Status refuseDefects(const TriangleMesh& mesh, const Topology& topo,
                     const PrepareMeshOptions& options, const std::string& path) {
  std::vector<std::string> defects;
  if (topo.boundaryEdges > 0 && !options.allowOpen) {
    defects.push_back("open (" + plural(topo.boundaryEdges, "boundary edge", "boundary edges") +
                      ")");
  }
  if (topo.nonManifoldEdges > 0) {
    defects.push_back("non-manifold (" + plural(topo.nonManifoldEdges, "edge", "edges") +
                      " shared by more than two triangles)");
  }
  const int nmv = countNonManifoldVertices(mesh, topo);
  if (nmv > 0) {
    defects.push_back("non-manifold at " + plural(nmv, "vertex", "vertices") +
                      " (surface sheets touching at a single vertex)");
  }
  if (!defects.empty()) {
    std::string msg = path + ": mesh is " + defects[0];
    for (size_t i = 1; i < defects.size(); ++i) msg += " and " + defects[i];
    msg += "; the method needs a closed manifold mesh";
    if (topo.boundaryEdges > 0 && !options.allowOpen) msg += " (or pass --allow-open)";
    return Status::failure(msg);
  }

  return {};
}

/// Step 5, orientation: BFS per component over manifold edges, each component keeping the
/// orientation most of its triangles already have.
Status orientComponents(const Topology& topo, int components, const ComponentTriangles& compTris,
                        const PrepareMeshOptions& options, const std::string& path,
                        PreparedMesh& out) {
  const int ft = out.mesh.numTriangles();
  const Adjacency adj = manifoldAdjacency(ft, topo);
  std::vector<int> flip(static_cast<size_t>(ft), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<size_t>(ft));
  int reoriented = 0;
  for (int c = 0; c < components; ++c) {
    const std::span<const int> tris = compTris.of(c);
    if (!orientFrom(tris.front(), adj, flip, queue)) {
      return Status::failure(path + ": mesh is not orientable (component " + std::to_string(c) +
                             " is a Moebius- or Klein-like surface); the method needs a closed "
                             "orientable mesh");
    }
    // Keep the orientation most of the input's triangles already have.
    int flips = 0;
    for (int t : tris) flips += flip[static_cast<size_t>(t)];
    if (2 * flips > static_cast<int>(tris.size())) {
      for (int t : tris) flip[static_cast<size_t>(t)] ^= 1;
      flips = static_cast<int>(tris.size()) - flips;
    }
    reoriented += flips;
  }
  if (reoriented > 0) {
    if (!options.fixOrientation) {
      return Status::failure(path + ": mesh is inconsistently oriented (" +
                             plural(topo.inconsistentEdges, "edge", "edges") +
                             " traversed twice in the same direction); re-orient it");
    }
    for (int t = 0; t < ft; ++t) {
      if (flip[static_cast<size_t>(t)])
        std::swap(out.mesh.triangles[static_cast<size_t>(t)][1],
                  out.mesh.triangles[static_cast<size_t>(t)][2]);
    }
    out.warnings.push_back(path + ": re-oriented " + plural(reoriented, "triangle", "triangles") +
                           " for a consistent orientation");
  }
  return {};
}

/// Step 6: closed components face outward: positive volume, except shells nested inside an odd
/// number of other shells (cavities), which face the other way.
Status faceOutward(int components, const ComponentTriangles& compTris,
                   const PrepareMeshOptions& options, const std::string& path, PreparedMesh& out) {
  const Vec3 origin = out.mesh.bounds().center();
  std::vector<Aabb> boxes(static_cast<size_t>(components));
  for (int c = 0; c < components; ++c) {
    for (int t : compTris.of(c)) {
      for (int v : out.mesh.triangles[static_cast<size_t>(t)])
        boxes[static_cast<size_t>(c)].extend(out.mesh.vertices[static_cast<size_t>(v)]);
    }
  }
  int inward = 0;
  for (int c = 0; c < components; ++c) {
    const std::span<const int> tris = compTris.of(c);
    const double vol = signedVolumeOf(out.mesh, tris, origin);
    if (vol == 0.0) continue;
    // Nested in shell j: c's box inside j's box and up to 9 spread-out vertices of c inside j
    // (all of them, so interpenetrating neighbours do not count as containers).
    const Aabb& bc = boxes[static_cast<size_t>(c)];
    int depth = 0;
    for (int j = 0; j < components; ++j) {
      const Aabb& bj = boxes[static_cast<size_t>(j)];
      if (j == c ||
          !((bj.min.array() <= bc.min.array()).all() && (bc.max.array() <= bj.max.array()).all()))
        continue;
      bool inside = true;
      const size_t nS = std::min<size_t>(9, tris.size());
      for (size_t k = 0; k < nS && inside; ++k) {
        const int t = tris[k * tris.size() / nS];
        const Vec3& p =
            out.mesh.vertices[static_cast<size_t>(out.mesh.triangles[static_cast<size_t>(t)][0])];
        inside = std::abs(windingNumber(out.mesh, compTris.of(j), p)) > 0.5;
      }
      if (inside) ++depth;
    }
    const bool wantPositive = depth % 2 == 0;
    if ((vol > 0) == wantPositive) continue;
    if (!options.fixOrientation) {
      return Status::failure(path + ": mesh faces inward (negative volume); flip its triangles");
    }
    ++inward;
    for (int t : tris)
      std::swap(out.mesh.triangles[static_cast<size_t>(t)][1],
                out.mesh.triangles[static_cast<size_t>(t)][2]);
  }
  if (inward > 0) {
    out.warnings.push_back(path + ": flipped " +
                           plural(inward, "inward-facing component", "inward-facing components") +
                           " (negative volume)");
  }
  return {};
}

}  // namespace

Result<PreparedMesh> prepareMesh(const TriangleMesh& mesh, const std::string& path,
                                 const PrepareMeshOptions& options) {
  PreparedMesh out;
  out.report = analyzeMesh(mesh);
  const MeshReport& in = out.report;
  if (in.triangles == 0) return R::failure(path + ": mesh has no triangles");
  if (Status st = checkIndicesAndCoordinates(mesh, in, path); !st) return R::failure(st.error());
  const std::vector<char> keep = keptTriangles(mesh, in, path, out);
  if (Status st = compactKept(mesh, in, keep, path, out); !st) return R::failure(st.error());
  const Topology topo = buildTopology(out.mesh);
  if (Status st = refuseDefects(out.mesh, topo, options, path); !st) return R::failure(st.error());
  int components = 0;
  const std::vector<int> comp = triangleComponents(out.mesh, topo, components);
  const ComponentTriangles compTris = groupByComponent(comp, components);
  if (Status st = orientComponents(topo, components, compTris, options, path, out); !st)
    return R::failure(st.error());
  if (topo.boundaryEdges == 0) {
    if (Status st = faceOutward(components, compTris, options, path, out); !st)
      return R::failure(st.error());
  }
  return out;
}

}  // namespace ssv::io
