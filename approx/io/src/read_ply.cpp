// PLY reader (Turk's polygon file format): ascii, binary_little_endian and binary_big_endian.
// Reads x, y, z of the "vertex" element (any numeric type) and the first list property of the
// "face" element (preferring "vertex_indices" / "vertex_index"); every other element and
// property is skipped according to its declared type, so files with normals, colours, texture
// coordinates, edges or materials read fine. Polygons are fan-triangulated.
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "mesh_readers.h"

namespace ssv::io::detail {

namespace {

enum class PlyType {
  kInt8,
  kUInt8,
  kInt16,
  kUInt16,
  kInt32,
  kUInt32,
  kFloat32,
  kFloat64,
  kInvalid
};

PlyType plyType(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::kInt8;
  if (s == "uchar" || s == "uint8") return PlyType::kUInt8;
  if (s == "short" || s == "int16") return PlyType::kInt16;
  if (s == "ushort" || s == "uint16") return PlyType::kUInt16;
  if (s == "int" || s == "int32") return PlyType::kInt32;
  if (s == "uint" || s == "uint32") return PlyType::kUInt32;
  if (s == "float" || s == "float32") return PlyType::kFloat32;
  if (s == "double" || s == "float64") return PlyType::kFloat64;
  return PlyType::kInvalid;
}

size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUInt8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUInt16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUInt32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
    case PlyType::kInvalid:
      return 0;
  }
  return 0;
}

