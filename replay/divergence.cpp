#include "replay/divergence.h"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>
#include <type_traits>
#include <utility>

#include "replay/event_text.h"

namespace medea {
namespace {

// The text form as (name, value) pairs: "t=5 birth robot=3 ..." gives (t,5), (kind,birth),
// (robot,3), ... Values never hold spaces (event_text.h).
std::vector<std::pair<std::string, std::string>> Fields(const Event& event) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::string text = FormatEvent(event);
  std::string_view rest = text;
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    const std::string_view token = rest.substr(0, end);
    const std::size_t eq = token.find('=');
    if (eq == std::string_view::npos) {
      out.emplace_back("kind", std::string(token));
    } else {
      out.emplace_back(std::string(token.substr(0, eq)), std::string(token.substr(eq + 1)));
    }
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return out;
}

void AddWeightDifference(const BirthEvent& a, const BirthEvent& b,
                         std::vector<FieldDifference>* out) {
  if (a.weights.size() != b.weights.size()) {
    out->push_back({"weights.size", fmt::format("{}", a.weights.size()),
                    fmt::format("{}", b.weights.size())});
    return;
  }
  std::size_t differing = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < a.weights.size(); ++i) {
    // Bitwise, like the events' operator== (which compares doubles with ==): -0 vs 0 and NaN
    // payloads are both "different" only where == says so.
    if (!(a.weights[i] == b.weights[i])) {
      if (differing++ == 0) first = i;
    }
  }
  if (differing == 0) return;
  std::string name = fmt::format("weights[{}]", first);
  if (differing > 1) name += fmt::format(" (and {} more)", differing - 1);
  out->push_back({name, fmt::format("{}", a.weights[first]), fmt::format("{}", b.weights[first])});
}

// The text form with a birth's weights cut to the first few, for reports read by people (the
// differing fields give the exact values).
std::string ShortText(const Event& event) {
  constexpr std::size_t kShownWeights = 3;
  std::string text = FormatEvent(event);
  const auto* birth = std::get_if<BirthEvent>(&event);
  if (birth == nullptr || birth->weights.size() <= kShownWeights) return text;
  std::string head = fmt::format("{}", birth->weights[0]);
  for (std::size_t i = 1; i < kShownWeights; ++i) head += fmt::format(",{}", birth->weights[i]);
  const std::size_t start = text.find(" weights=[");
  text.resize(start);
  return text + fmt::format(" weights=[{},...] ({} weights)", head, birth->weights.size());
}

}  // namespace

std::vector<FieldDifference> DifferingFields(const Event& a, const Event& b) {
  std::vector<FieldDifference> out;
  if (a.index() != b.index()) {
    out.push_back({"kind", std::string(EventKindName(a)), std::string(EventKindName(b))});
    return out;
  }
  const auto fa = Fields(a);
  const auto fb = Fields(b);
  for (std::size_t i = 0; i < fa.size() && i < fb.size(); ++i) {
    if (fa[i].first == "weights") continue;
    if (fa[i].second != fb[i].second) out.push_back({fa[i].first, fa[i].second, fb[i].second});
  }
  if (const auto* ba = std::get_if<BirthEvent>(&a)) {
    AddWeightDifference(*ba, std::get<BirthEvent>(b), &out);
  }
  return out;
}

std::vector<RobotId> EventRobots(const Event& event) {
  return std::visit(
      [](const auto& e) -> std::vector<RobotId> {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, ReceptionEvent>) {
          return {e.receiver, e.sender};
        } else if constexpr (requires { e.robot; }) {
          return {e.robot};
        } else {
          return {};
        }
      },
      event);
}

bool DivergenceFinder::Match(const Event* a, const Event* b) {
  if (a != nullptr && b != nullptr && *a == *b) {
    if (const auto* c = std::get_if<CheckpointEvent>(a)) {
      last_checkpoint_ = *c;
      ++checkpoints_matched_;
    }
    recent_.push_back(*a);
    if (recent_.size() > kWindow) recent_.pop_front();
    ++matched_;
    ++next_index_;
    return true;
  }
  Divergence d;
  d.index = next_index_;
  if (a != nullptr) d.a = *a;
  if (b != nullptr) d.b = *b;
  if (a != nullptr && b != nullptr) d.fields = DifferingFields(*a, *b);
  d.last_agreeing_checkpoint = last_checkpoint_;
  d.began_mid_stream = mid_stream_ || first_index_ > 0;
  d.first_compared = first_index_;

  // Context: the latest shared events about any robot either side's event names; for a global
  // event (or none), simply the latest shared events.
  std::vector<RobotId> robots;
  if (a != nullptr) robots = EventRobots(*a);
  if (b != nullptr) {
    for (RobotId r : EventRobots(*b)) {
      if (std::find(robots.begin(), robots.end(), r) == robots.end()) robots.push_back(r);
    }
  }
  for (auto it = recent_.rbegin(); it != recent_.rend() && d.context.size() < kContext; ++it) {
    bool involved = robots.empty();
    for (RobotId r : EventRobots(*it)) {
      involved = involved || std::find(robots.begin(), robots.end(), r) != robots.end();
    }
    if (involved) d.context.push_back(*it);
  }
  std::reverse(d.context.begin(), d.context.end());
  divergence_ = std::move(d);
  return false;
}

std::string FormatDivergence(const Divergence& d, std::string_view label_a,
                             std::string_view label_b) {
  const std::size_t width = std::max(label_a.size(), label_b.size());
  std::string out;
  auto it = std::back_inserter(out);
  const Event& some = d.a ? *d.a : *d.b;
  fmt::format_to(it, "first divergent event: #{} at t={}, {}", d.index, EventTime(some),
                 EventKindName(some));
  const std::vector<RobotId> robots = EventRobots(some);
  if (robots.size() == 1) fmt::format_to(it, ", robot {}", robots[0]);
  if (robots.size() == 2) fmt::format_to(it, ", robots {} and {}", robots[0], robots[1]);
  out += "\n";
  fmt::format_to(it, "  {:<{}}  {}\n", label_a, width,
                 d.a ? ShortText(*d.a) : std::string("(no more events)"));
  fmt::format_to(it, "  {:<{}}  {}\n", label_b, width,
                 d.b ? ShortText(*d.b) : std::string("(no more events)"));
  if (!d.fields.empty()) {
    out += "  differing fields:\n";
    for (const FieldDifference& f : d.fields) {
      fmt::format_to(it, "    {}: {} {} vs {} {}\n", f.name, label_a, f.a, label_b, f.b);
    }
  }
  if (d.last_agreeing_checkpoint) {
    fmt::format_to(it, "  last checkpoint that agreed: {}\n",
                   FormatEvent(Event{*d.last_agreeing_checkpoint}));
  } else if (d.began_mid_stream) {
    fmt::format_to(it, "  last checkpoint that agreed: none among the events compared (from #{} "
                   "on; the comparison began at a snapshot or branch point, after the checkpoints "
                   "before it)\n", d.first_compared);
  } else {
    out += "  last checkpoint that agreed: none (the streams part before the first checkpoint)\n";
  }
  if (!d.context.empty()) {
    fmt::format_to(it, "  the {} shared events before it{}:\n", d.context.size(),
                   robots.empty() ? "" : " for the robots involved");
    for (const Event& e : d.context) fmt::format_to(it, "    {}\n", ShortText(e));
  }
  return out;
}

}  // namespace medea
