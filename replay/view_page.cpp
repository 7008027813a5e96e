#include "replay/view_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/simulation.h"
#include "replay/json_writer.h"
#include "replay/page_blobs.h"
#include "replay/view_palette.h"
#include "replay/weight_names.h"

namespace medea {
namespace {

constexpr int kGzipLevel = 1;  // fast: the page is written once per view, its size is what counts
constexpr std::uint32_t kHeadingSteps = 1024;
constexpr double kFinestPositionScale = 8.0;  // 1/8 px: finer than any screen shows a robot
// Above this many weights in all, weights take one byte each instead of two.
constexpr std::size_t kWideWeightLimit = 3'000'000;

double PositionScale(const World& world) {
  return std::min(kFinestPositionScale, 65535.0 / std::max(world.width(), world.height()));
}

std::vector<std::uint16_t> QuantisePositions(const std::vector<float>& values, double scale) {
  std::vector<std::uint16_t> q(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = std::clamp(static_cast<double>(values[i]) * scale, 0.0, 65535.0);
    q[i] = static_cast<std::uint16_t>(v + 0.5);
  }
  return q;
}

std::vector<std::uint16_t> QuantiseHeadings(const std::vector<float>& values) {
  std::vector<std::uint16_t> q(values.size());
  const double per_radian = kHeadingSteps / (2.0 * std::numbers::pi);
  for (std::size_t i = 0; i < values.size(); ++i) {
    // Headings lie in [-pi, pi): shifted by a whole turn they are positive, and rounding by
    // adding a half is exact enough for a display quantity.
    const double turns = static_cast<double>(values[i]) * per_radian + kHeadingSteps;
    q[i] = static_cast<std::uint16_t>(static_cast<std::uint32_t>(turns + 0.5) % kHeadingSteps);
  }
  return q;
}

std::vector<PageBlob> FrameBlobs(const PageData& data, double pos_scale, double energy_max) {
  const ViewFrames& f = *data.frames;
  std::vector<PageBlob> blobs;
  for (auto [name, column] : {std::pair{"x", &f.x}, std::pair{"y", &f.y}}) {
    DeltaColumn coded = DeltaCode(name, QuantisePositions(*column, pos_scale), f.robots, 65536);
    blobs.push_back(std::move(coded.deltas));
    blobs.push_back(std::move(coded.starts));
  }
  DeltaColumn heading = DeltaCode("heading", QuantiseHeadings(f.heading), f.robots, kHeadingSteps);
  blobs.push_back(std::move(heading.deltas));
  blobs.push_back(std::move(heading.starts));

  const std::size_t frames = f.count();
  PageBlob state{"state", "uint8", f.state.size(), std::vector<std::uint8_t>(f.state.size())};
  PageBlob energy{"energy", "uint8", f.energy.size(), std::vector<std::uint8_t>(f.energy.size())};
  for (std::size_t i = 0; i < frames; ++i) {
    for (std::size_t r = 0; r < f.robots; ++r) {
      state.bytes[r * frames + i] = f.state[i * f.robots + r];
      if (!f.energy.empty()) {
        const double level = std::clamp(f.energy[i * f.robots + r] / energy_max, 0.0, 1.0);
        energy.bytes[r * frames + i] = static_cast<std::uint8_t>(level * 255.0 + 0.5);
      }
    }
  }
  blobs.push_back(std::move(state));
  if (!f.energy.empty()) blobs.push_back(std::move(energy));
  blobs.push_back(DeltaCodeInt32("genome", f.genome, f.robots));
  return blobs;
}

struct WeightBlob {
  PageBlob blob;
  double scale = 1.0;
};

WeightBlob QuantiseWeights(const std::vector<float>& weights) {
  float largest = 0.0f;
  for (float w : weights) largest = std::max(largest, std::fabs(w));
  const bool wide = weights.size() <= kWideWeightLimit;
  const double levels = wide ? 32767.0 : 127.0;
  WeightBlob out;
  out.scale = largest > 0.0f ? largest / levels : 1.0;
  if (wide) {
    std::vector<std::int16_t> q(weights.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      q[i] = static_cast<std::int16_t>(std::lround(weights[i] / out.scale));
    }
    out.blob = MakeBlob<std::int16_t>("weights", "int16", q);
  } else {
    std::vector<std::int8_t> q(weights.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      q[i] = static_cast<std::int8_t>(std::lround(weights[i] / out.scale));
    }
    out.blob = MakeBlob<std::int8_t>("weights", "int8", q);
  }
  return out;
}

std::vector<PageBlob> BirthBlobs(const PageData& data) {
  const std::vector<ViewBirth>& births = data.events->births;
  const std::size_t n = births.size();
  std::vector<double> id(n), time(n);
  std::vector<std::int32_t> parent(n), branch(n);
  std::vector<std::uint32_t> robot(n), depth(n);
  std::vector<float> sigma(n);
  std::vector<std::uint8_t> cause(n);
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = static_cast<double>(births[i].id);
    parent[i] = static_cast<std::int32_t>(data.genealogy->parent_row[i]);
    time[i] = static_cast<double>(births[i].time);
    robot[i] = births[i].robot;
    depth[i] = births[i].depth;
    sigma[i] = static_cast<float>(births[i].sigma);
    cause[i] = static_cast<std::uint8_t>(births[i].cause);
    branch[i] = data.branches->branch[i];
  }
  std::vector<PageBlob> blobs;
  blobs.push_back(MakeBlob<double>("birth_id", "float64", id));
  blobs.push_back(MakeBlob<std::int32_t>("birth_parent", "int32", parent));
  blobs.push_back(MakeBlob<double>("birth_time", "float64", time));
  blobs.push_back(MakeBlob<std::uint32_t>("birth_robot", "uint32", robot));
  blobs.push_back(MakeBlob<std::uint32_t>("birth_depth", "uint32", depth));
  blobs.push_back(MakeBlob<float>("birth_sigma", "float32", sigma));
  blobs.push_back(MakeBlob<std::uint8_t>("birth_cause", "uint8", cause));
  blobs.push_back(MakeBlob<std::int32_t>("birth_branch", "int32", branch));
  return blobs;
}

std::vector<PageBlob> FoodBlobs(const PageData& data) {
  const auto& absences = data.events->food_absences;
  std::vector<std::uint32_t> item;
  std::vector<double> from, to;
  for (const FoodAbsence& a : absences) {
    item.push_back(a.item);
    from.push_back(static_cast<double>(a.from));
    to.push_back(static_cast<double>(a.to));
  }
  return {MakeBlob<std::uint32_t>("food_item", "uint32", item),
          MakeBlob<double>("food_from", "float64", from),
          MakeBlob<double>("food_to", "float64", to)};
}

// Each generation's cluster per robot and the births row of the genome clustered (-1: none).
std::vector<PageBlob> ClusterBlobs(const PageData& data) {
  const GenomeClusterTable& table = *data.clusters;
  std::vector<std::int32_t> rows(table.genome.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i] = table.genome[i] == kNoGenome ? -1 : data.events->RowOf(table.genome[i]);
  }
  return {MakeBlob<std::uint8_t>("cluster", "uint8", table.cluster),
          MakeBlob<std::int32_t>("cluster_genome", "int32", rows)};
}

