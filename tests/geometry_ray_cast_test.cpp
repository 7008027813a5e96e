#include "geometry/ray_cast.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace medea {
namespace {

constexpr Vec2 kRight{1.0, 0.0};
constexpr Vec2 kLeft{-1.0, 0.0};
constexpr Vec2 kUp{0.0, 1.0};
constexpr Vec2 kDown{0.0, -1.0};
// 3-4-5 direction: the components are not exact in binary, so results are compared with Approx.
constexpr Vec2 kOblique{0.6, 0.8};

double Below(double v) { return std::nextafter(v, -1e300); }
double Above(double v) { return std::nextafter(v, 1e300); }

// Reference distance from p to segment a-b, written independently of the code under test.
double RefDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double len2 = LengthSquared(e);
  double s = len2 > 0.0 ? Dot(p - a, e) / len2 : 0.0;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return Length(p - (a + s * e));
}

// Segment-segment distance: 0 if they cross, else the nearest endpoint-to-segment distance.
double RefSegmentSegmentDistance(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const double o1 = Cross(q - p, a - p);
  const double o2 = Cross(q - p, b - p);
  const double o3 = Cross(b - a, p - a);
  const double o4 = Cross(b - a, q - a);
  if (((o1 < 0.0 && o2 > 0.0) || (o1 > 0.0 && o2 < 0.0)) &&
      ((o3 < 0.0 && o4 > 0.0) || (o3 > 0.0 && o4 < 0.0))) {
    return 0.0;
  }
  double d = RefDistance(p, a, b);
  d = std::fmin(d, RefDistance(q, a, b));
  d = std::fmin(d, RefDistance(a, p, q));
  d = std::fmin(d, RefDistance(b, p, q));
  return d;
}

// xorshift64*: a tiny fixed generator so the property tests do not depend on the library.
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1DULL;
  }
  double Uniform(double lo, double hi) {
    const double u = static_cast<double>(Next() >> 11) * (1.0 / 9007199254740992.0);
    return lo + u * (hi - lo);
  }
  Vec2 Point(double lo, double hi) { return {Uniform(lo, hi), Uniform(lo, hi)}; }
  Vec2 UnitVector() {
    for (;;) {
      const Vec2 v = Point(-1.0, 1.0);
      const double l2 = LengthSquared(v);
      if (l2 > 1e-4 && l2 <= 1.0) {
        const double l = std::sqrt(l2);
        return {v.x / l, v.y / l};
      }
    }
  }

 private:
  std::uint64_t state_;
};

// A random ray, aimed near the shape about half the time so that hits, grazes and misses all
// occur often.
struct Ray {
  Vec2 origin;
  Vec2 dir;
  double max_t;
};

Ray RandomRay(TestRng& rng, Vec2 a, Vec2 b, double radius, Vec2 around = {0.0, 0.0},
              double span = 100.0) {
  Ray ray;
  ray.origin = around + rng.Point(-span, span);
  if (rng.Next() % 2 == 0) {
    const double s = rng.Uniform(-0.2, 1.2);
    const double jitter = radius * 1.5 + 0.5;
    const Vec2 target = a + s * (b - a) + Vec2{rng.Uniform(-jitter, jitter),
                                               rng.Uniform(-jitter, jitter)};
    const Vec2 v = target - ray.origin;
    const double l = Length(v);
    ray.dir = l > 1e-6 ? Vec2{v.x / l, v.y / l} : rng.UnitVector();
  } else {
    ray.dir = rng.UnitVector();
  }
  ray.max_t = rng.Uniform(0.0, 200.0);
  return ray;
}

struct HitCounts {
  int hits = 0;
  int inside = 0;
  int misses = 0;
};

