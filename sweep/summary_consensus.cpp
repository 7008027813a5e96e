#include "sweep/summary_consensus.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "numeric/det_math.h"
#include "runs/run_directory.h"

namespace medea {

std::string FinalPositionsCsv(const std::vector<RobotPose>& poses, double width, double height) {
  const Vec2 centre{width / 2, height / 2};
  const double half_diagonal = Length({width / 2, height / 2});
  std::string csv = std::string(kFinalPositionsHeader) + "\n";
  for (std::size_t r = 0; r < poses.size(); ++r) {
    const Vec2 d = poses[r].position - centre;
    double angle = dm::Atan2(d.x, d.y);  // from +y toward +x, in [-pi, pi]
    if (angle < 0) angle += 2 * std::numbers::pi;
    const double orientation = std::min(100.0, angle / (2 * std::numbers::pi) * 100.0);
    csv += fmt::format("{},{},{},{},{:.4f},{:.4f}\n", r, poses[r].active ? 1 : 0,
                       poses[r].position.x, poses[r].position.y, orientation,
                       Length(d) / half_diagonal * 100.0);
  }
  return csv;
}

Result<std::string> SummariseFinalSwarm(const std::string& run_dir) {
  ConsensusOptions options;
  options.log_path = (std::filesystem::path(run_dir) / kRunLogName).string();
  options.no_sun_is_empty = true;
  Result<ConsensusReport> report = RunConsensus(options);
  if (!report) return Error{report.error()};
  if (!report->has_sun) return std::string();
  if (report->rerun.divergence) return Error{options.log_path + ": the re-run diverges from the log"};
  if (report->rows.empty()) return Error{options.log_path + ": no moment could be classified"};
  const ConsensusRow& last = report->rows.back();
  const std::string path = (std::filesystem::path(run_dir) / kFinalPositionsName).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << FinalPositionsCsv(report->last_poses, report->arena_width, report->arena_height);
  out.close();
  if (!out) return Error{"cannot write " + path};
  return std::string(ConsensusClassName(last.moment.cls));
}

}  // namespace medea
