#include "replay/export_csv.h"

#include <fmt/format.h>

#include <vector>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <system_error>

namespace medea {
namespace {

constexpr std::size_t kFlushBytes = 1u << 20;

void AppendText(std::string_view text, std::string* out) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) {
    out->append(text);
    return;
  }
  out->push_back('"');
  for (char c : text) {
    if (c == '"') out->push_back('"');
    out->push_back(c);
  }
  out->push_back('"');
}

void AppendCell(const Cell& cell, std::string* out) {
  switch (cell.kind) {
    case Cell::Kind::kNull: break;
    case Cell::Kind::kInteger: fmt::format_to(std::back_inserter(*out), "{}", cell.integer); break;
    case Cell::Kind::kReal: fmt::format_to(std::back_inserter(*out), "{}", cell.real); break;
    case Cell::Kind::kText: AppendText(cell.text, out); break;
  }
}

class CsvWriter final : public TableWriter {
 public:
  CsvWriter(std::string directory, std::span<const TableSpec> tables)
      : directory_(std::move(directory)),
        tables_(tables),
        files_(tables.size(), nullptr),
        buffers_(tables.size()) {}
  ~CsvWriter() override {
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      if (files_[t] != nullptr) std::fclose(files_[t]);
      if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(TempPath(t), ignored);
      }
    }
    if (!committed_) RemoveCreatedFolders();
  }

  Result<Ok> Begin() override {
    std::error_code error;
    created_ = MissingFolders(directory_);
    std::filesystem::create_directories(directory_, error);
    if (error) return Error{fmt::format("{}: cannot create the folder: {}", directory_, error.message())};
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      files_[t] = std::fopen(TempPath(t).c_str(), "wb");
      if (files_[t] == nullptr) {
        return Error{fmt::format("{}: cannot create: {}", TempPath(t), std::strerror(errno))};
      }
      const TableSpec& table = tables_[t];
      for (std::size_t c = 0; c < ColumnCount(table); ++c) {
        if (c > 0) buffers_[t].push_back(',');
        buffers_[t].append(ColumnAt(table, c).name);
      }
      buffers_[t].push_back('\n');
    }
    return Ok{};
  }

  void Row(std::size_t t, std::span<const Cell> cells) override {
    std::string& buffer = buffers_[t];
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) buffer.push_back(',');
      AppendCell(cells[c], &buffer);
    }
    buffer.push_back('\n');
    if (buffer.size() >= kFlushBytes) Flush(t);
  }

  Result<Ok> Finish() override {
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      Flush(t);
      if (std::fclose(files_[t]) != 0 && error_.empty()) {
        error_ = fmt::format("{}: cannot write: {}", TempPath(t), std::strerror(errno));
      }
      files_[t] = nullptr;
    }
    if (!error_.empty()) return Error{error_};
    return Ok{};
  }

  Result<Ok> Publish() override {
    for (std::size_t t = 0; t < tables_.size(); ++t) {
      std::error_code error;
      std::filesystem::rename(TempPath(t), FinalPath(t), error);
      if (error) return Error{fmt::format("{}: cannot rename: {}", TempPath(t), error.message())};
    }
    committed_ = true;
    return Ok{};
  }

 private:
  std::string FinalPath(std::size_t t) const {
    return (std::filesystem::path(directory_) / tables_[t].name).string() + ".csv";
  }
  std::string TempPath(std::size_t t) const { return FinalPath(t) + ".partial"; }

  // The folders Begin is about to create, innermost first: an export that fails removes them
  // again, so that nothing is left under --csv's name (a folder that was there stays).
  static std::vector<std::filesystem::path> MissingFolders(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> missing;
    std::error_code error;
    std::filesystem::path p = std::filesystem::absolute(folder, error).lexically_normal();
    if (!p.has_filename()) p = p.parent_path();  // "out/csv/"
    for (; !error && !std::filesystem::exists(p, error) && p != p.parent_path();
         p = p.parent_path()) {
      missing.push_back(p);
    }
    return missing;
  }

  // Only while empty: a folder someone else filled meanwhile stays.
  void RemoveCreatedFolders() const {
    for (const std::filesystem::path& folder : created_) {
      std::error_code ignored;
      if (!std::filesystem::remove(folder, ignored)) return;
    }
  }

  void Flush(std::size_t t) {
    std::string& buffer = buffers_[t];
    if (!buffer.empty() && std::fwrite(buffer.data(), 1, buffer.size(), files_[t]) != buffer.size() &&
        error_.empty()) {
      error_ = fmt::format("{}: cannot write: {}", TempPath(t), std::strerror(errno));
    }
    buffer.clear();
  }

  std::string directory_;
  std::span<const TableSpec> tables_;
  std::vector<std::FILE*> files_;
  std::vector<std::string> buffers_;
  std::string error_;
  std::vector<std::filesystem::path> created_;
  bool committed_ = false;
};

}  // namespace

std::unique_ptr<TableWriter> MakeCsvWriter(const std::string& directory,
                                           std::span<const TableSpec> tables) {
  return std::make_unique<CsvWriter>(directory, tables);
}

}  // namespace medea
