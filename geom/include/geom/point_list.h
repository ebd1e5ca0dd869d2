#pragma once
// A list of at most N points kept in place (no heap): the polygons and point sets of the contact
// geometry, whose sizes are bounded by the outlines' vertex count, so that a contact check in an
// evaluation allocates nothing. Reads as a std::span<const Vec2>.
#include <array>
#include <cassert>
#include <cstddef>
#include <span>

#include "geom/frames.h"

namespace crashfit::geom {

template <std::size_t N>
class PointList {
 public:
  PointList() = default;
  PointList(std::initializer_list<Vec2> points) {
    for (const Vec2& p : points) push_back(p);
  }

  // Appends p. The capacity is a bound the caller proves (an internal invariant): a point beyond it
  // is an assertion in a debug build, and dropped in a release build rather than written out of bounds.
  void push_back(const Vec2& p) {
    assert(size_ < N && "PointList capacity exceeded");
    if (size_ < N) points_[size_++] = p;
  }
  void pop_back() {
    assert(size_ > 0);
    --size_;
  }
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  static constexpr std::size_t capacity() { return N; }
  const Vec2& operator[](std::size_t i) const { return points_[i]; }
  Vec2& operator[](std::size_t i) { return points_[i]; }
  const Vec2& front() const { return points_[0]; }
  const Vec2& back() const { return points_[size_ - 1]; }
  const Vec2* begin() const { return points_.data(); }
  const Vec2* end() const { return points_.data() + size_; }
  const Vec2* data() const { return points_.data(); }
  operator std::span<const Vec2>() const { return {points_.data(), size_}; }

 private:
  std::array<Vec2, N> points_{};
  std::size_t size_ = 0;
};

}  // namespace crashfit::geom
