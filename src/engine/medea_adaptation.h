// mEDEA as an Adaptation (docs/model.md, "The algorithm: mEDEA"): at the end of each generation
// a robot selects one of the genomes it received and mutates it, or becomes inactive. Its rules
// are intertwined with the radio, the genome lists and the energy, so they stay in the
// simulation (simulation_lifetimes.cpp); this class is their entry point.
#pragma once

#include "engine/adaptation.h"

namespace medea {

class MedeaAdaptation final : public Adaptation {
 public:
  explicit MedeaAdaptation(Simulation* sim) : sim_(sim) {}
  void Start(RobotId r) override;
  void EndPeriod(RobotId r, Time time) override;

 private:
  Simulation* sim_;
};

}  // namespace medea
