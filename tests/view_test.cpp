// The replay page's data (replay/view*.h, page_blobs.h, lineage_branches.h) and `medea frame`'s
// stills, in-process: what the page decodes must be what the run did.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "genealogy_fixtures.h"
#include "replay/frame_svg.h"
#include "replay/json_writer.h"
#include "replay/lineage_branches.h"
#include "replay/page_blobs.h"
#include "replay/view.h"
#include "replay/weight_names.h"
#include "replay_test_util.h"

namespace medea {
namespace {

using testing::ReplayTempPath;

const std::string kGoldenTwoSuns = std::string(MEDEA_SOURCE_DIR) + "/golden/two_suns_20x10.mlog";
const std::string kGoldenCommons = std::string(MEDEA_SOURCE_DIR) + "/golden/commons_30x8.mlog";

// Decodes a robot-major delta column as the page does (docs/viewer_format.md).
std::vector<std::uint16_t> DecodeDeltas(const DeltaColumn& column, std::size_t robots,
                                        std::uint32_t modulus) {
  const std::size_t n = column.deltas.length;
  const std::size_t frames = n / robots;
  std::vector<std::int32_t> deltas(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (column.deltas.type == "int8") {
      deltas[i] = static_cast<std::int8_t>(column.deltas.bytes[i]);
    } else {
      std::int16_t v;
      std::memcpy(&v, &column.deltas.bytes[2 * i], 2);
      deltas[i] = v;
    }
  }
  std::vector<std::uint16_t> frame_major(n);
  for (std::size_t r = 0; r < robots; ++r) {
    std::uint16_t start;
    std::memcpy(&start, &column.starts.bytes[2 * r], 2);
    std::int64_t q = start;
    for (std::size_t i = 0; i < frames; ++i) {
      q = ((q + deltas[r * frames + i]) % modulus + modulus) % modulus;
      frame_major[i * robots + r] = static_cast<std::uint16_t>(q);
    }
  }
  return frame_major;
}

std::vector<std::uint8_t> Gunzip(const std::vector<std::uint8_t>& gz) {
  z_stream s{};
  REQUIRE(inflateInit2(&s, 15 + 16) == Z_OK);
  std::vector<std::uint8_t> out(1 << 20);
  s.next_in = const_cast<std::uint8_t*>(gz.data());
  s.avail_in = static_cast<uInt>(gz.size());
  s.next_out = out.data();
  s.avail_out = static_cast<uInt>(out.size());
  REQUIRE(inflate(&s, Z_FINISH) == Z_STREAM_END);
  out.resize(s.total_out);
  inflateEnd(&s);
  return out;
}

std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
    ++n;
  }
  return n;
}

TEST_CASE("delta-coded columns decode to the quantised values, across the wrap") {
  // Two robots, four frames (frame-major): robot 0 crosses 0 <-> 65535, robot 1 jumps far.
  const std::vector<std::uint16_t> q = {65534, 100, 1, 30000, 3, 29990, 65535, 0};
  DeltaColumn coded = DeltaCode("x", q, 2, 65536);
  CHECK(coded.deltas.type == "int16");  // robot 1's jump of 29890 does not fit int8
  CHECK(DecodeDeltas(coded, 2, 65536) == q);

  const std::vector<std::uint16_t> small = {1020, 5, 3, 6, 1, 1000};  // 3 frames, 2 robots
  DeltaColumn heading = DeltaCode("heading", small, 2, 1024);
  CHECK(heading.deltas.type == "int8");  // 1020 -> 3 -> 1 wraps by 7 and -2
  CHECK(DecodeDeltas(heading, 2, 1024) == small);
  CHECK(heading.starts.length == 2);
}

