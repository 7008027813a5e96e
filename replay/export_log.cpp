#include "replay/export_log.h"

#include <fmt/format.h>

#include <iterator>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#include "common/check.h"
#include "engine/coverage_map.h"
#include "engine/world.h"
#include "replay/event_text.h"
#include "replay/export_csv.h"
#include "replay/export_sqlite.h"
#include "replay/genealogy_table.h"
#include "replay/indicators.h"
#include "replay/weight_names.h"

namespace medea {
namespace {

Cell Count(std::uint64_t v) { return Cell::Integer(static_cast<std::int64_t>(v)); }
Cell GenomeCell(GenomeId g) { return g == kNoGenome ? Cell::Null() : Count(g); }

// Every writer gets every row; counts the rows per table.
class Tables {
 public:
  void Add(std::unique_ptr<TableWriter> writer) { writers_.push_back(std::move(writer)); }
  Result<Ok> Begin() {
    for (auto& writer : writers_) {
      if (Result<Ok> ok = writer->Begin(); !ok) return ok;
    }
    return Ok{};
  }
  void Row(ExportTable table, std::span<const Cell> cells) {
    MEDEA_CHECK(cells.size() == ColumnCount(ExportTableSpec(table)));
    for (auto& writer : writers_) writer->Row(static_cast<std::size_t>(table), cells);
    ++rows_[static_cast<std::size_t>(table)];
  }
  Result<Ok> Commit() {
    for (auto& writer : writers_) {
      if (Result<Ok> ok = writer->Finish(); !ok) return ok;
    }
    for (auto& writer : writers_) {
      if (Result<Ok> ok = writer->Publish(); !ok) return ok;
    }
    return Ok{};
  }
  const std::array<std::uint64_t, kExportTableCount>& rows() const { return rows_; }

 private:
  std::vector<std::unique_ptr<TableWriter>> writers_;
  std::array<std::uint64_t, kExportTableCount> rows_{};
};

// One row per event, in its kind's table, after the time columns (time, step, generation).
class EventRows {
 public:
  EventRows(Time lifetime, Tables* tables) : lifetime_(lifetime), tables_(tables) {}

  void Write(const Event& event) {
    std::visit([&](const auto& e) { WriteOwn(event, e); }, event);
  }

 private:
  // Lifetime ends count in the window they close (replay/indicators.h), the rest where they fall.
  static bool EndsALifetime(const Event& event) {
    return std::holds_alternative<SelectionEvent>(event) ||
           std::holds_alternative<InactiveEvent>(event) ||
           std::holds_alternative<LifetimeEvent>(event) ||
           std::holds_alternative<EvaluationEvent>(event) ||
           std::holds_alternative<ChampionEvent>(event) ||
           std::holds_alternative<CheckpointEvent>(event);
  }

  void Emit(const Event& event, std::initializer_list<Cell> own) {
    const Time t = EventTime(event);
    const Time generation = EndsALifetime(event) ? (t <= 0 ? 0 : (t - 1) / lifetime_) : t / lifetime_;
    cells_[0] = Cell::Integer(t);
    cells_[1] = Cell::Integer(t / kStep);
    cells_[2] = Cell::Integer(generation);
    std::copy(own.begin(), own.end(), cells_.begin() + 3);
    tables_->Row(static_cast<ExportTable>(event.index()),
                 std::span<const Cell>(cells_.data(), 3 + own.size()));
  }

