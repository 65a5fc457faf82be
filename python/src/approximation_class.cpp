// ssv.Mesh and ssv.Approximation as NumPy arrays, their writers, ssv.load_mesh and ssv.load.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "python_glue.h"
#include "python_types.h"
#include "ssv/geometry/mass_properties.h"
#include "ssv/io/atomic_file.h"
#include "ssv/io/gltf_export.h"
#include "ssv/io/mesh_io.h"
#include "ssv/io/mesh_validate.h"
#include "ssv/io/mjcf_export.h"
#include "ssv/sim/bullet/file_export.h"

namespace py = pybind11;

namespace ssv::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::object jsonToPy(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// Body name of the exports: the source mesh's stem, as the CLI ("mesh" without a source).
std::string bodyName(const io::ApproximationFile& f) {
  const std::string stem = std::filesystem::path(f.sourcePath).stem().string();
  return stem.empty() ? "mesh" : stem;
}

py::dict defects(const TriangleMesh& mesh) {
  const io::MeshReport r = io::analyzeMesh(mesh);
  py::dict d;
  d["boundary_edges"] = r.boundaryEdges;
  d["non_manifold_edges"] = r.nonManifoldEdges;
  d["non_manifold_vertices"] = r.nonManifoldVertices;
  d["inconsistent_edges"] = r.inconsistentEdges;
  d["degenerate_triangles"] = r.degenerateTriangles;
  d["duplicate_triangles"] = r.duplicateTriangles;
  d["non_finite_vertices"] = r.nonFiniteVertices;
  d["unreferenced_vertices"] = r.unreferencedVertices;
  d["components"] = r.components;
  d["closed"] = r.closed();
  d["manifold"] = r.manifold();
  d["oriented"] = r.oriented();
  return d;
}

PyMesh meshFromArrays(const py::object& verticesIn, const py::object& facesIn) {
  const py::array vertices = py::array::ensure(verticesIn), faces = py::array::ensure(facesIn);
  if (!vertices || !faces) throw py::value_error("vertices and faces must be arrays");
  if (vertices.ndim() != 2 || vertices.shape(1) != 3)
    throw py::value_error("vertices must be an (n, 3) array");
  if (faces.ndim() != 2 || faces.shape(1) != 3)
    throw py::value_error("faces must be an (m, 3) array");
  if (faces.size() > 0 && faces.dtype().kind() != 'i' && faces.dtype().kind() != 'u')
    throw py::value_error("faces must be an integer array");
  const DoubleArray v = DoubleArray::ensure(vertices);
  const auto f = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(faces);
  PyMesh m;
  const auto vr = v.unchecked<2>();
  for (py::ssize_t i = 0; i < vr.shape(0); ++i)
    m.mesh.vertices.emplace_back(vr(i, 0), vr(i, 1), vr(i, 2));
  const auto fr = f.unchecked<2>();
  for (py::ssize_t t = 0; t < fr.shape(0); ++t) {
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const long long idx = fr(t, k);
      if (idx < 0 || idx >= vr.shape(0))
        throw py::value_error("faces[" + std::to_string(t) + "] has vertex index " +
                              std::to_string(idx) + " outside [0, " + std::to_string(vr.shape(0)) +
                              ")");
      tri[std::size_t(k)] = int(idx);
    }
    m.mesh.triangles.push_back(tri);
  }
  return m;
}

// (K, 3, 3) core points as in .ssv.json: point p0; line p0, p1; rectangle p0 = origin,
// p1 = origin + edge0, p2 = origin + edge1; unused rows NaN.
py::array_t<double> corePoints(const std::vector<SSV>& ssvs) {
  py::array_t<double> a({py::ssize_t(ssvs.size()), py::ssize_t(3), py::ssize_t(3)});
  auto w = a.mutable_unchecked<3>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < ssvs.size(); ++i) {
    Vec3 p[3] = {Vec3::Constant(nan), Vec3::Constant(nan), Vec3::Constant(nan)};
    if (const auto* s = std::get_if<PointSSV>(&ssvs[i])) {
      p[0] = s->center;
    } else if (const auto* l = std::get_if<LineSSV>(&ssvs[i])) {
      p[0] = l->a;
      p[1] = l->b;
    } else if (const auto* r = std::get_if<RectSSV>(&ssvs[i])) {
      p[0] = r->origin;
      p[1] = r->origin + r->edge0;
      p[2] = r->origin + r->edge1;
    }
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) w(py::ssize_t(i), k, c) = p[k][c];
  }
  return a;
}

