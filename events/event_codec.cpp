#include "events/event_codec.h"

#include <fmt/format.h>

#include <type_traits>

namespace medea {
namespace {

// The schema's union ordinals equal the variant indices (events/medea_log.capnp); a change to
// either list that breaks this is caught here at compile time.
static_assert(static_cast<int>(schema::Event::BIRTH) == 0);
static_assert(static_cast<int>(schema::Event::POSE) == 10);
static_assert(static_cast<int>(schema::Event::LIFETIME) == kEventKindCount - 1);

template <typename E, typename S>
S ToSchemaEnum(E value) {
  return static_cast<S>(static_cast<std::uint16_t>(value));
}

// Reads a schema enum into ours; false if the value is beyond `last` (damage, or a value added
// by a newer writer that this build cannot represent).
template <typename E, typename S>
bool FromSchemaEnum(S value, E last, E* out) {
  const auto raw = static_cast<std::uint16_t>(value);
  if (raw > static_cast<std::uint16_t>(last)) return false;
  *out = static_cast<E>(raw);
  return true;
}

kj::StringPtr AsText(const std::string& s) { return kj::StringPtr(s.c_str(), s.size()); }

std::string FromText(capnp::Text::Reader text) { return std::string(text.begin(), text.size()); }

void EncodeEvent(const Event& event, schema::Event::Builder out) {
  std::visit(
      [&out](const auto& e) {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, BirthEvent>) {
          auto b = out.initBirth();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setGenome(e.genome);
          b.setParent(e.parent);
          b.setDepth(e.depth);
          b.setSigma(e.sigma);
          b.setCause(ToSchemaEnum<BirthCause, schema::BirthCause>(e.cause));
          auto w = b.initWeights(static_cast<unsigned>(e.weights.size()));
          for (unsigned i = 0; i < e.weights.size(); ++i) w.set(i, e.weights[i]);
        } else if constexpr (std::is_same_v<T, ReceptionEvent>) {
          auto b = out.initReception();
          b.setTime(e.time);
          b.setReceiver(e.receiver);
          b.setSender(e.sender);
          b.setGenome(e.genome);
          b.setSigma(e.sigma);
        } else if constexpr (std::is_same_v<T, SelectionEvent>) {
          auto b = out.initSelection();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setEndedGenome(e.ended_genome);
          b.setCandidates(e.candidates);
          b.setChosen(e.chosen);
          b.setMethod(ToSchemaEnum<SelectionKind, schema::SelectionKind>(e.method));
        } else if constexpr (std::is_same_v<T, InactiveEvent>) {
          auto b = out.initInactive();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setEndedGenome(e.ended_genome);
          b.setInactiveGenerations(e.inactive_generations);
        } else if constexpr (std::is_same_v<T, RestartEvent>) {
          auto b = out.initRestart();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setInactiveGenerations(e.inactive_generations);
        } else if constexpr (std::is_same_v<T, DeathEvent>) {
          auto b = out.initDeath();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setGenome(e.genome);
        } else if constexpr (std::is_same_v<T, RevivalEvent>) {
          auto b = out.initRevival();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setEnergy(e.energy);
        } else if constexpr (std::is_same_v<T, HarvestEvent>) {
          auto b = out.initHarvest();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setItem(e.item);
          b.setAmount(e.amount);
          b.setGained(e.gained);
          b.setAltruismCost(e.altruism_cost);
          b.setRegrowAt(e.regrow_at);
        } else if constexpr (std::is_same_v<T, EnvironmentChangeEvent>) {
          auto b = out.initEnvironmentChange();
          b.setTime(e.time);
          b.setKind(ToSchemaEnum<EnvironmentChangeKind, schema::EnvironmentChangeKind>(e.kind));
          b.setValue(e.value);
        } else if constexpr (std::is_same_v<T, CheckpointEvent>) {
          auto b = out.initCheckpoint();
          b.setTime(e.time);
          b.setDigest(e.digest);
          b.setActiveRobots(e.active_robots);
        } else if constexpr (std::is_same_v<T, PoseEvent>) {
          auto b = out.initPose();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setX(e.x);
          b.setY(e.y);
          b.setHeading(e.heading);
        } else if constexpr (std::is_same_v<T, LifetimeEvent>) {
          auto b = out.initLifetime();
          b.setTime(e.time);
          b.setRobot(e.robot);
          b.setGenome(e.genome);
          b.setActiveSteps(e.active_steps);
          b.setCellsVisited(e.cells_visited);
          b.setEnergyHarvested(e.energy_harvested);
          b.setEnergyConsumed(e.energy_consumed);
        } else {
          static_assert(sizeof(T) == 0, "an event kind without an encoder");
        }
      },
      event);
}

// Decodes one event; returns false with *error set for a bad enum value. A kind unknown to
// this build returns true with *known false.
bool DecodeEvent(schema::Event::Reader in, Event* out, bool* known, std::string* error) {
  *known = true;
  switch (in.which()) {
    case schema::Event::BIRTH: {
      auto b = in.getBirth();
      BirthEvent e;
      e.time = b.getTime();
      e.robot = b.getRobot();
      e.genome = b.getGenome();
      e.parent = b.getParent();
      e.depth = b.getDepth();
      e.sigma = b.getSigma();
      if (!FromSchemaEnum(b.getCause(), BirthCause::kInjected, &e.cause)) {
        *error = fmt::format("unknown birth cause {}", static_cast<unsigned>(b.getCause()));
        return false;
      }
      auto w = b.getWeights();
      e.weights.resize(w.size());
      for (unsigned i = 0; i < w.size(); ++i) e.weights[i] = w[i];
      *out = std::move(e);
      return true;
    }
    case schema::Event::RECEPTION: {
      auto b = in.getReception();
      *out = ReceptionEvent{b.getTime(), b.getReceiver(), b.getSender(), b.getGenome(),
                            b.getSigma()};
      return true;
    }
    case schema::Event::SELECTION: {
      auto b = in.getSelection();
      SelectionEvent e{b.getTime(), b.getRobot(), b.getEndedGenome(), b.getCandidates(),
                       b.getChosen()};
      if (!FromSchemaEnum(b.getMethod(), SelectionKind::kKinTournament, &e.method)) {
        *error = fmt::format("unknown selection method {}", static_cast<unsigned>(b.getMethod()));
        return false;
      }
      *out = e;
      return true;
    }
    case schema::Event::INACTIVE: {
      auto b = in.getInactive();
      *out = InactiveEvent{b.getTime(), b.getRobot(), b.getEndedGenome(),
                           b.getInactiveGenerations()};
      return true;
    }
    case schema::Event::RESTART: {
      auto b = in.getRestart();
      *out = RestartEvent{b.getTime(), b.getRobot(), b.getInactiveGenerations()};
      return true;
    }
    case schema::Event::DEATH: {
      auto b = in.getDeath();
      *out = DeathEvent{b.getTime(), b.getRobot(), b.getGenome()};
      return true;
    }
    case schema::Event::REVIVAL: {
      auto b = in.getRevival();
      *out = RevivalEvent{b.getTime(), b.getRobot(), b.getEnergy()};
      return true;
    }
    case schema::Event::HARVEST: {
      auto b = in.getHarvest();
      *out = HarvestEvent{b.getTime(),   b.getRobot(),        b.getItem(),    b.getAmount(),
                          b.getGained(), b.getAltruismCost(), b.getRegrowAt()};
      return true;
    }
    case schema::Event::ENVIRONMENT_CHANGE: {
      auto b = in.getEnvironmentChange();
      EnvironmentChangeEvent e;
      e.time = b.getTime();
      e.value = b.getValue();
      if (!FromSchemaEnum(b.getKind(), EnvironmentChangeKind::kPressure, &e.kind)) {
        *error = fmt::format("unknown environment change kind {}",
                             static_cast<unsigned>(b.getKind()));
        return false;
      }
      *out = e;
      return true;
    }
    case schema::Event::CHECKPOINT: {
      auto b = in.getCheckpoint();
      *out = CheckpointEvent{b.getTime(), b.getDigest(), b.getActiveRobots()};
      return true;
    }
    case schema::Event::POSE: {
      auto b = in.getPose();
      *out = PoseEvent{b.getTime(), b.getRobot(), b.getX(), b.getY(), b.getHeading()};
      return true;
    }
    case schema::Event::LIFETIME: {
      auto b = in.getLifetime();
      *out = LifetimeEvent{b.getTime(),        b.getRobot(),           b.getGenome(),
                           b.getActiveSteps(), b.getCellsVisited(),    b.getEnergyHarvested(),
                           b.getEnergyConsumed()};
      return true;
    }
  }
  *known = false;
  return true;
}

}  // namespace