TEST_CASE("int32 genome column: per-robot differences, robot-major") {
  const std::vector<std::int32_t> genome = {4, -1, 4, 7, 9, 7};  // 3 frames, 2 robots
  const PageBlob blob = DeltaCodeInt32("genome", genome, 2);
  std::vector<std::int32_t> d(6);
  std::memcpy(d.data(), blob.bytes.data(), 24);
  CHECK(d == std::vector<std::int32_t>{4, 0, 5, -1, 8, 0});
}

TEST_CASE("base64 is RFC 4648's") {
  auto b64 = [](std::string s) {
    return Base64(std::vector<std::uint8_t>(s.begin(), s.end()));
  };
  CHECK(b64("") == "");
  CHECK(b64("f") == "Zg==");
  CHECK(b64("fo") == "Zm8=");
  CHECK(b64("foo") == "Zm9v");
  CHECK(b64("foob") == "Zm9vYg==");
  CHECK(b64("fooba") == "Zm9vYmE=");
  CHECK(b64("foobar") == "Zm9vYmFy");
  CHECK(Base64(std::vector<std::uint8_t>{0xfb, 0xff}) == "+/8=");
}

TEST_CASE("gzip output inflates back with zlib") {
  std::vector<std::uint8_t> data(100000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * i % 251);
  Result<std::vector<std::uint8_t>> gz = Gzip(data, 1);
  REQUIRE(gz.ok());
  CHECK((*gz)[0] == 0x1f);  // the gzip magic, which DecompressionStream("gzip") needs
  CHECK((*gz)[1] == 0x8b);
  CHECK(Gunzip(*gz) == data);
}

TEST_CASE("JSON writer: structure, numbers and script-safe strings") {
  JsonWriter json;
  json.BeginObject().Key("a").Integer(1).Key("b").BeginArray().Number(0.5).Null().Bool(true);
  json.Number(std::nan("")).EndArray().Key("s").String("</script>\"\\\n\x01").EndObject();
  CHECK(json.text() ==
        R"({"a":1,"b":[0.5,null,true,null],"s":"\u003c/script\u003e\"\\\n\u0001"})");
}

TEST_CASE("weight names follow the genome's layout") {
  ControllerShape perceptron{10, 0, 2};
  const auto names = WeightNames({InputGroup::kProximity, InputGroup::kSun}, perceptron);
  REQUIRE(names.size() == perceptron.WeightCount());
  CHECK(names[8] == "sun_bearing->translation");
  CHECK(names[10] == "bias->translation");
  CHECK(names[11 + 8] == "sun_bearing->rotation");

  ControllerShape mlp{11, 5, 3};
  const auto groups = {InputGroup::kProximity, InputGroup::kFood, InputGroup::kEnergy};
  const auto mlp_names = WeightNames(groups, mlp);
  REQUIRE(mlp_names.size() == mlp.WeightCount());  // 78, the altruism robot
  CHECK(mlp_names.front() == "proximity_0->hidden_0");
  CHECK(mlp_names[12 * 5] == "hidden_0->translation");
  CHECK(mlp_names.back() == "bias->harvest");
}

TEST_CASE("lineage branches: below each surviving root's MRCA, numbered by top row") {
  const GenealogyTable t = testing::TreeTable(testing::kTwoRootsTree, 400000, 3);
  const LineageBranches b = FindLineageBranches(t);
  // Root 0's living genomes 4 and 5 meet at 2: its children 4 and 5 are the branches.
  REQUIRE(b.tops.size() == 2);
  CHECK(t.id[b.tops[0]] == 4);
  CHECK(t.id[b.tops[1]] == 5);
  CHECK(b.branch[t.RowOf(4)] == 0);
  CHECK(b.branch[t.RowOf(5)] == 1);
  CHECK(b.branch[t.RowOf(2)] == -1);  // the MRCA itself
  CHECK(b.branch[t.RowOf(0)] == -1);
  CHECK(b.branch[t.RowOf(3)] == -1);  // a lineage that died out
  CHECK(b.branch[t.RowOf(1)] == -1);
}

