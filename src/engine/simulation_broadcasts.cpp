// The broadcasts of the robots that stepped at a time: who hears each sender, then the
// deliveries into the receivers' genome lists.
#include <algorithm>

#include "common/check.h"
#include "engine/prefetch_line.h"
#include "engine/simulation.h"
#include "numeric/random_stream.h"

namespace medea {

namespace {

// The senders go in row order, but the snapshot rows around each and the receivers' lists can be
// anywhere in memory in a large swarm: they are asked for this many senders ahead, so that the
// reads overlap. The senders' own columns, and the slots their sensing writes, come front to
// back, yet amid so many scattered reads the hardware does not stream them in time: they are
// asked for further ahead (docs/performance.md, "The senders' own lines").
constexpr std::size_t kSenseAhead = 4;
constexpr std::size_t kJudgeAhead = 8;
constexpr std::size_t kSenderAhead = 16;

}  // namespace

void Simulation::HandleBroadcasts(const std::vector<ScheduledEvent>& batch) {
  const Time time = batch.front().time;
  // The batch holds exactly the robots of the last step batch that were flagged as
  // broadcasting: nothing runs between the two.
  MEDEA_CHECK(batch.size() <= step_order_.size());
  caches_.RefreshSnapshot(state_.robots.position);
  // 1. Who hears each sender, sender after sender in row order (SenderRows), which reads the
  // senders' columns front to back. heard_ holds, per sender, a count and that many receivers.
  SenderRows(batch);
  heard_.clear();
  const std::size_t n = senders_.size();
  const bool ask_ahead = n >= options_.ask_ahead_from;
  for (std::size_t j = 0; j < n; ++j) {
    if (ask_ahead && j + kSenderAhead < n) PrefetchSender(senders_[j + kSenderAhead]);
    if (ask_ahead && j + kSenseAhead < n) PrefetchHeard(senders_[j + kSenseAhead]);
    const std::uint32_t sender = senders_[j];
    const std::size_t at = heard_.size();
    heard_at_[sender] = static_cast<std::uint32_t>(at);
    heard_.push_back(0);
    AppendHeard(sender, &heard_);
    heard_[at] = static_cast<RobotId>(heard_.size() - at - 1);
  }
  // 2. Of those, who may still store the sender's genome. Judging the receivers here rather
  // than at each sender's delivery changes nothing: a list gains a genome, and the filter a
  // sender's record, only from that sender's own delivery (a list that fills up meanwhile is
  // refused by Receive).
  for (std::size_t j = 0; j < n; ++j) {
    if (ask_ahead && j + kJudgeAhead < n) PrefetchJudged(senders_[j + kJudgeAhead]);
    DropSettled(senders_[j]);
  }
  // 3. Deliveries. Senders go in the order they moved in at this time, so that no robot id is
  // privileged when a capped list fills up (first-met-first-served); each sender's receivers in
  // robot id order: the order the log records them in must not depend on how the snapshot's grid
  // happens to sort robots. (That changes no state: a robot receives at most once per
  // broadcast, and its coin is drawn from (time, receiver).)
  for (RobotId sender : step_order_) {
    if (!broadcasting_[sender]) continue;
    broadcasting_[sender] = 0;
    RobotId* first = heard_.data() + heard_at_[sender] + 1;
    RobotId* last = first + first[-1];
    if (last - first > 1) {
      std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) { return IdOf(a) < IdOf(b); });
    }
    for (const RobotId* receiver = first; receiver != last; ++receiver) {
      Receive(*receiver, sender, time);
    }
  }
}

void Simulation::SenderRows(const std::vector<ScheduledEvent>& batch) {
  // A large batch is found by a scan of the flags, in row order; a small one, from its events.
  const std::uint32_t count = state_.robots.count;
  senders_.clear();
  if (batch.size() * 8 < count) {
    for (const ScheduledEvent& e : batch) senders_.push_back(RowOf(e.entity));
    return;
  }
  for (std::uint32_t r = 0; r < count; ++r) {
    if (broadcasting_[r]) senders_.push_back(r);
  }
  MEDEA_CHECK(senders_.size() == batch.size());
}

double Simulation::HeardQueryRadius() const {
  // SenseProximity's query reaches further than the radio when the two fuse.
  const ScenarioSpec& spec = world_.spec();
  return caches_.fuse_sensing_with_radio() ? spec.sensor_range + 2 * world_.robot_radius()
                                           : spec.radio_radius;
}

void Simulation::PrefetchSender(RobotId sender) const {
  PrefetchLine(&state_.robots.position[sender]);
  if (!caches_.fuse_sensing_with_radio()) return;
  PrefetchLine(&state_.robots.heading_sin[sender]);
  PrefetchLine(&state_.robots.heading_cos[sender]);
  caches_.PrefetchSensingSlots(sender);
}