// Checks that t is the first hit of the ray against the set of points within radius of a-b.
void CheckFirstHit(const Ray& ray, Vec2 a, Vec2 b, double radius, double t, HitCounts& counts) {
  constexpr double kTol = 1e-9;
  constexpr int kSamples = 200;
  INFO("origin " << ray.origin.x << "," << ray.origin.y << " dir " << ray.dir.x << ","
                 << ray.dir.y << " max_t " << ray.max_t << " a " << a.x << "," << a.y << " b "
                 << b.x << "," << b.y << " r " << radius << " t " << t);
  if (t == kNoHit) {
    ++counts.misses;
    for (int k = 0; k <= kSamples; ++k) {
      const double ts = ray.max_t * k / kSamples;
      REQUIRE(RefDistance(ray.origin + ts * ray.dir, a, b) > radius - kTol);
    }
    const Vec2 end = ray.origin + ray.max_t * ray.dir;
    REQUIRE(RefSegmentSegmentDistance(ray.origin, end, a, b) > radius - kTol);
    return;
  }
  REQUIRE(t >= 0.0);
  REQUIRE(t <= ray.max_t);
  if (t == 0.0) {
    ++counts.inside;
    REQUIRE(RefDistance(ray.origin, a, b) <= radius + kTol);
    return;
  }
  ++counts.hits;
  REQUIRE(std::fabs(RefDistance(ray.origin + t * ray.dir, a, b) - radius) <= kTol);
  for (int k = 0; k < kSamples; ++k) {
    const double ts = t * k / kSamples;
    REQUIRE(RefDistance(ray.origin + ts * ray.dir, a, b) > radius - kTol);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Segment

TEST_CASE("segment: axis-aligned and oblique hits at known distances", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, -1}, {5, 1}) == 5.0);
  CHECK(RayVsSegment({0, 0}, kUp, 100, {-1, 7}, {3, 7}) == 7.0);
  CHECK(RayVsSegment({2, 3}, kLeft, 100, {-4, 0}, {-4, 10}) == 6.0);
  // A segment crossed obliquely, and an oblique ray against a vertical segment.
  CHECK(RayVsSegment({0, 0}, kRight, 100, {4, -2}, {6, 2}) == 5.0);
  CHECK(RayVsSegment({0, 0}, kOblique, 100, {3, -10}, {3, 10}) == Approx(5.0).margin(1e-12));
  CHECK(RayVsSegment({0, 0}, kOblique, 100, {0, 10}, {10, 0}) ==
        Approx(10.0 / 1.4).margin(1e-12));
}

TEST_CASE("segment: misses and rays pointing away", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, 1}, {5, 3}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, -3}, {5, -1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kLeft, 100, {5, -1}, {5, 1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kDown, 100, {5, -1}, {5, 1}) == kNoHit);
}

TEST_CASE("segment: max_t cut-off is inclusive", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 5.0, {5, -1}, {5, 1}) == 5.0);
  CHECK(RayVsSegment({0, 0}, kRight, Below(5.0), {5, -1}, {5, 1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 0.0, {5, -1}, {5, 1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, -1.0, {0, -1}, {0, 1}) == kNoHit);
}

TEST_CASE("segment: a ray touching an endpoint hits it", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, 0}, {5, 3}) == 5.0);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, 3}, {5, 0}) == 5.0);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, 0}, {8, -3}) == 5.0);
  // Just past the endpoint is a miss.
  CHECK(RayVsSegment({0, 0}, kRight, 100, {5, Above(0.0)}, {5, 3}) == kNoHit);
}

TEST_CASE("segment: origin on the segment hits at 0", "[geometry]") {
  CHECK(RayVsSegment({5, 0}, kRight, 100, {5, -1}, {5, 1}) == 0.0);
  CHECK(RayVsSegment({5, 0}, kLeft, 100, {5, -1}, {5, 1}) == 0.0);
  CHECK(RayVsSegment({5, 1}, kRight, 100, {5, -1}, {5, 1}) == 0.0);
}

TEST_CASE("segment: collinear overlap hits at the first point on it", "[geometry]") {
  // Starting before it, either orientation of the segment.
  CHECK(RayVsSegment({0, 0}, kRight, 100, {3, 0}, {7, 0}) == 3.0);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {7, 0}, {3, 0}) == 3.0);
  // Starting on it, or on its endpoints.
  CHECK(RayVsSegment({5, 0}, kRight, 100, {3, 0}, {7, 0}) == 0.0);
  CHECK(RayVsSegment({3, 0}, kRight, 100, {3, 0}, {7, 0}) == 0.0);
  CHECK(RayVsSegment({7, 0}, kRight, 100, {3, 0}, {7, 0}) == 0.0);
  // Past it, and cut off by max_t.
  CHECK(RayVsSegment({8, 0}, kRight, 100, {3, 0}, {7, 0}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 3.0, {3, 0}, {7, 0}) == 3.0);
  CHECK(RayVsSegment({0, 0}, kRight, Below(3.0), {3, 0}, {7, 0}) == kNoHit);
  // Along a diagonal, where the line is exactly representable.
  const Vec2 diag{std::sqrt(0.5), std::sqrt(0.5)};
  CHECK(RayVsSegment({-2, -2}, diag, 100, {1, 1}, {4, 4}) ==
        Approx(3.0 * std::sqrt(2.0)).margin(1e-12));
}

