// Philox known answers, stream independence and reproducibility, and the distributions.
// Statistical bounds are many standard deviations wide and use fixed seeds, so they cannot fail
// by chance, yet a biased or broken distribution would miss them by far.
#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "numeric/random_stream.h"

namespace medea {
namespace {

using Words = std::array<std::uint32_t, 4>;

TEST_CASE("Philox4x32-10 matches the Random123 known-answer vectors", "[random]") {
  CHECK(Philox4x32({0, 0, 0, 0}, {0, 0}) == Words{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8});
  CHECK(Philox4x32({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}) ==
        Words{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd});
  CHECK(Philox4x32({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}) ==
        Words{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1});
}

TEST_CASE("RandomBits lays out counter and key as documented", "[random]") {
  const std::uint64_t seed = 0x299f31d0a4093822ULL;
  const std::uint64_t block = 0x05a308d3243f6a88ULL;
  // Value n is half n % 2 of the block with counter {n / 2, entity, purpose}; purpose and
  // entity go in counter words 3 and 2; any 32-bit value is accepted for purpose.
  const Words out = Philox4x32({0x243f6a88, 0x05a308d3, 0x13198a2e, 0x03707344},
                               {0xa4093822, 0x299f31d0});
  const auto purpose = static_cast<RandomPurpose>(0x03707344);
  CHECK(RandomBits(seed, purpose, 0x13198a2e, 2 * block) ==
        ((static_cast<std::uint64_t>(out[1]) << 32) | out[0]));
  CHECK(RandomBits(seed, purpose, 0x13198a2e, 2 * block + 1) ==
        ((static_cast<std::uint64_t>(out[3]) << 32) | out[2]));
}

// Part of the determinism contract (README.md, "Determinism contract"): streams must never change
// for a given (seed, purpose, entity). Computed once from this implementation; do not re-bless
// casually. Re-blessed once, on purpose, when streams started using both halves of each Philox
// block.
TEST_CASE("pinned stream outputs", "[random][pinned]") {
  CHECK(RandomBits(42, RandomPurpose::kPlacement, 7, 0) == 0xdeb274148821a2a1ULL);
  CHECK(RandomBits(0x0123456789abcdefULL, RandomPurpose::kMutation, 3, 1000) ==
        0x56c4675e915ea680ULL);
  RandomStream s(2024, RandomPurpose::kMutation, 5);
  CHECK(std::bit_cast<std::uint64_t>(s.Normal()) == 0xbfe1f69fdf62620cULL);
  CHECK(std::bit_cast<std::uint64_t>(s.Normal()) == 0x3ff0ac3101054421ULL);
  CHECK(std::bit_cast<std::uint64_t>(s.Uniform01()) == 0x3fd8b1900496740eULL);
  std::vector<std::uint64_t> below;
  for (int i = 0; i < 10; ++i) below.push_back(s.Below(10));
  CHECK(below == std::vector<std::uint64_t>{0, 0, 5, 3, 4, 8, 6, 2, 3, 8});
  CHECK(s.counter() == 15);
}

TEST_CASE("streams are reproducible and NextBits walks the stateless counter", "[random]") {
  RandomStream a(123, RandomPurpose::kSelection, 9);
  RandomStream b(123, RandomPurpose::kSelection, 9);
  for (std::uint64_t n = 0; n < 1000; ++n) {
    const std::uint64_t x = a.NextBits();
    REQUIRE(x == b.NextBits());
    REQUIRE(x == RandomBits(123, RandomPurpose::kSelection, 9, n));
  }
  CHECK(a.counter() == 1000);
  RandomStream fork = a;  // copying forks: both continue identically
  CHECK(fork.Uniform01() == a.Uniform01());
  CHECK(fork.Normal() == a.Normal());
}

TEST_CASE("streams with a different seed, purpose or entity differ", "[random]") {
  auto first = [](std::uint64_t seed, RandomPurpose p, std::uint32_t entity) {
    RandomStream s(seed, p, entity);
    std::vector<std::uint64_t> v;
    for (int i = 0; i < 16; ++i) v.push_back(s.NextBits());
    return v;
  };
  const auto base = first(5, RandomPurpose::kClock, 1);
  CHECK(base != first(6, RandomPurpose::kClock, 1));
  CHECK(base != first(5 + (1ULL << 32), RandomPurpose::kClock, 1));  // high seed word is used
  CHECK(base != first(5, RandomPurpose::kFood, 1));
  CHECK(base != first(5, RandomPurpose::kClock, 2));
  // No value of one stream appears in the other at all (2^-50 chance for independent streams).
  const auto other = first(5, RandomPurpose::kClock, 2);
  for (std::uint64_t x : base) {
    for (std::uint64_t y : other) CHECK(x != y);
  }
  // The high half of the counter is used too.
  CHECK(RandomBits(5, RandomPurpose::kClock, 1, 1) !=
        RandomBits(5, RandomPurpose::kClock, 1, 1 + (1ULL << 32)));
}

TEST_CASE("Uniform01 is in [0, 1) with mean 1/2; Uniform respects its bounds", "[random]") {
  CHECK(BitsToUniform01(0) == 0.0);
  CHECK(BitsToUniform01(~0ULL) < 1.0);
  CHECK(BitsToUniform01(~0ULL) == 1.0 - 0x1p-53);
  RandomStream s(7, RandomPurpose::kPlacement, 0);
  double sum = 0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double u = s.Uniform01();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    sum += u;
  }
  CHECK(std::fabs(sum / n - 0.5) < 0.003);  // sd 2.9e-4
  for (int i = 0; i < 10000; ++i) {
    const double x = s.Uniform(-2.5, 4.0);
    REQUIRE(x >= -2.5);
    REQUIRE(x < 4.0);
  }
}

TEST_CASE("Below stays in range and is uniform (chi-square)", "[random]") {
  RandomStream s(11, RandomPurpose::kStepOrder, 0);
  CHECK(s.Below(1) == 0);
  for (std::uint64_t n : {2ULL, 3ULL, 7ULL, 1000ULL, (1ULL << 63) + 1, ~0ULL}) {
    for (int i = 0; i < 1000; ++i) REQUIRE(s.Below(n) < n);
  }
  const int kBins = 37;
  const int kDraws = 370000;
  std::vector<int> count(kBins, 0);
  for (int i = 0; i < kDraws; ++i) ++count[s.Below(kBins)];
  double chi2 = 0;
  const double expected = static_cast<double>(kDraws) / kBins;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  INFO("chi2 = " << chi2 << " with 36 degrees of freedom");
  CHECK(chi2 < 90.0);  // p ~ 2e-6; the mean is 36
  // A modulo-biased Below(n) for n = 3 * 2^62 would give 0 twice as often as 2: 1/2 vs 1/4.
  const std::uint64_t big = 3ULL << 62;
  int low_third = 0;
  for (int i = 0; i < 30000; ++i) low_third += s.Below(big) < (1ULL << 62);
  CHECK(std::abs(low_third - 10000) < 500);  // sd 82
}

TEST_CASE("Coin is fair", "[random]") {
  RandomStream s(13, RandomPurpose::kSigmaCoin, 4);
  int heads = 0;
  for (int i = 0; i < 100000; ++i) heads += s.Coin();
  CHECK(std::abs(heads - 50000) < 1000);  // sd 158
}

TEST_CASE("Normal has mean 0, variance 1 and Gaussian tails", "[random]") {
  RandomStream s(17, RandomPurpose::kMutation, 2);
  const int n = 1000000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond1 = 0, beyond3 = 0, beyond4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = s.Normal();
    REQUIRE(std::isfinite(z));
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    beyond1 += std::fabs(z) > 1.0;
    beyond3 += std::fabs(z) > 3.0;
    beyond4 += std::fabs(z) > 4.0;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  INFO("mean " << mean << " var " << var << " kurtosis " << sum4 / n << " |z|>1: " << beyond1
               << " |z|>3: " << beyond3 << " |z|>4: " << beyond4);
  CHECK(std::fabs(mean) < 0.006);         // sd 0.001
  CHECK(std::fabs(var - 1.0) < 0.009);    // sd 0.0014
  CHECK(std::fabs(sum4 / n - 3.0) < 0.06);  // sd ~0.01
  CHECK(std::abs(beyond1 - 317311) < 3000);  // sd 465
  CHECK(std::abs(beyond3 - 2700) < 350);     // sd 52
  CHECK(beyond4 >= 25);                      // expected 63
  CHECK(beyond4 <= 110);
}

}  // namespace
}  // namespace medea