PyApproximation fromArrays(const py::object& kind, const py::object& points,
                           const py::object& radius) {
  const auto k = py::array_t<int, py::array::forcecast>::ensure(kind);
  const DoubleArray p = DoubleArray::ensure(points), r = DoubleArray::ensure(radius);
  if (!k || k.ndim() != 1) throw py::value_error("kind must be a (K,) integer array");
  const py::ssize_t n = k.shape(0);
  if (!p || p.ndim() != 3 || p.shape(0) != n || p.shape(1) != 3 || p.shape(2) != 3)
    throw py::value_error("points must be a (K, 3, 3) array");
  if (!r || r.ndim() != 1 || r.shape(0) != n) throw py::value_error("radius must be a (K,) array");
  const auto kr = k.unchecked<1>();
  const auto pr = p.unchecked<3>();
  const auto rr = r.unchecked<1>();
  PyApproximation out;
  for (py::ssize_t i = 0; i < n; ++i) {
    auto pt = [&](int row) { return Vec3(pr(i, row, 0), pr(i, row, 1), pr(i, row, 2)); };
    const double rad = rr(i);
    if (!std::isfinite(rad) || rad < 0.0)
      throw py::value_error("radius[" + std::to_string(i) + "] must be finite and >= 0");
    const int rows = kr(i) == 0 ? 1 : kr(i) == 1 ? 2 : kr(i) == 2 ? 3 : 0;
    if (rows == 0) throw py::value_error("kind[" + std::to_string(i) + "] must be 0, 1 or 2");
    for (int row = 0; row < rows; ++row)
      if (!pt(row).allFinite())
        throw py::value_error("points[" + std::to_string(i) + "] must be finite");
    if (kr(i) == 0) {
      out.file.ssvs.push_back(PointSSV{pt(0), rad});
    } else if (kr(i) == 1) {
      out.file.ssvs.push_back(LineSSV{pt(0), pt(1), rad});
    } else {
      const Vec3 e0 = pt(1) - pt(0), e1 = pt(2) - pt(0);
      if (std::abs(e0.dot(e1)) > 1e-9 * (e0.squaredNorm() + e1.squaredNorm()))
        throw py::value_error("points[" + std::to_string(i) +
                              "]: rectangle edges must be perpendicular");
      out.file.ssvs.push_back(RectSSV{pt(0), e0, e1, rad});
    }
  }
  return out;
}

void writeGltfPy(PyApproximation& a, const std::string& path, double density) {
  io::GltfBody body;
  body.name = bodyName(a.file);
  body.mesh = &a.requireMesh();
  body.ssvs = a.file.ssvs;
  body.density = density;
  if (Status s = io::writeGltf(path, {body}); !s.ok()) raiseFailure(s.error());
}

std::vector<std::string> writeMjcfPy(PyApproximation& a, const std::string& path, double density) {
  io::MjcfModel model;
  model.name = bodyName(a.file);
  model.bodies.push_back(
      io::MjcfBody{model.name, &a.requireMesh(), a.file.ssvs, Transform{}, density});
  Result<io::MjcfResult> r = io::writeMjcf(path, model);
  if (!r.ok()) raiseFailure(r.error());
  return r->warnings;
}

void writeBulletPy(const PyApproximation& a, const std::string& path) {
  Result<std::string> bytes = sim::bulletFileBytes(a.file.ssvs, bodyName(a.file));
  if (!bytes.ok()) raiseFailure(path + ": " + bytes.error());
  if (Status s = io::writeFileAtomic(path, *bytes); !s.ok()) raiseFailure(s.error());
}

py::dict massProperties(PyApproximation& a, double density) {
  if (!(density > 0.0) || !std::isfinite(density)) throw py::value_error("density must be > 0");
  const MassProperties mp = meshMassProperties(a.requireMesh());
  py::dict d;
  d["volume"] = mp.volume;
  d["mass"] = mp.volume * density;
  py::array_t<double> c(3), inertia({3, 3});
  for (int i = 0; i < 3; ++i) {
    c.mutable_at(i) = mp.centroid[i];
    for (int j = 0; j < 3; ++j) inertia.mutable_at(i, j) = mp.inertia(i, j) * density;
  }
  d["center_of_mass"] = c;
  d["inertia"] = inertia;
  return d;
}

