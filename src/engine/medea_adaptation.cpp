#include "engine/medea_adaptation.h"

#include "engine/one_plus_one.h"
#include "engine/simulation.h"

namespace medea {

void MedeaAdaptation::Start(RobotId r) { sim_->GiveRandomGenome(r, 0, BirthCause::kInitial); }

void MedeaAdaptation::EndPeriod(RobotId r, Time time) { sim_->EndGeneration(r, time); }

std::unique_ptr<Adaptation> MakeAdaptation(const World& world, Simulation* sim,
                                           AdaptationHost* host) {
  if (world.spec().algorithm == AlgorithmKind::kMedea) {
    return std::make_unique<MedeaAdaptation>(sim);
  }
  return std::make_unique<OnePlusOne>(host);
}

}  // namespace medea
