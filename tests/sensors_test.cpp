// The proximity sensors against a brute-force reference: every ray tested exactly against every
// other robot's disc, with no filter and no grid. The sensors' filter may skip a neighbour only
// when no ray can hit it, so the readings must agree bit for bit, and the radio neighbours found
// in the same pass must be exactly the robots within radio range.
#include "engine/sensors.h"

#include <bit>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <optional>
#include <vector>

#include "engine/neighbour_snapshot.h"
#include "engine/robot_table.h"
#include "geometry/ray_cast.h"
#include "numeric/random_stream.h"
#include "test_scenarios.h"

using namespace medea;

namespace {

// Robots spread around the centre of a square arena: far from the walls when the arena is large,
// among them when it is small.
struct Swarm {
  Swarm(std::uint32_t n, double spread, std::uint64_t seed, double arena = 2000) {
    ScenarioSpec spec = testing::SmallTwoSuns(n, 1);
    spec.width = arena;
    spec.height = arena;
    spec.radio_radius = 32;
    spec.sun_positions = {{arena / 2, arena / 2}};
    Result<World> compiled = World::Compile(spec);
    REQUIRE(compiled.ok());
    world.emplace(std::move(compiled.value()));
    robots.Resize(n, world->controller().WeightCount(), 2, 0);
    RandomStream rng(seed, RandomPurpose::kPlacement, 0);
    for (RobotId r = 0; r < n; ++r) {
      robots.position[r] = {arena / 2 + rng.Uniform(-spread, spread),
                            arena / 2 + rng.Uniform(-spread, spread)};
      robots.SetHeading(r, rng.Uniform(-3.14159265358979, 3.14159265358979));
    }
    const double reach = spec.sensor_range + 2 * spec.robot_radius;
    snapshot.Configure(spec.width, spec.height, reach / 2, n);
    snapshot.Rebuild(robots.position);
  }

  // The reference reading of ray k of robot r: the same ray as the sensors cast (heading rotated
  // by k * 45 degrees, from the body edge), against every other disc and every border line
  // (divided out every time, with no shortcut).
  double Reference(RobotId r, int k) const {
    constexpr double h = 0.70710678118654752440;
    constexpr double cosk[8] = {1, h, 0, -h, -1, -h, 0, h};
    constexpr double sink[8] = {0, h, 1, h, 0, -h, -1, -h};
    const double c = robots.heading_cos[r], s = robots.heading_sin[r];
    const Vec2 dir{c * cosk[k] - s * sink[k], s * cosk[k] + c * sink[k]};
    const double radius = world->robot_radius(), range = world->spec().sensor_range;
    const Vec2 origin = robots.position[r] + radius * dir;
    double best = range;
    const double w = world->width(), ht = world->height();
    for (const double t :
         {dir.x < 0 ? -origin.x / dir.x : -1.0, dir.x > 0 ? (w - origin.x) / dir.x : -1.0,
          dir.y < 0 ? -origin.y / dir.y : -1.0, dir.y > 0 ? (ht - origin.y) / dir.y : -1.0}) {
      if (t >= 0 && t < best) best = t;
    }
    for (RobotId o = 0; o < robots.count; ++o) {
      if (o == r) continue;
      const double t = RayVsDisc(origin, dir, best, robots.position[o], radius);
      if (t >= 0 && t < best) best = t;
    }
    return best / range;
  }

  std::vector<RobotId> ReferenceWithin(RobotId r, double radius) const {
    std::vector<RobotId> out;
    const Vec2 p = robots.position[r];
    for (std::uint32_t slot = 0; slot < robots.count; ++slot) {  // snapshot order
      const RobotId o = snapshot.ids()[slot];
      const double dx = snapshot.xs()[slot] - p.x, dy = snapshot.ys()[slot] - p.y;
      if (o != r && dx * dx + dy * dy <= radius * radius) out.push_back(o);
    }
    return out;
  }

