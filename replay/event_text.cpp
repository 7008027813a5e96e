#include "replay/event_text.h"

#include <fmt/format.h>

#include <iterator>
#include <type_traits>

namespace medea {

std::string_view BirthCauseName(BirthCause cause) {
  switch (cause) {
    case BirthCause::kInitial: return "initial";
    case BirthCause::kSelection: return "selection";
    case BirthCause::kRestart: return "restart";
    case BirthCause::kInjected: return "injected";
  }
  return "unknown";
}

std::string_view SelectionKindName(SelectionKind kind) {
  switch (kind) {
    case SelectionKind::kRandom: return "random";
    case SelectionKind::kKinTournament: return "kin_tournament";
  }
  return "unknown";
}

std::string_view EnvironmentChangeKindName(EnvironmentChangeKind kind) {
  switch (kind) {
    case EnvironmentChangeKind::kSunMove: return "sun_move";
    case EnvironmentChangeKind::kSetupSwitch: return "setup_switch";
    case EnvironmentChangeKind::kPressure: return "pressure";
  }
  return "unknown";
}

namespace {

// Genome ids print in full, except the "no genome" sentinel, which would read as a real id.
struct GenomeText {
  GenomeId id;
};

}  // namespace
}  // namespace medea

template <>
struct fmt::formatter<medea::GenomeText> : fmt::formatter<std::string_view> {
  template <typename Context>
  auto format(medea::GenomeText g, Context& ctx) const {
    if (g.id == medea::kNoGenome) return fmt::format_to(ctx.out(), "none");
    return fmt::format_to(ctx.out(), "{}", g.id);
  }
};

namespace medea {

std::string FormatEvent(const Event& event) {
  std::string out = fmt::format("t={} {}", EventTime(event), EventKindName(event));
  auto it = std::back_inserter(out);
  std::visit(
      [&it](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        using G = GenomeText;
        if constexpr (std::is_same_v<T, BirthEvent>) {
          fmt::format_to(it, " robot={} genome={} parent={} depth={} cause={} sigma={} weights=[",
                         e.robot, G{e.genome}, G{e.parent}, e.depth, BirthCauseName(e.cause), e.sigma);
          for (std::size_t i = 0; i < e.weights.size(); ++i) {
            if (i > 0) *it++ = ',';
            fmt::format_to(it, "{}", e.weights[i]);
          }
          *it++ = ']';
        } else if constexpr (std::is_same_v<T, ReceptionEvent>) {
          fmt::format_to(it, " receiver={} sender={} genome={} sigma={}", e.receiver, e.sender,
                         G{e.genome}, e.sigma);
        } else if constexpr (std::is_same_v<T, SelectionEvent>) {
          fmt::format_to(it, " robot={} ended_genome={} candidates={} chosen={} method={}",
                         e.robot, G{e.ended_genome}, e.candidates, G{e.chosen},
                         SelectionKindName(e.method));
        } else if constexpr (std::is_same_v<T, InactiveEvent>) {
          fmt::format_to(it, " robot={} ended_genome={} inactive_generations={}", e.robot,
                         G{e.ended_genome}, e.inactive_generations);
        } else if constexpr (std::is_same_v<T, RestartEvent>) {
          fmt::format_to(it, " robot={} inactive_generations={}", e.robot,
                         e.inactive_generations);
        } else if constexpr (std::is_same_v<T, DeathEvent>) {
          fmt::format_to(it, " robot={} genome={}", e.robot, G{e.genome});
        } else if constexpr (std::is_same_v<T, RevivalEvent>) {
          fmt::format_to(it, " robot={} energy={}", e.robot, e.energy);
        } else if constexpr (std::is_same_v<T, HarvestEvent>) {
          fmt::format_to(it, " robot={} item={} amount={} gained={} altruism_cost={} regrow_at={}",
                         e.robot, e.item, e.amount, e.gained, e.altruism_cost, e.regrow_at);
        } else if constexpr (std::is_same_v<T, EnvironmentChangeEvent>) {
          fmt::format_to(it, " kind={} value={}", EnvironmentChangeKindName(e.kind), e.value);
        } else if constexpr (std::is_same_v<T, CheckpointEvent>) {
          fmt::format_to(it, " digest=0x{:016x} active_robots={}", e.digest, e.active_robots);
        } else if constexpr (std::is_same_v<T, PoseEvent>) {
          fmt::format_to(it, " robot={} x={} y={} heading={}", e.robot, e.x, e.y, e.heading);
        } else if constexpr (std::is_same_v<T, LifetimeEvent>) {
          fmt::format_to(it,
                         " robot={} genome={} active_steps={} cells_visited={} "
                         "energy_harvested={} energy_consumed={}",
                         e.robot, G{e.genome}, e.active_steps, e.cells_visited,
                         e.energy_harvested, e.energy_consumed);
        } else {
          static_assert(sizeof(T) == 0, "an event kind without a text form");
        }
      },
      event);
  return out;
}

std::string FormatHeader(const LogHeader& header) {
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "# format: {}.{}\n", header.format_major, header.format_minor);
  fmt::format_to(it, "# engine: {}\n", header.engine_version);
  fmt::format_to(it, "# seed: {}\n", header.seed);
  fmt::format_to(it, "# scenario_hash: 0x{:016x}\n", header.scenario_hash);
  fmt::format_to(it, "# pose_every: {}\n", header.pose_every);
  if (!header.provenance.empty()) {
    // One line whatever the provenance holds, so the header keeps its shape.
    std::string line = header.provenance;
    for (char& c : line) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    fmt::format_to(it, "# provenance: {}\n", line);
  }
  if (header.is_branch()) {
    fmt::format_to(it, "# branch_of: 0x{:016x} at generation {} (step {})\n",
                   header.parent_log_hash, header.branch_generation, header.branch_time / kStep);
  }
  out += "# scenario:\n";
  std::string_view text = header.scenario_text;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    out += line.empty() ? "#\n" : fmt::format("#   {}\n", line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return out;
}

std::optional<int> EventKindFromName(std::string_view name) {
  for (int kind = 0; kind < kEventKindCount; ++kind) {
    if (EventKindName(kind) == name) return kind;
  }
  return std::nullopt;
}

}  // namespace medea
