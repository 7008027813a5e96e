#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/genome_list.h"
#include "engine/genome_store.h"
#include "engine/robot_table.h"

using namespace medea;

namespace {

// A list over a store of one-weight genomes, and one genome's slot to offer it.
struct OneWeightList {
  explicit OneWeightList(std::uint32_t max_size) {
    store.Configure(1);
    list.Configure(&store, max_size);
    slot = store.Add(std::vector<double>{0.5});
  }
  GenomeStore store;  // declared first: it outlives the list
  GenomeList list;
  GenomeSlot slot = kNoSlot;
};

}  // namespace

TEST_CASE("the first reception of a genome id is kept", "[genome_list]") {
  GenomeStore store;
  store.Configure(3);
  GenomeList list;
  list.Configure(&store, 0);
  const std::vector<double> first = {0.1, 0.2, 0.3};
  const std::vector<double> second = {0.9, 0.9, 0.9};
  const GenomeSlot a = store.Add(first);
  const GenomeSlot b = store.Add(second);
  REQUIRE(list.Offer({42, 1, 0.2, 3}, a));
  REQUIRE_FALSE(list.Offer({42, 1, 0.4, 3}, b));
  REQUIRE(list.size() == 1);
  CHECK(list.entry(0).sigma == 0.2);
  CHECK(list.weights(0)[2] == 0.3);
  CHECK(store.References(a) == 2);
  CHECK(store.References(b) == 1);  // the refused offer took no reference
  CHECK_FALSE(list.Contains(kNoGenome));
  CHECK_FALSE(list.Offer({kNoGenome, 1, 0.2, 3}, b));
}

TEST_CASE("a capped list refuses new genomes once full", "[genome_list]") {
  OneWeightList capped(2);
  GenomeList& list = capped.list;
  const GenomeSlot slot = capped.slot;
  REQUIRE(list.Offer({1, 0, 0.1, 0}, slot));
  REQUIRE(list.Offer({2, 0, 0.1, 0}, slot));
  REQUIRE(list.Full());
  REQUIRE_FALSE(list.Offer({3, 0, 0.1, 0}, slot));
  REQUIRE(list.size() == 2);
  CHECK(list.entry(0).id == 1);
  CHECK(list.entry(1).id == 2);
  list.Clear();
  CHECK(list.empty());
  CHECK_FALSE(list.Contains(1));
  CHECK(list.Offer({3, 0, 0.1, 0}, slot));
}

TEST_CASE("each entry keeps its own sigma and shares the genome's weights", "[genome_list]") {
  GenomeStore store;
  store.Configure(2);
  std::vector<GenomeList> lists(3);
  for (GenomeList& list : lists) list.Configure(&store, 0);
  const std::vector<double> w = {0.5, -0.25};
  const GenomeSlot slot = store.Add(w);
  for (std::size_t r = 0; r < lists.size(); ++r) {
    REQUIRE(lists[r].Offer({7, 9, 0.1 * static_cast<double>(r + 1), 4}, slot));
  }
  CHECK(store.live() == 1);
  CHECK(store.References(slot) == 4);
  for (std::size_t r = 0; r < lists.size(); ++r) {
    CHECK(lists[r].entry(0).sigma == 0.1 * static_cast<double>(r + 1));
    CHECK(lists[r].weights(0).data() == store.Weights(slot).data());
  }
}

TEST_CASE("the store frees a genome exactly when its last reference goes", "[genome_store]") {
  GenomeStore store;
  store.Configure(2);
  const std::vector<double> w = {1.0, 2.0};
  const GenomeSlot slot = store.Add(w);
  GenomeList a, b;
  a.Configure(&store, 0);
  b.Configure(&store, 0);
  REQUIRE(a.Offer({1, 0, 0.1, 0}, slot));
  REQUIRE(b.Offer({1, 0, 0.1, 0}, slot));
  store.Release(slot);  // the sender's own reference
  CHECK(store.live() == 1);
  a.Clear();
  CHECK(store.live() == 1);
  CHECK(store.References(slot) == 1);
  CHECK(b.weights(0)[1] == 2.0);
  b.Clear();
  CHECK(store.live() == 0);
  CHECK(store.References(slot) == 0);
}

