// Exact ray and overlap geometry for sensors and collisions (docs/model.md, "Proximity
// sensors"): no pixel rasters.
//
// A ray is origin + t * dir for t in [0, max_t], dir of unit length. Every function returns the
// smallest hit parameter t in [0, max_t], or a negative value (kNoHit) when there is none.
// A ray whose origin lies inside the shape hits at t = 0.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "geometry/vec2.h"

namespace medea {

inline constexpr double kNoHit = -1.0;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Thin segment a-b (zero thickness). Grazing (collinear overlap) hits at the first point on it.
double RayVsSegment(Vec2 origin, Vec2 dir, double max_t, Vec2 a, Vec2 b);

// Disc of the given centre and radius. An origin on the circle hits at 0; a tangent ray hits.
// Inline: the proximity sensors call it for every neighbour in reach, every step.
inline double RayVsDisc(Vec2 origin, Vec2 dir, double max_t, Vec2 centre, double radius) {
  if (!(max_t >= 0.0)) return kNoHit;
  const Vec2 m = centre - origin;
  const double rr = radius * radius;
  if (LengthSquared(m) <= rr) return 0.0;  // origin inside or on the circle
  const double along = Dot(m, dir);
  if (along < 0.0) return kNoHit;  // outside and moving away: both roots are behind
  const double p = std::fabs(Cross(dir, m));  // distance from the centre to the ray's line
  if (p > radius) return kNoHit;        // p == radius is the tangent: a hit
  const double h = (radius - p) * (radius + p);
  double t = along - std::sqrt(h);
  // The origin is outside, so the exact root is positive; an origin within rounding of the
  // circle may give a tiny negative value, which is the boundary: 0.
  if (t < 0.0) t = 0.0;
  return t <= max_t ? t : kNoHit;
}

// a if take, else b, with no branch (a compiler may turn a ternary into one).
inline double SelectNoBranch(bool take, double a, double b) {
  const std::uint64_t mask = 0 - static_cast<std::uint64_t>(take);
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & mask) |
                               (std::bit_cast<std::uint64_t>(b) & ~mask));
}

// The hit parameter of RayVsDisc with no limit (max_t = +inf), +inf for none: the same
// operations on the same values, with every outcome chosen by a select instead of a branch, so
// that the sensors can take a plain minimum over many discs. Hits are unpredictable there.
inline double RayVsDiscUnboundedPortable(Vec2 origin, Vec2 dir, Vec2 centre, double radius) {
  const Vec2 m = centre - origin;
  const double rr = radius * radius;
  const bool inside = LengthSquared(m) <= rr;
  const double along = Dot(m, dir);
  const double p = std::fabs(Cross(dir, m));
  // (h < 0 only when p > radius, which is no hit; max keeps the square root real.)
  const double h = std::max((radius - p) * (radius + p), 0.0);
  const double t = std::max(along - std::sqrt(h), 0.0);
  const bool hit = !(along < 0.0) & !(p > radius);
  return SelectNoBranch(inside, 0.0, SelectNoBranch(hit, t, kInfinity));
}

// The same, in SSE2 scalar form where available: comparisons give masks in the same registers
// and a select is three bit operations (the portable form moves through integer registers).
// Both forms give the same bits (tests/geometry_ray_cast_test.cpp).
inline double RayVsDiscUnbounded(Vec2 origin, Vec2 dir, Vec2 centre, double radius) {
#if defined(__SSE2__)
  const __m128d rad = _mm_set_sd(radius);
  const __m128d zero = _mm_setzero_pd();
  const __m128d mx = _mm_sub_sd(_mm_set_sd(centre.x), _mm_set_sd(origin.x));
  const __m128d my = _mm_sub_sd(_mm_set_sd(centre.y), _mm_set_sd(origin.y));
  const __m128d dx = _mm_set_sd(dir.x), dy = _mm_set_sd(dir.y);
  const __m128d inside =
      _mm_cmple_sd(_mm_add_sd(_mm_mul_sd(mx, mx), _mm_mul_sd(my, my)), _mm_mul_sd(rad, rad));
  const __m128d along = _mm_add_sd(_mm_mul_sd(mx, dx), _mm_mul_sd(my, dy));
  const __m128d cross = _mm_sub_sd(_mm_mul_sd(dx, my), _mm_mul_sd(dy, mx));
  const __m128d p = _mm_andnot_pd(_mm_set_sd(-0.0), cross);  // fabs
  // max_sd(zero, v) is (0 > v) ? 0 : v, exactly std::max(v, 0.0), -0 and NaN included.
  const __m128d h = _mm_max_sd(zero, _mm_mul_sd(_mm_sub_sd(rad, p), _mm_add_sd(rad, p)));
  const __m128d t = _mm_max_sd(zero, _mm_sub_sd(along, _mm_sqrt_sd(h, h)));
  const __m128d miss = _mm_or_pd(_mm_cmplt_sd(along, zero), _mm_cmplt_sd(rad, p));
  const __m128d found = _mm_or_pd(_mm_andnot_pd(miss, t), _mm_and_pd(miss, _mm_set_sd(kInfinity)));
  return _mm_cvtsd_f64(_mm_andnot_pd(inside, found));  // inside: +0
#else
  return RayVsDiscUnboundedPortable(origin, dir, centre, radius);
#endif
}

// Capsule: all points within half_width of segment a-b (a thick segment with round ends).
// a == b is the disc of radius half_width; half_width == 0 is the thin segment.
double RayVsCapsule(Vec2 origin, Vec2 dir, double max_t, Vec2 a, Vec2 b, double half_width);

// Squared distance from p to the segment a-b (a == b allowed).
double PointSegmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b);

}  // namespace medea
