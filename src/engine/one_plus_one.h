// (1+1)-ONLINE and (1+1)-RESTART-ONLINE (docs/model.md, "The (1+1) algorithms"): each robot
// evolves alone, without radio. It keeps a champion and its fitness; each evaluation (a period of
// one_plus_one.evaluation_steps steps) runs either the champion again, with probability
// p_reevaluate, overwriting its fitness, or a challenger, the champion plus N(0, sigma) noise,
// which replaces the champion if it does better. sigma falls to sigma_min with each new champion
// and doubles, up to sigma_max, after each failed challenger. RESTART-ONLINE restarts from a
// random champion when a re-evaluation is due and the champion has had max_reevaluations.
//
// Fitness (exploration): the sum over the evaluation's steps after the first recovery_steps of
// |translation| x (1 - |rotation|) x (the smallest proximity reading), from the controller's
// outputs (after tanh, so each term is in [0, 1]) and inputs of the step.
//
// Births: the first champion is of cause kInitial, a restart's of kRestart (both without
// parent), a challenger of kSelection with the champion as its parent, so that the genealogy
// reads a (1+1) run as it reads a mEDEA one. A re-evaluation runs the champion again: no birth.
//
// Draws: the re-evaluation coin, the challengers' noise and the random genomes come from three
// per-robot streams of their own (kReevaluationCoin, kChallengerMutation, kOnePlusOneGenome).
#pragma once

#include <cstddef>

#include "engine/adaptation.h"

namespace medea {

class OnePlusOne final : public Adaptation {
 public:
  explicit OnePlusOne(AdaptationHost* host);
  void Prepare() override;
  void Start(RobotId r) override;
  bool ObservesSteps() const override { return true; }
  void ObserveStep(RobotId r, const double* inputs, const double* outputs) override;
  void EndPeriod(RobotId r, Time time) override;

 private:
  // Chooses and loads what the next evaluation runs (after any restarts it calls for).
  void StartEvaluation(RobotId r, Time time);
  void RunChampionAgain(RobotId r);
  void BearChallenger(RobotId r, Time time);
  void Restart(RobotId r, Time time);
  // A random champion (weights N(0, sigma_initial), clamped), with fitness 0.
  void RandomChampion(RobotId r, Time time, BirthCause cause);
  // The evaluation that ends was a challenger's: it wins or sigma grows.
  void JudgeChallenger(RobotId r, Time time, double fitness);
  double Bounded(double w) const;

  AdaptationHost* host_;
  const OnePlusOneSpec& spec_;
  bool restarts_;
  std::size_t proximity_column_ = 0;  // where the proximity readings start in the inputs
};

}  // namespace medea