TEST_CASE("segment: parallel but not collinear is a miss", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 100, {3, 1}, {7, 1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {3, -1e-300}, {7, -1e-300}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kUp, 100, {2, 3}, {2, 9}) == kNoHit);
}

TEST_CASE("segment: a == b behaves as a point", "[geometry]") {
  CHECK(RayVsSegment({0, 0}, kRight, 100, {4, 0}, {4, 0}) == 4.0);
  CHECK(RayVsSegment({4, 0}, kRight, 100, {4, 0}, {4, 0}) == 0.0);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {4, 1}, {4, 1}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 100, {-4, 0}, {-4, 0}) == kNoHit);
  CHECK(RayVsSegment({0, 0}, kRight, 3.0, {4, 0}, {4, 0}) == kNoHit);
}

TEST_CASE("segment: random rays agree with an extended-precision reference", "[geometry]") {
  TestRng rng(0x5E6E4E47ULL);
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 a = rng.Point(-40, 40);
    const Vec2 b = a + rng.Point(-60, 60);
    const Ray ray = RandomRay(rng, a, b, 0.0);
    const double t = RayVsSegment(ray.origin, ray.dir, ray.max_t, a, b);
    INFO("i " << i << " t " << t);
    if (t != kNoHit) {
      REQUIRE(t >= 0.0);
      REQUIRE(t <= ray.max_t);
      REQUIRE(RefDistance(ray.origin + t * ray.dir, a, b) <= 1e-9);
    }
    // Cramer's rule in long double: well defined away from parallel rays.
    using L = long double;
    const L dx = ray.dir.x, dy = ray.dir.y;
    const L ex = L(b.x) - L(a.x), ey = L(b.y) - L(a.y);
    const L wx = L(a.x) - L(ray.origin.x), wy = L(a.y) - L(ray.origin.y);
    const L den = dx * ey - dy * ex;
    if (std::fabs(static_cast<double>(den)) < 1e-3) continue;
    const L tr = (wx * ey - wy * ex) / den;
    const L sr = (wx * dy - wy * dx) / den;
    constexpr L kMargin = 1e-9L;
    const bool clear_hit = sr > kMargin && sr < 1 - kMargin && tr > kMargin &&
                           tr < L(ray.max_t) - kMargin;
    const bool clear_miss = sr < -kMargin || sr > 1 + kMargin || tr < -kMargin ||
                            tr > L(ray.max_t) + kMargin;
    if (clear_hit) {
      REQUIRE(t != kNoHit);
      REQUIRE(std::fabs(t - static_cast<double>(tr)) <= 1e-9 * (1.0 + t));
      ++compared;
    } else if (clear_miss) {
      REQUIRE(t == kNoHit);
    }
  }
  CHECK(compared > 2000);
}

// ---------------------------------------------------------------------------------------------
// Disc

TEST_CASE("disc: axis-aligned and oblique hits at known distances", "[geometry]") {
  CHECK(RayVsDisc({0, 0}, kRight, 100, {10, 0}, 2) == 8.0);
  CHECK(RayVsDisc({0, 0}, kDown, 100, {0, -20}, 2.5) == 17.5);
  CHECK(RayVsDisc({0, 0}, kOblique, 100, {6, 8}, 5) == Approx(5.0).margin(1e-12));
  // Off-centre chord: perpendicular offset 3, radius 5, so the entry is 4 before the centre.
  CHECK(RayVsDisc({0, 3}, kRight, 100, {10, 0}, 5) == 6.0);
}

