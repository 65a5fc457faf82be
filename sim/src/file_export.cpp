// `.bullet` export of a body's SSVs (see bullet/file_export.h).
#include "ssv/sim/bullet/file_export.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <LinearMath/btSerializer.h>

#include <cmath>
#include <memory>

#include "ssv/sim/bullet/baseline_shapes.h"

namespace ssv::sim {
namespace {

bool finiteSSV(const SSV& s) {
  return std::visit(
      [](const auto& v) -> bool {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, PointSSV>) {
          return v.center.allFinite();
        } else if constexpr (std::is_same_v<T, LineSSV>) {
          return v.a.allFinite() && v.b.allFinite();
        } else {
          return v.origin.allFinite() && v.edge0.allFinite() && v.edge1.allFinite();
        }
      },
      s);
}

}  // namespace

Result<std::string> bulletFileBytes(const std::vector<SSV>& ssvs, const std::string& name) {
  using R = Result<std::string>;
  if (ssvs.empty()) return R::failure(name + ": no SSVs to export");
  for (std::size_t i = 0; i < ssvs.size(); ++i) {
    const double r = radiusOf(ssvs[i]);
    if (!finiteSSV(ssvs[i]) || !std::isfinite(r) || r < 0.0) {
      return R::failure(name + ": SSV " + std::to_string(i) +
                        " has a non-finite coordinate or a negative radius");
    }
  }
  ShapeStore store;
  btCompoundShape* compound = makeBulletCompound(ssvs, &store);
  // Large enough for any compound: the serializer grows past the initial size on demand.
  auto serializer = std::make_unique<btDefaultSerializer>(1024 * 1024);
  serializer->startSerialization();
  serializer->registerNameForPointer(compound, name.c_str());
  compound->serializeSingleShape(serializer.get());
  serializer->finishSerialization();
  return std::string(reinterpret_cast<const char*>(serializer->getBufferPointer()),
                     static_cast<std::size_t>(serializer->getCurrentBufferSize()));
}

}  // namespace ssv::sim
