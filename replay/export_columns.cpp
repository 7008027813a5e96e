#include "replay/export_columns.h"

#include <fmt/format.h>

#include "common/check.h"

namespace medea {
namespace {

using T = ColumnType;
constexpr ColumnType kI = T::kInteger;
constexpr ColumnType kR = T::kReal;
constexpr ColumnType kS = T::kText;
constexpr bool kIndexed = true;

constexpr std::string_view kTimeUnit = "time units (1000 per step)";
constexpr std::string_view kEnergy = "energy (1 per active step)";

constexpr ColumnSpec kTimeColumns[] = {
    {"time", kI, kTimeUnit, "when the event happened", kIndexed},
    {"step", kI, "steps", "time / 1000, rounded down"},
    {"generation", kI, "generations",
     "the generation (indicators row) the event counts in: lifetime ends (selections, "
     "inactivity, lifetimes, checkpoints) in the window (kL, (k+1)L] they close, other events in "
     "[kL, (k+1)L), for a lifetime of L time units"},
};

constexpr ColumnSpec kBirths[] = {
    {"robot", kI, "", "the robot the genome was born in", kIndexed},
    {"genome", kI, "", "the new genome's id (ids grow in event order)", kIndexed},
    {"parent", kI, "",
     "the genome it was copied from and mutated (or injected from); missing for a random genome "
     "(cause initial or restart)",
     kIndexed},
    {"depth", kI, "generations", "the parent's depth + 1; 0 for a root"},
    {"sigma", kR, "", "the mutation step size the genome carries (weights lie in [-1, 1])"},
    {"cause", kS, "", "initial, selection, restart or injected"},
    {"weights", kS, "",
     "the controller's weights in genome order as a JSON array (names: the weight_names table; "
     "SQLite's json_each(weights) gives one row per weight)"},
};

constexpr ColumnSpec kReceptions[] = {
    {"robot", kI, "", "the receiver", kIndexed},
    {"sender", kI, "", "the robot that broadcast the genome"},
    {"genome", kI, "", "the genome received, the first time in the receiver's generation",
     kIndexed},
    {"sigma", kR, "", "the sigma that came with this copy (after the sender's coin)"},
};

constexpr ColumnSpec kSelections[] = {
    {"robot", kI, "", "the robot whose generation ended with a non-empty genome list", kIndexed},
    {"ended_genome", kI, "", "the genome of the generation that ended; missing if it was inactive",
     kIndexed},
    {"candidates", kI, "genomes", "the size of its genome list"},
    {"chosen", kI, "", "the genome selected: the parent of the robot's next genome", kIndexed},
    {"method", kS, "", "random or kin_tournament"},
};

constexpr ColumnSpec kInactivity[] = {
    {"robot", kI, "", "the robot whose generation ended with an empty genome list", kIndexed},
    {"ended_genome", kI, "", "the genome of the generation that ended; missing if it was inactive",
     kIndexed},
    {"inactive_generations", kI, "generations", "consecutive inactive generations, this one included"},
};

constexpr ColumnSpec kRestarts[] = {
    {"robot", kI, "", "the inactive robot that takes a fresh random genome", kIndexed},
    {"inactive_generations", kI, "generations", "consecutive inactive generations before it"},
};

constexpr ColumnSpec kDeaths[] = {
    {"robot", kI, "", "the robot whose energy reached 0", kIndexed},
    {"genome", kI, "", "the genome it lost", kIndexed},
};

constexpr ColumnSpec kRevivals[] = {
    {"robot", kI, "", "the dead or exhausted robot refilled", kIndexed},
    {"energy", kR, kEnergy, "the energy it was given (its revival level)"},
};

constexpr ColumnSpec kHarvests[] = {
    {"robot", kI, "", "the robot that harvested", kIndexed},
    {"item", kI, "", "the food item's id"},
    {"amount", kR, kEnergy, "energy taken from the item"},
    {"gained", kR, kEnergy, "energy the robot kept (amount minus what the cap lost)"},
    {"altruism_cost", kR, kEnergy, "max(0, min(item, room left) - amount)"},
    {"regrow_time", kI, kTimeUnit, "when the item comes back"},
    {"regrow_step", kI, "steps", "regrow_time / 1000, rounded down"},
};

constexpr ColumnSpec kEnvironmentChanges[] = {
    {"kind", kS, "", "sun_move, setup_switch or pressure"},
    {"value", kR, "",
     "sun_move: the index of the new sun position; setup_switch: the index of the new setup; "
     "pressure: the new pressure parameter (EP_LagMax, in steps)"},
};

constexpr ColumnSpec kCheckpoints[] = {
    {"digest", kS, "", "the full state's digest, as 0x and 16 hex digits (as medea dump prints it)"},
    {"active_robots", kI, "robots", "robots holding a genome at that time"},
};

constexpr ColumnSpec kPoses[] = {
    {"robot", kI, "", "the robot sampled (every pose_every steps and at the run's end)",
     kIndexed},
    {"x", kR, "px", "its centre, from the arena's left edge"},
    {"y", kR, "px", "its centre, from the arena's top edge"},
    {"heading", kR, "rad", "its heading"},
};

constexpr ColumnSpec kLifetimes[] = {
    {"robot", kI, "", "the robot whose lifetime ended", kIndexed},
    {"genome", kI, "", "the genome of that lifetime; missing if the robot was inactive", kIndexed},
    {"active_steps", kI, "steps", "steps it spent active (moving and broadcasting)"},
    {"cells_visited", kI, "cells", "distinct 4 x 4 px cells its centre visited"},
    {"energy_harvested", kR, kEnergy, "energy gained from food"},
    {"energy_consumed", kR, kEnergy, "energy spent"},
};

constexpr ColumnSpec kEvaluations[] = {
    {"robot", kI, "", "the robot whose (1+1) evaluation ended", kIndexed},
    {"genome", kI, "", "the genome evaluated", kIndexed},
    {"role", kS, "", "champion (a re-evaluation, whose fitness replaces the champion's) or challenger"},
    {"fitness", kR, "", "sum over the steps after the recovery of |translation| x (1 - |rotation|) x "
     "the smallest proximity reading, each in [0, 1]"},
    {"reevaluations", kI, "evaluations", "the champion's re-evaluations since it won or the restart, "
     "this one included"},
};

constexpr ColumnSpec kChampions[] = {
    {"robot", kI, "", "the robot whose challenger beat its champion", kIndexed},
    {"genome", kI, "", "the new champion (the challenger)", kIndexed},
    {"previous", kI, "", "the champion it replaces"},
    {"fitness", kR, "", "the new champion's fitness"},
};

constexpr ColumnSpec kIndicators[] = {
    {"generation", kI, "generations",
     "0-based; generation k covers times [kL, (k+1)L) for a lifetime of L time units", kIndexed},
    {"end_time", kI, kTimeUnit, "(k+1)L, the end of the generation", kIndexed},
    {"end_step", kI, "steps", "end_time / 1000"},
    {"active_robots", kI, "robots", "lifetimes that ended in this window carrying a genome"},
    {"mean_list_size", kR, "genomes",
     "genomes imported per active robot (its genome list at the end of its lifetime); missing "
     "without active robots"},
    {"mean_sigma", kR, "", "mean mutation step of the genomes born in this window; missing without births"},
    {"sigma_q1", kR, "", "first quartile of the same; missing without births"},
    {"sigma_median", kR, "", "median of the same; missing without births"},
    {"sigma_q3", kR, "", "third quartile of the same; missing without births"},
    {"births", kI, "genomes", "births in the window"},
    {"restarts", kI, "robots", "restarts in the window"},
    {"inactive", kI, "robots", "lifetimes that ended in the window with an empty genome list"},
    {"deaths", kI, "robots", "deaths in the window"},
    {"revivals", kI, "robots", "revivals in the window"},
    {"receptions", kI, "receptions", "first receptions of a genome in the window"},
    {"harvests", kI, "harvests", "harvests in the window"},
    {"energy_harvested", kR, kEnergy, "energy gained from food over the lifetimes that ended in the window"},
    {"energy_consumed", kR, kEnergy, "energy spent over the lifetimes that ended in the window"},
    {"energy_balance", kR, kEnergy, "energy_harvested - energy_consumed"},
    {"altruism_cost_mean", kR, kEnergy,
     "mean cost of altruism of the window's harvests, max(0, min(item, room left) - taken); "
     "missing without harvests"},
    {"altruism_cost_median", kR, kEnergy, "median of the same; missing without harvests"},
    {"area_covered", kR, "fraction",
     "mean over active lifetimes of visited 4 x 4 px cells / all cells; missing without active "
     "lifetimes"},
    {"energy_from_harvests", kR, kEnergy, "energy the window's harvests gave (what robots kept)"},
    {"energy_from_revivals", kR, kEnergy, "energy the window's revivals gave"},
    {"champion_fitness_mean", kR, "",
     "(1+1): mean over robots of its champion's fitness after its evaluation in the window; "
     "missing in a mEDEA run"},
    {"champion_fitness_best", kR, "", "(1+1): the largest of the same; missing in a mEDEA run"},
    {"challenger_fitness_mean", kR, "",
     "(1+1): mean fitness of the window's challengers; missing without challengers"},
    {"distinct_champions", kR, "genomes",
     "(1+1): genomes that were champion so far, over all robots (first champions, restarts, "
     "challengers that won); missing in a mEDEA run"},
};

constexpr ColumnSpec kRun[] = {
    {"format_version", kS, "", "the log format's major.minor version"},
    {"engine_version", kS, "", "the version of the engine that wrote the log"},
    {"scenario", kS, "", "the scenario's name"},
    {"seed", kI, "", "the random seed"},
    {"scenario_hash", kS, "", "FNV-1a hash of the canonical scenario text, as 0x and 16 hex digits"},
    {"robots", kI, "robots", "robots in the arena"},
    {"lifetime_steps", kI, "steps", "steps per generation (L / 1000)"},
    {"generations", kI, "generations", "generations the scenario runs"},
    {"pose_every", kI, "steps", "steps between pose samples; 0: no poses"},
    {"log_end", kS, "", "complete, or truncated (a killed run: the tables hold its readable prefix)"},
    {"events", kI, "events", "events read from the log"},
    {"provenance", kS, "", "the log's provenance note; missing when it has none"},
    {"scenario_text", kS, "", "the canonical scenario text (TOML) the run used"},
};

constexpr ColumnSpec kWeightNames[] = {
    {"weight_index", kI, "", "0-based position in a birth's weights array"},
    {"name", kS, "", "FROM->TO, e.g. proximity_3->hidden_0 or bias->translation"},
};

constexpr ColumnSpec kColumnsTable[] = {
    {"table_name", kS, "", "a table of this database"},
    {"column_name", kS, "", "one of its columns"},
    {"type", kS, "", "INTEGER, REAL or TEXT"},
    {"unit", kS, "", "its unit; missing for ids, names and counts of nothing in particular"},
    {"meaning", kS, "", "what it holds"},
};

constexpr std::array<TableSpec, kExportTableCount> kTables = {{
    {"births", "One row per genome born (birth events)", true, kBirths},
    {"receptions", "A robot's first reception of a genome in its generation", true, kReceptions},
    {"selections", "The end of a robot's generation with genomes to choose from", true,
     kSelections},
    {"inactivity", "The end of a robot's generation with an empty genome list", true, kInactivity},
    {"restarts", "A robot takes a fresh random genome: inactive too long (mEDEA), or its "
     "champion's re-evaluations ran out ((1+1)-RESTART-ONLINE, inactive_generations 0)", true,
     kRestarts},
    {"deaths", "A robot's energy reached 0 and its genome is lost", true, kDeaths},
    {"revivals", "A dead or exhausted robot is refilled", true, kRevivals},
    {"harvests", "A robot takes energy from a food item", true, kHarvests},
    {"environment_changes", "The sun moves, the setup switches or the pressure changes", true,
     kEnvironmentChanges},
    {"checkpoints", "A digest of the full state, every generation", true, kCheckpoints},
    {"poses", "A robot's position and heading, every pose_every steps and at the run's end", true,
     kPoses},
    {"lifetimes", "What a robot did during a lifetime that ended", true, kLifetimes},
    {"evaluations", "The end of a robot's (1+1) evaluation: what ran and its fitness", true,
     kEvaluations},
    {"champions", "A (1+1) challenger beats its champion and replaces it", true, kChampions},
    {"indicators", "One row per generation: the run directory's indicators.csv, from the log",
     false, kIndicators},
    {"run", "One row: the log's header and its scenario", false, kRun},
    {"weight_names", "The names of the controller's weights, in genome order", false,
     kWeightNames},
    {"columns", "This data dictionary: every column of every table", false, kColumnsTable},
}};

}  // namespace

std::string_view SqlTypeName(ColumnType type) {
  switch (type) {
    case ColumnType::kInteger: return "INTEGER";
    case ColumnType::kReal: return "REAL";
    case ColumnType::kText: return "TEXT";
  }
  return "TEXT";
}

std::span<const ColumnSpec> EventTimeColumns() { return kTimeColumns; }

const TableSpec& ExportTableSpec(ExportTable table) {
  return kTables[static_cast<std::size_t>(table)];
}

std::span<const TableSpec> ExportTableSpecs() { return kTables; }

std::size_t ColumnCount(const TableSpec& table) {
  return (table.event_table ? std::size(kTimeColumns) : 0) + table.own.size();
}

const ColumnSpec& ColumnAt(const TableSpec& table, std::size_t index) {
  MEDEA_CHECK(index < ColumnCount(table));
  if (!table.event_table) return table.own[index];
  if (index < std::size(kTimeColumns)) return kTimeColumns[index];
  return table.own[index - std::size(kTimeColumns)];
}

std::string ColumnsMarkdown() {
  std::string out =
      "# Columns of `medea export`\n\n"
      "Generated by `medea columns` from `replay/export_columns.cpp`; do not edit by hand\n"
      "(`tests/cli/export_cli_tests.sh` checks that this file matches). Every database written by\n"
      "`medea export` holds the same as its `columns` table. A missing value is NULL in SQLite\n"
      "and an empty field in CSV. Indexed columns are marked with *.\n";
  for (const TableSpec& table : kTables) {
    out += fmt::format("\n## `{}`\n\n{}.\n\n| column | type | unit | meaning |\n|---|---|---|---|\n",
                       table.name, table.meaning);
    for (std::size_t c = 0; c < ColumnCount(table); ++c) {
      const ColumnSpec& column = ColumnAt(table, c);
      out += fmt::format("| `{}`{} | {} | {} | {} |\n", column.name, column.indexed ? " *" : "",
                         SqlTypeName(column.type), column.unit, column.meaning);
    }
  }
  return out;
}

}  // namespace medea
