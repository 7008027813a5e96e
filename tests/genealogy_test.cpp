// Lineage tables, MRCA, the MRCA series and the exports, on hand-drawn genealogies and on random
// forests checked against brute force.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "genealogy_fixtures.h"
#include "replay/genealogy_summary.h"
#include "replay/genealogy_table.h"
#include "replay/mrca.h"
#include "replay/phylogeny_export.h"

namespace medea {
namespace {

using testing::TreeTable;

constexpr Time kL = 400000;

const char* const kTwoRoots = testing::kTwoRootsTree;

const char* const kNoCommonAncestor = R"(
0 r0 0..1
  2 r0 1..*
1 r1 0..1
  3 r1 1..*
)";

// Asynchronous: genome 0 is still alive when its grandchild is born.
const char* const kOverlapping = R"(
0 r0 0..*
  1 r1 1..*
  2 r2 1..2
    3 r2 2..*
)";

// A random forest: each genome is a root with probability p_root, else a child of a recent one.
GenealogyTable RandomForest(std::mt19937_64& rng, int n, double p_root) {
  GenealogyTable t;
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < n; ++i) {
    std::int64_t parent = -1;
    if (i > 0 && u(rng) >= p_root) {
      const int window = std::min(i, 30);
      parent = i - 1 - static_cast<int>(rng() % static_cast<unsigned>(window));
    }
    const std::int32_t depth = parent < 0 ? 0 : t.depth[parent] + 1;
    t.Append(i, parent, i, static_cast<std::int32_t>(i % 7), depth, 0.1,
             parent < 0 ? BirthCause::kInitial : BirthCause::kSelection);
  }
  // End times: a random lifespan after birth, or alive at the end.
  for (std::size_t r = 0; r < t.size(); ++r) {
    t.end_time[r] = u(rng) < 0.15 ? -1 : t.birth_time[r] + 1 + static_cast<Time>(rng() % 40);
  }
  t.last_time = n + 5;
  return t;
}

GenomeRow BruteMrca(const GenealogyTable& t, const std::vector<GenomeRow>& rows) {
  if (rows.empty()) return -1;
  std::set<GenomeRow> common;
  for (GenomeRow r = rows[0]; r >= 0; r = t.parent_row[r]) common.insert(r);
  for (GenomeRow row : rows) {
    std::set<GenomeRow> mine;
    for (GenomeRow r = row; r >= 0; r = t.parent_row[r]) mine.insert(r);
    std::set<GenomeRow> both;
    std::set_intersection(common.begin(), common.end(), mine.begin(), mine.end(),
                          std::inserter(both, both.begin()));
    common = both;
  }
  GenomeRow best = -1;
  for (GenomeRow r : common) {
    if (best < 0 || t.depth[r] > t.depth[best]) best = r;
  }
  return best;
}

// A tiny Newick parser: label and branch length per node, children lists.
struct NewickNode {
  std::string label;
  double length = -1;  // -1: none
  std::vector<int> children;
  int parent = -1;
};
struct NewickForest {
  std::vector<NewickNode> nodes;
  std::vector<int> roots;
};

NewickForest ParseNewick(const std::string& text) {
  NewickForest f;
  std::size_t i = 0;
  std::function<int(int)> node = [&](int parent) -> int {
    const int me = static_cast<int>(f.nodes.size());
    f.nodes.push_back(NewickNode{});
    f.nodes[me].parent = parent;
    if (text[i] == '(') {
      do {
        ++i;  // '(' or ','
        const int child = node(me);
        f.nodes[me].children.push_back(child);
      } while (text[i] == ',');
      REQUIRE(text[i] == ')');
      ++i;
    }
    while (i < text.size() && std::isalnum(static_cast<unsigned char>(text[i]))) f.nodes[me].label += text[i++];
    if (text[i] == ':') {
      ++i;
      std::size_t used = 0;
      f.nodes[me].length = std::stod(text.substr(i), &used);
      i += used;
    }
    return me;
  };
  while (i < text.size()) {
    f.roots.push_back(node(-1));
    REQUIRE(text[i] == ';');
    ++i;
    if (i < text.size() && text[i] == '\n') ++i;
  }
  return f;
}

