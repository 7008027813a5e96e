// Counter-based random numbers with independent streams (docs/model.md, "Random streams";
// README.md, "Determinism contract").
//
// Every draw is a pure function of (seed, purpose, entity, counter) through Philox4x32-10
// (Salmon et al., "Parallel random numbers: as easy as 1, 2, 3", SC 2011). A stream is the
// sequence of counters 0, 1, 2, ... for one (seed, purpose, entity), so adding a new purpose,
// a new observer or a new log field never shifts another stream. The distributions are our own
// code, not std::*_distribution, whose output differs between standard libraries.
#pragma once

#include <array>
#include <cstdint>

namespace medea {

// What a stream is for. Values are part of the determinism contract: never renumber; add new
// purposes at the end.
enum class RandomPurpose : std::uint32_t {
  kPlacement = 1,       // initial positions and headings (entity: robot or food item)
  kInitialGenome = 2,   // random initial / restart genomes (entity: robot)
  kStepOrder = 3,       // per-step shuffle of the moving robots (entity: 0)
  kSelection = 4,       // selection among the genome list (entity: robot)
  kMutation = 5,        // Gaussian mutation (entity: robot)
  kSigmaCoin = 6,       // sigma coin on each transmission (stateless; entity: sender)
  kClock = 7,           // asynchronous clock offsets and periods (entity: robot)
  kFood = 8,            // food placement and regrowth positions (entity: item)
  kEnvironment = 9,     // environment schedules (entity: 0)
  kBattle = 10,         // post-mortem battle setup (entity: battle index)
  kRelatedness = 11,    // random pairs for the relatedness indicator (entity: generation)
  kRadioDropout = 12,   // radio dropouts (stateless, keyed by the robot's step; entity: robot)
  kSunSample = 13,      // the step phase of stale sun samples (stateless; entity: robot)
  kReevaluationCoin = 14,     // (1+1): re-evaluate the champion or not (entity: robot)
  kChallengerMutation = 15,   // (1+1): a challenger's Gaussian noise (entity: robot)
  kOnePlusOneGenome = 16,     // (1+1): initial and restart genomes, N(0, sigma) (entity: robot)
};

// Philox4x32-10: a bijection of a 128-bit counter under a 64-bit key.
std::array<std::uint32_t, 4> Philox4x32(std::array<std::uint32_t, 4> counter,
                                        std::array<std::uint32_t, 2> key);

// One 64-bit draw, stateless: the n-th value of stream (seed, purpose, entity). Value n is
// half n % 2 (words 0-1, or 2-3) of the Philox block with counter
// {low32(n / 2), high32(n / 2), entity, purpose} and key {low32(seed), high32(seed)}.
std::uint64_t RandomBits(std::uint64_t seed, RandomPurpose purpose, std::uint32_t entity,
                         std::uint64_t n);

// A stream with its own counter. Value type: copy it to fork, compare counters for the digest.
class RandomStream {
 public:
  RandomStream() = default;
  RandomStream(std::uint64_t seed, RandomPurpose purpose, std::uint32_t entity);

  std::uint64_t NextBits();           // next 64 raw bits
  double Uniform01();                 // [0, 1), 53 random bits
  double Uniform(double lo, double hi);  // [lo, hi)
  std::uint64_t Below(std::uint64_t n);  // uniform in [0, n), unbiased; REQUIRES: n > 0
  bool Coin();                        // fair coin
  double Normal();                    // N(0, 1), Marsaglia polar method with our own Log

  std::uint64_t counter() const { return counter_; }
  // Moves the stream to draw `counter` next, as a restored run does (the counter is the
  // stream's whole state: see NextBits).
  void set_counter(std::uint64_t counter) { counter_ = counter; }
  std::uint64_t seed() const { return seed_; }
  std::uint32_t entity() const { return entity_; }

 private:
  std::uint64_t seed_ = 0;
  RandomPurpose purpose_ = RandomPurpose::kPlacement;
  std::uint32_t entity_ = 0;
  std::uint64_t counter_ = 0;
  // The last block computed (both its halves are values of the stream).
  std::array<std::uint32_t, 4> cache_{};
  std::uint64_t cached_block_ = 0;
  bool cache_valid_ = false;
};

// Stateless helpers for draws that must not depend on visiting order (e.g. the sigma coin of
// one transmission, keyed by (time, receiver)).
inline double BitsToUniform01(std::uint64_t bits) {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

}  // namespace medea
