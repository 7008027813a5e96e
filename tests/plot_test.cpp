// medea plot's pieces that need no gnuplot: Wilson intervals against published values, the row
// selection (--where, --facet, the refusal to pool an axis silently), the colours, the output
// formats and the axis labels.
#include <catch2/catch.hpp>
#include <set>

#include "sweep/csv_table.h"
#include "sweep/plot_palette.h"
#include "sweep/plot_script.h"
#include "sweep/plot_selection.h"
#include "sweep/plot_stats.h"
#include "sweep/sweep_columns.h"

namespace medea {
namespace {

// Newcombe (1998), "Two-sided confidence intervals for the single proportion", Table I, method 3
// (the score interval), to 4 decimals.
TEST_CASE("Wilson intervals match Newcombe's published values") {
  struct Case {
    std::uint64_t successes, trials;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval ci = WilsonInterval(c.successes, c.trials);
    CHECK(ci.low == Approx(c.low).margin(5e-5));
    CHECK(ci.high == Approx(c.high).margin(5e-5));
  }
}

TEST_CASE("Wilson intervals stay in [0, 1] and are symmetric around a half") {
  const Interval all = WilsonInterval(10, 10);
  CHECK(all.high == 1.0);
  CHECK(all.low == Approx(0.7225).margin(5e-5));
  const Interval half = WilsonInterval(5, 10);
  CHECK(half.low + half.high == Approx(1.0));
  CHECK(half.low == Approx(0.2366).margin(5e-5));
}

CsvTable Summary() {
  CsvTable t;
  t.header = {"run_id", "point_id", "robots.count", "medea.radio_radius", "seed", "outcome"};
  t.rows = {{"0", "0", "20", "16.0", "1", "survived"}, {"1", "0", "20", "16.0", "2", "extinct"},
            {"2", "1", "20", "64.0", "1", "survived"}, {"3", "1", "20", "64.0", "2", "survived"},
            {"4", "2", "40", "16.0", "1", "survived"}, {"5", "3", "40", "64.0", "1", "extinct"}};
  return t;
}

TEST_CASE("the axes of a collected table are the columns between point_id and seed") {
  CHECK(TableAxes(Summary()) == std::vector<std::string>{"robots.count", "medea.radio_radius"});
  CHECK(TableAxes(CsvTable{{"generation", "active_robots"}, {}}).empty());
}

TEST_CASE("plot --where keeps the matching rows, numbers compared as numbers") {
  Result<std::vector<WhereFilter>> where = ParseWhereFilters({"medea.radio_radius=16", "robots.count=20"});
  REQUIRE(where);
  Result<CsvTable> kept = FilterRows(Summary(), "summary.csv", *where);
  REQUIRE(kept);
  REQUIRE(kept->rows.size() == 2);
  CHECK(kept->rows[0][0] == "0");
  CHECK(kept->rows[1][0] == "1");
}

TEST_CASE("plot --where that keeps nothing or names no column is refused") {
  Result<CsvTable> none = FilterRows(Summary(), "summary.csv", {{"medea.radio_radius", "32"}});
  REQUIRE_FALSE(none);
  CHECK(none.error() == "--where medea.radio_radius=32: no row has it; medea.radio_radius takes 16.0, 64.0");
  Result<CsvTable> unknown = FilterRows(Summary(), "summary.csv", {{"radius", "32"}});
  REQUIRE_FALSE(unknown);
  CHECK(unknown.error().starts_with("summary.csv: --where radius: no such column; the table has run_id"));
  CHECK_FALSE(ParseWhere("radius"));
}

TEST_CASE("an axis that varies and is not shown is refused, naming it and the ways to choose") {
  const CsvTable t = Summary();
  const std::vector<std::string> axes = TableAxes(t);
  Result<Ok> refused = CheckNothingPooled(t, axes, {"robots.count"}, {}, true);
  REQUIRE_FALSE(refused);
  CHECK(refused.error() ==
        "the runs differ in medea.radio_radius (16.0, 64.0), which this figure does not show: "
        "choose one with --where medea.radio_radius=16.0, show it with --group medea.radio_radius "
        "or --facet medea.radio_radius, or pool them on purpose with --pool medea.radio_radius");
  CHECK(CheckNothingPooled(t, axes, {"robots.count", "medea.radio_radius"}, {}, true));
  CHECK(CheckNothingPooled(t, axes, {"robots.count"}, {"medea.radio_radius"}, true));
  Result<CsvTable> one = FilterRows(t, "s", {{"medea.radio_radius", "64"}});
  REQUIRE(one);
  CHECK(CheckNothingPooled(*one, axes, {"robots.count"}, {}, true));  // it no longer varies
}

TEST_CASE("plot --facet splits the rows by value, in numeric order") {
  const auto parts = SplitByColumn(Summary(), 2);
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].first == "20");
  CHECK(parts[0].second.rows.size() == 4);
  CHECK(parts[1].second.rows.size() == 2);
  CHECK(SelectionNote({{"robots.count", "20"}}, {"medea.radio_radius"}) ==
        "where robots.count=20; pooled over medea.radio_radius");
}

TEST_CASE("a value keeps its colour whatever the other values, and one figure's differ") {
  const auto two = LevelColours("medea.radio_radius", {"16.0", "64.0"});
  const auto three = LevelColours("medea.radio_radius", {"16.0", "32.0", "64.0"});
  CHECK(two.at("16.0") == three.at("16.0"));
  std::vector<std::string> many;
  for (int i = 0; i < kPaletteSize; ++i) many.push_back(std::to_string(i * 10));
  const auto colours = LevelColours("robots.count", many);
  std::set<std::string> distinct;
  for (const auto& [value, colour] : colours) distinct.insert(colour);
  CHECK(distinct.size() == static_cast<std::size_t>(kPaletteSize));
}

TEST_CASE("plot --out names the formats by its extension") {
  const PlotOutput all = ParsePlotOut("/tmp/fig/success");
  CHECK(all.base == "/tmp/fig/success");
  CHECK(all.formats == std::vector<std::string>{"png", "svg", "pdf"});
  const PlotOutput pdf = ParsePlotOut("/tmp/fig/success.pdf");
  CHECK(pdf.base == "/tmp/fig/success");
  CHECK(pdf.formats == std::vector<std::string>{"pdf"});
  CHECK(ParsePlotOut("/tmp/fig/v1.5").formats.size() == 3);
}

TEST_CASE("axis labels come from the data dictionary, with units") {
  CHECK(SweepColumnLabel("active_robots") == "active robots");
  CHECK(SweepColumnLabel("mean_list_size") == "mean list size [genomes]");
  CHECK(SweepColumnLabel("altruism_cost_median") == "altruism cost median [energy]");
  CHECK(SweepColumnLabel("mean_sigma") == "mean sigma");
  CHECK(SweepColumnLabel("generation") == "generation");
  // A sweep axis: the scenario key as written, with its unit from the scenario key table.
  CHECK(SweepColumnLabel("robots.count") == "robots.count [robots]");
  CHECK(SweepColumnLabel("medea.radio_radius") == "medea.radio_radius [px]");
  CHECK(SweepColumnLabel("robots.v_max") == "robots.v_max [px/step]");
  CHECK(SweepColumnLabel("medea.alpha") == "medea.alpha");
  CHECK(SweepColumnLabel("medea.selection") == "medea.selection");
  CHECK(DescribeSweepColumn("runs", "medea.radio_radius").unit == "px");
}

}  // namespace
}  // namespace medea