// The genome a Newick label names: "42" for a leaf, "g42" for an inner node.
std::int64_t NewickGenome(const NewickNode& n) {
  const bool inner = !n.children.empty();
  REQUIRE(n.label.size() > (inner ? 1u : 0u));
  if (inner) REQUIRE(n.label[0] == kInnerLabelPrefix);
  return std::stoll(n.label.substr(inner ? 1 : 0));
}

// Checks a Newick forest against the table it was written from: every node is a genome; a
// child's parent is its ancestor, at the given depth difference; the leaves are the extant
// genomes, each once; an inner node that is not extant branches (two or more children), one that
// is has itself as a zero-length leaf among its children.
void CheckNewickMatches(const GenealogyTable& t, const std::string& text) {
  const NewickForest f = ParseNewick(text);
  std::set<std::int64_t> leaves, inner;
  for (const NewickNode& n : f.nodes) {
    const GenomeRow r = t.RowOf(NewickGenome(n));
    REQUIRE(r >= 0);
    if (n.children.empty()) {
      REQUIRE(t.alive_at_end(r));
      REQUIRE(leaves.insert(t.id[r]).second);
    } else {
      REQUIRE(inner.insert(t.id[r]).second);
      if (!t.alive_at_end(r)) REQUIRE(n.children.size() >= 2);
    }
    if (n.parent < 0) {
      REQUIRE(n.length == -1);
      continue;
    }
    const GenomeRow p = t.RowOf(NewickGenome(f.nodes[n.parent]));
    if (p == r) {  // the zero-length leaf of a living genome with living descendants
      REQUIRE(n.length == 0);
      continue;
    }
    GenomeRow a = t.parent_row[r];
    while (a >= 0 && a != p) a = t.parent_row[a];
    REQUIRE(a == p);
    REQUIRE(n.length == t.depth[r] - t.depth[p]);
  }
  std::set<std::int64_t> final_population;
  for (GenomeRow r : t.FinalPopulation()) final_population.insert(t.id[r]);
  REQUIRE(leaves == final_population);
}

struct AlifeRow {
  std::int64_t id;
  std::string ancestors;
  std::string origin, destruction;
};

std::vector<AlifeRow> ParseAlife(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "id,ancestor_list,origin_time,destruction_time,robot,depth,sigma");
  std::vector<AlifeRow> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string id, anc, origin, destruction;
    std::getline(fields, id, ',');
    std::getline(fields, anc, ',');
    std::getline(fields, origin, ',');
    std::getline(fields, destruction, ',');
    rows.push_back({std::stoll(id), anc, origin, destruction});
  }
  return rows;
}

// The standard: every listed ancestor is a row of the file, roots are [none], ids unique.
void CheckAlifeStandard(const std::string& csv) {
  const std::vector<AlifeRow> rows = ParseAlife(csv);
  std::set<std::int64_t> ids;
  for (const AlifeRow& r : rows) REQUIRE(ids.insert(r.id).second);
  for (const AlifeRow& r : rows) {
    REQUIRE(r.ancestors.size() >= 3);
    REQUIRE(r.ancestors.front() == '[');
    REQUIRE(r.ancestors.back() == ']');
    const std::string inner = r.ancestors.substr(1, r.ancestors.size() - 2);
    if (inner != "none") REQUIRE(ids.count(std::stoll(inner)) == 1);
  }
}

TEST_CASE("summary of a hand-drawn genealogy with two roots") {
  const GenealogyTable t = TreeTable(kTwoRoots, kL, 3);
  const GenealogySummary s = Summarise(t, kL);
  CHECK(s.genomes == 6);
  CHECK(s.roots == 2);
  CHECK(s.final_population == 2);
  CHECK(s.lineages_alive == 1);
  CHECK(s.max_depth == 2);
  REQUIRE(s.final_mrca.mrca >= 0);
  CHECK(t.id[s.final_mrca.mrca] == 2);
  CHECK(s.final_mrca.generations_back == 1.0);
  CHECK(s.final_mrca.theoretical_back == 2.0);  // born at boundary 1, the log ends at 3
  CHECK(t.children[t.RowOf(2)] == 2);
  CHECK(t.end_time[t.RowOf(0)] == kL);
  CHECK(Lineage(t, t.RowOf(5)) == std::vector<GenomeRow>{t.RowOf(5), t.RowOf(2), t.RowOf(0)});
}

