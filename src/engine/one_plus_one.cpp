#include "engine/one_plus_one.h"

#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "engine/controller.h"

namespace medea {

OnePlusOne::OnePlusOne(AdaptationHost* host)
    : host_(host),
      spec_(host->compiled_world().spec().one_plus_one),
      restarts_(host->compiled_world().spec().algorithm == AlgorithmKind::kOnePlusOneRestartOnline) {
  const ScenarioSpec& spec = host->compiled_world().spec();
  bool found = false;
  for (InputGroup group : spec.inputs) {
    if (group == InputGroup::kProximity) {
      found = true;
      break;
    }
    proximity_column_ += InputGroupWidth(group);
  }
  MEDEA_CHECK(found);  // the parser requires the proximity input of a (1+1) scenario
}

void OnePlusOne::Prepare() {
  ModelState& state = host_->model();
  OnePlusOneTable& o = state.one_plus_one;
  o.Resize(state.robots.count, state.robots.weight_count);
  const std::uint64_t seed = host_->seed();
  for (std::uint32_t r = 0; r < o.count; ++r) {
    const RobotId id = state.robots.IdOf(r);
    o.choice_rng[r] = RandomStream(seed, RandomPurpose::kReevaluationCoin, id);
    o.mutation_rng[r] = RandomStream(seed, RandomPurpose::kChallengerMutation, id);
    o.genome_rng[r] = RandomStream(seed, RandomPurpose::kOnePlusOneGenome, id);
  }
}

double OnePlusOne::Bounded(double w) const {
  if (w != w) return 0.0;  // a NaN weight (from an infinite sigma) becomes neutral
  return std::clamp(w, -spec_.weight_bound, spec_.weight_bound);
}

void OnePlusOne::Start(RobotId r) {
  host_->model().robots.sigma[r] = spec_.sigma_initial;
  RandomChampion(r, 0, BirthCause::kInitial);
  StartEvaluation(r, 0);
}

void OnePlusOne::RandomChampion(RobotId r, Time time, BirthCause cause) {
  ModelState& state = host_->model();
  RobotTable& robots = state.robots;
  OnePlusOneTable& o = state.one_plus_one;
  RandomStream& rng = o.genome_rng[r];
  for (double& w : robots.NewWeights(r)) w = Bounded(spec_.sigma_initial * rng.Normal());
  robots.depth[r] = 0;
  host_->SetActive(r, true);
  host_->EmitBirth(r, time, kNoGenome, cause);
  const std::span<const double> weights = robots.Weights(r);
  std::copy(weights.begin(), weights.end(), o.ChampionWeights(r).begin());
  o.champion[r] = robots.genome[r];
  o.champion_depth[r] = 0;
  o.champion_fitness[r] = 0.0;
  o.reevaluations[r] = 0;
}

// Algorithm 1's loop body up to run_and_evaluate. A restart runs nothing, so the same moment
// goes on to the next iteration; the restart's random challenger is never run (the next
// challenger is drawn from the new champion), so it is not drawn.
void OnePlusOne::StartEvaluation(RobotId r, Time time) {
  OnePlusOneTable& o = host_->model().one_plus_one;
  o.fitness[r] = 0.0;
  for (;;) {
    if (o.choice_rng[r].Uniform01() < spec_.p_reevaluate) {
      if (restarts_ && o.reevaluations[r] >= spec_.max_reevaluations) {
        Restart(r, time);
        continue;
      }
      ++o.reevaluations[r];
      RunChampionAgain(r);
      return;
    }
    BearChallenger(r, time);
    return;
  }
}

void OnePlusOne::RunChampionAgain(RobotId r) {
  ModelState& state = host_->model();
  OnePlusOneTable& o = state.one_plus_one;
  const std::span<const double> champion = o.ChampionWeights(r);
  state.robots.SetWeights(r, champion);
  state.robots.genome[r] = o.champion[r];
  state.robots.depth[r] = o.champion_depth[r];
  o.evaluating_champion[r] = 1;
}

void OnePlusOne::BearChallenger(RobotId r, Time time) {
  ModelState& state = host_->model();
  RobotTable& robots = state.robots;
  OnePlusOneTable& o = state.one_plus_one;
  const std::span<const double> champion = o.ChampionWeights(r);
  const std::span<double> child = robots.NewWeights(r);
  const double sigma = robots.sigma[r];
  RandomStream& rng = o.mutation_rng[r];
  for (std::size_t m = 0; m < child.size(); ++m) child[m] = Bounded(champion[m] + sigma * rng.Normal());
  robots.depth[r] = o.champion_depth[r] + 1;
  o.evaluating_champion[r] = 0;
  host_->EmitBirth(r, time, o.champion[r], BirthCause::kSelection);
}

void OnePlusOne::Restart(RobotId r, Time time) {
  host_->Emit(RestartEvent{time, host_->model().robots.IdOf(r), 0});
  host_->model().robots.sigma[r] = spec_.sigma_min;
  RandomChampion(r, time, BirthCause::kRestart);
}

void OnePlusOne::ObserveStep(RobotId r, const double* inputs, const double* outputs) {
  ModelState& state = host_->model();
  if (state.robots.active_steps[r] < spec_.recovery_steps) return;  // recovery: free of charge
  const double* proximity = inputs + proximity_column_;
  double nearest = proximity[0];
  for (int i = 1; i < kProximityRays; ++i) nearest = std::min(nearest, proximity[i]);
  const double translation = std::fabs(outputs[0]);
  const double rotation = std::fabs(outputs[1]);
  state.one_plus_one.fitness[r] += translation * (1.0 - rotation) * nearest;
}

void OnePlusOne::EndPeriod(RobotId r, Time time) {
  ModelState& state = host_->model();
  OnePlusOneTable& o = state.one_plus_one;
  host_->EndLifetime(r, time);
  const double fitness = o.fitness[r];
  const bool champion = o.evaluating_champion[r] != 0;
  host_->Emit(EvaluationEvent{time, state.robots.IdOf(r), state.robots.genome[r],
                              champion ? EvaluationRole::kChampion : EvaluationRole::kChallenger,
                              fitness, o.reevaluations[r]});
  if (champion) {
    o.champion_fitness[r] = fitness;  // overwritten, not averaged
  } else {
    JudgeChallenger(r, time, fitness);
  }
  StartEvaluation(r, time);
}

void OnePlusOne::JudgeChallenger(RobotId r, Time time, double fitness) {
  ModelState& state = host_->model();
  RobotTable& robots = state.robots;
  OnePlusOneTable& o = state.one_plus_one;
  if (!(fitness > o.champion_fitness[r])) {
    robots.sigma[r] = std::min(robots.sigma[r] * 2.0, spec_.sigma_max);
    return;
  }
  host_->Emit(ChampionEvent{time, robots.IdOf(r), robots.genome[r], o.champion[r], fitness});
  const std::span<const double> weights = robots.Weights(r);
  std::copy(weights.begin(), weights.end(), o.ChampionWeights(r).begin());
  o.champion[r] = robots.genome[r];
  o.champion_depth[r] = robots.depth[r];
  o.champion_fitness[r] = fitness;
  robots.sigma[r] = spec_.sigma_min;
  o.reevaluations[r] = 0;
}

}  // namespace medea