TEST_CASE("disc: misses and rays pointing away", "[geometry]") {
  CHECK(RayVsDisc({0, 0}, kRight, 100, {10, 3}, 2) == kNoHit);
  CHECK(RayVsDisc({0, 0}, kLeft, 100, {10, 0}, 2) == kNoHit);
  CHECK(RayVsDisc({0, 0}, kUp, 100, {10, 0}, 2) == kNoHit);
}

TEST_CASE("disc: max_t cut-off is inclusive", "[geometry]") {
  CHECK(RayVsDisc({0, 0}, kRight, 8.0, {10, 0}, 2) == 8.0);
  CHECK(RayVsDisc({0, 0}, kRight, Below(8.0), {10, 0}, 2) == kNoHit);
  CHECK(RayVsDisc({0, 0}, kRight, -1.0, {0, 0}, 2) == kNoHit);
}

TEST_CASE("disc: origin inside or on the circle hits at 0", "[geometry]") {
  CHECK(RayVsDisc({0, 0}, kRight, 100, {0, 0}, 2) == 0.0);
  CHECK(RayVsDisc({1, 0}, kRight, 100, {0, 0}, 2) == 0.0);
  CHECK(RayVsDisc({1, 0}, kLeft, 100, {0, 0}, 2) == 0.0);
  CHECK(RayVsDisc({2, 0}, kRight, 100, {0, 0}, 2) == 0.0);  // on it, pointing away
  CHECK(RayVsDisc({2, 0}, kLeft, 100, {0, 0}, 2) == 0.0);   // on it, pointing in
  CHECK(RayVsDisc({0, 2}, kRight, 100, {0, 0}, 2) == 0.0);  // on it, tangent
  CHECK(RayVsDisc({1, 0}, kRight, 0.0, {0, 0}, 2) == 0.0);  // max_t = 0 still includes 0
}

TEST_CASE("disc: a tangent ray hits, one just outside misses", "[geometry]") {
  CHECK(RayVsDisc({0, 2}, kRight, 100, {5, 0}, 2) == 5.0);
  CHECK(RayVsDisc({0, -2}, kRight, 100, {5, 0}, 2) == 5.0);
  CHECK(RayVsDisc({0, Above(2.0)}, kRight, 100, {5, 0}, 2) == kNoHit);
  CHECK(RayVsDisc({0, Below(2.0)}, kRight, 100, {5, 0}, 2) == Approx(5.0).margin(1e-6));
}

TEST_CASE("disc: zero radius is a point", "[geometry]") {
  CHECK(RayVsDisc({0, 0}, kRight, 100, {4, 0}, 0) == 4.0);
  CHECK(RayVsDisc({0, 0}, kRight, 100, {4, 1e-300}, 0) == kNoHit);
}

TEST_CASE("disc: far from the origin keeps its accuracy", "[geometry]") {
  // A robot-sized disc a whole arena away, where b^2 - c would cancel.
  const double t = RayVsDisc({1.0, 1.0}, kRight, 2000, {1001.0, 1.0}, 2.5);
  CHECK(t == 997.5);
  const double t2 = RayVsDisc({0, 0}, kOblique, 2000, {600, 800}, 2.5);
  CHECK(t2 == Approx(997.5).margin(1e-9));
}

TEST_CASE("disc: random rays return the first hit", "[geometry]") {
  TestRng rng(0xD15CULL);
  HitCounts counts;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 c = rng.Point(-40, 40);
    const double r = rng.Uniform(0.0, 15.0);
    const Ray ray = RandomRay(rng, c, c, r);
    CheckFirstHit(ray, c, c, r, RayVsDisc(ray.origin, ray.dir, ray.max_t, c, r), counts);
  }
  CHECK(counts.hits > 2000);
  CHECK(counts.misses > 2000);
  CHECK(counts.inside > 10);
}

