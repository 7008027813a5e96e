#include "engine/medea_adaptation.h"

#include "engine/simulation.h"

namespace medea {

void MedeaAdaptation::Start(RobotId r) { sim_->GiveRandomGenome(r, 0, BirthCause::kInitial); }

void MedeaAdaptation::EndPeriod(RobotId r, Time time) { sim_->EndGeneration(r, time); }

}  // namespace medea