std::size_t EventWordsBound(const Event& event) {
  // List element (1 data word for the discriminant + 1 pointer) + the kind's struct (at most
  // 7 words today; 8 leaves room) + the weights list body.
  std::size_t words = 2 + 8;
  if (const auto* birth = std::get_if<BirthEvent>(&event)) words += birth->weights.size();
  return words;
}

void EncodeEventFrame(std::span<const Event> events, schema::EventFrame::Builder frame) {
  auto list = frame.initEvents(static_cast<unsigned>(events.size()));
  for (unsigned i = 0; i < events.size(); ++i) EncodeEvent(events[i], list[i]);
}

std::string DecodeEventFrame(schema::EventFrame::Reader frame, std::uint32_t expected_count,
                             bool skip_unknown_kinds, std::vector<Event>* events,
                             std::uint64_t* skipped) {
  auto list = frame.getEvents();
  if (list.size() != expected_count) {
    return fmt::format("the frame header counts {} events, the frame holds {}", expected_count,
                       list.size());
  }
  events->reserve(events->size() + list.size());
  for (unsigned i = 0; i < list.size(); ++i) {
    Event event;
    bool known = true;
    std::string error;
    if (!DecodeEvent(list[i], &event, &known, &error)) {
      return fmt::format("event {} of the frame: {}", i, error);
    }
    if (!known) {
      if (!skip_unknown_kinds) {
        return fmt::format("event {} of the frame has unknown kind {}", i,
                           static_cast<unsigned>(list[i].which()));
      }
      ++*skipped;
      continue;
    }
    events->push_back(std::move(event));
  }
  return {};
}

void EncodeHeader(const LogHeader& header, schema::Header::Builder body) {
  body.setEngineVersion(AsText(header.engine_version));
  body.setScenarioText(AsText(header.scenario_text));
  body.setScenarioHash(header.scenario_hash);
  body.setSeed(header.seed);
  body.setPoseEvery(header.pose_every);
  body.setProvenance(AsText(header.provenance));
  body.setParentLogHash(header.parent_log_hash);
  body.setBranchTime(header.branch_time);
  body.setBranchGeneration(header.branch_generation);
}

void DecodeHeader(schema::Header::Reader body, LogHeader* header) {
  header->engine_version = FromText(body.getEngineVersion());
  header->scenario_text = FromText(body.getScenarioText());
  header->scenario_hash = body.getScenarioHash();
  header->seed = body.getSeed();
  header->pose_every = body.getPoseEvery();
  header->provenance = FromText(body.getProvenance());
  header->parent_log_hash = body.getParentLogHash();
  header->branch_time = body.getBranchTime();
  header->branch_generation = body.getBranchGeneration();
}

}  // namespace medea