// The branch-free form used by the sensors, folded into a running minimum, must give exactly
// RayVsDisc's answer with that minimum as max_t, bit for bit, including the edge cases: inside,
// tangent, behind, beyond best, best == 0.
TEST_CASE("disc: RayVsDiscUnbounded folded into a minimum is bit-identical to RayVsDisc",
          "[geometry]") {
  auto folded = [](Vec2 o, Vec2 d, double best, Vec2 c, double r) {
    const double t = RayVsDisc(o, d, best, c, r);
    return (t >= 0 && t < best) ? t : best;
  };
  auto same_bits = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  // Hand-placed edge cases (radius 2.5, as the robots).
  const double r = 2.5;
  const struct { Vec2 o, d, c; double best; } cases[] = {
      {{0, 0}, kRight, {5, 0}, 64},        // straight hit at 2.5
      {{0, 0}, kRight, {5, 2.5}, 64},      // tangent: hits
      {{0, 0}, kRight, {5, Above(2.5)}, 64},  // just outside: misses
      {{0, 0}, kRight, {-5, 0}, 64},       // behind
      {{0, 0}, kRight, {1, 0}, 64},        // origin inside
      {{0, 0}, kRight, {2.5, 0}, 64},      // origin on the circle
      {{0, 0}, kRight, {1, 0}, 0.0},       // inside with best already 0
      {{0, 0}, kRight, {5, 0}, 2.5},       // hit exactly at best
      {{0, 0}, kRight, {5, 0}, Below(2.5)},  // hit just beyond best
      {{0, 0}, kOblique, {30, 40}, 64},    // oblique
      {{0, 0}, kRight, {70, 0}, 64},       // beyond the range
  };
  for (const auto& e : cases) {
    CHECK(same_bits(std::min(e.best, RayVsDiscUnbounded(e.o, e.d, e.c, r)),
                    folded(e.o, e.d, e.best, e.c, r)));
    CHECK(same_bits(std::min(e.best, RayVsDiscUnboundedPortable(e.o, e.d, e.c, r)),
                    folded(e.o, e.d, e.best, e.c, r)));
  }
  // Random sensor-like rays: arena coordinates, unit directions, best anywhere in [0, 64].
  TestRng rng(0xB2A7CULL);
  int hits = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec2 c = rng.Point(0, 1024);
    const double angle = rng.Uniform(-3.14159, 3.14159);
    const Vec2 d{std::cos(angle), std::sin(angle)};
    const Vec2 o = c + rng.Uniform(-70.0, 70.0) * d + Vec2{rng.Uniform(-3, 3), rng.Uniform(-3, 3)};
    const double best = rng.Uniform(0.0, 1.0) < 0.05 ? 0.0 : rng.Uniform(0.0, 64.0);
    const double got = std::min(best, RayVsDiscUnbounded(o, d, c, r));
    // Both forms (SSE2 and portable) must agree bit for bit, with no limit too.
    CHECK(same_bits(RayVsDiscUnbounded(o, d, c, r), RayVsDiscUnboundedPortable(o, d, c, r)));
    const double want = folded(o, d, best, c, r);
    hits += got < best;
    if (!same_bits(got, want)) {
      FAIL_CHECK("ray " << o.x << "," << o.y << " dir " << d.x << "," << d.y << " best " << best
                        << ": " << got << " vs " << want);
    }
  }
  CHECK(hits > 10000);
}

// ---------------------------------------------------------------------------------------------
// Capsule

TEST_CASE("capsule: hits on the sides and on the round ends", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{10, 0};
  CHECK(RayVsCapsule({5, 10}, kDown, 100, a, b, 2) == 8.0);
  CHECK(RayVsCapsule({5, -10}, kUp, 100, a, b, 2) == 8.0);
  CHECK(RayVsCapsule({-10, 0}, kRight, 100, a, b, 2) == 8.0);
  CHECK(RayVsCapsule({20, 0}, kLeft, 100, a, b, 2) == 8.0);
  // Over the end: straight down onto the cap at x = -1, where the cap's height is sqrt(3).
  CHECK(RayVsCapsule({-1, 10}, kDown, 100, a, b, 2) == Approx(10.0 - std::sqrt(3.0)));
  // Oblique onto the long side of a wide obstacle: the top side is y = 5, 15 below the origin.
  CHECK(RayVsCapsule({50, 20}, {0.6, -0.8}, 100, {0, 0}, {100, 0}, 5) ==
        Approx(18.75).margin(1e-12));
  // Oblique capsule, ray along its normal through the middle.
  const Vec2 n{-0.8, 0.6};
  const Vec2 mid{30, 40};
  const Vec2 origin = mid + 20.0 * n;
  CHECK(RayVsCapsule(origin, {0.8, -0.6}, 100, {0, 0}, {60, 80}, 5) ==
        Approx(15.0).margin(1e-12));
}

