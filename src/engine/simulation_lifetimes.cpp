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
    const RobotId r = e.entity;
    if (e.token != robots_.epoch[r]) continue;  // the clock restarted since: a stale end
    EndGeneration(r, e.time);
    Schedule(e.time + std::int64_t{world_.spec().lifetime} * robots_.period[r],
             EventRank::kGenerationEnd, r, robots_.epoch[r]);
  }
  if (active_count_ == 0) CheckExtinction(batch.front().time);
}

void Simulation::SetActive(RobotId r, bool active) {
  if ((robots_.active[r] != 0) == active) return;
  robots_.active[r] = active ? 1 : 0;
  if (active) {
    ++active_count_;
  } else {
    --active_count_;
  }
}

void Simulation::ClearList(RobotId r) {
  robots_.lists[r].Clear();
  if (!heard_.empty()) {
    // The receiver's column: rare (once per lifetime), so the strided writes do not matter.
    for (std::size_t sender = 0; sender < robots_.count; ++sender) {
      heard_[sender * robots_.count + r] = kNoGenome;
    }
  }
}

void Simulation::EndLifetime(RobotId r, Time time) {
  Emit(LifetimeEvent{time, r, robots_.active[r] ? robots_.genome[r] : kNoGenome,
                     robots_.active_steps[r], coverage_.visited(r), robots_.harvested[r],
                     robots_.consumed[r]});
  robots_.active_steps[r] = 0;
  robots_.harvested[r] = 0.0;
  robots_.consumed[r] = 0.0;
  coverage_.Clear(r);
  coverage_.Visit(r, robots_.position[r]);
}

void Simulation::EndGeneration(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  EndLifetime(r, time);
  GenomeList& list = robots_.lists[r];
  const bool was_active = robots_.active[r] != 0;
  const GenomeId ended = was_active ? robots_.genome[r] : kNoGenome;
  if (was_active) {
    std::span<const double> w = robots_.Weights(r);
    std::copy(w.begin(), w.end(), robots_.PreviousWeights(r).begin());
    robots_.has_previous[r] = 1;
  }
  if (robots_.deaf[r]) {
    // The generation after a death (commons): from now on the robot listens.
    MEDEA_CHECK(list.empty());
    robots_.deaf[r] = 0;
    ++robots_.inactive_generations[r];
    Emit(InactiveEvent{time, r, kNoGenome, robots_.inactive_generations[r]});
    return;
  }
  // An exhausted robot is refilled at the end of its generation (free_run_then_energy), or when
  // it finally has a genome to run (commons).
  if (robots_.needs_revival[r] && (spec.death == DeathRule::kWaitForGenome || !list.empty())) {
    Revive(r, time);
  }
  if (!list.empty()) {
    SelectionKind method = SelectionKind::kRandom;
    const std::size_t chosen = Select(r, &method);
    const GenomeCopy& parent = list.entry(chosen);
    const std::span<const double> parent_weights = list.weights(chosen);
    std::span<double> child = robots_.Weights(r);
    RandomStream& rng = robots_.mutation_rng[r];
    if (options_.mutate) {
      for (std::size_t m = 0; m < child.size(); ++m) {
        const double w = parent_weights[m] + parent.sigma * rng.Normal();
        child[m] = spec.weight_bounds ? Reflect(w) : w;
      }
    } else {
      std::copy(parent_weights.begin(), parent_weights.end(), child.begin());
    }
    Emit(SelectionEvent{time, r, ended, static_cast<std::uint32_t>(list.size()), parent.id, method});
    robots_.sigma[r] = parent.sigma;
    robots_.depth[r] = parent.depth + 1;
    SetActive(r, true);
    robots_.inactive_generations[r] = 0;
    EmitBirth(r, time, parent.id, BirthCause::kSelection);
  } else {
    robots_.inactive_generations[r] = was_active ? 0 : robots_.inactive_generations[r] + 1;
    SetActive(r, false);
    robots_.genome[r] = kNoGenome;
    Emit(InactiveEvent{time, r, ended, robots_.inactive_generations[r]});
    const std::uint32_t restart_after = spec.restart_after_inactive_generations;
    if (restart_after > 0 && robots_.inactive_generations[r] >= restart_after) {
      Emit(RestartEvent{time, r, robots_.inactive_generations[r]});
      robots_.inactive_generations[r] = 0;
      if (robots_.needs_revival[r]) Revive(r, time);
      GiveRandomGenome(r, time, BirthCause::kRestart);
    }
  }
  ClearList(r);
}