TEST_CASE("MRCA series of a hand-drawn genealogy, one point per generation boundary") {
  const GenealogyTable t = TreeTable(kTwoRoots, kL, 3);
  const std::vector<MrcaPoint> series = MrcaSeries(t, kL);
  REQUIRE(series.size() == 4);
  CHECK(series[0].living == 2);
  CHECK(series[0].mrca == -1);  // two initial genomes
  CHECK(t.id[series[1].mrca] == 0);
  CHECK(series[1].generations_back == 1.0);
  CHECK(series[1].theoretical_back == 1.0);
  CHECK(t.id[series[2].mrca] == 2);
  CHECK(series[2].theoretical_back == 1.0);
  CHECK(t.id[series[3].mrca] == 2);
  CHECK(series[3].theoretical_back == 2.0);
}

TEST_CASE("a population with no common ancestor has no MRCA") {
  const GenealogyTable t = TreeTable(kNoCommonAncestor, kL, 2);
  const GenealogySummary s = Summarise(t, kL);
  CHECK(s.final_mrca.mrca == -1);
  CHECK(s.lineages_alive == 2);
  CHECK(ExtantNewick(t) == "2;\n3;\n");
  std::ostringstream csv;
  WriteAlifeCsv(t, true, csv);
  CheckAlifeStandard(csv.str());
}

TEST_CASE("a genome alive with its descendants is its own MRCA, an inner node and a leaf") {
  const GenealogyTable t = TreeTable(kOverlapping, kL, 3);
  const GenealogySummary s = Summarise(t, kL);
  REQUIRE(s.final_mrca.mrca >= 0);
  CHECK(t.id[s.final_mrca.mrca] == 0);
  CHECK(s.final_mrca.generations_back == 1.0);  // depths 0, 1, 2 against 0
  CHECK(ExtantNewick(t) == "(1:1,3:2,0:0)g0;\n");
  CheckNewickMatches(t, ExtantNewick(t));
}

TEST_CASE("exports of a hand-drawn genealogy") {
  const GenealogyTable t = TreeTable(kTwoRoots, kL, 3);
  std::ostringstream all;
  WriteAlifeCsv(t, false, all);
  CHECK(all.str() ==
        "id,ancestor_list,origin_time,destruction_time,robot,depth,sigma\n"
        "0,[none],0,400000,0,0,0.1\n"
        "1,[none],0,400000,1,0,0.1\n"
        "2,[0],400000,800000,0,1,0.1\n"
        "3,[0],400000,800000,1,1,0.1\n"
        "4,[2],800000,inf,0,2,0.1\n"
        "5,[2],800000,inf,1,2,0.1\n");
  std::ostringstream extant;
  WriteAlifeCsv(t, true, extant);
  CHECK(extant.str() ==
        "id,ancestor_list,origin_time,destruction_time,robot,depth,sigma\n"
        "0,[none],0,400000,0,0,0.1\n"
        "2,[0],400000,800000,0,1,0.1\n"
        "4,[2],800000,inf,0,2,0.1\n"
        "5,[2],800000,inf,1,2,0.1\n");
  CHECK(ExtantNewick(t) == "(4:1,5:1)g2;\n");
  CheckNewickMatches(t, ExtantNewick(t));
}