void Simulation::PrefetchHeard(RobotId sender) const {
  caches_.snapshot().PrefetchRowsAround(state_.robots.position[sender], HeardQueryRadius());
}

void Simulation::AppendHeard(RobotId sender, std::vector<RobotId>* out) {
  const double radius = world_.spec().radio_radius;
  const Vec2 p = state_.robots.position[sender];
  if (caches_.fuse_sensing_with_radio()) {
    // The sender's next proximity reading comes from this same snapshot unless a robot moves
    // first, so one query serves both; ComputeInputs checks the snapshot version.
    SenseRobot(sender, caches_.ProximitySlot(sender), radius, out);
    return;
  }
  const NeighbourSnapshot& snapshot = caches_.snapshot();
  const double radius2 = radius * radius;
  const double* xs = snapshot.xs();
  const double* ys = snapshot.ys();
  const RobotId* ids = snapshot.ids();
  snapshot.ForEachRunAround(p, radius, [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
      const double dx = xs[i] - p.x;
      const double dy = ys[i] - p.y;
      if (dx * dx + dy * dy <= radius2 && ids[i] != sender) out->push_back(ids[i]);
    }
  });
}

void Simulation::PrefetchJudged(RobotId sender) const {
  const RobotId* first = heard_.data() + heard_at_[sender] + 1;
  const RobotId* last = first + first[-1];
  const BroadcastFilter& filter = caches_.broadcast_filter();
  const GenomeList* lists = state_.robots.lists.data();
  if (first != last) filter.PrefetchSender(sender);
  for (const RobotId* receiver = first; receiver != last; ++receiver) {
    filter.PrefetchKey(*receiver);
    // Contains reads the list object's table pointers, at its end.
    PrefetchLine(reinterpret_cast<const char*>(lists + *receiver + 1) - 1);
  }
}

void Simulation::DropSettled(RobotId sender) {
  // Most receivers already hold this genome: drop them (Receive would return at once for them,
  // changing nothing). The filter knows most without reading their lists; the lists tell the
  // rest, and what they tell goes into the filter, so that the sender's next broadcasts skip
  // those receivers without reading their lists again (unless, in a dense cluster, the sender
  // has more such receivers than the filter keeps).
  RobotId* first = heard_.data() + heard_at_[sender] + 1;
  RobotId* last = first + first[-1];
  BroadcastFilter& filter = caches_.broadcast_filter();
  const std::vector<GenomeList>& lists = state_.robots.lists;
  const GenomeId genome = state_.robots.genome[sender];
  RobotId* kept = first;
  for (const RobotId* i = first; i != last; ++i) {
    const RobotId receiver = *i;
    *kept = receiver;
    if (filter.Settled(sender, genome, receiver)) continue;
    if (lists[receiver].Contains(genome)) {
      filter.Record(sender, genome, receiver);
      continue;
    }
    ++kept;
  }
  first[-1] = static_cast<RobotId>(kept - first);
  // Most senders have nothing left: the deliveries (in step order, so a large swarm's heard_ is
  // read anywhere) then pass them by without reading it.
  if (kept == first) broadcasting_[sender] = 0;
}

void Simulation::Receive(RobotId receiver, RobotId sender, Time time) {
  if (state_.robots.deaf[receiver] || state_.gap.Offline(receiver)) return;
  GenomeList& list = state_.robots.lists[receiver];
  const GenomeId id = state_.robots.genome[sender];
  if (list.Full() || list.Contains(id)) {
    caches_.broadcast_filter().Record(sender, id, receiver);
    return;
  }
  // The sender's coin for this transmission, drawn statelessly from (time, receiver) so that the
  // grid's visiting order cannot change which receiver gets which sigma.
  const ScenarioSpec& spec = world_.spec();
  const RobotId sender_id = IdOf(sender);
  const RobotId receiver_id = IdOf(receiver);
  const std::uint64_t bits = RandomBits(options_.seed, RandomPurpose::kSigmaCoin, sender_id,
                                        SigmaCoinKey(time, receiver_id));
  double sigma = state_.robots.sigma[sender] * ((bits >> 63) ? 1.0 + spec.alpha : 1.0 - spec.alpha);
  sigma = std::clamp(sigma, spec.sigma_min, spec.sigma_max);
  const GenomeSlot weights = state_.robots.ShareGenome(sender);  // copied once per genome
  list.Offer(GenomeCopy{id, sender_id, sigma, state_.robots.depth[sender]}, weights);
  caches_.broadcast_filter().Record(sender, id, receiver);
  Emit(ReceptionEvent{time, receiver_id, sender_id, id, sigma});
}

}  // namespace medea
