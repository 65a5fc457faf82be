#pragma once
// The C++ objects behind ssv.Mesh and ssv.Approximation.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "ssv/geometry/triangle_mesh.h"
#include "ssv/io/ssv_json.h"

namespace ssv::python {

/// ssv.Mesh: a triangle mesh as read (not yet validated) and where it came from.
struct PyMesh {
  std::string path;  ///< "" for a mesh made from arrays
  TriangleMesh mesh;
};

/// ssv.Approximation: the `.ssv.json` document and the prepared mesh it was fitted to.
struct PyApproximation {
  io::ApproximationFile file;
  /// The prepared mesh (render mesh of the exports, mass properties); null for a document
  /// loaded from a file until its source mesh is read.
  std::shared_ptr<const TriangleMesh> mesh;
  /// The prepared mesh, reading file.sourcePath when loaded; raises when it cannot.
  const TriangleMesh& requireMesh();
};

void bindApproximationClass(pybind11::module_& m);

}  // namespace ssv::python
