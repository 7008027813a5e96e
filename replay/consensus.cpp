#include "replay/consensus.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <numeric>

#include "replay/indicators.h"

namespace medea {

std::string_view ConsensusClassName(ConsensusClass c) {
  switch (c) {
    case ConsensusClass::kToward: return "toward";
    case ConsensusClass::kAway: return "away";
    case ConsensusClass::kDouble: return "double";
    case ConsensusClass::kMisc: return "misc";
    case ConsensusClass::kExtinction: return "extinction";
  }
  return "?";
}

namespace {

struct ThresholdField {
  std::string_view name;
  double ConsensusThresholds::*field;
};

constexpr std::array<ThresholdField, 6> kThresholdFields = {{
    {"near", &ConsensusThresholds::near},
    {"far", &ConsensusThresholds::far},
    {"majority", &ConsensusThresholds::majority},
    {"group_link", &ConsensusThresholds::group_link},
    {"group_share", &ConsensusThresholds::group_share},
    {"stable", &ConsensusThresholds::stable},
}};

std::string ThresholdNames() {
  std::string names;
  for (const ThresholdField& f : kThresholdFields) {
    names += std::string(names.empty() ? "" : ", ") + std::string(f.name);
  }
  return names;
}

}  // namespace

Result<Ok> SetConsensusThreshold(std::string_view assignment, ConsensusThresholds* thresholds) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return Error{fmt::format("--threshold {}: expected key=value (keys: {})", assignment,
                             ThresholdNames())};
  }
  const std::string_view key = assignment.substr(0, equals);
  const std::string_view text = assignment.substr(equals + 1);
  const auto field = std::find_if(kThresholdFields.begin(), kThresholdFields.end(),
                                  [key](const ThresholdField& f) { return f.name == key; });
  if (field == kThresholdFields.end()) {
    return Error{fmt::format("--threshold {}: unknown threshold '{}' (expected one of: {})",
                             assignment, key, ThresholdNames())};
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !(value >= 0.0)) {
    return Error{fmt::format("--threshold {}: expected a number >= 0, got '{}'", assignment, text)};
  }
  thresholds->*(field->field) = value;
  return Ok{};
}

Result<Ok> CheckConsensusThresholds(const ConsensusThresholds& t) {
  const auto fraction = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!fraction(t.near) || !fraction(t.far) || !fraction(t.majority) ||
      !fraction(t.group_share) || !fraction(t.group_link)) {
    return Error{"--threshold: near, far, majority, group_link and group_share are fractions "
                 "from 0 to 1"};
  }
  if (!(t.near < t.far)) {
    return Error{fmt::format("--threshold: near ({}) must be less than far ({})", t.near, t.far)};
  }
  if (t.group_share <= 0.0) return Error{"--threshold: group_share must be above 0"};
  return Ok{};
}

std::string ConsensusThresholdsText(const ConsensusThresholds& t) {
  std::string text;
  for (const ThresholdField& f : kThresholdFields) {
    text += fmt::format("{}{}={}", text.empty() ? "" : ",", f.name, t.*(f.field));
  }
  return text;
}

double SunReach(const SwarmPoses& poses) {
  const double dx = std::max(poses.sun.x, poses.width - poses.sun.x);
  const double dy = std::max(poses.sun.y, poses.height - poses.sun.y);
  return Length({dx, dy});
}

SunRegion RegionAt(double distance, double reach, const ConsensusThresholds& t) {
  if (distance <= t.near * reach) return SunRegion::kToward;
  return distance >= t.far * reach ? SunRegion::kAway : SunRegion::kMiddle;
}

std::vector<std::uint32_t> GroupSizes(const std::vector<Vec2>& points, double link) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&parent](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // Sweep in x order: only pairs closer than `link` in x can be linked.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&points](std::uint32_t a, std::uint32_t b) {
    return points[a].x != points[b].x ? points[a].x < points[b].x : a < b;
  });
  const double link_squared = link * link;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n && points[order[j]].x - points[order[i]].x <= link; ++j) {
      if (LengthSquared(points[order[j]] - points[order[i]]) <= link_squared) {
        parent[root(order[j])] = root(order[i]);
      }
    }
  }
  std::vector<std::uint32_t> size(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) ++size[root(i)];
  std::vector<std::uint32_t> sizes;
  for (std::uint32_t s : size) {
    if (s > 0) sizes.push_back(s);
  }
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  return sizes;
}

namespace {

struct GroupCount {
  std::uint32_t groups = 0;  // groups of at least group_share
  double share_in_them = 0.0;
  double largest_share = 0.0;
};

GroupCount CountGroups(const SwarmPoses& poses, const ConsensusThresholds& t) {
  GroupCount count;
  if (poses.active.empty()) return count;
  const double n = static_cast<double>(poses.active.size());
  const std::vector<std::uint32_t> sizes = GroupSizes(poses.active, t.group_link * SunReach(poses));
  count.largest_share = sizes.front() / n;
  for (std::uint32_t s : sizes) {
    if (s / n < t.group_share) break;
    ++count.groups;
    count.share_in_them += s / n;
  }
  return count;
}

bool TwoGroups(const GroupCount& g, const ConsensusThresholds& t) {
  return g.groups >= 2 && g.share_in_them > t.majority;
}

}  // namespace

ConsensusMoment ClassifySwarm(const SwarmPoses& now, const SwarmPoses& earlier,
                              const ConsensusThresholds& t) {
  ConsensusMoment m;
  m.active = static_cast<std::uint32_t>(now.active.size());
  if (m.active == 0) return m;
  const double reach = SunReach(now);
  std::vector<double> distances;
  distances.reserve(m.active);
  std::uint32_t toward = 0;
  std::uint32_t away = 0;
  for (Vec2 p : now.active) {
    const double d = Length(p - now.sun);
    distances.push_back(d);
    const SunRegion region = RegionAt(d, reach, t);
    toward += region == SunRegion::kToward ? 1 : 0;
    away += region == SunRegion::kAway ? 1 : 0;
  }
  const double n = m.active;
  m.share_toward = toward / n;
  m.share_away = away / n;
  m.share_middle = (m.active - toward - away) / n;
  m.distance_q1 = Quantile(distances, 0.25);
  m.distance_median = Quantile(distances, 0.5);
  m.distance_q3 = Quantile(distances, 0.75);
  const GroupCount groups = CountGroups(now, t);
  m.groups = groups.groups;
  m.largest_group_share = groups.largest_share;
  if (m.share_toward > t.majority) {
    m.cls = ConsensusClass::kToward;
  } else if (m.share_away > t.majority) {
    m.cls = ConsensusClass::kAway;
  } else if (TwoGroups(groups, t) && TwoGroups(CountGroups(earlier, t), t)) {
    m.cls = ConsensusClass::kDouble;
  } else {
    m.cls = ConsensusClass::kMisc;
  }
  return m;
}

}  // namespace medea
