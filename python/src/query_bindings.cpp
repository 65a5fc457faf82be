// ssv.distance and ssv.signed_distance: batch_queries.h over NumPy arrays, GIL released, in
// chunks between which Ctrl+C is polled.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "python_glue.h"
#include "python_types.h"
#include "ssv/python/batch_queries.h"

namespace py = pybind11;

namespace ssv::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
constexpr std::size_t kChunk = 1 << 14;  // poses or points between two polls of Ctrl+C

// (N, 4, 4) rigid transforms or (N, 7) x, y, z, qw, qx, qy, qz → transforms.
std::vector<Transform> parsePoses(const py::object& arr) {
  const DoubleArray a = DoubleArray::ensure(arr);
  if (!a) throw py::value_error("poses must be a float array");
  std::vector<Transform> out;
  const double* d = a.data();
  if (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4) {
    for (py::ssize_t k = 0; k < a.shape(0); ++k, d += 16) {
      Transform t;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) t.R(i, j) = d[4 * i + j];
        t.p[i] = d[4 * i + 3];
      }
      const bool lastRow = d[12] == 0.0 && d[13] == 0.0 && d[14] == 0.0 && d[15] == 1.0;
      const double orth = (t.R.transpose() * t.R - Mat3::Identity()).cwiseAbs().maxCoeff();
      if (!lastRow || !(orth < 1e-6) || !(t.R.determinant() > 0.0) || !t.p.allFinite())
        throw py::value_error(
            "poses[" + std::to_string(k) +
            "] is not a rigid transform (rotation, translation, last row 0 0 0 1)");
      out.push_back(t);
    }
  } else if (a.ndim() == 2 && a.shape(1) == 7) {
    for (py::ssize_t k = 0; k < a.shape(0); ++k, d += 7) {
      bool finite = true;
      for (int i = 0; i < 7; ++i) finite = finite && std::isfinite(d[i]);
      const double qn = d[3] * d[3] + d[4] * d[4] + d[5] * d[5] + d[6] * d[6];
      if (!finite || !(qn > 1e-24))
        throw py::value_error(
            "poses[" + std::to_string(k) +
            "] must be finite x, y, z, qw, qx, qy, qz with a non-zero quaternion");
      out.push_back(poseFromXyzQuat(d));
    }
  } else {
    throw py::value_error("poses must be an (N, 4, 4) or (N, 7) array");
  }
  return out;
}

void requireSsvs(const PyApproximation& a, const char* name) {
  if (a.file.ssvs.empty()) throw py::value_error(std::string(name) + " has no SSVs");
}

py::dict distancePy(const PyApproximation& a, const PyApproximation& b, const py::object& poses,
                    std::optional<int> threads) {
  requireSsvs(a, "a");
  requireSsvs(b, "b");
  if (threads && (*threads < 0 || *threads > 1024))
    throw py::value_error("threads must be in [0, 1024]");
  const std::vector<Transform> xf = parsePoses(poses);
  const py::ssize_t n = py::ssize_t(xf.size());
  py::array_t<double> dist(n), pa({n, py::ssize_t(3)}), pb({n, py::ssize_t(3)}),
      nrm({n, py::ssize_t(3)});
  py::array_t<std::int32_t> ia(n), ib(n);
  std::vector<SetDistance> res;
  for (std::size_t begin = 0; begin < xf.size(); begin += kChunk) {
    const std::size_t end = std::min(xf.size(), begin + kChunk);
    const std::vector<Transform> part(xf.begin() + std::ptrdiff_t(begin),
                                      xf.begin() + std::ptrdiff_t(end));
    {
      py::gil_scoped_release release;
      setDistances(a.file.ssvs, b.file.ssvs, part, threads.value_or(0), &res);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    for (std::size_t k = 0; k < res.size(); ++k) {
      const py::ssize_t i = py::ssize_t(begin + k);
      dist.mutable_at(i) = res[k].distance;
      ia.mutable_at(i) = res[k].ssvA;
      ib.mutable_at(i) = res[k].ssvB;
      for (int c = 0; c < 3; ++c) {
        pa.mutable_at(i, c) = res[k].pointA[c];
        pb.mutable_at(i, c) = res[k].pointB[c];
        nrm.mutable_at(i, c) = res[k].normal[c];
      }
    }
  }
  py::dict d;
  d["distance"] = dist;
  d["point_a"] = pa;
  d["point_b"] = pb;
  d["normal"] = nrm;
  d["ssv_a"] = ia;
  d["ssv_b"] = ib;
  return d;
}

py::array_t<double> signedDistancePy(const PyApproximation& a, const py::object& points,
                                     std::optional<int> threads) {
  requireSsvs(a, "a");
  if (threads && (*threads < 0 || *threads > 1024))
    throw py::value_error("threads must be in [0, 1024]");
  const DoubleArray p = DoubleArray::ensure(points);
  if (!p || p.ndim() != 2 || p.shape(1) != 3)
    throw py::value_error("points must be an (N, 3) array");
  const std::size_t n = std::size_t(p.shape(0));
  for (std::size_t i = 0; i < 3 * n; ++i)
    if (!std::isfinite(p.data()[i])) throw py::value_error("points must be finite");
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  double* o = out.mutable_data();
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t count = std::min(n - begin, kChunk);
    {
      py::gil_scoped_release release;
      signedDistances(a.file.ssvs, p.data() + 3 * begin, count, threads.value_or(0), o + begin);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return out;
}

}  // namespace

void bindQueries(py::module_& m) {
  m.def("distance", &distancePy, py::arg("a"), py::arg("b"), py::arg("poses"),
        py::arg("threads") = py::none(),
        "Signed distance between SSV sets a and b for N poses of b in a's frame.\n\n"
        "poses: (N, 4, 4) rigid transforms or (N, 7) rows x, y, z, qw, qx, qy, qz.\n"
        "Returns a dict of arrays: distance (N,) (m; negative = penetration depth), point_a,\n"
        "point_b (N, 3) closest surface points and normal (N, 3) unit from a to b, all in a's\n"
        "frame, and ssv_a, ssv_b (N,) the closest pair. Every SSV pair is evaluated (the\n"
        "geometry core's coreDistance), over all cores (threads: None or 0 = all) with the GIL\n"
        "released.");
  m.def("signed_distance", &signedDistancePy, py::arg("a"), py::arg("points"),
        py::arg("threads") = py::none(),
        "Signed distance (N,) of (N, 3) points (a's frame, m) to the union of a's SSVs: exact\n"
        "outside, negative inside (minus the depth in the deepest SSV).");
}

}  // namespace ssv::python
