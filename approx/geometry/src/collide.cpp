#include "ssv/geometry/collide.h"

#include "collide_detail.h"

namespace ssv {

namespace {

using PairFn = Manifold (*)(const SSV& a, const SSV& b, const Transform& bInA, double speculative);

template <class A, class B, Manifold (*F)(const A&, const B&, const Transform&, double)>
Manifold call(const SSV& a, const SSV& b, const Transform& bInA, double speculative) {
  return F(*std::get_if<A>(&a), *std::get_if<B>(&b), bInA, speculative);
}

/// One dispatch entry (Box2D b2AddType / MuJoCo mjCOLLISIONFUNC): the upper-triangle function
/// and whether the pair must be swapped to call it.
struct Entry {
  PairFn fn;
  bool flipped;
};

constexpr PairFn kPP = call<PointSSV, PointSSV, collidePointPoint>;
constexpr PairFn kPL = call<PointSSV, LineSSV, collidePointLine>;
constexpr PairFn kPR = call<PointSSV, RectSSV, collidePointRect>;
constexpr PairFn kLL = call<LineSSV, LineSSV, collideLineLine>;
constexpr PairFn kLR = call<LineSSV, RectSSV, collideLineRect>;
constexpr PairFn kRR = call<RectSSV, RectSSV, collideRectRect>;

/// [kind(a)][kind(b)]; lower entries reuse the upper function with A and B swapped.
constexpr Entry kTable[kSSVKindCount][kSSVKindCount] = {
    {{kPP, false}, {kPL, false}, {kPR, false}},
    {{kPL, true}, {kLL, false}, {kLR, false}},
    {{kPR, true}, {kLR, true}, {kRR, false}},
};

}  // namespace

Manifold collide(const SSV& a, const SSV& b, const Transform& bInA, double speculative) {
  const Entry& e = kTable[a.index()][b.index()];
  if (!e.flipped) return e.fn(a, b, bInA, speculative);
  return detail::flipManifold(e.fn(b, a, bInA.inverse(), speculative), bInA);
}

}  // namespace ssv