/// A face index read as a double, for an error message: exact when it is an integer that fits,
/// otherwise as %g (casting a huge or non-finite value to an integer is undefined).
std::string formatIndex(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e15) {
    return std::to_string(static_cast<std::int64_t>(v));
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool isIntegral(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kInvalid;       // value type (item type for lists)
  PlyType countType = PlyType::kInvalid;  // kInvalid for scalar properties
  bool isList() const { return countType != PlyType::kInvalid; }
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// Reads binary values with the file's byte order; all reads are bounds-checked.
class BinaryCursor {
 public:
  BinaryCursor(std::string_view data, size_t pos, bool bigEndian)
      : data_(data),
        pos_(std::min(pos, data.size())),
        swap_(bigEndian != (std::endian::native == std::endian::big)) {}
  bool read(PlyType t, double& v) {
    const size_t n = typeSize(t);
    if (remaining() < n) return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (swap_) {
      for (size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    }
    switch (t) {
      case PlyType::kInt8: {
        std::int8_t x;
        std::memcpy(&x, b, 1);
        v = x;
        break;
      }
      case PlyType::kUInt8: {
        v = b[0];
        break;
      }
      case PlyType::kInt16: {
        std::int16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case PlyType::kUInt16: {
        std::uint16_t x;
        std::memcpy(&x, b, 2);
        v = x;
        break;
      }
      case PlyType::kInt32: {
        std::int32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case PlyType::kUInt32: {
        std::uint32_t x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case PlyType::kFloat32: {
        float x;
        std::memcpy(&x, b, 4);
        v = x;
        break;
      }
      case PlyType::kFloat64: {
        double x;
        std::memcpy(&x, b, 8);
        v = x;
        break;
      }
      case PlyType::kInvalid:
        return false;
    }
    return true;
  }
  bool skip(size_t n) {
    if (remaining() < n) return false;
    pos_ += n;
    return true;
  }
  size_t remaining() const { return data_.size() - pos_; }

 private:
  std::string_view data_;
  size_t pos_;
  bool swap_;
};

/// ASCII body: a flat stream of whitespace-separated tokens (line breaks carry no meaning).
class AsciiCursor {
 public:
  AsciiCursor(std::string_view data, size_t pos) : data_(data), pos_(pos) {}
  bool next(std::string_view& tok) {
    while (pos_ < data_.size() && (isSpace(data_[pos_]) || data_[pos_] == '\n')) ++pos_;
    if (pos_ >= data_.size()) return false;
    const size_t b = pos_;
    while (pos_ < data_.size() && !isSpace(data_[pos_]) && data_[pos_] != '\n') ++pos_;
    tok = data_.substr(b, pos_ - b);
    return true;
  }

 private:
  std::string_view data_;
  size_t pos_;
};

enum class Format { kAscii, kLittle, kBig, kUnknown };

/// The header after the 'ply' line, up to 'end_header' (`lr` is left on the first body byte).
struct PlyHeader {
  Format format = Format::kUnknown;
  std::vector<PlyElement> elements;
};

Result<PlyHeader> parsePlyHeader(LineReader& lr) {
  std::string_view line;
  std::vector<std::string_view> tokens;
  PlyHeader h;
  Format& format = h.format;
  std::vector<PlyElement>& elements = h.elements;
  bool ended = false;
  while (lr.next(line)) {
    tokenize(line, tokens);
    if (tokens.empty()) continue;
    const std::string_view k = tokens[0];
    const std::string at = "header line " + std::to_string(lr.lineNumber()) + ": ";
    if (k == "format") {
      if (tokens.size() < 2) return Result<PlyHeader>::failure(at + "'format' without a value");
      if (tokens[1] == "ascii")
        format = Format::kAscii;
      else if (tokens[1] == "binary_little_endian")
        format = Format::kLittle;
      else if (tokens[1] == "binary_big_endian")
        format = Format::kBig;
      else
        return Result<PlyHeader>::failure(at + "unknown format '" + printable(tokens[1]) + "'");
    } else if (k == "comment" || k == "obj_info" || k == "Created") {
      // "Created by Blender3D ...": Blender 2.4x writes its comment without the keyword.
    } else if (k == "element") {
      std::int64_t count = 0;
      if (tokens.size() < 3 || !parseInt(tokens[2], count) || count < 0) {
        return Result<PlyHeader>::failure(at + "expected 'element NAME COUNT'");
      }
      elements.push_back({std::string(tokens[1]), count, {}});
    } else if (k == "property") {
      if (elements.empty())
        return Result<PlyHeader>::failure(at + "'property' before any 'element'");
      PlyProperty p;
      if (tokens.size() >= 2 && tokens[1] == "list") {
        if (tokens.size() < 5)
          return Result<PlyHeader>::failure(at + "expected 'property list COUNTTYPE TYPE NAME'");
        p.countType = plyType(tokens[2]);
        p.type = plyType(tokens[3]);
        p.name = std::string(tokens[4]);
        if (p.countType == PlyType::kInvalid || p.type == PlyType::kInvalid ||
            !isIntegral(p.countType)) {
          return Result<PlyHeader>::failure(at + "bad list property types '" +
                                            printable(tokens[2]) + " " + printable(tokens[3]) +
                                            "'");
        }
      } else {
        if (tokens.size() < 3)
          return Result<PlyHeader>::failure(at + "expected 'property TYPE NAME'");
        p.type = plyType(tokens[1]);
        p.name = std::string(tokens[2]);
        if (p.type == PlyType::kInvalid) {
          return Result<PlyHeader>::failure(at + "unknown property type '" + printable(tokens[1]) +
                                            "'");
        }
      }
      elements.back().properties.push_back(std::move(p));
    } else if (k == "end_header") {
      ended = true;
      break;
    } else {
      return Result<PlyHeader>::failure(at + "unexpected '" + printable(k) + "' in the PLY header");
    }
  }
  if (!ended) return Result<PlyHeader>::failure("truncated PLY header (no 'end_header')");
  if (format == Format::kUnknown)
    return Result<PlyHeader>::failure("PLY header has no 'format' line");

  return h;
}

/// Where the data we read lives: the vertex element's x, y, z and the face element's index
/// list (preferring "vertex_indices" / "vertex_index", else the first integer list).
struct PlyLayout {
  int vx = -1, vy = -1, vz = -1, faceList = -1;
  const PlyElement* vertexEl = nullptr;
  const PlyElement* faceEl = nullptr;
};

Result<PlyLayout> locateProperties(const std::vector<PlyElement>& elements) {
  PlyLayout l;
  int& vx = l.vx;
  int& vy = l.vy;
  int& vz = l.vz;
  int& faceList = l.faceList;
  const PlyElement*& vertexEl = l.vertexEl;
  const PlyElement*& faceEl = l.faceEl;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex" && !vertexEl) {
      vertexEl = &e;
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const PlyProperty& p = e.properties[i];
        if (p.isList()) continue;
        if (p.name == "x") vx = static_cast<int>(i);
        if (p.name == "y") vy = static_cast<int>(i);
        if (p.name == "z") vz = static_cast<int>(i);
      }
    } else if (e.name == "face" && !faceEl) {
      faceEl = &e;
      for (size_t i = 0; i < e.properties.size(); ++i) {
        const PlyProperty& p = e.properties[i];
        if (!p.isList() || !isIntegral(p.type)) continue;
        if (p.name == "vertex_indices" || p.name == "vertex_index") {
          faceList = static_cast<int>(i);
          break;
        }
        if (faceList < 0) faceList = static_cast<int>(i);
      }
    }
  }
  if (!vertexEl) return Result<PlyLayout>::failure("PLY file has no 'vertex' element");
  if (vx < 0 || vy < 0 || vz < 0)
    return Result<PlyLayout>::failure("the vertex element lacks an x, y or z property");
  if (!faceEl || faceEl->count == 0)
    return Result<PlyLayout>::failure("PLY file has no faces (a point cloud?)");
  if (faceList < 0)
    return Result<PlyLayout>::failure("the face element has no integer list of vertex indices");
  return l;
}

/// Every element instance takes at least one byte and at least its properties' bytes (binary:
/// the scalars and list counts; ASCII: a digit and a separator each): refuses counts that the
/// `dataBytes` after the header cannot hold, before anything is allocated for them.
Status checkElementCounts(const std::vector<PlyElement>& elements, Format format,
                          const PlyElement* vertexEl, std::uint64_t dataBytes,
                          std::size_t fileSize) {
  for (const PlyElement& e : elements) {
    std::uint64_t minBytes = 0;
    bool scalars = true;  // binary scalar vertices get the exact message further down
    for (const PlyProperty& p : e.properties) {
      scalars = scalars && !p.isList();
      minBytes += format == Format::kAscii ? 2 : typeSize(p.isList() ? p.countType : p.type);
    }
    minBytes = std::max<std::uint64_t>(minBytes, 1);
    const bool exactLater = format != Format::kAscii && scalars && &e == vertexEl;
    if (e.count > static_cast<std::int64_t>(fileSize) ||
        (!exactLater && static_cast<std::uint64_t>(e.count) > (dataBytes + 1) / minBytes)) {
      return Status::failure("header declares " + std::to_string(e.count) + " " + e.name +
                             " elements but the file has only " + std::to_string(dataBytes) +
                             " bytes of data (truncated?)");
    }
  }

  return {};
}

/// Reads the body element by element into `mesh`.
class PlyBodyReader {
 public:
  PlyBodyReader(std::string_view data, size_t pos, Format format, const PlyLayout& layout)
      : binary_(format != Format::kAscii),
        bin_(data, pos, format == Format::kBig),
        asc_(data, pos),
        l_(layout),
        nv_(layout.vertexEl->count) {}

  Status readElement(const PlyElement& e) {
    const bool isVertex = &e == l_.vertexEl;
    const bool isFace = &e == l_.faceEl;
    // Fast path: a binary element of scalar properties that we do not need.
    bool allScalar = true;
    size_t recordSize = 0;
    for (const PlyProperty& p : e.properties) {
      allScalar = allScalar && !p.isList();
      recordSize += typeSize(p.type);
    }
    if (binary_ && allScalar && !isVertex && !isFace) {
      const std::uint64_t bytes = static_cast<std::uint64_t>(e.count) * recordSize;
      if (bytes > bin_.remaining()) {
        return Status::failure("truncated binary PLY (element '" + e.name + "' needs " +
                               std::to_string(bytes) + " bytes, " +
                               std::to_string(bin_.remaining()) + " left)");
      }
      (void)bin_.skip(static_cast<size_t>(bytes));
      return {};
    }
    if (binary_ && allScalar && isVertex &&
        static_cast<std::uint64_t>(e.count) * recordSize > bin_.remaining()) {
      return Status::failure("truncated binary PLY (expected " + std::to_string(e.count) +
                             " vertices of " + std::to_string(recordSize) + " bytes, only " +
                             std::to_string(bin_.remaining()) + " bytes of data)");
    }
    if (isVertex) mesh.vertices.reserve(static_cast<size_t>(e.count));
    for (std::int64_t i = 0; i < e.count; ++i)
      if (Status st = readRecord(e, i, isVertex, isFace); !st) return st;
    return {};
  }

  TriangleMesh mesh;

 private:
  /// Reads one value of type t; false at end of data or on a malformed ASCII token.
  bool readValue(PlyType t, double& v) {
    if (binary_) return bin_.read(t, v);
    std::string_view tok;
    if (!asc_.next(tok)) return false;
    if (!parseDouble(tok, v)) {
      badToken_ = printable(tok);
      return false;
    }
    return true;
  }

  Status truncated(const PlyElement& e, std::int64_t i) const {
    if (!badToken_.empty()) {
      return Status::failure("'" + badToken_ + "' is not a number (in " + e.name + " " +
                             std::to_string(i) + ")");
    }
    return Status::failure(std::string("truncated ") + (binary_ ? "binary" : "ASCII") +
                           " PLY (data ends in " + e.name + " " + std::to_string(i) + " of " +
                           std::to_string(e.count) + ")");
  }

  /// List property `prop` of record i of `e`: its length, then the items (the face indices
  /// when `wanted`, appended as a fan).
  Status readList(const PlyElement& e, std::int64_t i, const PlyProperty& prop, bool wanted) {
    double countD = 0.0;
    if (!readValue(prop.countType, countD)) return truncated(e, i);
    if (countD < 0 || countD != std::floor(countD) || countD > 1e6) {
      return Status::failure(e.name + " " + std::to_string(i) + ": bad list length " +
                             std::to_string(countD));
    }
    const auto count = static_cast<std::int64_t>(countD);
    if (wanted) {
      if (count < 3) {
        return Status::failure("face " + std::to_string(i) + " has " + std::to_string(count) +
                               " vertices (at least 3 needed)");
      }
      poly_.clear();
    }
    if (binary_ && !wanted) {
      const std::uint64_t bytes = static_cast<std::uint64_t>(count) * typeSize(prop.type);
      if (!bin_.skip(static_cast<size_t>(std::min<std::uint64_t>(bytes, SIZE_MAX))))
        return truncated(e, i);
      return {};
    }
    for (std::int64_t k = 0; k < count; ++k) {
      double v = 0.0;
      if (!readValue(prop.type, v)) return truncated(e, i);
      if (wanted) {
        if (v < 0 || v >= static_cast<double>(nv_) || v != std::floor(v)) {
          return Status::failure("face " + std::to_string(i) + " references vertex " +
                                 formatIndex(v) + " but the file has " + std::to_string(nv_));
        }
        poly_.push_back(static_cast<int>(v));
      }
    }
    if (wanted) appendFan(poly_, mesh.triangles);
    return {};
  }

  Status readRecord(const PlyElement& e, std::int64_t i, bool isVertex, bool isFace) {
    Vec3 p = Vec3::Zero();
    for (size_t pi = 0; pi < e.properties.size(); ++pi) {
      const PlyProperty& prop = e.properties[pi];
      if (prop.isList()) {
        const bool wanted = isFace && static_cast<int>(pi) == l_.faceList;
        if (Status st = readList(e, i, prop, wanted); !st) return st;
        continue;
      }
      double v = 0.0;
      if (!readValue(prop.type, v)) return truncated(e, i);
      if (isVertex) {
        if (static_cast<int>(pi) == l_.vx) p.x() = v;
        if (static_cast<int>(pi) == l_.vy) p.y() = v;
        if (static_cast<int>(pi) == l_.vz) p.z() = v;
      }
    }
    if (isVertex) {
      if (!finite3(p))
        return Status::failure("vertex " + std::to_string(i) + " has a non-finite coordinate");
      mesh.vertices.push_back(p);
    }
    return {};
  }

  bool binary_;
  BinaryCursor bin_;
  AsciiCursor asc_;
  const PlyLayout& l_;
  std::int64_t nv_;
  std::vector<int> poly_;
  std::string badToken_;
};

}  // namespace

Result<TriangleMesh> parsePly(std::string_view data, const std::string& name) {
  using R = Result<TriangleMesh>;
  auto fail = [&](const std::string& msg) { return R::failure(name + ": " + msg); };
  LineReader lr(data);
  std::string_view line;
  if (!lr.next(line) || line != "ply") {
    return fail("not a PLY file (the first line must be 'ply')");
  }
  Result<PlyHeader> header = parsePlyHeader(lr);
  if (!header) return fail(header.error());
  const std::vector<PlyElement>& elements = header->elements;
  Result<PlyLayout> layout = locateProperties(elements);
  if (!layout) return fail(layout.error());
  const std::uint64_t dataBytes = data.size() - std::min(data.size(), lr.position());
  if (Status st =
          checkElementCounts(elements, header->format, layout->vertexEl, dataBytes, data.size());
      !st)
    return fail(st.error());
  PlyBodyReader body(data, lr.position(), header->format, *layout);
  for (const PlyElement& e : elements)
    if (Status st = body.readElement(e); !st) return fail(st.error());
  if (body.mesh.triangles.empty()) return fail("PLY file has no faces");
  return std::move(body.mesh);
}

}  // namespace ssv::io::detail