TEST_CASE("the store reuses freed slots, the last freed first", "[genome_store]") {
  GenomeStore store;
  store.Configure(1);
  std::vector<GenomeSlot> slots;
  for (int i = 0; i < 4; ++i) slots.push_back(store.Add(std::vector<double>{double(i)}));
  CHECK(store.slots() == 4);
  store.Release(slots[1]);
  store.Release(slots[3]);
  const GenomeSlot first = store.Add(std::vector<double>{10.0});
  const GenomeSlot second = store.Add(std::vector<double>{11.0});
  CHECK(first == slots[3]);
  CHECK(second == slots[1]);
  CHECK(store.slots() == 4);  // no new slot while a freed one was there
  CHECK(store.Weights(first)[0] == 10.0);
  CHECK(store.Weights(second)[0] == 11.0);
  CHECK(store.Weights(slots[2])[0] == 2.0);
}

TEST_CASE("renumbering the store moves each slot's weights and references along",
          "[genome_store]") {
  GenomeStore store;
  store.Configure(2);
  std::vector<GenomeSlot> slots;
  for (int i = 0; i < 6; ++i) {
    slots.push_back(store.Add(std::vector<double>{double(i), -double(i)}));
  }
  store.Retain(slots[4]);  // two references
  store.Release(slots[2]);  // free
  GenomeList list;
  list.Configure(&store, 0);
  REQUIRE(list.Offer(GenomeCopy{7, 0, 0.1, 0}, slots[5]));
  // Named first: 5, then 3 (and 5 again); the other live ones (0, 1, 4) follow in their order.
  const std::vector<GenomeSlot> new_of = store.Renumber(std::vector<GenomeSlot>{5, 3, 5});
  CHECK(new_of[5] == 0);
  CHECK(new_of[3] == 1);
  CHECK(new_of[0] == 2);
  CHECK(new_of[1] == 3);
  CHECK(new_of[4] == 4);
  CHECK(new_of[2] == 5);  // the free slot comes last
  for (const int i : {0, 1, 3, 4, 5}) {
    CHECK(store.Weights(new_of[i])[0] == double(i));
    CHECK(store.Weights(new_of[i])[1] == -double(i));
  }
  CHECK(store.References(new_of[4]) == 2);
  CHECK(store.References(new_of[5]) == 2);  // its own and the list's
  CHECK(store.References(new_of[2]) == 0);
  CHECK(store.live() == 5);
  list.RenumberSlots(new_of);
  CHECK(list.weights(0)[0] == 5.0);
  CHECK(store.Add(std::vector<double>{9.0, 9.0}) == 5);  // the free slot is reused
  CHECK(store.slots() == 6);
  list.Clear();
  CHECK(store.References(0) == 1);
}

TEST_CASE("a list keeps the weights sent even after the sender takes a new genome",
          "[genome_list]") {
  RobotTable robots;
  robots.Resize(2, 3, 1, 0);
  CHECK(robots.genomes->live() == 1);  // every robot's zero weights, current and previous
  CHECK(robots.genomes->References(robots.ShareGenome(1)) == 4);
  const std::vector<double> sent = {0.25, -0.5, 0.75};
  robots.SetWeights(0, sent);
  robots.genome[0] = 10;
  REQUIRE(robots.lists[1].Offer({10, 0, 0.1, 0}, robots.ShareGenome(0)));
  // A second reception of the same genome shares the sender's copy.
  REQUIRE(robots.lists[0].Offer({10, 0, 0.1, 0}, robots.ShareGenome(0)));
  CHECK(robots.genomes->live() == 2);
  CHECK(robots.genomes->References(robots.ShareGenome(0)) == 3);
  // The sender's lifetime ends: its genome becomes its previous one, and it takes new weights.
  robots.RememberAsPrevious(0);
  robots.genome[0] = 11;
  for (double& w : robots.NewWeights(0)) w = 0.0;
  REQUIRE(robots.lists[1].Offer({11, 0, 0.1, 1}, robots.ShareGenome(0)));
  const std::span<const double> kept = robots.lists[1].weights(0);
  CHECK(std::vector<double>(kept.begin(), kept.end()) == sent);
  const std::span<const double> previous = robots.PreviousWeights(0);
  CHECK(std::vector<double>(previous.begin(), previous.end()) == sent);
  CHECK(robots.lists[1].weights(1)[0] == 0.0);
  CHECK(robots.genomes->live() == 3);
  robots.lists[0].Clear();
  robots.lists[1].Clear();
  // The zeros, robot 0's previous genome and its new weights.
  CHECK(robots.genomes->live() == 3);
  robots.SetWeights(1, sent);
  CHECK(robots.genomes->live() == 4);
  robots.RememberAsPrevious(1);  // the zeros go: nothing refers to them any more
  CHECK(robots.genomes->live() == 3);
}

