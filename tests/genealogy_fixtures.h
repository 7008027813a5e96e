// Hand-drawn genealogies for the genealogy tests, as small text trees, which read more easily
// than tables of ids. One genome per line, indented two spaces per generation below its parent:
//
//   0 r0 0..1        genome 0 in robot 0, born at generation boundary 0, ended at boundary 1
//     2 r0 1..*      its child 2, born at boundary 1, alive at the end ("*")
//   1 r1 0..1        another root
//
// Boundaries are in lifetimes (time = boundary x lifetime). Ids must increase with birth time,
// as the engine assigns them. The log ends at `end` lifetimes (a checkpoint there).
#pragma once

#include <catch2/catch.hpp>
#include <algorithm>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "events/event.h"
#include "replay/genealogy_table.h"

namespace medea::testing {

// Two roots; the first has two children, one of which has two living children.
inline constexpr const char* kTwoRootsTree = R"(
0 r0 0..1
  2 r0 1..2
    4 r0 2..*
    5 r1 2..*
  3 r1 1..2
1 r1 0..1
)";

inline std::vector<Event> TreeEvents(const std::string& tree, Time lifetime, std::int64_t end,
                                     std::size_t weights = 0) {
  struct Node {
    std::int64_t id, birth, end;
    std::uint32_t robot, depth;
    std::int64_t parent;
  };
  std::vector<Node> nodes;
  std::vector<std::int64_t> stack;  // the last genome seen at each indentation
  std::istringstream in(tree);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t text = line.find_first_not_of(' ');
    if (text == std::string::npos) continue;
    REQUIRE(text % 2 == 0);
    const std::size_t level = text / 2;
    std::istringstream fields(line.substr(text));
    Node n{};
    std::string robot, span;
    fields >> n.id >> robot >> span;
    REQUIRE(robot.size() > 1);
    REQUIRE(robot[0] == 'r');
    n.robot = static_cast<std::uint32_t>(std::stoul(robot.substr(1)));
    const std::size_t dots = span.find("..");
    REQUIRE(dots != std::string::npos);
    n.birth = std::stoll(span.substr(0, dots));
    const std::string e = span.substr(dots + 2);
    n.end = e == "*" ? -1 : std::stoll(e);
    REQUIRE(level <= stack.size());
    stack.resize(level);
    n.parent = level == 0 ? -1 : stack.back();
    n.depth = static_cast<std::uint32_t>(level);
    stack.push_back(n.id);
    nodes.push_back(n);
  }
  // (time, order, id): at one time, generation ends come before the births they make room for.
  std::vector<std::tuple<Time, int, std::int64_t, Event>> events;
  for (const Node& n : nodes) {
    BirthEvent b;
    b.time = n.birth * lifetime;
    b.robot = n.robot;
    b.genome = static_cast<GenomeId>(n.id);
    b.parent = n.parent < 0 ? kNoGenome : static_cast<GenomeId>(n.parent);
    b.depth = n.depth;
    b.sigma = 0.1;
    b.cause = n.parent < 0 ? BirthCause::kInitial : BirthCause::kSelection;
    b.weights.assign(weights, static_cast<double>(n.id));
    events.emplace_back(b.time, 1, n.id, b);
    if (n.end >= 0) {
      SelectionEvent s;
      s.time = n.end * lifetime;
      s.robot = n.robot;
      s.ended_genome = static_cast<GenomeId>(n.id);
      s.candidates = 1;
      events.emplace_back(s.time, 0, n.id, s);
    }
  }
  events.emplace_back(end * lifetime, 2, 0, CheckpointEvent{end * lifetime, 0, 0});
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) <
           std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b));
  });
  std::vector<Event> out;
  for (auto& e : events) out.push_back(std::get<3>(e));
  return out;
}

inline GenealogyTable TreeTable(const std::string& tree, Time lifetime, std::int64_t end) {
  GenealogyTableBuilder builder;
  for (const Event& e : TreeEvents(tree, lifetime, end)) builder.Record(e);
  Result<GenealogyTable> table = builder.Finish();
  REQUIRE(table.ok());
  return std::move(table.value());
}

}  // namespace medea::testing
