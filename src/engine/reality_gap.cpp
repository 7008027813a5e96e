#include "engine/reality_gap.h"

#include "common/check.h"
#include "numeric/random_stream.h"

namespace medea {

void RealityGapState::Configure(const RealityGapSpec& gap, std::uint32_t robot_count) {
  offline_steps.assign(gap.dropout_per_minute > 0.0 ? robot_count : 0, 0);
  const std::size_t suns = gap.sun_update_every > 0 ? robot_count : 0;
  sun_seen.assign(2 * suns, 0.0);
  sun_sample.assign(2 * suns, 0.0);
  sun_sample_due.assign(suns, kNoSample);
}

void RealityGapState::Reorder(const RowPermutation& rows) {
  rows.Apply(&offline_steps);
  rows.Apply(&sun_seen, 2);
  rows.Apply(&sun_sample, 2);
  rows.Apply(&sun_sample_due);
}

void BinaryProximity(double threshold, double range, double* readings) {
  const double near = threshold / range;
  for (int i = 0; i < kProximityRays; ++i) readings[i] = readings[i] < near ? 0.0 : 1.0;
}

double DropoutChancePerStep(const ScenarioSpec& spec) {
  return spec.gap.dropout_per_minute * spec.seconds_per_step / 60.0;
}

bool TouchesAnotherRobot(const World& world, const NeighbourSnapshot& snapshot,
                         const RobotTable& robots, RobotId self) {
  const double reach = 2 * world.robot_radius() + kContactGap;
  const double reach2 = reach * reach;
  const Vec2 p = robots.position[self];
  const double* xs = snapshot.xs();
  const double* ys = snapshot.ys();
  const RobotId* ids = snapshot.ids();
  bool touches = false;
  snapshot.ForEachRunAround(p, reach, [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
      const double dx = xs[i] - p.x;
      const double dy = ys[i] - p.y;
      touches |= ids[i] != self && dx * dx + dy * dy < reach2;
    }
  });
  return touches;
}

bool StepRadio(const World& world, std::uint64_t seed, const NeighbourSnapshot& snapshot,
               const RobotTable& robots, RobotId r, RealityGapState* gap) {
  const RealityGapSpec& spec = world.spec().gap;
  std::uint32_t& left = gap->offline_steps[r];
  if (left > 0) --left;
  if (left > 0) return true;
  double chance = DropoutChancePerStep(world.spec());
  if (spec.dropout_contact_factor != 1.0 && TouchesAnotherRobot(world, snapshot, robots, r)) {
    chance *= spec.dropout_contact_factor;
  }
  const std::uint64_t bits =
      RandomBits(seed, RandomPurpose::kRadioDropout, robots.IdOf(r), robots.steps[r]);
  if (BitsToUniform01(bits) < chance) left = spec.dropout_steps;
  return left > 0;
}

std::uint32_t SunSamplePhase(std::uint64_t seed, RobotId r, std::uint32_t sun_update_every) {
  return static_cast<std::uint32_t>(RandomBits(seed, RandomPurpose::kSunSample, r, 0) %
                                    sun_update_every);
}

void UpdateSunReadings(const World& world, std::uint64_t seed, const RobotTable& robots,
                       std::span<const std::uint32_t> rows, Vec2 sun, RealityGapState* gap,
                       SunScratch* scratch) {
  const RealityGapSpec& spec = world.spec().gap;
  MEDEA_CHECK(spec.sun_update_every > 0);
  scratch->ids.clear();
  for (const std::uint32_t r : rows) {
    const std::uint64_t k = robots.steps[r];
    if (gap->sun_sample_due[r] <= k) {
      gap->sun_seen[2 * r] = gap->sun_sample[2 * r];
      gap->sun_seen[2 * r + 1] = gap->sun_sample[2 * r + 1];
      gap->sun_sample_due[r] = RealityGapState::kNoSample;
    }
    const bool sampling = (k + SunSamplePhase(seed, robots.IdOf(r), spec.sun_update_every)) %
                              spec.sun_update_every == 0;
    if (sampling || k == 0) scratch->ids.push_back(r);
  }
  const std::size_t n = scratch->ids.size();
  scratch->values.resize(2 * n);
  SenseLandmark(world, robots, scratch->ids.data(), n, sun, scratch->values.data(), 2,
                &scratch->landmark);
  for (std::size_t i = 0; i < n; ++i) {
    const RobotId r = scratch->ids[i];
    const std::uint64_t k = robots.steps[r];
    const double bearing = scratch->values[2 * i];
    const double distance = scratch->values[2 * i + 1];
    const bool sampling = (k + SunSamplePhase(seed, robots.IdOf(r), spec.sun_update_every)) %
                              spec.sun_update_every == 0;
    if (k == 0 || (sampling && spec.sun_delay == 0)) {
      gap->sun_seen[2 * r] = bearing;
      gap->sun_seen[2 * r + 1] = distance;
    }
    if (sampling && spec.sun_delay > 0) {
      gap->sun_sample[2 * r] = bearing;
      gap->sun_sample[2 * r + 1] = distance;
      gap->sun_sample_due[r] = k + spec.sun_delay;
    }
  }
}

void CopySunReadings(const RealityGapState& gap, const RobotId* ids, std::size_t n, double* out,
                     std::size_t stride) {
  for (std::size_t i = 0; i < n; ++i) {
    out[i * stride] = gap.sun_seen[2 * std::size_t{ids[i]}];
    out[i * stride + 1] = gap.sun_seen[2 * std::size_t{ids[i]} + 1];
  }
}

}  // namespace medea