TEST_CASE("MRCA matches brute force on random forests") {
  std::mt19937_64 rng(12345);
  MrcaFinder finder;
  int found = 0, none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double p_root = trial % 3 == 0 ? 0.0 : (trial % 3 == 1 ? 0.02 : 0.2);
    const GenealogyTable t = RandomForest(rng, 50 + static_cast<int>(rng() % 200), p_root);
    for (int q = 0; q < 20; ++q) {
      std::vector<GenomeRow> rows;
      const int k = 1 + static_cast<int>(rng() % 12);
      for (int j = 0; j < k; ++j) rows.push_back(static_cast<GenomeRow>(rng() % t.size()));
      const GenomeRow expected = BruteMrca(t, rows);
      REQUIRE(finder.Find(t, rows) == expected);
      (expected >= 0 ? found : none) += 1;
    }
  }
  CHECK(found > 500);  // both outcomes are exercised
  CHECK(none > 500);
}

TEST_CASE("MRCA series matches brute force over the living sets of random forests") {
  std::mt19937_64 rng(777);
  for (int trial = 0; trial < 60; ++trial) {
    const GenealogyTable t = RandomForest(rng, 300, trial % 2 == 0 ? 0.01 : 0.1);
    const Time lifetime = 7;
    const std::vector<MrcaPoint> series = MrcaSeries(t, lifetime);
    REQUIRE(series.size() == static_cast<std::size_t>(t.last_time / lifetime + 1));
    for (std::size_t k = 0; k < series.size(); ++k) {
      const std::vector<GenomeRow> living = LivingAt(t, static_cast<Time>(k) * lifetime);
      REQUIRE(series[k].living == static_cast<std::int64_t>(living.size()));
      REQUIRE(series[k].mrca == BruteMrca(t, living));
    }
  }
}

TEST_CASE("exports of random forests follow the ALife standard and Newick parses back") {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const GenealogyTable t = RandomForest(rng, 20 + static_cast<int>(rng() % 300), trial % 2 ? 0.05 : 0.0);
    for (bool extant : {false, true}) {
      std::ostringstream csv;
      WriteAlifeCsv(t, extant, csv);
      CheckAlifeStandard(csv.str());
      const std::size_t rows = ParseAlife(csv.str()).size();
      if (!extant) CHECK(rows == t.size());
    }
    CheckNewickMatches(t, ExtantNewick(t));
  }
}

TEST_CASE("a parent outside the table (a battle's source genome) is a root in the ALife CSV") {
  GenealogyTable t;
  t.Append(1000, 42, 0, 0, 5, 0.1, BirthCause::kInjected);
  t.Append(1001, 1000, 10, 0, 6, 0.1, BirthCause::kSelection);
  t.end_time[0] = 10;
  std::ostringstream csv;
  WriteAlifeCsv(t, false, csv);
  CheckAlifeStandard(csv.str());
  CHECK(t.Roots() == std::vector<GenomeRow>{0});
  CHECK(t.parent[0] == 42);
}

TEST_CASE("sparse genome ids are looked up through a map") {
  GenealogyTable t;
  t.Append(3, -1, 0, 0, 0, 0.1, BirthCause::kInitial);
  t.Append(10, 3, 5, 0, 1, 0.1, BirthCause::kSelection);
  CHECK_FALSE(t.dense);
  CHECK(t.RowOf(10) == 1);
  CHECK(t.RowOf(4) == -1);
  CHECK(t.parent_row[1] == 0);
}

TEST_CASE("the builder refuses a genome that ends twice or is born out of order") {
  GenealogyTableBuilder twice;
  twice.Record(BirthEvent{0, 0, 0, kNoGenome, 0, 0.1, BirthCause::kInitial, {}});
  twice.Record(DeathEvent{5, 0, 0});
  twice.Record(SelectionEvent{6, 0, 0, 1, 0, SelectionKind::kRandom});
  CHECK_FALSE(twice.Finish().ok());
  GenealogyTableBuilder order;
  order.Record(BirthEvent{0, 0, 5, kNoGenome, 0, 0.1, BirthCause::kInitial, {}});
  order.Record(BirthEvent{0, 1, 4, kNoGenome, 0, 0.1, BirthCause::kInitial, {}});
  CHECK_FALSE(order.Finish().ok());
}

}  // namespace
}  // namespace medea
