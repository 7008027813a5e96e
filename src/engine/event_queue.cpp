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

EventQueue::EventQueue() : buckets_(kBucketCount) {}

void EventQueue::PushOverflow(ScheduledEvent event) {
  overflow_.push_back(event);
  std::push_heap(overflow_.begin(), overflow_.end(), After{});
}

void EventQueue::InsertInOrder(std::vector<ScheduledEvent>* slot, ScheduledEvent event) {
  auto pos = std::upper_bound(slot->begin() + static_cast<std::ptrdiff_t>(head_), slot->end(),
                              event, EventBefore);
  slot->insert(pos, event);
}

void EventQueue::PassOnStorage(std::vector<ScheduledEvent>* drained) {
  // While bucket t is current, the handlers fill bucket t + 1 (every robot's next step); bucket
  // t + 2 fills during t + 1. Each bucket keeps its capacity, so without this swap a step wrote
  // its events into storage last used kBucketCount steps earlier, long evicted from the cache
  // (stores that miss: docs/performance.md, "Event queue"). The swap changes no bucket's
  // contents: both are empty.
  std::vector<ScheduledEvent>& next =
      buckets_[static_cast<std::size_t>(cursor_ + 2) % kBucketCount];
  if (!next.empty()) return;
  next.swap(*drained);
  // What the swap brought back is idle storage (a bucket that once held a generation's ends, say)
  // that nothing will fill for a while: freed, so that such storage does not pile up across the
  // ring. In the steady state it has no capacity and this frees nothing.
  std::vector<ScheduledEvent>().swap(*drained);
}

std::size_t EventQueue::bytes() const {
  std::size_t total = buckets_.capacity() * sizeof(std::vector<ScheduledEvent>);
  for (const std::vector<ScheduledEvent>& slot : buckets_) {
    total += slot.capacity() * sizeof(ScheduledEvent);
  }
  return total + overflow_.capacity() * sizeof(ScheduledEvent);
}

std::vector<ScheduledEvent> EventQueue::Pending() const {
  std::vector<ScheduledEvent> pending;
  pending.reserve(size_);
  for (std::size_t b = 0; b < kBucketCount; ++b) {
    const std::vector<ScheduledEvent>& slot = buckets_[b];
    // Only the current bucket has popped events, before head_.
    const bool current = b == static_cast<std::size_t>(cursor_) % kBucketCount;
    pending.insert(pending.end(), slot.begin() + static_cast<std::ptrdiff_t>(current ? head_ : 0),
                   slot.end());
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
    std::vector<ScheduledEvent>& slot = buckets_[static_cast<std::size_t>(cursor_) % kBucketCount];
    if (head_ < slot.size()) {
      if (!current_sorted_) {
        // A bucket filled by one batch (every robot's next step) usually arrives in order.
        const auto begin = slot.begin() + static_cast<std::ptrdiff_t>(head_);
        if (!std::is_sorted(begin, slot.end(), EventBefore)) std::sort(begin, slot.end(), EventBefore);
        current_sorted_ = true;
      }
      return;
    }
    // The current bucket is drained: move on.
    slot.clear();
    PassOnStorage(&slot);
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
  return buckets_[static_cast<std::size_t>(cursor_) % kBucketCount][head_];
}

ScheduledEvent EventQueue::Pop() {
  SettleCurrent();
  const ScheduledEvent event = buckets_[static_cast<std::size_t>(cursor_) % kBucketCount][head_];
  ++head_;
  --ring_size_;
  --size_;
  last_popped_ = event;
  return event;
}

void EventQueue::PopBatch(std::vector<ScheduledEvent>* batch) {
  batch->clear();
  const ScheduledEvent first = Pop();
  batch->push_back(first);
  // Peek only inside the current bucket: the cursor must not move past the batch's time, since
  // the batch's handlers may still push events at that time with a later rank. A drained bucket
  // means the next event lies in a later bucket, hence at a later time.
  // Find the end of the run first, then copy it in one go.
  const std::vector<ScheduledEvent>& slot =
      buckets_[static_cast<std::size_t>(cursor_) % kBucketCount];
  std::size_t end = head_;
  while (end < slot.size() && slot[end].time == first.time && slot[end].rank == first.rank) ++end;
  const auto from = slot.begin() + static_cast<std::ptrdiff_t>(head_);
  batch->insert(batch->end(), from, from + static_cast<std::ptrdiff_t>(end - head_));
  ring_size_ -= end - head_;
  size_ -= end - head_;
  head_ = end;
  last_popped_ = batch->back();
}

}  // namespace medea
