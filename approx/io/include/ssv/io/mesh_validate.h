#pragma once
/// \file
/// Mesh validation: topology and geometry report, and the gate the approximation needs
/// (closed, manifold, consistently oriented, finite, non-degenerate).

#include <string>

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
  int degenerateTriangles = 0;  ///< zero area or repeated vertex indices
  int duplicateTriangles = 0;   ///< same vertex set as another triangle
  int nonFiniteVertices = 0;
  int genus = -1;               ///< for a closed manifold: from χ = V − E + F per component
  double bboxDiagonal = 0.0;
  double volume = 0.0;          ///< signed (negative = inward-facing)
  double area = 0.0;
  bool closed() const { return boundaryEdges == 0 && triangles > 0; }
  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
  bool oriented() const { return inconsistentEdges == 0; }
};

MeshReport analyzeMesh(const TriangleMesh& mesh);

struct PrepareMeshOptions {
  bool allowOpen = false;      ///< accept boundary edges (the medial axis then is unreliable)
  bool fixOrientation = true;  ///< re-orient inconsistent / inward-facing closed meshes
};

/// Everything the approximation pipeline needs from a mesh: validated, consistently
/// outward-oriented, degenerate triangles dropped. `warnings` lists what was fixed.
struct PreparedMesh {
  TriangleMesh mesh;
  MeshReport report;  ///< of the input, before fixes
  std::vector<std::string> warnings;
  std::vector<int> originalTriangle;  ///< index of each kept triangle in the input
};

/// Validates and fixes `mesh` read from `path` (used in messages). Refuses (one line naming
/// `path` and the defect with counts): open, non-manifold, non-finite, no triangles.
Result<PreparedMesh> prepareMesh(const TriangleMesh& mesh, const std::string& path,
                                 const PrepareMeshOptions& options = {});

}  // namespace ssv::io
