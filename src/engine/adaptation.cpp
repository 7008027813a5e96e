#include "engine/adaptation.h"

#include "engine/medea_adaptation.h"
#include "engine/one_plus_one.h"

namespace medea {

std::unique_ptr<Adaptation> MakeAdaptation(const World& world, Simulation* sim,
                                           AdaptationHost* host) {
  if (world.spec().algorithm == AlgorithmKind::kMedea) {
    return std::make_unique<MedeaAdaptation>(sim);
  }
  return std::make_unique<OnePlusOne>(host);
}

}  // namespace medea