void checkDensity(double density) {
  if (!(density >= 1e-12 && density <= 1e12))
    throw py::value_error("density must be in [1e-12, 1e12] kg/m^3");
}

}  // namespace

const TriangleMesh& PyApproximation::requireMesh() {
  if (mesh) return *mesh;
  if (file.sourcePath.empty())
    throw py::value_error("this approximation has no source mesh (made from arrays)");
  Result<TriangleMesh> in = io::readMesh(file.sourcePath);
  if (!in.ok()) raiseFailure(in.error());
  Result<io::PreparedMesh> prepared = io::prepareMesh(*in, file.sourcePath);
  if (!prepared.ok()) raiseFailure(prepared.error());
  mesh = std::make_shared<TriangleMesh>(std::move(prepared->mesh));
  return *mesh;
}

void bindMesh(py::module_& m) {
  py::class_<PyMesh>(m, "Mesh",
                     "A triangle mesh (metres). Mesh(vertices, faces) from an (n, 3) float array "
                     "and an (m, 3) integer array of counter-clockwise triangles.")
      .def(py::init(&meshFromArrays), py::arg("vertices"), py::arg("faces"))
      .def_property_readonly(
          "vertices",
          [](const PyMesh& pm) {
            py::array_t<double> a({py::ssize_t(pm.mesh.vertices.size()), py::ssize_t(3)});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < pm.mesh.vertices.size(); ++i)
              for (int c = 0; c < 3; ++c) w(py::ssize_t(i), c) = pm.mesh.vertices[i][c];
            return a;
          },
          "(n, 3) float64 vertex positions (a copy).")
      .def_property_readonly(
          "faces",
          [](const PyMesh& pm) {
            py::array_t<std::int32_t> a({py::ssize_t(pm.mesh.triangles.size()), py::ssize_t(3)});
            auto w = a.mutable_unchecked<2>();
            for (std::size_t t = 0; t < pm.mesh.triangles.size(); ++t)
              for (int c = 0; c < 3; ++c)
                w(py::ssize_t(t), c) = pm.mesh.triangles[t][std::size_t(c)];
            return a;
          },
          "(m, 3) int32 vertex indices per triangle (a copy).")
      .def_property_readonly(
          "defects", [](const PyMesh& pm) { return defects(pm.mesh); },
          "dict of the validation counts (boundary_edges, non_manifold_edges, ...) and the flags "
          "closed, manifold, oriented; approximate() needs closed and manifold.")
      .def_readonly("path", &PyMesh::path, "the file it was read from ('' for arrays)")
      .def("__repr__", [](const PyMesh& pm) {
        return "<ssv.Mesh " + std::to_string(pm.mesh.numVertices()) + " vertices, " +
               std::to_string(pm.mesh.numTriangles()) + " faces>";
      });
  m.def(
      "load_mesh",
      [](const std::string& path) {
        Result<TriangleMesh> r = [&] {
          py::gil_scoped_release release;
          return io::readMesh(path);
        }();
        if (!r.ok()) raiseFailure(r.error());
        return PyMesh{path, std::move(*r)};
      },
      py::arg("path"),
      "Read a mesh file (OFF, OBJ, STL, PLY, glTF/GLB) as is. Raises OSError or ValueError "
      "with the CLI's one-line message.");
}