// The clusters' count and sizes per generation, for the legend.
void WriteClusters(JsonWriter& json, const PageData& data) {
  if (data.clusters == nullptr) {
    json.Key("clusters").Null();
    return;
  }
  const GenomeClusterTable& table = *data.clusters;
  json.Key("clusters").BeginObject();
  json.Key("generations").Integer(static_cast<std::int64_t>(table.generations()));
  json.Key("sizes").BeginArray();
  for (std::size_t g = 0; g < table.generations(); ++g) {
    std::vector<std::int64_t> sizes(table.k[g], 0);
    for (std::uint32_t r = 0; r < table.robots; ++r) {
      const std::uint8_t c = table.cluster[g * table.robots + r];
      if (c > 0) ++sizes[c - 1];
    }
    json.BeginArray();
    for (std::int64_t n : sizes) json.Integer(n);
    json.EndArray();
  }
  json.EndArray().EndObject();
}

template <typename Strings>
void StringArray(JsonWriter& json, const Strings& strings) {
  json.BeginArray();
  for (const auto& s : strings) json.String(s);
  json.EndArray();
}

void WritePalette(JsonWriter& json) {
  json.Key("palette").BeginObject();
  json.Key("state");
  StringArray(json, palette::kState);
  json.Key("state_names");
  StringArray(json, palette::kStateNames);
  json.Key("branches");
  StringArray(json, palette::kBranches);
  json.Key("no_branch").String(palette::kNoBranch);
  json.Key("ramp");
  StringArray(json, palette::kRamp);
  json.Key("background").String(palette::kBackground);
  json.Key("wall").String(palette::kWall);
  json.Key("obstacle").String(palette::kObstacle);
  json.Key("sun").String(palette::kSun);
  json.Key("food").String(palette::kFood);
  json.Key("food_away").String(palette::kFoodAway);
  json.Key("radio").String(palette::kRadio);
  json.Key("ray").String(palette::kRay);
  json.EndObject();
}

