// Lifetimes: generation ends (select and mutate, or become inactive), restarts, deaths by
// exhaustion and revivals (docs/model.md, "The algorithm: mEDEA" and "Deaths and revivals").
#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "engine/simulation.h"

namespace medea {
namespace {

// Keeps a weight in [-1, 1] by reflecting it at the bounds (repeatedly, for large steps).
double Reflect(double w) {
  // Far outside, fold in closed form first: reflection has period 4, and the loop below would
  // take |w| / 4 passes (forever once 2 - w rounds to -w). Ordinary mutations never get here,
  // so their results do not depend on this branch.
  if (!(std::fabs(w) <= 1e3)) {
    if (w != w) return 0.0;  // a NaN weight (from an infinite sigma) becomes neutral
    w = std::fmod(w + 1.0, 4.0);  // exact
    if (w < 0) w += 4.0;
    w -= 1.0;                     // now in [-1, 3)
  }
  for (;;) {
    if (w > 1.0) {
      w = 2.0 - w;
    } else if (w < -1.0) {
      w = -2.0 - w;
    } else {
      return w;
    }
  }
}

}  // namespace

void Simulation::HandleGenerationEnds(const std::vector<ScheduledEvent>& batch) {
  // Robots' generation ends do not interact (each draws from its own streams), so key order
  // (robot id) is as good as any; genome ids are assigned in that order.
  for (const ScheduledEvent& e : batch) {
    const RobotId id = e.entity;
    const std::uint32_t r = RowOf(id);
    if (e.token != state_.robots.epoch[id]) continue;  // the clock restarted since: a stale end
    adaptation_->EndPeriod(r, e.time);
    ScheduleRobot(e.time + std::int64_t{world_.spec().lifetime} * state_.robots.period[id],
                  EventRank::kGenerationEnd, id, state_.robots.epoch[id]);
  }
  if (state_.active_count == 0) CheckExtinction(batch.front().time);
}

void Simulation::SetActive(RobotId r, bool active) {
  if ((state_.robots.active[r] != 0) == active) return;
  state_.robots.active[r] = active ? 1 : 0;
  if (active) {
    ++state_.active_count;
  } else {
    --state_.active_count;
  }
}

void Simulation::ClearList(RobotId r) {
  state_.robots.lists[r].Clear();
  caches_.broadcast_filter().ListCleared(r);
}

void Simulation::EndLifetime(RobotId r, Time time) {
  Emit(LifetimeEvent{time, IdOf(r), state_.robots.active[r] ? state_.robots.genome[r] : kNoGenome,
                     state_.robots.active_steps[r], state_.coverage.visited(r), state_.robots.harvested[r],
                     state_.robots.consumed[r]});
  state_.robots.active_steps[r] = 0;
  state_.robots.harvested[r] = 0.0;
  state_.robots.consumed[r] = 0.0;
  state_.coverage.Clear(r);
  state_.coverage.Visit(r, state_.robots.position[r]);
}

void Simulation::EndGeneration(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  EndLifetime(r, time);
  GenomeList& list = state_.robots.lists[r];
  const bool was_active = state_.robots.active[r] != 0;
  const GenomeId ended = was_active ? state_.robots.genome[r] : kNoGenome;
  if (was_active) state_.robots.RememberAsPrevious(r);
  if (state_.robots.deaf[r]) {
    // The generation after a death (commons): from now on the robot listens.
    MEDEA_CHECK(list.empty());
    state_.robots.deaf[r] = 0;
    ++state_.robots.inactive_generations[r];
    Emit(InactiveEvent{time, IdOf(r), kNoGenome, state_.robots.inactive_generations[r]});
    return;
  }
  // An exhausted robot is refilled at the end of its generation (free_run_then_energy), or when
  // it finally has a genome to run (commons).
  if (state_.robots.needs_revival[r] && (spec.death == DeathRule::kWaitForGenome || !list.empty())) {
    Revive(r, time);
  }
  if (!list.empty()) {
    SelectionKind method = SelectionKind::kRandom;
    const std::size_t chosen = Select(r, &method);
    const GenomeCopy& parent = list.entry(chosen);
    const std::span<const double> parent_weights = list.weights(chosen);
    const std::span<double> child = state_.robots.NewWeights(r);
    RobotStream mutation_stream = state_.robots.Stream(RandomPurpose::kMutation, r);
    RandomStream& rng = *mutation_stream;
    if (options_.mutate) {
      for (std::size_t m = 0; m < child.size(); ++m) {
        const double w = parent_weights[m] + parent.sigma * rng.Normal();
        child[m] = spec.weight_bounds ? Reflect(w) : w;
      }
    } else {
      std::copy(parent_weights.begin(), parent_weights.end(), child.begin());
    }
    Emit(SelectionEvent{time, IdOf(r), ended, static_cast<std::uint32_t>(list.size()), parent.id, method});
    state_.robots.sigma[r] = parent.sigma;
    state_.robots.depth[r] = parent.depth + 1;
    SetActive(r, true);
    state_.robots.inactive_generations[r] = 0;
    EmitBirth(r, time, parent.id, BirthCause::kSelection);
  } else {
    state_.robots.inactive_generations[r] = was_active ? 0 : state_.robots.inactive_generations[r] + 1;
    SetActive(r, false);
    state_.robots.genome[r] = kNoGenome;
    Emit(InactiveEvent{time, IdOf(r), ended, state_.robots.inactive_generations[r]});
    const std::uint32_t restart_after = spec.restart_after_inactive_generations;
    if (restart_after > 0 && state_.robots.inactive_generations[r] >= restart_after) {
      Emit(RestartEvent{time, IdOf(r), state_.robots.inactive_generations[r]});
      state_.robots.inactive_generations[r] = 0;
      if (state_.robots.needs_revival[r]) Revive(r, time);
      GiveRandomGenome(r, time, BirthCause::kRestart);
    }
  }
  ClearList(r);
}

void Simulation::Die(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  Emit(DeathEvent{time, IdOf(r), state_.robots.genome[r]});
  // The genome it loses is its previous active genome, for kin tournament selection later.
  state_.robots.RememberAsPrevious(r);
  // The clock restarts at death (commons): the lifetime, with the genome it carried, ends now.
  if (spec.death == DeathRule::kDeafThenListen) EndLifetime(r, time);
  SetActive(r, false);
  state_.robots.genome[r] = kNoGenome;
  // Refilled at once (commons), keeping the level unspent until it revives, or at its revival.
  state_.robots.energy[r] = spec.refill == RefillRule::kAtDeath ? spec.energy_revival : 0.0;
  state_.robots.needs_revival[r] = 1;
  state_.robots.inactive_generations[r] = 0;
  if (spec.death == DeathRule::kDeafThenListen) {
    // Then one generation deaf, on the restarted clock.
    state_.robots.deaf[r] = 1;
    ClearList(r);
    const RobotId id = IdOf(r);
    ++state_.robots.epoch[id];
    ScheduleRobot(time + std::int64_t{spec.lifetime} * state_.robots.period[id],
                  EventRank::kGenerationEnd, id, state_.robots.epoch[id]);
  }
  if (state_.active_count == 0) CheckExtinction(time);
}

void Simulation::Revive(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  state_.robots.needs_revival[r] = 0;
  state_.robots.energy[r] = spec.energy_revival;
  // Maturity: the genomes it carries first stay its own, so revival alone spreads nothing.
  state_.robots.silent_steps[r] = spec.energy_maturity_steps;
  Emit(RevivalEvent{time, IdOf(r), state_.robots.energy[r]});
}

void Simulation::CheckExtinction(Time time) {
  if (state_.extinction_time >= 0 || state_.active_count != 0) return;
  if (world_.spec().restart_after_inactive_generations != 0) return;  // restarts can revive it
  // No robot broadcasts any more; robots still holding received genomes will run them.
  for (const GenomeList& list : state_.robots.lists) {
    if (!list.empty()) return;
  }
  state_.extinction_time = time;
  if (world_.spec().stop_at_extinction) {
    Emit(CheckpointEvent{time, StateDigest(), 0});
    state_.done = true;
  }
}

std::size_t Simulation::Select(RobotId r, SelectionKind* method) {
  const GenomeList& list = state_.robots.lists[r];
  RobotStream selection_stream = state_.robots.Stream(RandomPurpose::kSelection, r);
  RandomStream& rng = *selection_stream;
  const ScenarioSpec& spec = world_.spec();
  if (spec.selection == SelectionMethod::kRandom || !state_.robots.has_previous[r]) {
    *method = SelectionKind::kRandom;
    return static_cast<std::size_t>(rng.Below(list.size()));
  }
  // Kin tournament: K distinct entries by a partial Fisher-Yates shuffle; the closest to the
  // previous active genome wins, ties to the earlier drawn.
  *method = SelectionKind::kKinTournament;
  const std::size_t k = std::min<std::size_t>(spec.tournament_size, list.size());
  tournament_.resize(list.size());
  for (std::uint32_t i = 0; i < tournament_.size(); ++i) tournament_[i] = i;
  std::size_t best = 0;
  double best_distance = 0.0;
  const std::span<const double> previous = state_.robots.PreviousWeights(r);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = i + static_cast<std::size_t>(rng.Below(list.size() - i));
    std::swap(tournament_[i], tournament_[j]);
    const std::span<const double> w = list.weights(tournament_[i]);
    double d = 0.0;
    for (std::size_t m = 0; m < w.size(); ++m) d += (w[m] - previous[m]) * (w[m] - previous[m]);
    if (i == 0 || d < best_distance) {
      best = tournament_[i];
      best_distance = d;
    }
  }
  return best;
}

void Simulation::GiveRandomGenome(RobotId r, Time time, BirthCause cause) {
  RobotStream genome_stream = state_.robots.Stream(RandomPurpose::kInitialGenome, r);
  RandomStream& rng = *genome_stream;
  for (double& w : state_.robots.NewWeights(r)) w = rng.Uniform(-1.0, 1.0);
  state_.robots.sigma[r] = world_.spec().sigma_initial;
  state_.robots.depth[r] = 0;
  SetActive(r, true);
  EmitBirth(r, time, kNoGenome, cause);
}

void Simulation::EmitBirth(RobotId r, Time time, GenomeId parent, BirthCause cause) {
  state_.robots.genome[r] = state_.next_genome_id++;
  if (sink_ == nullptr) return;
  const std::span<const double> w = state_.robots.Weights(r);
  Emit(BirthEvent{time, IdOf(r), state_.robots.genome[r], parent, state_.robots.depth[r], state_.robots.sigma[r], cause,
                  std::vector<double>(w.begin(), w.end())});
}

}  // namespace medea