void bindApproximationClass(py::module_& m) {
  py::class_<PyApproximation>(m, "Approximation",
                              "SSVs fitted to a mesh: the content of an .ssv.json. SSV i has "
                              "kind[i] (0 point, 1 line, 2 rectangle), points[i] and radius[i].")
      .def_static("from_arrays", &fromArrays, py::arg("kind"), py::arg("points"), py::arg("radius"),
                  "SSVs from arrays as .kind, .points, .radius return them (no source mesh).")
      .def("__len__", [](const PyApproximation& a) { return a.file.ssvs.size(); })
      .def_property_readonly(
          "kind",
          [](const PyApproximation& a) {
            py::array_t<std::int32_t> k(py::ssize_t(a.file.ssvs.size()));
            for (std::size_t i = 0; i < a.file.ssvs.size(); ++i)
              k.mutable_at(py::ssize_t(i)) = int(kindOf(a.file.ssvs[i]));
            return k;
          },
          "(K,) int32: 0 point (sphere), 1 line (capsule), 2 rectangle (rounded box).")
      .def_property_readonly(
          "points", [](const PyApproximation& a) { return corePoints(a.file.ssvs); },
          "(K, 3, 3) float64 core points (m): point [centre, nan, nan]; line [a, b, nan]; "
          "rectangle [origin, origin + edge0, origin + edge1] (the frame, edges perpendicular).")
      .def_property_readonly(
          "radius",
          [](const PyApproximation& a) {
            py::array_t<double> r(py::ssize_t(a.file.ssvs.size()));
            for (std::size_t i = 0; i < a.file.ssvs.size(); ++i)
              r.mutable_at(py::ssize_t(i)) = radiusOf(a.file.ssvs[i]);
            return r;
          },
          "(K,) float64 sphere radius of every SSV (m).")
      .def_property_readonly(
          "triangle_region",
          [](const PyApproximation& a) {
            py::array_t<std::int32_t> r(py::ssize_t(a.file.triangleRegion.size()));
            for (std::size_t i = 0; i < a.file.triangleRegion.size(); ++i)
              r.mutable_at(py::ssize_t(i)) = a.file.triangleRegion[i];
            return r;
          },
          "(m,) int32: the SSV of every input triangle.")
      .def_property_readonly(
          "stats", [](const PyApproximation& a) { return jsonToPy(a.file.stats); },
          "dict: the stats of `ssv approximate --json` (method, counts, error figures, ...).")
      .def_property_readonly(
          "error",
          [](const PyApproximation& a) {
            nlohmann::json e = nlohmann::json::object();
            for (const auto& [k, v] : a.file.stats.items())
              if (k.rfind("epsilon", 0) == 0 || k.rfind("hausdorff", 0) == 0 ||
                  k.rfind("union_", 0) == 0 || k == "iou" || k == "bbox_diagonal")
                e[k] = v;
            return jsonToPy(e);
          },
          "dict: the CLI's error figures (epsilon, epsilon_over_diag, hausdorff, union_*, "
          "iou, bbox_diagonal; metres or fractions of the bounding-box diagonal).")
      .def_property_readonly(
          "source", [](const PyApproximation& a) { return a.file.sourcePath; },
          "the mesh file it was fitted to ('' for arrays).")
      .def("mass_properties", &massProperties, py::arg("density") = 1000.0,
           "dict volume (m^3), mass (kg), center_of_mass (3,), inertia (3, 3) about it (kg m^2) "
           "of the closed mesh at `density` (kg/m^3), as the exports write them.")
      .def(
          "save",
          [](const PyApproximation& a, const std::string& path) {
            if (Status s = io::writeApproximation(path, a.file); !s.ok()) raiseFailure(s.error());
          },
          py::arg("path"), "Write the .ssv.json (atomically): the bytes of `ssv approximate -o`.")
      .def(
          "to_gltf",
          [](PyApproximation& a, const std::string& path, double density) {
            checkDensity(density);
            writeGltfPy(a, path, density);
          },
          py::arg("path"), py::arg("density") = 1000.0,
          "Write a .glb with the render mesh and KHR_physics colliders (`--gltf`).")
      .def(
          "to_mjcf",
          [](PyApproximation& a, const std::string& path, double density) {
            checkDensity(density);
            return writeMjcfPy(a, path, density);
          },
          py::arg("path"), py::arg("density") = 1000.0,
          "Write a MuJoCo model (`--mjcf`: .xml and the render mesh .stl beside it); returns "
          "the warnings.")
      .def("to_bullet", &writeBulletPy, py::arg("path"),
           "Write the SSVs as one btCompoundShape (.bullet, `--bullet`).")
      .def("__repr__", [](const PyApproximation& a) {
        return "<ssv.Approximation " + std::to_string(a.file.ssvs.size()) + " SSVs of '" +
               a.file.sourcePath + "'>";
      });
  m.def(
      "load",
      [](const std::string& path) {
        Result<io::ApproximationFile> f = io::readApproximation(path);
        if (!f.ok()) raiseFailure(f.error());
        PyApproximation a;
        a.file = std::move(*f);
        return a;
      },
      py::arg("path"),
      "Read an .ssv.json. The source mesh is read when an export or mass_properties needs it.");
}

}  // namespace ssv::python
