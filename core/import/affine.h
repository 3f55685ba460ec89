#pragma once
// A plane affine map p ↦ linear · p + offset: SVG transforms, and a drawing's file units to the
// scenario's metres (scale, y flip, origin).

#include <Eigen/Core>
#include <Eigen/LU>

#include "common/vec2.h"

namespace trajlab {

struct Affine {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Vec2 offset = Vec2::Zero();

  Vec2 operator()(const Vec2& p) const { return linear * p + offset; }
  // This map after `inner`: (this ∘ inner)(p) = this(inner(p)).
  Affine after(const Affine& inner) const {
    return {linear * inner.linear, linear * inner.offset + offset};
  }
};

}  // namespace trajlab