void Simulation::Die(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  Emit(DeathEvent{time, r, robots_.genome[r]});
  // The genome it loses is its previous active genome, for kin tournament selection later.
  std::span<const double> w = robots_.Weights(r);
  std::copy(w.begin(), w.end(), robots_.PreviousWeights(r).begin());
  robots_.has_previous[r] = 1;
  // The clock restarts at death (commons): the lifetime, with the genome it carried, ends now.
  if (spec.death == DeathRule::kDeafThenListen) EndLifetime(r, time);
  SetActive(r, false);
  robots_.genome[r] = kNoGenome;
  // Refilled at once (commons), keeping the level unspent until it revives, or at its revival.
  robots_.energy[r] = spec.refill == RefillRule::kAtDeath ? spec.energy_revival : 0.0;
  robots_.needs_revival[r] = 1;
  robots_.inactive_generations[r] = 0;
  if (spec.death == DeathRule::kDeafThenListen) {
    // Then one generation deaf, on the restarted clock.
    robots_.deaf[r] = 1;
    ClearList(r);
    ++robots_.epoch[r];
    Schedule(time + std::int64_t{spec.lifetime} * robots_.period[r], EventRank::kGenerationEnd, r,
             robots_.epoch[r]);
  }
  if (active_count_ == 0) CheckExtinction(time);
}

void Simulation::Revive(RobotId r, Time time) {
  const ScenarioSpec& spec = world_.spec();
  robots_.needs_revival[r] = 0;
  robots_.energy[r] = spec.energy_revival;
  // Maturity: the genomes it carries first stay its own, so revival alone spreads nothing.
  robots_.silent_steps[r] = spec.energy_maturity_steps;
  Emit(RevivalEvent{time, r, robots_.energy[r]});
}

void Simulation::CheckExtinction(Time time) {
  if (extinction_time_ >= 0 || active_count_ != 0) return;
  if (world_.spec().restart_after_inactive_generations != 0) return;  // restarts can revive it
  // No robot broadcasts any more; robots still holding received genomes will run them.
  for (const GenomeList& list : robots_.lists) {
    if (!list.empty()) return;
  }
  extinction_time_ = time;
  if (world_.spec().stop_at_extinction) {
    Emit(CheckpointEvent{time, StateDigest(), 0});
    done_ = true;
  }
}

std::size_t Simulation::Select(RobotId r, SelectionKind* method) {
  const GenomeList& list = robots_.lists[r];
  RandomStream& rng = robots_.selection_rng[r];
  const ScenarioSpec& spec = world_.spec();
  if (spec.selection == SelectionMethod::kRandom || !robots_.has_previous[r]) {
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
  const std::span<const double> previous = robots_.PreviousWeights(r);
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
  RandomStream& rng = robots_.genome_rng[r];
  for (double& w : robots_.Weights(r)) w = rng.Uniform(-1.0, 1.0);
  robots_.sigma[r] = world_.spec().sigma_initial;
  robots_.depth[r] = 0;
  SetActive(r, true);
  EmitBirth(r, time, kNoGenome, cause);
}

void Simulation::EmitBirth(RobotId r, Time time, GenomeId parent, BirthCause cause) {
  robots_.genome[r] = next_genome_id_++;
  if (sink_ == nullptr) return;
  const std::span<const double> w = robots_.Weights(r);
  Emit(BirthEvent{time, r, robots_.genome[r], parent, robots_.depth[r], robots_.sigma[r], cause,
                  std::vector<double>(w.begin(), w.end())});
}

}  // namespace medea
