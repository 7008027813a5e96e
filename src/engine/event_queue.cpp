#include "engine/event_queue.h"

#include <algorithm>

#include "common/check.h"

namespace medea {
namespace {

struct After {
  bool operator()(const ScheduledEvent& a, const ScheduledEvent& b) const {
    return EventBefore(b, a);
  }
};

}  // namespace

EventQueue::EventQueue() : ring_(kBucketCount, kNoStorage) {}

EventQueue::Bucket& EventQueue::ClaimStorage(std::size_t i) {
  MEDEA_CHECK(!HasStorage(i));
  if (spare_.empty()) {
    spare_.push_back(static_cast<std::uint16_t>(storage_.size()));
    storage_.emplace_back();
  }
  ring_[i] = spare_.back();
  spare_.pop_back();
  return StorageOf(i);
}

void EventQueue::ReleaseStorage(std::size_t i) {
  if (!HasStorage(i)) return;
  MEDEA_CHECK(StorageOf(i).empty());
  Bucket().swap(StorageOf(i));
  spare_.push_back(ring_[i]);
  ring_[i] = kNoStorage;
}

void EventQueue::PushOverflow(ScheduledEvent event) {
  overflow_.push_back(event);
  std::push_heap(overflow_.begin(), overflow_.end(), After{});
}

void EventQueue::InsertInOrder(Bucket* slot, RingEvent event) {
  auto pos = std::upper_bound(slot->begin() + static_cast<std::ptrdiff_t>(head_), slot->end(),
                              event, RingBefore);
  slot->insert(pos, event);
}

void EventQueue::PassOnStorage(std::size_t drained) {
  // While bucket t is current, the handlers fill bucket t + 1 (every robot's next step); bucket
  // t + 2 fills during t + 1. Each bucket keeps its capacity, so without this hand-over a step
  // wrote its events into storage last used kBucketCount steps earlier, long evicted from the
  // cache (stores that miss: docs/performance.md, "Event queue"). It changes no bucket's
  // contents: both are empty.
  const std::size_t next = RingIndex(cursor_ + 2);
  if (HasStorage(next) && !StorageOf(next).empty()) {
    // Bucket t + 2 already holds events (a generation's ends, say) and storage of its own: the
    // drained storage would lie idle for kBucketCount steps, so it is freed.
    ReleaseStorage(drained);
    return;
  }
  // Storage that bucket t + 2 holds empty is idle (it once held a generation's ends, say) and
  // nothing will fill it for a while: freed, so that such storage does not pile up across the
  // ring. In the steady state it has none.
  ReleaseStorage(next);
  ring_[next] = ring_[drained];
  ring_[drained] = kNoStorage;
}

void EventQueue::ReuseDrainedCurrent() {
  Bucket& slot = StorageOf(RingIndex(cursor_));
  if (head_ < slot.size()) return;
  // Still current and still sorted (it is empty): pushes at the batch's time append to it.
  slot.clear();
  head_ = 0;
}

std::size_t EventQueue::bytes() const {
  std::size_t total = (ring_.capacity() + spare_.capacity()) * sizeof(std::uint16_t) +
                      storage_.capacity() * sizeof(Bucket);
  for (const Bucket& slot : storage_) total += slot.capacity() * sizeof(RingEvent);
  return total + overflow_.capacity() * sizeof(ScheduledEvent);
}

EventQueue::Census EventQueue::BucketCensus() const {
  Census census;
  for (const Bucket& slot : storage_) {
    if (slot.capacity() == 0) continue;
    ++census.buckets;
    census.events += slot.size();
    census.slots += slot.capacity();
    census.largest = std::max(census.largest, slot.capacity());
  }
  return census;
}

std::vector<ScheduledEvent> EventQueue::Pending() const {
  std::vector<ScheduledEvent> pending;
  pending.reserve(size_);
  for (std::size_t b = 0; b < kBucketCount; ++b) {
    if (!HasStorage(b)) continue;
    const Bucket& slot = StorageOf(b);
    // Only the current bucket has popped events, before head_. The window holds the buckets
    // cursor_ to cursor_ + kBucketCount - 1, so ring index b is that of one absolute bucket.
    const std::size_t current_index = RingIndex(cursor_);
    const bool current = b == current_index;
    const std::int64_t bucket =
        cursor_ + static_cast<std::int64_t>((b + kBucketCount - current_index) % kBucketCount);
    for (std::size_t i = current ? head_ : 0; i < slot.size(); ++i) {
      pending.push_back(Unpack(slot[i], bucket));
    }
  }
  pending.insert(pending.end(), overflow_.begin(), overflow_.end());
  MEDEA_CHECK(pending.size() == size_);
  std::sort(pending.begin(), pending.end(), EventBefore);
  return pending;
}

void EventQueue::PullOverflow() {
  const std::int64_t window_end = cursor_ + static_cast<std::int64_t>(kBucketCount);
  while (!overflow_.empty() && BucketOf(overflow_.front().time) < window_end) {
    std::pop_heap(overflow_.begin(), overflow_.end(), After{});
    const ScheduledEvent event = overflow_.back();
    overflow_.pop_back();
    InsertIntoRing(event, BucketOf(event.time));
  }
}

void EventQueue::SettleCurrent() {
  MEDEA_CHECK(size_ > 0);
  for (;;) {
    const std::size_t current = RingIndex(cursor_);
    if (HasStorage(current) && head_ < StorageOf(current).size()) {
      Bucket& slot = StorageOf(current);
      if (!current_sorted_) {
        // A bucket filled by one batch (every robot's next step) usually arrives in order.
        const auto begin = slot.begin() + static_cast<std::ptrdiff_t>(head_);
        if (!std::is_sorted(begin, slot.end(), RingBefore)) {
          std::sort(begin, slot.end(), RingBefore);
        }
        current_sorted_ = true;
      }
      return;
    }
    // The current bucket is drained: move on.
    if (HasStorage(current)) StorageOf(current).clear();
    PassOnStorage(current);
    head_ = 0;
    current_sorted_ = false;
    if (ring_size_ == 0) {
      // Nothing in the window: jump straight to the first overflow event's bucket.
      MEDEA_CHECK(!overflow_.empty());
      cursor_ = BucketOf(overflow_.front().time);
    } else {
      ++cursor_;
    }
    PullOverflow();
  }
}

const ScheduledEvent& EventQueue::Top() {
  SettleCurrent();
  top_ = Unpack(StorageOf(RingIndex(cursor_))[head_], cursor_);
  return top_;
}

ScheduledEvent EventQueue::Pop() {
  SettleCurrent();
  const ScheduledEvent event = Unpack(StorageOf(RingIndex(cursor_))[head_], cursor_);
  ++head_;
  --ring_size_;
  --size_;
  last_popped_ = event;
  ReuseDrainedCurrent();
  return event;
}

void EventQueue::PopBatch(std::vector<ScheduledEvent>* batch) {
  batch->clear();
  SettleCurrent();
  // Peek only inside the current bucket: the cursor must not move past the batch's time, since
  // the batch's handlers may still push events at that time with a later rank. A drained bucket
  // means the next event lies in a later bucket, hence at a later time. Events of one bucket
  // share (time, rank) exactly when they share their key's top 32 bits.
  const Bucket& slot = StorageOf(RingIndex(cursor_));
  const std::uint64_t time_and_rank = slot[head_].key >> 32;
  std::size_t end = head_ + 1;
  while (end < slot.size() && slot[end].key >> 32 == time_and_rank) ++end;
  batch->reserve(end - head_);
  for (std::size_t i = head_; i < end; ++i) batch->push_back(Unpack(slot[i], cursor_));
  ring_size_ -= end - head_;
  size_ -= end - head_;
  head_ = end;
  last_popped_ = batch->back();
  ReuseDrainedCurrent();
}

}  // namespace medea