TEST_CASE("lineage branches: two surviving roots, and a lone survivor") {
  constexpr const char* kTree = R"(
0 r0 0..1
  2 r0 1..*
  3 r1 1..2
    5 r1 2..*
1 r2 0..1
  4 r2 1..*
)";
  const GenealogyTable t = testing::TreeTable(kTree, 400000, 3);
  const LineageBranches b = FindLineageBranches(t);
  REQUIRE(b.tops.size() == 3);
  CHECK(t.id[b.tops[0]] == 2);  // root 0's MRCA is 0 itself: children 2 and 3 are branches
  CHECK(t.id[b.tops[1]] == 3);
  CHECK(t.id[b.tops[2]] == 4);  // root 1 goes down to its lone living genome
  CHECK(b.branch[t.RowOf(5)] == 1);
  CHECK(b.branch[t.RowOf(1)] == -1);
}

Result<ViewResult> View(const std::string& log, std::optional<std::uint32_t> every = 1,
                        std::size_t budget = 20'000'000) {
  ViewOptions options;
  options.log_path = log;
  options.every = every;
  options.budget_bytes = budget;
  return MakeView(options);
}

TEST_CASE("view of a golden run: every step a frame, and the page holds the data") {
  Result<ViewResult> view = View(kGoldenTwoSuns);
  REQUIRE(view.ok());
  CHECK(!view->divergence);
  CHECK(view->robots == 20);
  CHECK(view->frames == 4001);  // steps 0 to 4000 of 10 generations of 400
  CHECK(view->log_status.end == LogEnd::kComplete);
  const std::string& page = view->page;
  CHECK(page.find(std::string(kPageDataMarker)) == std::string::npos);
  CHECK(Count(page, "<script id=\"medea-meta\" type=\"application/json\">") == 1);
  for (const char* blob : {"x", "y", "heading", "state", "genome", "birth_id", "birth_parent",
                           "birth_branch", "weights"}) {
    CHECK(Count(page, fmt::format("<script id=\"medea-blob-{}\"", blob)) == 1);
  }
  CHECK(Count(page, "medea-blob-energy") == 0);  // two_suns has no energy
  CHECK(page.find("\"truncated\":null") != std::string::npos);
  CHECK(page.find("\"newick\":\"") != std::string::npos);
  CHECK(view->size.total == page.size());
}