TEST_CASE("the duplicate check agrees with a scan of the list over random receptions",
          "[genome_list]") {
  GenomeStore store;
  store.Configure(1);
  const GenomeSlot slot = store.Add(std::vector<double>{0.0});
  std::mt19937_64 rng(20261217);
  for (std::uint32_t cap : {0u, 5u, 40u}) {
    GenomeList list;
    list.Configure(&store, cap);
    std::vector<GenomeId> held;  // the brute-force model: the ids in arrival order
    for (int step = 0; step < 20000; ++step) {
      if (rng() % 300 == 0) {  // a lifetime ends
        list.Clear();
        held.clear();
        continue;
      }
      // Ids from a range a few times a long list's length, so that repeats are common; with
      // some far apart ones to exercise the hash's spread.
      const GenomeId id = rng() % 8 == 0 ? rng() % (GenomeId{1} << 40) : rng() % 200;
      const bool present = std::find(held.begin(), held.end(), id) != held.end();
      REQUIRE(list.Contains(id) == present);
      const bool expect_stored = !present && (cap == 0 || held.size() < cap);
      REQUIRE(list.Offer({id, 0, 0.1, 0}, slot) == expect_stored);
      if (expect_stored) held.push_back(id);
      REQUIRE(list.size() == held.size());
      if (!held.empty()) REQUIRE(list.entry(list.size() - 1).id == held.back());
    }
    list.Clear();
  }
  CHECK(store.References(slot) == 1);
}

TEST_CASE("the store grows a block at a time and never moves a slot's weights", "[genome_store]") {
  GenomeStore store;
  store.Configure(67);
  const std::vector<double> weights(67, 0.25);
  const GenomeSlot first = store.Add(weights);
  const double* at = store.Weights(first).data();
  const std::size_t block = GenomeStore::kBlockSlots * 67 * sizeof(double);
  CHECK(store.bytes() == block + sizeof(void*) + sizeof(std::uint32_t));
  std::vector<GenomeSlot> held;
  for (std::uint32_t i = 1; i < GenomeStore::kBlockSlots; ++i) held.push_back(store.Add(weights));
  CHECK(store.bytes() >= block);
  CHECK(store.bytes() < block + 1024);  // one block and the small vectors
  held.push_back(store.Add(weights));    // the 33rd slot opens a second block
  CHECK(store.bytes() >= 2 * block);
  CHECK(store.bytes() < 2 * block + 1024);
  for (int i = 0; i < 200; ++i) held.push_back(store.Add(weights));
  CHECK(store.Weights(first).data() == at);
  CHECK(store.Weights(first)[66] == 0.25);
  CHECK(store.Weights(held.back())[0] == 0.25);
}

TEST_CASE("a list's entries take 28 bytes, its hash at most 3/4 full, its room what it used",
          "[genome_list]") {
  OneWeightList unbounded(0);
  GenomeList& list = unbounded.list;
  const GenomeStore& store = unbounded.store;
  const GenomeSlot slot = unbounded.slot;
  for (GenomeId id = 1; id <= 6; ++id) REQUIRE(list.Offer({id, 2, 0.25, 3}, slot));
  // 6 entries in room for 8 (a vector's doubling), 6 ids in 8 places (3/4 full).
  CHECK(list.bytes() == 8 * 28 + 8 * 8);
  REQUIRE(list.Offer({7, 2, 0.25, 3}, slot));
  CHECK(list.bytes() == 8 * 28 + 16 * 8);  // the 7th id would fill more than 3/4
  for (GenomeId id = 8; id <= 40; ++id) REQUIRE(list.Offer({id, 2, 0.25, 3}, slot));
  CHECK(list.bytes() == 64 * 28 + 64 * 8);
  list.Clear();
  CHECK(list.bytes() == 64 * 28 + 64 * 8);  // a generation like it needs the room again
  for (GenomeId id = 41; id <= 43; ++id) REQUIRE(list.Offer({id, 2, 0.25, 3}, slot));
  list.Clear();
  CHECK(list.bytes() == 6 * 28 + 8 * 8);  // room for twice the 3 entries, the smallest hash
  CHECK(store.References(slot) == 1);
  for (GenomeId id = 100; id <= 120; ++id) REQUIRE(list.Offer({id, 4, 0.5, 1}, slot));
  for (GenomeId id = 100; id <= 120; ++id) CHECK(list.Contains(id));
  CHECK_FALSE(list.Contains(99));
  CHECK(list.entry(20).id == 120);
  CHECK(list.entry(20).sender == 4);
  CHECK(list.entry(20).sigma == 0.5);
  CHECK(list.entry(20).depth == 1);
  CHECK(list.slot(20) == slot);
}