void WriteWorld(JsonWriter& json, const PageData& data) {
  const World& world = *data.world;
  const ScenarioSpec& spec = world.spec();
  json.Key("arena").BeginObject();
  json.Key("width").Number(world.width()).Key("height").Number(world.height());
  json.Key("obstacles").BeginArray();
  for (const ObstacleSegment& o : spec.obstacles) {
    json.BeginObject().Key("ax").Number(o.a.x).Key("ay").Number(o.a.y);
    json.Key("bx").Number(o.b.x).Key("by").Number(o.b.y);
    json.Key("thickness").Number(o.thickness).EndObject();
  }
  json.EndArray().EndObject();

  json.Key("robots").BeginObject();
  json.Key("count").Integer(spec.robot_count).Key("radius").Number(spec.robot_radius);
  json.Key("sensor_range").Number(spec.sensor_range);
  json.Key("radio_radius").Number(spec.radio_radius).EndObject();

  json.Key("sun").BeginObject().Key("positions").BeginArray();
  for (Vec2 p : spec.sun_positions) json.BeginArray().Number(p.x).Number(p.y).EndArray();
  json.EndArray().Key("changes").BeginArray();
  if (!spec.sun_positions.empty()) json.BeginArray().Integer(0).Integer(0).EndArray();
  for (auto [time, index] : data.events->sun_changes) {
    json.BeginArray().Integer(time).Integer(index).EndArray();
  }
  json.EndArray().EndObject();

  if (data.food_positions.empty()) {
    json.Key("food").Null();
  } else {
    json.Key("food").BeginObject().Key("radius").Number(spec.food_radius);
    json.Key("from_time")
        .Integer(std::int64_t{spec.energy_from_generation} * world.lifetime_time());
    json.Key("items").BeginArray();
    for (Vec2 p : data.food_positions) json.BeginArray().Number(p.x).Number(p.y).EndArray();
    json.EndArray().EndObject();
  }
  if (spec.energy_enabled) {
    json.Key("energy").BeginObject().Key("max").Number(spec.energy_max).EndObject();
  } else {
    json.Key("energy").Null();
  }
  json.Key("sigma").BeginObject().Key("min").Number(spec.sigma_min);
  json.Key("max").Number(spec.sigma_max).EndObject();
}

void WriteIndicators(JsonWriter& json, const std::vector<GenerationRow>& rows) {
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos;
         start = comma + 1) {
      fields.push_back(line.substr(start, comma - start));
    }
    fields.push_back(line.substr(start));
    return fields;
  };
  json.Key("indicators").BeginObject().Key("columns");
  StringArray(json, split(IndicatorCsvHeader()));
  json.Key("rows").BeginArray();
  for (const GenerationRow& row : rows) {
    json.BeginArray();
    for (const std::string& field : split(IndicatorCsvRow(row))) {
      if (field.empty()) {
        json.Null();
      } else {
        json.Raw(field);
      }
    }
    json.EndArray();
  }
  json.EndArray().EndObject();
}

void WriteFrames(JsonWriter& json, const PageData& data, double pos_scale) {
  const ViewFrames& f = *data.frames;
  json.Key("frames").BeginObject().Key("count").Integer(static_cast<std::int64_t>(f.count()));
  json.Key("every").Integer(data.every);
  json.Key("first").Integer(f.times.empty() ? 0 : f.times.front());
  json.Key("times").BeginArray();
  for (Time t : f.times) json.Integer(t);
  json.EndArray().EndObject();
  json.Key("quant").BeginObject().Key("pos_scale").Number(pos_scale);
  json.Key("heading_steps").Integer(kHeadingSteps).EndObject();
}

void WriteGenealogy(JsonWriter& json, const PageData& data) {
  json.Key("genealogy").BeginObject().Key("extant").BeginArray();
  for (GenomeRow r : data.genealogy->FinalPopulation()) json.Integer(r);
  json.EndArray().Key("branches").BeginArray();
  for (GenomeRow r : data.branches->tops) json.Integer(r);
  json.EndArray().Key("newick").String(data.newick).EndObject();
}

