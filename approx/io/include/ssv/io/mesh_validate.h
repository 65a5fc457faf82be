#pragma once
/// \file
/// Mesh validation: topology and geometry report, and the gate the approximation needs
/// (closed, manifold, consistently oriented, finite, non-degenerate).

#include <string>
#include <vector>

#include "ssv/geometry/result.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::io {

struct MeshReport {
  int vertices = 0;
  int triangles = 0;
  int boundaryEdges = 0;        ///< edges used by exactly one triangle
  int nonManifoldEdges = 0;     ///< edges used by more than two triangles
  int nonManifoldVertices = 0;  ///< vertices whose triangle fan is not a single disk/cycle
  int inconsistentEdges = 0;    ///< interior edges traversed in the same direction twice
  int components = 0;           ///< connected components (through shared edges)
  int degenerateTriangles = 0;  ///< zero area or repeated / out-of-range vertex indices
  int duplicateTriangles = 0;   ///< same vertex set as another triangle
  int nonFiniteVertices = 0;
  int zeroAreaTriangles = 0;    ///< distinct indices but (numerically) zero area; included in
                                ///< degenerateTriangles
  int unreferencedVertices = 0; ///< vertices used by no (non-degenerate) triangle
  bool orientable = true;       ///< a consistent orientation exists (BFS 2-colouring succeeds)
  int genus = -1;               ///< for a closed manifold: from χ = V − E + F per component
                                ///< (sum over components); -1 when not closed/manifold/orientable
  std::vector<int> componentGenus;  ///< per component (empty when genus is -1)
  double bboxDiagonal = 0.0;
  double volume = 0.0;          ///< signed (negative = inward-facing)
  double area = 0.0;
  bool closed() const { return boundaryEdges == 0 && triangles > 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
  bool oriented() const { return inconsistentEdges == 0; }
};

MeshReport analyzeMesh(const TriangleMesh& mesh);

/// The topology counts of analyzeMesh alone (same definitions as MeshReport's fields), without
/// its geometry, components, orientation and genus: for callers that only compare topologies.
struct TopologyDefects {
  int boundaryEdges = 0;
  int nonManifoldEdges = 0;
  int nonManifoldVertices = 0;
};

TopologyDefects countTopologyDefects(const TriangleMesh& mesh);

struct PrepareMeshOptions {
  bool allowOpen = false;      ///< accepted for compatibility; open meshes are always accepted
  bool fixOrientation = true;  ///< re-orient inconsistent / inward-facing closed meshes
};

/// Everything the approximation pipeline needs from a mesh: validated, consistently
/// outward-oriented, degenerate triangles dropped. `warnings` lists what was fixed.
///
/// Policy: triangles with a repeated vertex index and exact duplicates (same vertex set as an
/// earlier triangle, either orientation) are dropped. Zero-area triangles with distinct
/// vertices are dropped only if dropping all of them opens no edge; otherwise all are kept (a
/// warning says so) because the surface needs them to stay closed. Unreferenced vertices are
/// dropped (`originalVertex` maps back). Every component is made consistently oriented by BFS
/// over its edges (keeping the orientation most of its triangles had); a closed component
/// whose signed volume is negative is flipped, except shells nested inside an odd number of
/// other shells (cavities, found by generalised winding number), which face inward.
/// What prepareMesh found and let through (the approximation's solid is the generalized
/// winding number's, so none of these is fatal). Counted on the kept triangles (after dropping
/// degenerate and duplicate ones), before orientation fixes.
struct MeshDefects {
  int boundaryEdges = 0;        ///< edges used by one triangle (open mesh)
  int nonManifoldEdges = 0;     ///< edges used by more than two triangles
  int nonManifoldVertices = 0;  ///< vertices whose fan is not one disk or cycle
  int components = 0;           ///< connected components through shared edges
  int flippedPatches = 0;       ///< edge-connected patches facing against their component
  bool nonOrientable = false;   ///< some component has no consistent orientation

  /// Open, non-manifold, flipped or non-orientable (several components alone are no defect).
  bool any() const {
    return boundaryEdges > 0 || nonManifoldEdges > 0 || nonManifoldVertices > 0 ||
           flippedPatches > 0 || nonOrientable;
  }
};

/// One line with the counts of `d` ("3 boundary edges, 0 non-manifold edges, …").
std::string describeDefects(const MeshDefects& d);

struct PreparedMesh {
  TriangleMesh mesh;
  MeshReport report;  ///< of the input, before fixes
  MeshDefects defects;  ///< of the kept triangles, before orientation fixes
  std::vector<std::string> warnings;
  std::vector<int> originalTriangle;  ///< index of each kept triangle in the input
  std::vector<int> originalVertex;    ///< index of each kept vertex in the input
};

/// Validates and fixes `mesh` read from `path` (used in messages). Refuses (one line naming
/// `path` and the problem): non-finite coordinates, indices out of range, no triangles (or none
/// left after dropping degenerate ones). Open, non-manifold, multi-component, flipped and
/// non-orientable meshes are accepted: `defects` counts them (a non-orientable component keeps
/// its input orientation, closed ones are still made to face outward when the whole mesh is
/// closed).
Result<PreparedMesh> prepareMesh(const TriangleMesh& mesh, const std::string& path,
                                 const PrepareMeshOptions& options = {});

}  // namespace ssv::io