  std::optional<World> world;
  RobotTable robots;
  NeighbourSnapshot snapshot;
};

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

TEST_CASE("proximity readings equal exact rays against every other robot", "[sensors]") {
  // Every kernel this machine can run (4 lanes; 8 with AVX2; 8 and 16 with AVX-512), and the
  // default dispatch.
  for (const SensingKernel kernel : SensingKernels()) {
    INFO("kernel " << SensingKernelName(kernel));
    // From sparse to packed tighter than robots can be (overlapping discs: every ray is tested),
    // then a small arena where the walls are in reach of most robots.
    for (const double spread : {400.0, 100.0, 40.0, 12.0, -150.0}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        Swarm swarm = spread > 0 ? Swarm(150, spread, seed) : Swarm(60, -spread, seed, 304);
        std::uint32_t seen = 0, mismatches = 0;
        for (RobotId r = 0; r < swarm.robots.count; ++r) {
          double out[kProximityRays], by_default[kProximityRays];
          SenseProximityWithKernel(kernel, *swarm.world, swarm.robots, swarm.snapshot, r, out);
          SenseProximity(*swarm.world, swarm.robots, swarm.snapshot, r, by_default);
          for (int k = 0; k < kProximityRays; ++k) CHECK(SameBits(out[k], by_default[k]));
          for (int k = 0; k < kProximityRays; ++k) {
            const double want = swarm.Reference(r, k);
            seen += want < 1.0;
            if (!SameBits(out[k], want)) {
              ++mismatches;
              FAIL_CHECK("spread " << spread << " seed " << seed << " robot " << r << " ray " << k
                                   << ": " << out[k] << " vs " << want);
            }
          }
        }
        CHECK(mismatches == 0);
        if (spread <= 100) CHECK(seen > 100);  // the dense cases do exercise hits
      }
    }
  }
}

TEST_CASE("the sensing pass finds the radio neighbours, in snapshot order", "[sensors]") {
  for (const SensingKernel kernel : SensingKernels()) {
    INFO("kernel " << SensingKernelName(kernel));
    for (const double spread : {200.0, 40.0}) {
      Swarm swarm(120, spread, 7);
      std::size_t total = 0;
      for (RobotId r = 0; r < swarm.robots.count; ++r) {
        double plain[kProximityRays], fused[kProximityRays];
        std::vector<RobotId> within;
        SenseProximityWithKernel(kernel, *swarm.world, swarm.robots, swarm.snapshot, r, plain);
        SenseProximityWithKernel(kernel, *swarm.world, swarm.robots, swarm.snapshot, r, fused,
                                 32.0, &within);
        for (int k = 0; k < kProximityRays; ++k) CHECK(SameBits(plain[k], fused[k]));
        CHECK(within == swarm.ReferenceWithin(r, 32.0));
        total += within.size();
      }
      CHECK(total > 100);
    }
  }
}

TEST_CASE("robots on the border of radio range are heard exactly as the double test decides",
          "[sensors]") {
  // A robot at the centre and rings of robots at distances within a few hundredths of a pixel of
  // the radio radius, on both sides and exactly on it: single precision cannot tell these apart,
  // so a kernel that trusts it there would hear the wrong ones.
  const double radio = 32.0;
  const double offsets[] = {0.0, 1e-9, -1e-9, 1e-4, -1e-4, 0.01, -0.01, 0.04, -0.04, 0.06, -0.06};
  const int per_ring = 12;
  Swarm swarm(1 + per_ring * static_cast<std::uint32_t>(std::size(offsets)), 1.0, 3);
  const Vec2 centre = swarm.robots.position[0] = {1000.3, 999.7};
  RobotId next = 1;
  for (std::size_t ring = 0; ring < std::size(offsets); ++ring) {
    for (int j = 0; j < per_ring; ++j) {
      const double angle = (static_cast<double>(j) + 0.1 * static_cast<double>(ring)) * 0.5236;
      const double d = radio + offsets[ring];
      swarm.robots.position[next++] = {centre.x + d * std::cos(angle), centre.y + d * std::sin(angle)};
    }
  }
  swarm.robots.position[1] = {centre.x + radio, centre.y};  // d2 exactly radio^2: heard
  swarm.snapshot.Rebuild(swarm.robots.position);
  const std::vector<RobotId> want = swarm.ReferenceWithin(0, radio);
  CHECK(want.size() > 40);
  CHECK(want.size() < 100);
  for (const SensingKernel kernel : SensingKernels()) {
    INFO("kernel " << SensingKernelName(kernel));
    double readings[kProximityRays];
    std::vector<RobotId> within;
    SenseProximityWithKernel(kernel, *swarm.world, swarm.robots, swarm.snapshot, 0, readings, radio,
                             &within);
    CHECK(within == want);
  }
}

