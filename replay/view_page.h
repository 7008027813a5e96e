// The replay page: the viewer's code (viewer/, embedded at build time) with a run's data
// inserted as JSON metadata and base64 gzip blobs (docs/viewer_format.md).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "engine/world.h"
#include "events/log_format.h"
#include "replay/genealogy_table.h"
#include "replay/genome_clusters.h"
#include "replay/indicators.h"
#include "replay/lineage_branches.h"
#include "replay/view_recording.h"

namespace medea {

// Everything a page shows. Pointers are borrowed for the duration of BuildPage.
struct PageData {
  const LogHeader* header = nullptr;
  const World* world = nullptr;
  std::string log_name;  // the log's file name, for the title
  const ViewFrames* frames = nullptr;
  std::uint32_t every = 1;  // steps between frames
  const ViewEventRecorder* events = nullptr;
  const GenealogyTable* genealogy = nullptr;  // same rows as events->births
  const LineageBranches* branches = nullptr;
  std::string newick;
  const std::vector<GenerationRow>* indicators = nullptr;
  // Each generation's genome clusters (replay/genome_clusters.h); null: none (fewer than 2
  // genomes over the run).
  const GenomeClusterTable* clusters = nullptr;
  std::vector<Vec2> food_positions;  // by item
  std::string truncated;             // empty when the log is complete
};

struct PageSize {
  std::size_t total = 0;     // bytes of the page
  std::size_t template_bytes = 0;
  std::size_t meta = 0;      // bytes of the metadata JSON
  std::size_t frames = 0;    // bytes of the per-frame blobs (base64)
  std::size_t genealogy = 0;  // bytes of the births and weights blobs (base64)
};

// The marker in the page template where the data goes.
inline constexpr std::string_view kPageDataMarker = "<!--MEDEA-DATA-->";

// REQUIRES: the data's tables agree (frames->robots robots; genealogy rows = births).
Result<std::string> BuildPage(const PageData& data, std::string_view page_template,
                              PageSize* size);

// The page template compiled into the binary (viewer/, bundled by the build).
std::string_view ViewerPageTemplate();

}  // namespace medea
