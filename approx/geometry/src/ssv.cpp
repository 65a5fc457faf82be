#include "ssv/geometry/ssv.h"

namespace ssv {

SSV transformed(const SSV& s, const Transform& xf) {
  switch (kindOf(s)) {
    case SSVKind::kPoint: {
      const auto& p = std::get<PointSSV>(s);
      return PointSSV{xf.apply(p.center), p.radius};
    }
    case SSVKind::kLine: {
      const auto& l = std::get<LineSSV>(s);
      return LineSSV{xf.apply(l.a), xf.apply(l.b), l.radius};
    }
    case SSVKind::kRect: {
      const auto& r = std::get<RectSSV>(s);
      return RectSSV{xf.apply(r.origin), xf.applyVector(r.edge0), xf.applyVector(r.edge1),
                     r.radius};
    }
  }
  return s;
}

}  // namespace ssv