TEST_CASE("the sensing pass lists the robots nearby: all within the radius, few beyond",
          "[sensors]") {
  for (const SensingKernel kernel : SensingKernels()) {
    INFO("kernel " << SensingKernelName(kernel));
    // Spread out, then packed tighter than robots can be (more than the list's capacity).
    for (const double spread : {100.0, 30.0, 8.0}) {
      Swarm swarm(150, spread, 5);
      std::size_t listed = 0, overflowed = 0;
      for (RobotId r = 0; r < swarm.robots.count; ++r) {
        RobotId ids[NearbyRobots::kRoom];
        NearbyRobots nearby;
        nearby.radius = 9.0;
        nearby.ids = ids;
        double readings[kProximityRays];
        SenseProximityWithKernel(kernel, *swarm.world, swarm.robots, swarm.snapshot, r, readings,
                                 32.0, nullptr, &nearby);
        // The exact reference, in snapshot order: within 9 surely listed, beyond 9.2 never.
        std::vector<RobotId> must, may;
        const Vec2 p = swarm.robots.position[r];
        for (std::uint32_t slot = 0; slot < swarm.robots.count; ++slot) {
          const RobotId o = swarm.snapshot.ids()[slot];
          const double d2 = LengthSquared(swarm.robots.position[o] - p);
          if (o == r) continue;
          if (d2 < 9.0 * 9.0) must.push_back(o);
          if (d2 < 9.2 * 9.2) may.push_back(o);
        }
        CHECK(nearby.count >= must.size());
        CHECK(nearby.count <= may.size());
        if (nearby.count > NearbyRobots::kCapacity) {
          ++overflowed;
          continue;
        }
        const std::vector<RobotId> got(ids, ids + nearby.count);
        CHECK(std::includes(may.begin(), may.end(), got.begin(), got.end(),
                            [&](RobotId a, RobotId b) {
                              return swarm.snapshot.slot_of(a) < swarm.snapshot.slot_of(b);
                            }));
        for (const RobotId o : must) CHECK(std::find(got.begin(), got.end(), o) != got.end());
        listed += got.size();
      }
      if (spread > 8.0) CHECK(listed > 0);
      if (spread == 8.0) CHECK(overflowed > 0);  // the capacity is reached, and reported
    }
  }
}

TEST_CASE("every sensing kernel the CPU can run is offered, and so tested above", "[sensors]") {
  const std::vector<SensingKernel> kernels = SensingKernels();
  auto offers = [&kernels](SensingKernel k) {
    return std::find(kernels.begin(), kernels.end(), k) != kernels.end();
  };
  CHECK(kernels.back() == SensingKernel::k4Lanes);
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(MEDEA_SENSING_4_LANES_ONLY)
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
                      __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
  CHECK(offers(SensingKernel::k8LanesAvx2) == (__builtin_cpu_supports("avx2") != 0));
  CHECK(offers(SensingKernel::k8LanesAvx512) == avx512);
  if (avx512) CHECK(kernels.front() == SensingKernel::k8LanesAvx512);
#else
  CHECK(kernels.size() == 1);
#endif
}

TEST_CASE("a sensing kernel is forced by name; an unknown or unrunnable one is refused") {
  const SensingKernel default_kernel = SensingKernels().front();
  for (SensingKernel kernel : SensingKernels()) {
    Result<SensingKernel> forced = ForceSensingKernel(SensingKernelKey(kernel));
    REQUIRE(forced.ok());
    CHECK(*forced == kernel);
    CHECK(ActiveSensingKernel() == kernel);
  }
  Result<SensingKernel> unknown = ForceSensingKernel("avx9");
  REQUIRE_FALSE(unknown.ok());
  CHECK_THAT(unknown.error(), Catch::Contains("\"avx9\" is not a kernel; this machine runs: "));
  CHECK_THAT(unknown.error(), Catch::Contains("4"));
  CHECK(ActiveSensingKernel() == SensingKernel::k4Lanes);  // the last one forced stays
  REQUIRE(ForceSensingKernel(SensingKernelKey(default_kernel)).ok());
}
