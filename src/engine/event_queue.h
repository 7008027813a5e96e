// The scheduler: one queue of timestamped events in a single total order (docs/model.md,
// "Time and events").
//
// Why the order is deterministic. Events are ordered by the key
//     (time, kind rank, entity id, per-entity sequence number)
// and nothing else: no insertion order, no pointer value, no hash-table iteration. Time is an
// integer count of base units (kStep = 1000 per control step), so equal times are exactly equal.
// The rank of each kind is fixed below; the entity is a robot id, a food item id or 0 for global
// events; the sequence number is a per-entity counter kept by the engine, so two events of one
// kind for one entity at one time (which the engine never schedules, but could) still have a
// defined order. Two different events never share a key, so the pop order is a function of the
// set of events pushed, not of the order they were pushed in (tests/event_queue_test.cpp
// shuffles insertions to check exactly that).
//
// Kind ranks, lowest first, and why:
//   kEnvironmentChange  the world changes (sun switch, setup switch) before anyone acts at t.
//   kFoodRegrow         items that come back at t are available to the robots stepping at t.
//   kGenerationEnd      a robot whose lifetime [t - L, t) is over selects before it steps at t,
//                       so generation g covers exactly L steps.
//   kCheckpoint         the digest at t sees every generation that ended at t, before any step.
//   kRobotStep          sense, think, move, harvest.
//   kBroadcast          after every robot due at t has moved, active robots broadcast.
// Events of one (time, kind) form a batch that the engine handles as a unit (for instance the
// moves of one step, in an order shuffled from the run's random stream).
//
// Implementation: a calendar queue with one bucket per control step over a window of
// kBucketCount steps and a binary heap for events beyond it. A bucket is sorted once when it
// becomes current; pushes into the current bucket are inserted in order. In the common case
// (every robot steps every step) a push is an append and nothing is allocated once the buckets
// have grown to their working size.
//
// Memory: the ring holds, per step of the window, a 2-byte index of the bucket storage it uses,
// if any; only the few buckets in use have a vector of their own. A bucket holds its events in
// 16 bytes each (RingEvent: the time as its offset within the bucket's step, packed with the
// rank and the entity into one word that compares in key order), not the 24 of a
// ScheduledEvent. A current bucket drained by a batch is emptied at once, so the batch's own
// follow-ups (the broadcasts after the moves) reuse its storage instead of doubling it: a step's
// bucket needs room for one event per robot, not two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/check.h"
#include "common/time.h"

namespace medea {

enum class EventRank : std::uint8_t {
  kEnvironmentChange = 0,
  kFoodRegrow = 1,
  kGenerationEnd = 2,
  kCheckpoint = 3,
  kRobotStep = 4,
  kBroadcast = 5,
};

struct ScheduledEvent {
  Time time = 0;
  EventRank rank = EventRank::kRobotStep;
  std::uint32_t entity = 0;
  std::uint32_t sequence = 0;
  std::uint32_t token = 0;  // payload for the handler (e.g. a generation epoch); not in the key
};

// Strict total order on keys.
inline bool EventBefore(const ScheduledEvent& a, const ScheduledEvent& b) {
  if (a.time != b.time) return a.time < b.time;
  if (a.rank != b.rank) return a.rank < b.rank;
  if (a.entity != b.entity) return a.entity < b.entity;
  return a.sequence < b.sequence;
}

class EventQueue {
 public:
  EventQueue();

  // REQUIRES: event is not before the last event popped or returned by Top() (no scheduling
  // into the past). Handlers of a batch may push events at the batch's own time with a later rank.
  // Inline: a step pushes two events per robot, and the common case is an append. By value, like
  // the helpers below, so that inlined the event stays in registers (see Append).
  void Push(ScheduledEvent event) {
    MEDEA_CHECK(!EventBefore(event, last_popped_));
    const std::int64_t bucket = BucketOf(event.time);
    ++size_;
    if (bucket >= cursor_ + static_cast<std::int64_t>(kBucketCount)) {
      PushOverflow(event);
      return;
    }
    // The cursor only moves to the bucket of an event returned by Top() or Pop(), so an event
    // before it would break this function's precondition.
    MEDEA_CHECK(bucket >= cursor_);
    InsertIntoRing(event, bucket);
  }

  bool Empty() const { return size_ == 0; }
  // Every event pushed and not popped yet, in key order (a snapshot of the queue: pushed into an
  // empty queue, they pop in the same order, since the order is a function of the set).
  std::vector<ScheduledEvent> Pending() const;
  std::size_t size() const { return size_; }
  // Heap bytes held: the buckets and the overflow heap, counting capacity.
  std::size_t bytes() const;
  // The buckets holding storage, and how many events and slots they hold (for bench_memory).
  struct Census {
    std::size_t buckets = 0;
    std::size_t events = 0;
    std::size_t slots = 0;
    std::size_t largest = 0;  // slots of the largest bucket
  };
  Census BucketCensus() const;

  // REQUIRES: !Empty().
  const ScheduledEvent& Top();
  ScheduledEvent Pop();

  // Pops the top event and every following event with the same time and rank, in key order.
  // REQUIRES: !Empty().
  void PopBatch(std::vector<ScheduledEvent>* batch);

