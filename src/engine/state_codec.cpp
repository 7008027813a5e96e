#include "engine/state_codec.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <string>
#include <type_traits>

#include "common/byte_stream.h"
#include "engine/list_restore.h"

namespace medea {
namespace {

// "DMSTATE" and the encoding's version: a change of the layout below changes the version.
constexpr std::uint64_t kStateMagic = 0x0245544154534d44;  // "DMSTATE\x02", little-endian
// Version 1 held each robot's visited cells as a bitmap over the whole arena; it is still read
// (ReadCoverageBitmaps), so that the snapshots of older logs still restore.
constexpr std::uint64_t kStateMagicBitmaps = 0x0145544154534d44;  // "DMSTATE\x01"

// One list of fields for both directions, so that the encoder and the decoder cannot disagree:
// Io is Encoder or Decoder below, and Transfer visits every field of the state in one order.
class Encoder {
 public:
  static constexpr bool kReading = false;
  template <typename T>
  void Value(const T& v) {
    if constexpr (std::is_same_v<T, double>) {
      out.F64(v);
    } else if constexpr (sizeof(T) == 1) {
      out.U8(static_cast<std::uint8_t>(v));
    } else if constexpr (sizeof(T) == 4) {
      out.U32(static_cast<std::uint32_t>(v));
    } else {
      out.U64(static_cast<std::uint64_t>(v));
    }
  }
  // A length the decoder checks against its own (n is the state's).
  void Count(std::uint64_t n, std::uint64_t /*expected*/) { out.U64(n); }
  ByteWriter out;
};

class Decoder {
 public:
  static constexpr bool kReading = true;
  explicit Decoder(std::span<const std::uint8_t> bytes) : in(bytes) {}
  template <typename T>
  void Value(T& v) {
    if constexpr (std::is_same_v<T, double>) {
      v = in.F64();
    } else if constexpr (std::is_same_v<T, bool>) {
      v = in.U8() != 0;
    } else if constexpr (sizeof(T) == 1) {
      v = static_cast<T>(in.U8());
    } else if constexpr (sizeof(T) == 4) {
      v = static_cast<T>(in.U32());
    } else {
      v = static_cast<T>(in.U64());
    }
  }
  void Count(std::uint64_t /*n*/, std::uint64_t expected) {
    if (in.U64() != expected) Fail("snapshot sizes differ from the run's");
  }
  void Fail(const char* why) {
    if (error.empty()) error = why;
  }
  ByteReader in;
  std::string error;
};

template <typename Io, typename T>
void Column(Io& io, std::vector<T>& column) {
  io.Count(column.size(), column.size());
  for (T& v : column) io.Value(v);
}

template <typename Io>
void TransferStream(Io& io, RandomStream& stream) {
  std::uint64_t counter = stream.counter();
  io.Value(counter);
  if constexpr (Io::kReading) stream.set_counter(counter);
}

// A robot's weights, each robot's in turn, as one column of count x weight_count values: the
// layout of the column the table held before its weights moved into the genome store. Read
// back, a row equal bit for bit to the robot's slot in same_as shares that slot, as the run did
// (an inactive robot's previous genome is its current one).
template <typename Io>
void WeightRows(Io& io, RobotTable& r, std::vector<GenomeSlot>& slots,
                const std::vector<GenomeSlot>* same_as, std::vector<double>& row) {
  io.Count(std::uint64_t{r.count} * r.weight_count, std::uint64_t{r.count} * r.weight_count);
  row.resize(r.weight_count);
  GenomeStore& store = *r.genomes;
  for (RobotId id = 0; id < r.count; ++id) {
    if constexpr (Io::kReading) {
      for (double& w : row) io.Value(w);
      store.Release(slots[id]);
      if (same_as != nullptr && std::memcmp(store.Weights((*same_as)[id]).data(), row.data(),
                                            row.size() * sizeof(double)) == 0) {
        slots[id] = (*same_as)[id];
        store.Retain(slots[id]);
      } else {
        slots[id] = store.Add(row);
      }
    } else {
      for (const double w : store.Weights(slots[id])) io.Value(w);
    }
  }
}

template <typename Io>
void TransferQueue(Io& io, EventQueue& queue) {
  std::vector<ScheduledEvent> pending;
  std::uint64_t count = 0;
  if constexpr (!Io::kReading) {
    pending = queue.Pending();
    count = pending.size();
  }
  io.Value(count);
  if constexpr (Io::kReading) {
    // Each event takes 21 bytes: refuse a count the bytes cannot hold before allocating.
    if (!io.in.CanRead(count, 21)) return;
    pending.resize(count);
  }
  for (ScheduledEvent& e : pending) {
    io.Value(e.time);
    io.Value(e.rank);
    io.Value(e.entity);
    io.Value(e.sequence);
    io.Value(e.token);
  }
  if constexpr (Io::kReading) {
    queue = EventQueue();
    for (const ScheduledEvent& e : pending) queue.Push(e);
  }
}

// ListRestore is used when reading only (restore is null when writing).
template <typename Io>
void TransferList(Io& io, GenomeList& list, std::uint32_t weight_count,
                  std::vector<double>& weights, ListRestore* restore) {
  std::uint64_t size = list.size();
  io.Value(size);
  if constexpr (Io::kReading) {
    list.Clear();
    if (!io.in.CanRead(size, 24 + 8 * std::size_t{weight_count})) return;
  }
  weights.resize(weight_count);
  for (std::size_t i = 0; i < size; ++i) {
    GenomeCopy copy;
    if constexpr (!Io::kReading) {
      copy = list.entry(i);
      const std::span<const double> w = list.weights(i);
      weights.assign(w.begin(), w.end());
    }
    io.Value(copy.id);
    io.Value(copy.sender);
    io.Value(copy.sigma);
    io.Value(copy.depth);
    for (double& w : weights) io.Value(w);
    // A list holds each id once and never more than its cap: Add refuses anything else.
    if constexpr (Io::kReading) {
      if (!restore->Add(list, copy, weights) && io.error.empty()) {
        io.error = "snapshot list is invalid";
      }
    }
  }
}

template <typename Io>
void TransferRobots(Io& io, RobotTable& r) {
  io.Count(r.count, r.count);
  io.Count(r.weight_count, r.weight_count);
  io.Count(r.output_count, r.output_count);
  for (Vec2& p : r.position) {
    io.Value(p.x);
    io.Value(p.y);
  }
  Column(io, r.heading);
  Column(io, r.heading_cos);
  Column(io, r.heading_sin);
  Column(io, r.active);
  Column(io, r.genome);
  Column(io, r.sigma);
  Column(io, r.depth);
  std::vector<double> row;
  WeightRows(io, r, r.weights_slot, nullptr, row);
  Column(io, r.has_previous);
  WeightRows(io, r, r.previous_slot, &r.weights_slot, row);
  Column(io, r.inactive_generations);
  Column(io, r.energy);
  Column(io, r.deaf);
  Column(io, r.needs_revival);
  Column(io, r.silent_steps);
  Column(io, r.active_steps);
  Column(io, r.harvested);
  Column(io, r.consumed);
  Column(io, r.period);
  Column(io, r.steps);
  Column(io, r.sequence);
  Column(io, r.epoch);
  Column(io, r.outputs);
  for (std::uint64_t& counter : r.genome_draws) io.Value(counter);
  for (std::uint64_t& counter : r.selection_draws) io.Value(counter);
  for (std::uint64_t& counter : r.mutation_draws) io.Value(counter);
  std::vector<double> weights;
  if constexpr (Io::kReading) {
    ListRestore restore(r);
    for (GenomeList& list : r.lists) TransferList(io, list, r.weight_count, weights, &restore);
  } else {
    for (GenomeList& list : r.lists) TransferList(io, list, r.weight_count, weights, nullptr);
  }
}

// Written only in a (1+1) run (its table is sized by the world on both sides), so that mEDEA
// snapshots stay what they were.
template <typename Io>
void TransferOnePlusOne(Io& io, OnePlusOneTable& o) {
  if (o.count == 0) return;
  io.Count(o.count, o.count);
  Column(io, o.champion);
  Column(io, o.champion_depth);
  Column(io, o.champion_fitness);
  Column(io, o.champion_weights);
  Column(io, o.reevaluations);
  Column(io, o.evaluating_champion);
  Column(io, o.fitness);
  for (RandomStream& s : o.choice_rng) TransferStream(io, s);
  for (RandomStream& s : o.mutation_rng) TransferStream(io, s);
  for (RandomStream& s : o.genome_rng) TransferStream(io, s);
}

template <typename Io>
void TransferFood(Io& io, FoodField& food, std::vector<Time>& regrow_at) {
  io.Count(food.size(), food.size());
  for (FoodId item = 0; item < food.size(); ++item) {
    bool available = food.available(item);
    io.Value(available);
    if constexpr (Io::kReading) food.SetAvailable(item, available);
  }
  Column(io, regrow_at);
}

// Per robot: the number of cells it visited, then the cells in ascending order (a canonical
// order, so that equal states give equal bytes whatever the order of the visits).
template <typename Io>
void TransferCoverage(Io& io, CoverageMap& coverage, std::uint32_t robot_count) {
  std::vector<std::uint64_t> cells;
  for (RobotId r = 0; r < robot_count; ++r) {
    std::uint64_t count = 0;
    if constexpr (!Io::kReading) {
      cells = coverage.cells(r).Sorted();
      count = cells.size();
    }
    io.Value(count);
    if constexpr (Io::kReading) {
      if (!io.in.CanRead(count, 8)) return io.Fail("snapshot is cut short");
      cells.resize(count);
    }
    for (std::uint64_t& cell : cells) io.Value(cell);
    if constexpr (Io::kReading) {
      const bool ascending = std::adjacent_find(cells.begin(), cells.end(),
                                                std::greater_equal<>{}) == cells.end();
      if (!ascending || !coverage.Restore(r, cells)) {
        return io.Fail("snapshot has visited cells out of order or outside the arena");
      }
    }
  }
}

// Version 1: the number of 64-bit words per robot, then each robot's bitmap (bit c of word w
// set if cell 64 w + c was visited). Read into the cells in ascending order, which is what
// version 2 writes, so the restored state (and its digest) is the one the run had.
void ReadCoverageBitmaps(Decoder& io, CoverageMap& coverage, std::uint32_t robot_count) {
  const std::uint64_t words = (coverage.total_cells() + 63) / 64;
  io.Count(words, words);
  if (!io.error.empty()) return;
  std::vector<std::uint64_t> cells;
  for (RobotId r = 0; r < robot_count && io.in.ok(); ++r) {
    cells.clear();
    for (std::uint64_t w = 0; w < words && io.in.ok(); ++w) {
      for (std::uint64_t bits = io.in.U64(); bits != 0; bits &= bits - 1) {
        cells.push_back(64 * w + static_cast<std::uint64_t>(std::countr_zero(bits)));
      }
    }
    if (!coverage.Restore(r, cells)) return io.Fail("snapshot has visited cells outside the arena");
  }
}

// The reality gap's columns follow only when its effects are on (their sizes come from the
// world, on both sides), so that a snapshot of any other run keeps its bytes.
template <typename Io>
void TransferGap(Io& io, RealityGapState& gap) {
  if (gap.dropouts()) Column(io, gap.offline_steps);
  if (gap.stale_sun()) {
    Column(io, gap.sun_seen);
    Column(io, gap.sun_sample);
    Column(io, gap.sun_sample_due);
  }
}

template <typename Io>
void Transfer(Io& io, ModelState& s) {
  std::uint64_t magic = kStateMagic;
  io.Value(magic);
  if (magic != kStateMagic && magic != kStateMagicBitmaps) return;
  io.Value(s.now);
  io.Value(s.done);
  io.Value(s.global_sequence);
  io.Value(s.next_genome_id);
  io.Value(s.active_count);
  io.Value(s.sun_index);
  io.Value(s.energy_phase);
  io.Value(s.lag_max);
  io.Value(s.extinction_time);
  TransferStream(io, s.step_order_rng);
  TransferQueue(io, s.queue);
  TransferRobots(io, s.robots);
  TransferOnePlusOne(io, s.one_plus_one);
  TransferFood(io, s.food, s.regrow_at);
  if (magic == kStateMagicBitmaps) {
    if constexpr (Io::kReading) ReadCoverageBitmaps(io, s.coverage, s.robots.count);
  } else {
    TransferCoverage(io, s.coverage, s.robots.count);
  }
  TransferGap(io, s.gap);
}

}  // namespace

std::vector<std::uint8_t> EncodeState(const ModelState& state) {
  Encoder encoder;
  // Transfer only reads the state when encoding.
  Transfer(encoder, const_cast<ModelState&>(state));
  return encoder.out.Take();
}

Result<Ok> DecodeState(std::span<const std::uint8_t> bytes, ModelState* state) {
  Decoder decoder(bytes);
  std::uint64_t magic = 0;
  {
    ByteReader peek(bytes);
    magic = peek.U64();
  }
  if (magic != kStateMagic && magic != kStateMagicBitmaps) {
    return Error{"not a medea state snapshot (or of another version)"};
  }
  Transfer(decoder, *state);
  if (!decoder.error.empty()) return Error{decoder.error};
  if (!decoder.in.ok()) return Error{"snapshot is cut short"};
  if (!decoder.in.AtEnd()) return Error{"snapshot has bytes after its end"};
  return Ok{};
}

}  // namespace medea