  void WriteOwn(const Event& event, const BirthEvent& e) {
    json_.clear();
    json_.push_back('[');
    for (std::size_t i = 0; i < e.weights.size(); ++i) {
      if (i > 0) json_.push_back(',');
      fmt::format_to(std::back_inserter(json_), "{}", e.weights[i]);
    }
    json_.push_back(']');
    Emit(event, {Count(e.robot), GenomeCell(e.genome), GenomeCell(e.parent), Count(e.depth),
                 Cell::Real(e.sigma), Cell::Text(BirthCauseName(e.cause)), Cell::Text(json_)});
  }
  void WriteOwn(const Event& event, const ReceptionEvent& e) {
    Emit(event, {Count(e.receiver), Count(e.sender), GenomeCell(e.genome), Cell::Real(e.sigma)});
  }
  void WriteOwn(const Event& event, const SelectionEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.ended_genome), Count(e.candidates),
                 GenomeCell(e.chosen), Cell::Text(SelectionKindName(e.method))});
  }
  void WriteOwn(const Event& event, const InactiveEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.ended_genome), Count(e.inactive_generations)});
  }
  void WriteOwn(const Event& event, const RestartEvent& e) {
    Emit(event, {Count(e.robot), Count(e.inactive_generations)});
  }
  void WriteOwn(const Event& event, const DeathEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.genome)});
  }
  void WriteOwn(const Event& event, const RevivalEvent& e) {
    Emit(event, {Count(e.robot), Cell::Real(e.energy)});
  }
  void WriteOwn(const Event& event, const HarvestEvent& e) {
    Emit(event, {Count(e.robot), Count(e.item), Cell::Real(e.amount), Cell::Real(e.gained),
                 Cell::Real(e.altruism_cost), Cell::Integer(e.regrow_at),
                 Cell::Integer(e.regrow_at / kStep)});
  }
  void WriteOwn(const Event& event, const EnvironmentChangeEvent& e) {
    Emit(event, {Cell::Text(EnvironmentChangeKindName(e.kind)), Cell::Real(e.value)});
  }
  void WriteOwn(const Event& event, const CheckpointEvent& e) {
    digest_ = fmt::format("{:#018x}", e.digest);
    Emit(event, {Cell::Text(digest_), Count(e.active_robots)});
  }
  void WriteOwn(const Event& event, const PoseEvent& e) {
    Emit(event, {Count(e.robot), Cell::Real(e.x), Cell::Real(e.y), Cell::Real(e.heading)});
  }
  void WriteOwn(const Event& event, const LifetimeEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.genome), Count(e.active_steps),
                 Count(e.cells_visited), Cell::Real(e.energy_harvested),
                 Cell::Real(e.energy_consumed)});
  }

  void WriteOwn(const Event& event, const EvaluationEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.genome), Cell::Text(EvaluationRoleName(e.role)),
                 Cell::Real(e.fitness), Count(e.reevaluations)});
  }
  void WriteOwn(const Event& event, const ChampionEvent& e) {
    Emit(event, {Count(e.robot), GenomeCell(e.genome), GenomeCell(e.previous),
                 Cell::Real(e.fitness)});
  }

  Time lifetime_;
  Tables* tables_;
  std::array<Cell, 16> cells_;
  std::string json_;
  std::string digest_;
};

void WriteIndicatorRow(const GenerationRow& r, Tables* tables) {
  const Cell cells[] = {
      Count(r.generation), Cell::Integer(r.end_time), Cell::Integer(r.end_time / kStep),
      Count(r.active_robots), Cell::Real(r.mean_list_size), Cell::Real(r.mean_sigma),
      Cell::Real(r.sigma_q1), Cell::Real(r.sigma_median), Cell::Real(r.sigma_q3),
      Count(r.births), Count(r.restarts), Count(r.inactive), Count(r.deaths), Count(r.revivals),
      Count(r.receptions), Count(r.harvests), Cell::Real(r.energy_harvested),
      Cell::Real(r.energy_consumed), Cell::Real(r.energy_balance),
      Cell::Real(r.altruism_cost_mean), Cell::Real(r.altruism_cost_median),
      Cell::Real(r.area_covered), Cell::Real(r.energy_from_harvests),
      Cell::Real(r.energy_from_revivals), Cell::Real(r.champion_fitness_mean),
      Cell::Real(r.champion_fitness_best), Cell::Real(r.challenger_fitness_mean),
      Cell::Real(r.distinct_champions)};
  tables->Row(ExportTable::kIndicators, cells);
}