TEST_CASE("view: the default frame spacing fits the budget") {
  CHECK(ChooseFrameEvery(100, 60000, 15100, 67, false, 20'000'000) == 1);
  CHECK(ChooseFrameEvery(5000, 1000, 15000, 67, false, 20'000'000) == 1);
  CHECK(ChooseFrameEvery(5000, 4000, 15000, 67, false, 20'000'000) == 3);
  CHECK(ChooseFrameEvery(100, 400000, 100000, 78, true, 20'000'000) > 1);
  // A tiny budget makes the page thin its frames until it fits, or as far as it can.
  Result<ViewResult> view = View(kGoldenTwoSuns, std::nullopt, 50'000);
  REQUIRE(view.ok());
  CHECK(view->every_was_chosen);
  CHECK(view->every > 1);
  CHECK(view->frames < 4001);
}

TEST_CASE("view of a commons run carries energy and food") {
  Result<ViewResult> view = View(kGoldenCommons, 5);
  REQUIRE(view.ok());
  const std::string& page = view->page;
  CHECK(Count(page, "<script id=\"medea-blob-energy\"") == 1);
  CHECK(Count(page, "<script id=\"medea-blob-food_from\"") == 1);
  CHECK(page.find("\"food\":{\"radius\":") != std::string::npos);
}

TEST_CASE("view: a truncated log gives its prefix with a note; a diverging one no page") {
  const std::string whole = testing::ReadFile(kGoldenTwoSuns);
  const std::string cut = ReplayTempPath("view_cut.mlog");
  std::ofstream(cut, std::ios::binary) << whole.substr(0, whole.size() / 2);
  Result<ViewResult> view = View(cut);
  REQUIRE(view.ok());
  CHECK(view->log_status.end == LogEnd::kTruncated);
  CHECK(view->frames > 10);
  CHECK(view->frames < 4001);
  CHECK(view->page.find("\"truncated\":\"The log is truncated at byte") != std::string::npos);

  const ScenarioSpec spec = testing::SmallTwoSuns(10, 2);
  const std::string diverging = ReplayTempPath("view_diverging.mlog");
  testing::WriteEvents(diverging, testing::RunHeader(spec, 2), testing::RunEvents(spec, 1));
  Result<ViewResult> diverged = View(diverging);
  REQUIRE(diverged.ok());
  CHECK(diverged->divergence);
  CHECK(diverged->page.empty());
}

TEST_CASE("view: bad windows and unreadable logs are errors") {
  ViewOptions options;
  options.log_path = kGoldenTwoSuns;
  options.to_generation = 11;
  Result<ViewResult> past = MakeView(options);
  REQUIRE(!past.ok());
  CHECK(past.error().find("--to 11 is past the run's last generation, 9") != std::string::npos);
  options.to_generation = 10;  // there are 10 generations: the last is 9
  CHECK(!MakeView(options).ok());
  options.to_generation = 3;
  options.from_generation = 4;
  Result<ViewResult> reversed = MakeView(options);
  REQUIRE(!reversed.ok());
  CHECK(reversed.error().find("--from 4 is after --to 3") != std::string::npos);
  options.log_path = ReplayTempPath("does_not_exist.mlog");
  CHECK(!MakeView(options).ok());
}

TEST_CASE("view: a window of generations") {
  ViewOptions options;
  options.log_path = kGoldenTwoSuns;
  options.from_generation = 2;
  options.to_generation = 3;  // to the end of generation 3
  options.every = 10;
  Result<ViewResult> view = MakeView(options);
  REQUIRE(view.ok());
  CHECK(view->frames == 81);  // steps 800 to 1600 every 10
  options.from_generation = options.to_generation = 9;  // the last generation alone
  Result<ViewResult> last = MakeView(options);
  REQUIRE(last.ok());
  CHECK(last->frames == 41);  // steps 3600 to 4000 every 10
  CHECK(view->page.find("\"first\":800000") != std::string::npos);
}

TEST_CASE("frame: one robot element per robot, and its errors") {
  FrameOptions options;
  options.log_path = kGoldenTwoSuns;
  options.at_step = 1234;
  for (FrameColour colour : {FrameColour::kState, FrameColour::kLineage, FrameColour::kSigma}) {
    options.colour = colour;
    Result<FrameResult> frame = MakeFrameSvg(options);
    REQUIRE(frame.ok());
    CHECK(Count(frame->svg, "<g class=\"robot\"") == 20);
    CHECK(Count(frame->svg, "<circle class=\"sun\"") == 1);
  }
  options.colour = FrameColour::kEnergy;
  CHECK(!MakeFrameSvg(options).ok());  // two_suns has no energy
  options.colour = FrameColour::kState;
  options.at_step = 4001;
  Result<FrameResult> past = MakeFrameSvg(options);
  REQUIRE(!past.ok());
  CHECK(past.error().find("outside the run (steps 0 to 4000)") != std::string::npos);
  options.at_step = 4000;
  CHECK(MakeFrameSvg(options).ok());
  CHECK(!ParseFrameColour("rainbow"));
}

TEST_CASE("frame: a commons still shows its food") {
  FrameOptions options;
  options.log_path = kGoldenCommons;
  options.at_step = 300;
  options.colour = FrameColour::kEnergy;
  Result<FrameResult> frame = MakeFrameSvg(options);
  REQUIRE(frame.ok());
  CHECK(Count(frame->svg, "<circle class=\"food\"") == 300);
  CHECK(Count(frame->svg, "<g class=\"robot\"") == 30);
}

}  // namespace
}  // namespace medea