TEST_CASE("capsule: misses, rays pointing away, parallel rays", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{10, 0};
  CHECK(RayVsCapsule({5, 10}, kUp, 100, a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({-10, 0}, kLeft, 100, a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({-10, 3}, kRight, 100, a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({-3, 10}, kDown, 100, a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({13, -10}, kUp, 100, a, b, 2) == kNoHit);
}

TEST_CASE("capsule: max_t cut-off is inclusive", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{10, 0};
  CHECK(RayVsCapsule({5, 10}, kDown, 8.0, a, b, 2) == 8.0);
  CHECK(RayVsCapsule({5, 10}, kDown, Below(8.0), a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({-10, 0}, kRight, 8.0, a, b, 2) == 8.0);
  CHECK(RayVsCapsule({-10, 0}, kRight, Below(8.0), a, b, 2) == kNoHit);
  CHECK(RayVsCapsule({5, 0}, kDown, -1.0, a, b, 2) == kNoHit);
}

TEST_CASE("capsule: origin inside or on the boundary hits at 0", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{10, 0};
  CHECK(RayVsCapsule({5, 0}, kUp, 100, a, b, 2) == 0.0);     // on the centre line
  CHECK(RayVsCapsule({5, 1}, kUp, 100, a, b, 2) == 0.0);     // in the rectangle
  CHECK(RayVsCapsule({-1, 1}, kLeft, 100, a, b, 2) == 0.0);  // in an end disc
  CHECK(RayVsCapsule({11, -1}, kRight, 100, a, b, 2) == 0.0);
  CHECK(RayVsCapsule({5, 2}, kUp, 100, a, b, 2) == 0.0);     // on a long side
  CHECK(RayVsCapsule({5, -2}, kRight, 100, a, b, 2) == 0.0);
  CHECK(RayVsCapsule({-2, 0}, kLeft, 100, a, b, 2) == 0.0);  // on an end
  CHECK(RayVsCapsule({12, 0}, kUp, 100, a, b, 2) == 0.0);
}

TEST_CASE("capsule: grazing rays hit at the first touching point", "[geometry]") {
  const Vec2 a{0, 0};
  const Vec2 b{10, 0};
  // Along the top side from beyond the end: first touches at (0, 2), the top of the cap.
  CHECK(RayVsCapsule({-10, 2}, kRight, 100, a, b, 2) == 10.0);
  CHECK(RayVsCapsule({20, -2}, kLeft, 100, a, b, 2) == 10.0);
  // Tangent to an end cap, across the capsule's axis.
  CHECK(RayVsCapsule({-2, 10}, kDown, 100, a, b, 2) == 10.0);
  CHECK(RayVsCapsule({12, -10}, kUp, 100, a, b, 2) == 10.0);
  CHECK(RayVsCapsule({Below(-2.0), 10}, kDown, 100, a, b, 2) == kNoHit);
  // Just outside the side, parallel: a miss.
  CHECK(RayVsCapsule({-10, Above(2.0)}, kRight, 100, a, b, 2) == kNoHit);
}

TEST_CASE("capsule: degenerate shapes", "[geometry]") {
  // a == b is the disc, bit for bit.
  const Vec2 c{3, 4};
  TestRng rng(7);
  for (int i = 0; i < 1000; ++i) {
    const Ray ray = RandomRay(rng, c, c, 3.0);
    CHECK(RayVsCapsule(ray.origin, ray.dir, ray.max_t, c, c, 3.0) ==
          RayVsDisc(ray.origin, ray.dir, ray.max_t, c, 3.0));
  }
  CHECK(RayVsCapsule({0, 0}, kRight, 100, {10, 0}, {10, 0}, 2) == 8.0);
  // Zero half width is the thin segment, collinear rules included.
  CHECK(RayVsCapsule({0, 0}, kRight, 100, {3, 0}, {7, 0}, 0) == 3.0);
  CHECK(RayVsCapsule({0, 0}, kRight, 100, {5, -1}, {5, 1}, 0) == 5.0);
  CHECK(RayVsCapsule({0, 0}, kRight, 100, {3, 1}, {7, 1}, 0) == kNoHit);
}

TEST_CASE("capsule: the obstacles of the arena keep their accuracy far from the origin",
          "[geometry]") {
  // A horizontal ray from the far side of the arena onto (729,296)-(874,463), 11 px thick.
  const Vec2 a{729, 296};
  const Vec2 b{874, 463};
  const double t = RayVsCapsule({0.5, 380}, kRight, 2000, a, b, 5.5);
  REQUIRE(t != kNoHit);
  CHECK(std::fabs(RefDistance(Vec2{0.5, 380} + t * kRight, a, b) - 5.5) <= 1e-9);
}

TEST_CASE("capsule: random rays return the first hit", "[geometry]") {
  TestRng rng(0xCA95017EULL);
  HitCounts counts;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 a = rng.Point(-40, 40);
    const Vec2 b = rng.Next() % 16 == 0 ? a : a + rng.Point(-60, 60);
    const double r = rng.Uniform(0.0, 12.0);
    const Ray ray = RandomRay(rng, a, b, r);
    CheckFirstHit(ray, a, b, r, RayVsCapsule(ray.origin, ray.dir, ray.max_t, a, b, r), counts);
  }
  CHECK(counts.hits > 2000);
  CHECK(counts.misses > 2000);
  CHECK(counts.inside > 10);
}

TEST_CASE("capsule: sensor-sized rays against the arena obstacles", "[geometry]") {
  // The shape of the real workload: 64 px rays from anywhere near the obstacles.
  TestRng rng(0x0B57AC1EULL);
  const Vec2 obstacles[][2] = {{{54, 48}, {84, 93}},     {{101, 122}, {132, 169}},
                               {{189, 251}, {221, 239}}, {{258, 36}, {271, 54}},
                               {{486, 142}, {603, 333}}, {{754, 183}, {887, 78}}};
  HitCounts counts;
  for (const auto& o : obstacles) {
    for (int i = 0; i < 2000; ++i) {
      const double r = rng.Uniform(5.0, 6.0);
      Ray ray = RandomRay(rng, o[0], o[1], r, o[0] + 0.5 * (o[1] - o[0]), 100.0);
      ray.max_t = 64.0;
      CheckFirstHit(ray, o[0], o[1], r,
                    RayVsCapsule(ray.origin, ray.dir, ray.max_t, o[0], o[1], r), counts);
    }
  }
  CHECK(counts.hits > 500);
}

// ---------------------------------------------------------------------------------------------
// Point-segment distance

TEST_CASE("point-segment distance: interior, ends and a == b", "[geometry]") {
  CHECK(PointSegmentDistanceSquared({5, 3}, {0, 0}, {10, 0}) == 9.0);
  CHECK(PointSegmentDistanceSquared({5, 0}, {0, 0}, {10, 0}) == 0.0);
  CHECK(PointSegmentDistanceSquared({-3, 4}, {0, 0}, {10, 0}) == 25.0);
  CHECK(PointSegmentDistanceSquared({13, -4}, {0, 0}, {10, 0}) == 25.0);
  CHECK(PointSegmentDistanceSquared({0, 0}, {0, 0}, {10, 0}) == 0.0);
  CHECK(PointSegmentDistanceSquared({10, 0}, {0, 0}, {10, 0}) == 0.0);
  CHECK(PointSegmentDistanceSquared({4, 5}, {1, 1}, {1, 1}) == 25.0);
  CHECK(PointSegmentDistanceSquared({1, 1}, {1, 1}, {1, 1}) == 0.0);
  // Oblique: (0, 10) is 6 from the line through (0,0) and (8,6) (a 3-4-5 triangle scaled).
  CHECK(PointSegmentDistanceSquared({0, 10}, {0, 0}, {8, 6}) == 64.0);
}

TEST_CASE("point-segment distance: random points agree with the reference", "[geometry]") {
  TestRng rng(0xD157ULL);
  for (int i = 0; i < 20000; ++i) {
    const Vec2 a = rng.Point(-100, 100);
    const Vec2 b = rng.Next() % 16 == 0 ? a : rng.Point(-100, 100);
    const Vec2 p = rng.Point(-200, 200);
    const double ref = RefDistance(p, a, b);
    const double d2 = PointSegmentDistanceSquared(p, a, b);
    REQUIRE(d2 >= 0.0);
    REQUIRE(std::fabs(std::sqrt(d2) - ref) <= 1e-9);
  }
}

}  // namespace medea