void WriteRunRow(const GenealogyLog& log, const LogStatus& status, Tables* tables) {
  const LogHeader& header = log.reader->header();
  const std::string version = fmt::format("{}.{}", header.format_major, header.format_minor);
  const std::string hash = fmt::format("{:#018x}", header.scenario_hash);
  const std::string seed_text = fmt::format("{}", header.seed);
  // SQLite integers are signed 64-bit: a seed above that range is kept exact, as text.
  const Cell seed = header.seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
                        ? Count(header.seed)
                        : Cell::Text(seed_text);
  const Cell cells[] = {
      Cell::Text(version), Cell::Text(header.engine_version), Cell::Text(log.spec.name), seed,
      Cell::Text(hash), Count(log.spec.robot_count), Count(log.spec.lifetime),
      Count(log.spec.generations), Count(header.pose_every),
      Cell::Text(status.end == LogEnd::kComplete ? "complete" : "truncated"), Count(status.events),
      header.provenance.empty() ? Cell::Null() : Cell::Text(header.provenance),
      Cell::Text(header.scenario_text)};
  tables->Row(ExportTable::kRun, cells);
}

void WriteWeightNames(const ScenarioSpec& spec, Tables* tables) {
  Result<World> world = World::Compile(spec);
  if (!world) return;  // the log's own scenario compiled when it ran; nothing to name otherwise
  const std::vector<std::string> names = WeightNames(spec.inputs, world->controller());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Cell cells[] = {Count(i), Cell::Text(names[i])};
    tables->Row(ExportTable::kWeightNames, cells);
  }
}

void WriteDictionary(Tables* tables) {
  ForEachDictionaryRow(ExportTableSpecs(), [&](std::span<const Cell> cells) {
    tables->Row(ExportTable::kColumns, cells);
  });
}

// The events, in one pass, into their tables and the indicators.
Result<LogStatus> WriteEvents(GenealogyLog& log, const ExportOptions& options, Tables* tables) {
  EventRows rows(log.lifetime, tables);
  IndicatorTracker indicators(log.lifetime, CoverageCellCount(log.spec.width, log.spec.height),
                              [&](const GenerationRow& row) { WriteIndicatorRow(row, tables); });
  LogReader& reader = *log.reader;
  FrameInfo frame;
  std::vector<Event> events;
  while (reader.ReadFrame(&frame, &events)) {
    for (const Event& event : events) {
      rows.Write(event);
      indicators.Record(event);
    }
    if (options.progress) options.progress(frame.offset + frame.size, reader.file_size());
  }
  const LogStatus& status = reader.status();
  if (status.end == LogEnd::kCorrupt) {
    return Error{fmt::format("{}: corrupt log at byte {}: {} ({} events before it)",
                             options.log_path, status.offset, status.message, status.events)};
  }
  indicators.Finish();
  return status;
}

}  // namespace

Result<ExportSummary> ExportLog(const ExportOptions& options) {
  Result<GenealogyLog> log = OpenGenealogyLog(options.log_path);
  if (!log) return Error{log.error()};
  ExportSummary summary;
  Tables tables;
  if (!options.sqlite_path.empty()) {
    tables.Add(MakeSqliteWriter(options.sqlite_path, ExportTableSpecs()));
  }
  if (!options.csv_dir.empty()) tables.Add(MakeCsvWriter(options.csv_dir, ExportTableSpecs()));
  if (Result<Ok> ok = tables.Begin(); !ok) {
    summary.write_error = ok.error();
    return summary;
  }
  Result<LogStatus> status = WriteEvents(*log, options, &tables);
  if (!status) return Error{status.error()};
  WriteRunRow(*log, *status, &tables);
  WriteWeightNames(log->spec, &tables);
  WriteDictionary(&tables);
  if (Result<Ok> ok = tables.Commit(); !ok) summary.write_error = ok.error();
  summary.status = *status;
  summary.rows = tables.rows();
  return summary;
}

}  // namespace medea