void WriteHeader(JsonWriter& json, const PageData& data) {
  const World& world = *data.world;
  const ScenarioSpec& spec = world.spec();
  json.Key("format").Integer(1);
  json.Key("title").String(fmt::format("{}, seed {}", spec.name, data.header->seed));
  json.Key("scenario").String(spec.name);
  json.Key("seed").String(fmt::format("{}", data.header->seed));  // may exceed 2^53
  json.Key("engine_version").String(data.header->engine_version);
  json.Key("log").String(data.log_name);
  if (data.truncated.empty()) {
    json.Key("truncated").Null();
  } else {
    json.Key("truncated").String(data.truncated);
  }
  json.Key("time").BeginObject().Key("units_per_step").Integer(kStep);
  json.Key("lifetime_steps").Integer(spec.lifetime).Key("seconds_per_step").Null();
  json.Key("generations").Integer(spec.generations);
  json.Key("end_time").Integer(world.end_time());
  json.Key("asynchronous").Bool(spec.generation_mode == GenerationMode::kAsynchronous);
  json.EndObject();
}

// Compresses each blob and appends its script element; records its length in the metadata.
Result<Ok> AppendBlobs(const std::vector<PageBlob>& blobs, JsonWriter& json, std::string* scripts,
                       std::size_t* bytes) {
  for (const PageBlob& blob : blobs) {
    Result<std::vector<std::uint8_t>> gz = Gzip(blob.bytes, kGzipLevel);
    if (!gz) return Error{gz.error()};
    const std::string text = Base64(*gz);
    *bytes += text.size();
    *scripts += fmt::format("<script id=\"medea-blob-{}\" type=\"application/octet-stream\">",
                            blob.name);
    *scripts += text;
    *scripts += "</script>\n";
    json.Key(blob.name).BeginObject().Key("type").String(blob.type);
    json.Key("length").Integer(static_cast<std::int64_t>(blob.length)).EndObject();
  }
  return Ok{};
}

}  // namespace

Result<std::string> BuildPage(const PageData& data, std::string_view page_template,
                              PageSize* size) {
  const std::size_t marker = page_template.find(kPageDataMarker);
  if (marker == std::string_view::npos) {
    return Error{"the viewer's page template has no data marker (a build problem)"};
  }
  const World& world = *data.world;
  const ScenarioSpec& spec = world.spec();
  const double pos_scale = PositionScale(world);
  const std::vector<std::string> weight_names = WeightNames(spec.inputs, world.controller());
  const WeightBlob weights = QuantiseWeights(data.events->weights);

  JsonWriter json;
  json.BeginObject();
  WriteHeader(json, data);
  WriteWorld(json, data);
  WriteFrames(json, data, pos_scale);
  json.Key("weights").BeginObject().Key("count").Integer(world.controller().WeightCount());
  json.Key("scale").Number(weights.scale).Key("names");
  StringArray(json, weight_names);
  json.EndObject();
  json.Key("births").Integer(static_cast<std::int64_t>(data.events->births.size()));
  WriteGenealogy(json, data);
  WriteIndicators(json, *data.indicators);
  WriteClusters(json, data);
  WritePalette(json);

  PageSize sizes;
  std::string scripts;
  json.Key("blobs").BeginObject();
  Result<Ok> framed = AppendBlobs(FrameBlobs(data, pos_scale, spec.energy_max), json, &scripts,
                                  &sizes.frames);
  if (!framed) return Error{framed.error()};
  std::vector<PageBlob> genealogy = BirthBlobs(data);
  genealogy.push_back(weights.blob);
  if (!data.food_positions.empty()) {
    for (PageBlob& blob : FoodBlobs(data)) genealogy.push_back(std::move(blob));
  }
  if (data.clusters != nullptr) {
    for (PageBlob& blob : ClusterBlobs(data)) genealogy.push_back(std::move(blob));
  }
  Result<Ok> born = AppendBlobs(genealogy, json, &scripts, &sizes.genealogy);
  if (!born) return Error{born.error()};
  json.EndObject().EndObject();

  std::string page;
  page.reserve(page_template.size() + json.text().size() + scripts.size() + 128);
  page.append(page_template.substr(0, marker));
  page += "<script id=\"medea-meta\" type=\"application/json\">";
  page += json.text();
  page += "</script>\n";
  page += scripts;
  page.append(page_template.substr(marker + kPageDataMarker.size()));
  sizes.meta = json.text().size();
  sizes.template_bytes = page_template.size() - kPageDataMarker.size();
  sizes.total = page.size();
  if (size != nullptr) *size = sizes;
  return page;
}

}  // namespace medea
