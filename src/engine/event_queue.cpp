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

std::int64_t EventQueue::BucketOf(Time time) const {
  MEDEA_CHECK(time >= 0);
  return time / kStep;
}

void EventQueue::Push(const ScheduledEvent& event) {
  MEDEA_CHECK(!popped_any_ || !EventBefore(event, last_popped_));
  const std::int64_t bucket = BucketOf(event.time);
  ++size_;
  if (bucket >= cursor_ + static_cast<std::int64_t>(kBucketCount)) {
    overflow_.push_back(event);
    std::push_heap(overflow_.begin(), overflow_.end(), After{});
    return;
  }
  // The cursor only moves to the bucket of an event returned by Top() or Pop(), so an event
  // before it would break this function's precondition.
  MEDEA_CHECK(bucket >= cursor_);
  InsertIntoRing(event);
}

void EventQueue::InsertIntoRing(const ScheduledEvent& event) {
  const std::int64_t bucket = BucketOf(event.time);
  std::vector<ScheduledEvent>& slot = buckets_[static_cast<std::size_t>(bucket) % kBucketCount];
  ++ring_size_;
  // The current bucket, once sorted, stays sorted: insert in order after the popped head (the
  // common case, an event after every other one, is an append).
  if (bucket == cursor_ && current_sorted_ && !slot.empty() && EventBefore(event, slot.back())) {
    auto pos = std::upper_bound(slot.begin() + static_cast<std::ptrdiff_t>(head_), slot.end(),
                                event, EventBefore);
    slot.insert(pos, event);
  } else {
    slot.push_back(event);
  }
}

void EventQueue::PullOverflow() {
  const std::int64_t window_end = cursor_ + static_cast<std::int64_t>(kBucketCount);
  while (!overflow_.empty() && BucketOf(overflow_.front().time) < window_end) {
    std::pop_heap(overflow_.begin(), overflow_.end(), After{});
    const ScheduledEvent event = overflow_.back();
    overflow_.pop_back();
    InsertIntoRing(event);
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
  popped_any_ = true;
  return event;
}

void EventQueue::PopBatch(std::vector<ScheduledEvent>* batch) {
  batch->clear();
  const ScheduledEvent first = Pop();
  batch->push_back(first);
  // Peek only inside the current bucket: the cursor must not move past the batch's time, since
  // the batch's handlers may still push events at that time with a later rank. A drained bucket
  // means the next event lies in a later bucket, hence at a later time.
  std::vector<ScheduledEvent>& slot = buckets_[static_cast<std::size_t>(cursor_) % kBucketCount];
  while (head_ < slot.size() && slot[head_].time == first.time && slot[head_].rank == first.rank) {
    batch->push_back(slot[head_]);
    ++head_;
    --ring_size_;
    --size_;
  }
  last_popped_ = batch->back();
}

}  // namespace medea
