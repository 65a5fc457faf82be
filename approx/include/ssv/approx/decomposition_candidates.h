#pragma once
/// \file
/// Candidate decompositions of machined parts for the automatic method (auto_method.h): a box
/// is a stack of rectangle SSVs (slabs), a plate one thin rectangle, a shaft a stack of strips;
/// each slab is the SSV inscribed in the box bounding the part's cross-section over the slab,
/// so the union stays inside the part's flat faces (its radius is half the box's smallest side,
/// not eq. (1)'s mean). Section slabs (SectionVolume) split each slab's cross-section into
/// rectangles of the part's interior, so holes and gaps stay empty.

#include <cstdint>
#include <string>
#include <vector>

#include "ssv/approx/union_score.h"
#include "ssv/approx/voxelize.h"
#include "ssv/geometry/ssv.h"
#include "ssv/geometry/triangle_mesh.h"

namespace ssv::approx {

/// Area fraction of `mesh` in planar patches: edge-connected triangles whose normals agree
/// within 1° with the normal of the patch's seed (its lowest-numbered triangle), counted when a
/// patch holds at least 0.2 % of the area. A curved surface, however finely tessellated, gives
/// patches of about a degree and counts as not planar.
double planarPatchFraction(const TriangleMesh& mesh);

/// The SSV touching all six faces of the box center + frame·[−h, h] (frame: orthonormal
/// columns; h ≥ 0, half extents along them): radius the smallest half extent, the core in the
/// plane of the other two axes, inset by the radius (an LSS or PSS when those are as small).
SSV inscribedSSV(const Vec3& center, const Mat3& frame, const Vec3& halfExtents);

/// A part's frame (orthonormal columns, right-handed): the normal of the largest total area
/// of triangles (normals within 2° grouped, either sign), then the largest-area normal
/// perpendicular to it (within 2°), then their cross product. A missing axis is taken from
/// `fallback` (e.g. the PCA axes), made orthogonal.
Mat3 dominantFrame(const TriangleMesh& mesh, const std::vector<int>& triangles,
                   const Mat3& fallback);

/// `n` ≥ 1 slabs of equal thickness across frame column `axis` of the part `triangles`: slab i
/// is the inscribedSSV of the box bounding (in `frame`) the triangles clipped to the slab.
/// Empty slabs (gaps along the axis) give no SSV.
std::vector<SSV> slabStack(const TriangleMesh& mesh, const std::vector<int>& triangles,
                           const Mat3& frame, int axis, int n);

/// The interior of a part (`triangles`, closed) on a grid aligned with `frame`, for slab stacks
/// that follow the part's cross-sections: a slab's section is split into rectangles of inside
/// cells, so holes, gaps and notches of the section stay empty (a washer's slab becomes four
/// strips around its hole, not one plate across it).
class SectionVolume {
 public:
  /// `cells` along the part's longest extent in `frame` (plus one cell of padding).
  SectionVolume(const TriangleMesh& mesh, const std::vector<int>& triangles, const Mat3& frame,
                int cells = 64);
  /// Inside cells of the part (0: too thin for the grid; sectionSlabs then gives nothing).
  std::int64_t insideCount() const { return voxels_.insideCount; }
  /// `n` ≥ 1 slabs of equal thickness across frame column `axis` (the part's extent along it,
  /// as slabStack). A cell of slab i's section is occupied when it is inside in at least half
  /// of the slab's cell layers (the layer nearest the slab's middle when no cell centre lies in
  /// it). Greedy, up to `maxPerSlab` times: the largest rectangle of occupied cells not yet
  /// taken (ties to the lowest cell index), kept while it holds at least `minFraction` of the
  /// section's cells; each rectangle × the slab is a box, and the SSV its inscribedSSV.
  std::vector<SSV> sectionSlabs(int axis, int n, int maxPerSlab, double minFraction = 0.04) const;

 private:
  Mat3 frame_;
  double lo_[3], hi_[3];  // the part's extent along the frame axes
  VoxelGrid voxels_;      // of the part mapped to frame coordinates
};

/// Each triangle's SSV: the one whose surface is nearest its centroid (|signed distance|,
/// ties to the lower index). `ssvs` must not be empty.
std::vector<int> nearestSSVRegions(const TriangleMesh& mesh, const std::vector<SSV>& ssvs);

/// One candidate decomposition of a mesh.
struct Decomposition {
  std::string name;  ///< "medial", "components", "kmeans", "slabs", "sections"
  std::vector<SSV> ssvs;
  std::vector<int> triangleRegion;  ///< one per triangle, into ssvs
  UnionScore score;
};

/// Slab-stack candidates of a mesh for frames × axes × slab counts, at most `budget` SSVs each:
/// per connected component (`components`: one label per triangle) its dominant frame and the
/// PCA frame `pcaFrames[c]`, each component's slab count in proportion to its bounding-box
/// extent along the axis (at least 1). "slabs": slabStack; "sections": SectionVolume's
/// sectionSlabs with 1–8 rectangles per slab (a component too thin for its grid: slabStack).
std::vector<Decomposition> slabDecompositions(const TriangleMesh& mesh,
                                              const std::vector<int>& components,
                                              int componentCount,
                                              const std::vector<Mat3>& pcaFrames, int budget);

}  // namespace ssv::approx
