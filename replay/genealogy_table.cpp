#include "replay/genealogy_table.h"

#include <fmt/format.h>

#include <memory>
#include <type_traits>

#include "events/log_reader.h"
#include "scenario/scenario_parse.h"

namespace medea {
namespace {

std::int64_t IdOf(GenomeId genome) {
  return genome == kNoGenome ? kNoId : static_cast<std::int64_t>(genome);
}

}  // namespace

GenomeRow GenealogyTable::RowOf(std::int64_t genome_id) const {
  if (genome_id < 0) return -1;
  if (dense) {
    const std::int64_t r = genome_id - first_id;
    return r >= 0 && r < static_cast<std::int64_t>(size()) ? r : -1;
  }
  const auto it = sparse_rows.find(genome_id);
  return it == sparse_rows.end() ? -1 : it->second;
}

std::vector<GenomeRow> GenealogyTable::Roots() const {
  std::vector<GenomeRow> roots;
  for (GenomeRow r = 0; r < static_cast<GenomeRow>(size()); ++r) {
    if (parent_row[r] < 0) roots.push_back(r);
  }
  return roots;
}

std::vector<GenomeRow> GenealogyTable::FinalPopulation() const {
  std::vector<GenomeRow> rows;
  for (GenomeRow r = 0; r < static_cast<GenomeRow>(size()); ++r) {
    if (alive_at_end(r)) rows.push_back(r);
  }
  return rows;
}

GenomeRow GenealogyTable::Append(std::int64_t genome_id, std::int64_t parent_id, Time birth,
                                 std::int32_t robot_id, std::int32_t genome_depth,
                                 double genome_sigma, BirthCause birth_cause) {
  const auto row = static_cast<GenomeRow>(size());
  if (row == 0) first_id = genome_id;
  if (dense && genome_id != first_id + row) {
    // Ids with gaps (never from the engine): switch to a map once, keeping lookups O(1).
    dense = false;
    for (GenomeRow r = 0; r < row; ++r) sparse_rows.emplace(id[r], r);
  }
  if (!dense) sparse_rows.emplace(genome_id, row);
  const GenomeRow prow = RowOf(parent_id);
  id.push_back(genome_id);
  parent.push_back(parent_id);
  parent_row.push_back(prow);
  birth_time.push_back(birth);
  robot.push_back(robot_id);
  depth.push_back(genome_depth);
  end_time.push_back(-1);
  children.push_back(0);
  sigma.push_back(genome_sigma);
  cause.push_back(birth_cause);
  if (prow >= 0) ++children[prow];
  return row;
}

void GenealogyTableBuilder::Fail(std::string message) {
  if (error_.empty()) error_ = std::move(message);
}

void GenealogyTableBuilder::End(GenomeId genome, Time time) {
  if (genome == kNoGenome) return;
  const GenomeRow r = table_.RowOf(IdOf(genome));
  if (r < 0) {
    Fail(fmt::format("genome {} ends at time {} but was never born", genome, time));
    return;
  }
  if (table_.end_time[r] >= 0) {
    Fail(fmt::format("genome {} ends twice (times {} and {})", genome, table_.end_time[r], time));
    return;
  }
  if (time < table_.birth_time[r]) {
    Fail(fmt::format("genome {} ends at time {}, before its birth at time {}", genome, time,
                     table_.birth_time[r]));
    return;
  }
  table_.end_time[r] = time;
}

void GenealogyTableBuilder::EndLoser(RobotId robot) {
  if (robot >= loser_.size() || loser_[robot] == kNoGenome) return;
  End(loser_[robot], loser_time_[robot]);
  loser_[robot] = kNoGenome;
}

void GenealogyTableBuilder::RecordOnePlusOne(const Event& event) {
  const auto grow = [this](RobotId robot) {
    if (champion_.size() <= robot) {
      champion_.resize(robot + std::size_t{1}, kNoGenome);
      loser_.resize(robot + std::size_t{1}, kNoGenome);
      loser_time_.resize(robot + std::size_t{1}, 0);
    }
  };
  if (const auto* b = std::get_if<BirthEvent>(&event)) {
    grow(b->robot);
    EndLoser(b->robot);
    if (b->parent == kNoGenome) champion_[b->robot] = b->genome;
  } else if (const auto* e = std::get_if<EvaluationEvent>(&event)) {
    one_plus_one_ = true;
    grow(e->robot);
    if (e->role == EvaluationRole::kChallenger) {
      loser_[e->robot] = e->genome;
      loser_time_[e->robot] = e->time;
    }
  } else if (const auto* c = std::get_if<ChampionEvent>(&event)) {
    grow(c->robot);
    if (loser_[c->robot] == c->genome) loser_[c->robot] = kNoGenome;
    End(c->previous, c->time);
    champion_[c->robot] = c->genome;
  } else if (const auto* r = std::get_if<RestartEvent>(&event)) {
    if (!one_plus_one_ || r->robot >= champion_.size()) return;  // mEDEA: ends by inactivity
    EndLoser(r->robot);
    End(champion_[r->robot], r->time);
    champion_[r->robot] = kNoGenome;
  }
}

void GenealogyTableBuilder::Record(const Event& event) {
  table_.last_time = std::max(table_.last_time, EventTime(event));
  RecordOnePlusOne(event);
  if (const auto* b = std::get_if<BirthEvent>(&event)) {
    const std::int64_t id = IdOf(b->genome);
    if (id < 0) return Fail(fmt::format("a birth at time {} has no genome id", b->time));
    if (table_.size() > 0 && id <= table_.id.back()) {
      return Fail(fmt::format("genome {} is born after genome {}: ids must increase", id,
                              table_.id.back()));
    }
    if (table_.size() > 0 && b->time < table_.birth_time.back()) {
      return Fail(fmt::format("genome {} is born at time {}, before the previous birth (time {})",
                              id, b->time, table_.birth_time.back()));
    }
    const std::int64_t parent = IdOf(b->parent);
    const GenomeRow prow = table_.RowOf(parent);
    if (prow >= 0 && b->depth != static_cast<std::uint32_t>(table_.depth[prow]) + 1) {
      return Fail(fmt::format("genome {} has depth {} but its parent {} has depth {}", id,
                              b->depth, parent, table_.depth[prow]));
    }
    table_.Append(id, parent, b->time, static_cast<std::int32_t>(b->robot),
                  static_cast<std::int32_t>(b->depth), b->sigma, b->cause);
  } else if (const auto* s = std::get_if<SelectionEvent>(&event)) {
    End(s->ended_genome, s->time);
  } else if (const auto* i = std::get_if<InactiveEvent>(&event)) {
    End(i->ended_genome, i->time);
  } else if (const auto* d = std::get_if<DeathEvent>(&event)) {
    End(d->genome, d->time);
  }
}

Result<GenealogyTable> GenealogyTableBuilder::Finish() {
  for (RobotId robot = 0; robot < loser_.size(); ++robot) EndLoser(robot);
  if (!error_.empty()) return Error{error_};
  return std::move(table_);
}

std::string DescribeBranchLog(const std::string& path, const LogHeader& header) {
  return fmt::format("{} is a branch of another log (parent 0x{:016x}, from generation {}, step "
                     "{})", path, header.parent_log_hash, header.branch_generation,
                     header.branch_time / kStep);
}

Result<GenealogyLog> OpenGenealogyLog(const std::string& path) {
  Result<std::unique_ptr<LogReader>> opened = LogReader::Open(path);
  if (!opened) return Error{opened.error()};
  const LogHeader& header = (*opened)->header();
  if (header.is_branch()) {
    // Its genomes descend from births in the parent log, which it does not hold.
    return Error{DescribeBranchLog(path, header) +
                 ": its genealogy starts in the parent; run this on the parent log, or compare "
                 "the two with medea diff"};
  }
  GenealogyLog log;
  log.path = path;
  log.reader = std::move(opened.value());
  const std::string name = path + " (header scenario)";
  ScenarioSource source;
  source.text = log.reader->header().scenario_text;
  source.name = name;
  Result<ScenarioSpec> spec = ParseScenario(source);
  if (!spec) return Error{spec.error()};
  log.spec = std::move(spec.value());
  log.lifetime = StepsToTime(log.spec.lifetime);
  return log;
}

Result<GenealogyLoad> ReadGenealogy(GenealogyLog* log, EventSink* also) {
  LogReader& reader = *log->reader;
  GenealogyTableBuilder builder;
  Event event;
  while (reader.Next(&event)) {
    builder.Record(event);
    if (also != nullptr) also->Record(event);
  }
  const LogStatus& status = reader.status();
  if (status.end == LogEnd::kCorrupt) {
    return Error{fmt::format("{}: corrupt log at byte {}: {}", log->path, status.offset,
                             status.message)};
  }
  Result<GenealogyTable> table = builder.Finish();
  if (!table) return Error{fmt::format("{}: {}", log->path, table.error())};
  GenealogyLoad load;
  load.table = std::move(table.value());
  load.header = reader.header();
  load.spec = log->spec;
  load.lifetime = log->lifetime;
  load.truncated = status.end == LogEnd::kTruncated;
  return load;
}

Result<GenealogyLoad> LoadGenealogy(const std::string& path, EventSink* also) {
  Result<GenealogyLog> log = OpenGenealogyLog(path);
  if (!log) return Error{log.error()};
  return ReadGenealogy(&log.value(), also);
}

}  // namespace medea
