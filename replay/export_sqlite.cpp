#include "replay/export_sqlite.h"

#include <fmt/format.h>
#include <sqlite3.h>
#include <unistd.h>

#include <vector>
#include <filesystem>
#include <system_error>

#include "common/check.h"

namespace medea {
namespace {

// No rollback journal and no syncs: the file is private until it is renamed, and a crash leaves
// only the temporary name behind, which the next export overwrites. Page and cache sizes: the
// fastest measured (docs/performance.md, "medea export").
constexpr const char* kPragmas =
    "PRAGMA page_size = 16384; PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;"
    "PRAGMA locking_mode = EXCLUSIVE; PRAGMA temp_store = MEMORY; PRAGMA cache_size = -65536;";

// When an index is built. Most are built after the rows, by one sort of the whole table. An index
// on a robot column is built while the rows go in: with a hundred robots or so and rows in time
// order, each insert appends at one of a hundred places that stay in the cache, which costs less
// than sorting a million keys that nearly all tie on their first field.
bool IndexedWhileInserting(const ColumnSpec& column) { return column.name == "robot"; }

// Names are quoted: a sweep's axes are scenario keys such as robots.count.
std::string Quoted(std::string_view name) { return fmt::format("\"{}\"", name); }

std::string CreateTableSql(const TableSpec& table) {
  std::string sql = fmt::format("CREATE TABLE {} (", Quoted(table.name));
  for (std::size_t c = 0; c < ColumnCount(table); ++c) {
    const ColumnSpec& column = ColumnAt(table, c);
    sql += fmt::format("{}{} {}", c == 0 ? "" : ", ", Quoted(column.name), SqlTypeName(column.type));
  }
  return sql + ")";
}

std::string InsertSql(const TableSpec& table) {
  std::string sql = fmt::format("INSERT INTO {} VALUES (", Quoted(table.name));
  for (std::size_t c = 0; c < ColumnCount(table); ++c) sql += c == 0 ? "?" : ", ?";
  return sql + ")";
}

class SqliteWriter final : public TableWriter {
 public:
  SqliteWriter(std::string path, std::span<const TableSpec> tables)
      : path_(std::move(path)),
        temp_path_(fmt::format("{}.partial-{}", path_, getpid())),
        tables_(tables),
        inserts_(tables.size(), nullptr) {}
  ~SqliteWriter() override {
    Close();
    if (!committed_) {
      std::error_code ignored;
      std::filesystem::remove(temp_path_, ignored);
    }
  }

  Result<Ok> Begin() override {
    std::error_code ignored;
    std::filesystem::remove(temp_path_, ignored);
    // One thread uses the connection: no mutexes.
    if (sqlite3_open_v2(temp_path_.c_str(), &db_,
                        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                        nullptr) != SQLITE_OK) {
      return Failure("cannot create");
    }
    if (Result<Ok> ok = Exec(kPragmas); !ok) return ok;
    if (Result<Ok> ok = Exec("BEGIN"); !ok) return ok;
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      const TableSpec& table = tables_[t];
      if (Result<Ok> ok = Exec(CreateTableSql(table)); !ok) return ok;
      if (Result<Ok> ok = CreateIndexes(table, true); !ok) return ok;
      if (sqlite3_prepare_v3(db_, InsertSql(table).c_str(), -1, SQLITE_PREPARE_PERSISTENT,
                             &inserts_[t], nullptr) != SQLITE_OK) {
        return Failure("cannot prepare the inserts of");
      }
    }
    return Ok{};
  }

  void Row(std::size_t table, std::span<const Cell> cells) override {
    if (!error_.empty()) return;
    sqlite3_stmt* insert = inserts_[table];
    MEDEA_CHECK(static_cast<int>(cells.size()) == sqlite3_bind_parameter_count(insert));
    for (std::size_t c = 0; c < cells.size(); ++c) Bind(insert, static_cast<int>(c) + 1, cells[c]);
    if (sqlite3_step(insert) != SQLITE_DONE) {
      error_ = fmt::format("{}: cannot write: {}", path_, sqlite3_errmsg(db_));
    }
    sqlite3_reset(insert);
  }

  Result<Ok> Finish() override {
    if (!error_.empty()) return Error{error_};
    for (const TableSpec& table : tables_) {
      if (Result<Ok> ok = CreateIndexes(table, false); !ok) return ok;
    }
    if (Result<Ok> ok = Exec("COMMIT"); !ok) return ok;
    if (!Close()) return Error{fmt::format("{}: cannot close the database", path_)};
    return Ok{};
  }

  Result<Ok> Publish() override {
    std::error_code error;
    std::filesystem::rename(temp_path_, path_, error);
    if (error) return Error{fmt::format("{}: cannot rename {} to it: {}", path_, temp_path_,
                                        error.message())};
    committed_ = true;
    return Ok{};
  }

 private:
  static void Bind(sqlite3_stmt* insert, int index, const Cell& cell) {
    switch (cell.kind) {
      case Cell::Kind::kNull: sqlite3_bind_null(insert, index); break;
      case Cell::Kind::kInteger: sqlite3_bind_int64(insert, index, cell.integer); break;
      case Cell::Kind::kReal: sqlite3_bind_double(insert, index, cell.real); break;
      case Cell::Kind::kText:
        sqlite3_bind_text(insert, index, cell.text.data(), static_cast<int>(cell.text.size()),
                          SQLITE_STATIC);
        break;
    }
  }

  // The table's indexes that are built while inserting, or those built after.
  Result<Ok> CreateIndexes(const TableSpec& table, bool while_inserting) {
    for (std::size_t c = 0; c < ColumnCount(table); ++c) {
      const ColumnSpec& column = ColumnAt(table, c);
      if (!column.indexed || IndexedWhileInserting(column) != while_inserting) continue;
      const std::string sql = fmt::format("CREATE INDEX {} ON {} ({})",
                                          Quoted(fmt::format("{}_{}", table.name, column.name)),
                                          Quoted(table.name), Quoted(column.name));
      if (Result<Ok> ok = Exec(sql); !ok) return ok;
    }
    return Ok{};
  }

  Result<Ok> Exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) == SQLITE_OK) return Ok{};
    std::string text = message != nullptr ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    return Error{fmt::format("{}: {}", path_, text)};
  }

  Error Failure(std::string_view what) const {
    return Error{fmt::format("{}: {} the database: {}", path_, what,
                             db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory")};
  }

  // Finalizes the statements and closes the database; false if closing failed.
  bool Close() {
    for (sqlite3_stmt*& insert : inserts_) {
      sqlite3_finalize(insert);
      insert = nullptr;
    }
    if (db_ == nullptr) return true;
    const bool ok = sqlite3_close(db_) == SQLITE_OK;
    db_ = nullptr;
    return ok;
  }

  std::string path_;
  std::string temp_path_;
  sqlite3* db_ = nullptr;
  std::span<const TableSpec> tables_;
  std::vector<sqlite3_stmt*> inserts_;
  std::string error_;
  bool committed_ = false;
};

}  // namespace

std::unique_ptr<TableWriter> MakeSqliteWriter(const std::string& path,
                                              std::span<const TableSpec> tables) {
  // Without memory statistics every allocation skips a global mutex. Only possible before
  // SQLite is first used in the process; later calls fail harmlessly and change nothing.
  static const int configured = sqlite3_config(SQLITE_CONFIG_MEMSTATUS, 0);
  (void)configured;
  return std::make_unique<SqliteWriter>(path, tables);
}

}  // namespace medea