 private:
  // The window covers a lifetime of every shipped scenario (400 steps), so that generation ends,
  // pushed a lifetime ahead, go into the ring; a longer lifetime's go through the heap, one push
  // and one pull per robot and generation.
  static constexpr std::size_t kBucketCount = 512;
  // A ring position without storage of its own (holding no event).
  static constexpr std::uint16_t kNoStorage = 0xFFFF;
  static_assert(kBucketCount < kNoStorage);

  // An event of the ring, its bucket implied. key = offset << 40 | rank << 32 | entity, where
  // offset = time - bucket * kStep, in [0, kStep): within a bucket, (key, sequence) orders
  // events exactly as EventBefore does.
  struct RingEvent {
    std::uint64_t key = 0;
    std::uint32_t sequence = 0;
    std::uint32_t token = 0;
  };
  static_assert(sizeof(RingEvent) == 16);
  static_assert(kStep <= (1 << 24), "a bucket's offsets must fit in the key's top 24 bits");
  static bool RingBefore(const RingEvent& a, const RingEvent& b) {
    if (a.key != b.key) return a.key < b.key;
    return a.sequence < b.sequence;
  }
  static RingEvent Pack(const ScheduledEvent& e, std::int64_t bucket) {
    const auto offset = static_cast<std::uint64_t>(e.time - bucket * kStep);
    const std::uint64_t rank = static_cast<std::uint8_t>(e.rank);
    return RingEvent{offset << 40 | rank << 32 | e.entity, e.sequence, e.token};
  }
  static ScheduledEvent Unpack(const RingEvent& e, std::int64_t bucket) {
    return ScheduledEvent{bucket * kStep + static_cast<Time>(e.key >> 40),
                          static_cast<EventRank>((e.key >> 32) & 0xFF),
                          static_cast<std::uint32_t>(e.key), e.sequence, e.token};
  }
  using Bucket = std::vector<RingEvent>;

  static std::int64_t BucketOf(Time time) {
    MEDEA_CHECK(time >= 0);
    return time / kStep;
  }
  static std::size_t RingIndex(std::int64_t bucket) {
    return static_cast<std::size_t>(bucket) % kBucketCount;
  }
  // The storage of ring position i. REQUIRES: it has some (HasStorage).
  Bucket& StorageOf(std::size_t i) { return storage_[ring_[i]]; }
  const Bucket& StorageOf(std::size_t i) const { return storage_[ring_[i]]; }
  bool HasStorage(std::size_t i) const { return ring_[i] != kNoStorage; }
  // Ring position i's storage, given some first if it has none. May add to storage_, so that
  // references into it taken before do not survive the call.
  Bucket& ClaimStorage(std::size_t i);
  // Frees ring position i's storage, if any. REQUIRES: it holds no event.
  void ReleaseStorage(std::size_t i);
  void SettleCurrent();  // makes the current bucket non-empty, sorted and current
  void PullOverflow();
  // Gives the storage of a drained bucket (hot in the cache) to the bucket filled next.
  void PassOnStorage(std::size_t drained);
  void PushOverflow(ScheduledEvent event);
  // REQUIRES: bucket == BucketOf(event.time), within the window.
  void InsertIntoRing(ScheduledEvent event, std::int64_t bucket) {
    const std::size_t i = RingIndex(bucket);
    Bucket& slot = HasStorage(i) ? StorageOf(i) : ClaimStorage(i);
    ++ring_size_;
    const RingEvent packed = Pack(event, bucket);
    // The current bucket, once sorted, stays sorted: an event before its last one goes in
    // order (the common case, an event after every other one, is an append).
    if (bucket == cursor_ && current_sorted_ && !slot.empty() && RingBefore(packed, slot.back())) {
      InsertInOrder(&slot, packed);
    } else {
      Append(&slot, packed);
    }
  }
  // Stores the event field by field from registers. The callers build events from scalars; a
  // reference parameter kept the event on the stack, and the block copy of push_back then loaded
  // 8 or 16 bytes written by narrower stores, which cannot be store-forwarded: a stall that
  // showed in profiles of the step handler (docs/performance.md, "Event queue").
  static void Append(Bucket* slot, RingEvent event) {
    RingEvent& copy = slot->emplace_back();
    copy.key = event.key;
    copy.sequence = event.sequence;
    copy.token = event.token;
  }
  void InsertInOrder(Bucket* slot, RingEvent event);
  // Empties the current bucket once drained, keeping it current (see "Memory" above).
  void ReuseDrainedCurrent();

  std::vector<std::uint16_t> ring_;        // per ring position, its index in storage_ or kNoStorage
  std::vector<Bucket> storage_;            // the buckets' storage: in use, or freed and spare
  std::vector<std::uint16_t> spare_;       // the indices in storage_ that no ring position uses
  std::vector<ScheduledEvent> overflow_;  // min-heap on EventBefore, beyond the window
  std::int64_t cursor_ = 0;               // absolute bucket number of the current bucket
  std::size_t head_ = 0;                  // next unpopped index in the current bucket
  bool current_sorted_ = false;
  std::size_t ring_size_ = 0;             // events in the ring, the current bucket included
  std::size_t size_ = 0;
  ScheduledEvent top_;  // what Top() returned last, unpacked
  // Before any pop, a key before every event's (the earliest time), so that Push needs no
  // "popped yet" test.
  ScheduledEvent last_popped_{std::numeric_limits<Time>::min(), EventRank::kEnvironmentChange, 0, 0,
                              0};
};

}  // namespace medea
