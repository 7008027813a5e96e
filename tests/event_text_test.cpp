// The text form of events is what golden files hold: pinned here, one line per kind.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "replay/event_text.h"

namespace medea {

TEST_CASE("FormatEvent prints every kind in its pinned form", "[text]") {
  CHECK(FormatEvent(BirthEvent{12000, 3, 105, 42, 2, 0.135, BirthCause::kSelection,
                               {0.5, -0.25, 1e-300, -0.0}}) ==
        "t=12000 birth robot=3 genome=105 parent=42 depth=2 cause=selection sigma=0.135 "
        "weights=[0.5,-0.25,1e-300,-0]");
  CHECK(FormatEvent(BirthEvent{0, 0, 7, kNoGenome, 0, 0.1, BirthCause::kInitial, {}}) ==
        "t=0 birth robot=0 genome=7 parent=none depth=0 cause=initial sigma=0.1 weights=[]");
  CHECK(FormatEvent(BirthEvent{5, 1, 8, kNoGenome, 0, 0.1, BirthCause::kRestart, {1}}) ==
        "t=5 birth robot=1 genome=8 parent=none depth=0 cause=restart sigma=0.1 weights=[1]");
  CHECK(FormatEvent(BirthEvent{5, 1, 9, 3, 4, 0.1, BirthCause::kInjected, {}}) ==
        "t=5 birth robot=1 genome=9 parent=3 depth=4 cause=injected sigma=0.1 weights=[]");
  CHECK(FormatEvent(ReceptionEvent{13000, 4, 3, 105, 0.1}) ==
        "t=13000 reception receiver=4 sender=3 genome=105 sigma=0.1");
  CHECK(FormatEvent(SelectionEvent{400000, 3, kNoGenome, 17, 99, SelectionKind::kKinTournament}) ==
        "t=400000 selection robot=3 ended_genome=none candidates=17 chosen=99 "
        "method=kin_tournament");
  CHECK(FormatEvent(SelectionEvent{400000, 4, 12, 1, 105, SelectionKind::kRandom}) ==
        "t=400000 selection robot=4 ended_genome=12 candidates=1 chosen=105 method=random");
  CHECK(FormatEvent(InactiveEvent{800000, 5, 77, 4}) ==
        "t=800000 inactive robot=5 ended_genome=77 inactive_generations=4");
  CHECK(FormatEvent(RestartEvent{1200000, 5, 5}) ==
        "t=1200000 restart robot=5 inactive_generations=5");
  CHECK(FormatEvent(DeathEvent{1300000, 8, 120}) == "t=1300000 death robot=8 genome=120");
  CHECK(FormatEvent(RevivalEvent{1700000, 8, 500.0}) == "t=1700000 revival robot=8 energy=500");
  CHECK(FormatEvent(HarvestEvent{1800000, 9, 1999, 37.5, 12.25, 0.0, 2200000}) ==
        "t=1800000 harvest robot=9 item=1999 amount=37.5 gained=12.25 altruism_cost=0 "
        "regrow_at=2200000");
  CHECK(FormatEvent(EnvironmentChangeEvent{2000000, EnvironmentChangeKind::kSunMove, 1.0}) ==
        "t=2000000 environment kind=sun_move value=1");
  CHECK(FormatEvent(EnvironmentChangeEvent{1, EnvironmentChangeKind::kSetupSwitch, 2.0}) ==
        "t=1 environment kind=setup_switch value=2");
  CHECK(FormatEvent(EnvironmentChangeEvent{1, EnvironmentChangeKind::kPressure, 105.0}) ==
        "t=1 environment kind=pressure value=105");
  CHECK(FormatEvent(CheckpointEvent{2400000, 0xDEADBEEFull, 100}) ==
        "t=2400000 checkpoint digest=0x00000000deadbeef active_robots=100");
  CHECK(FormatEvent(PoseEvent{2000003, 11, 1023.5, -0.0, -3.141592653589793}) ==
        "t=2000003 pose robot=11 x=1023.5 y=-0 heading=-3.141592653589793");
  CHECK(FormatEvent(LifetimeEvent{400000, 3, 105, 400, 97, 150.5, 400.0}) ==
        "t=400000 lifetime robot=3 genome=105 active_steps=400 cells_visited=97 "
        "energy_harvested=150.5 energy_consumed=400");
}

TEST_CASE("FormatEvent writes doubles exactly, in shortest round-trip form", "[text]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(FormatEvent(ReceptionEvent{-1, 0, 1, 2, 0.1 + 0.2}) ==
        "t=-1 reception receiver=0 sender=1 genome=2 sigma=0.30000000000000004");
  CHECK(FormatEvent(PoseEvent{0, 0, 1e300, -inf, 5e-324}) ==
        "t=0 pose robot=0 x=1e+300 y=-inf heading=5e-324");
  CHECK(FormatEvent(DeathEvent{0, 4294967295u, kNoGenome - 1}) ==
        "t=0 death robot=4294967295 genome=18446744073709551614");
}

TEST_CASE("FormatHeader writes one key per line and indents the scenario", "[text]") {
  LogHeader header;
  header.engine_version = "0.1.0";
  header.scenario_text = "name = \"two_suns\"\n\nrobots = 20\n";
  header.scenario_hash = 0xABCDEF;
  header.seed = 42;
  header.pose_every = 10;
  CHECK(FormatHeader(header) ==
        "# format: 1.2\n"
        "# engine: 0.1.0\n"
        "# seed: 42\n"
        "# scenario_hash: 0x0000000000abcdef\n"
        "# pose_every: 10\n"
        "# scenario:\n"
        "#   name = \"two_suns\"\n"
        "#\n"
        "#   robots = 20\n");
  header.provenance = "host-free\nnote";
  CHECK_THAT(FormatHeader(header), Catch::Contains("# pose_every: 10\n# provenance: host-free "
                                                   "note\n# scenario:\n"));
  header.parent_log_hash = 0x1234;
  header.branch_time = 3200 * kStep;
  header.branch_generation = 8;
  CHECK_THAT(FormatHeader(header),
             Catch::Contains("# branch_of: 0x0000000000001234 at generation 8 (step 3200)\n"));
}

TEST_CASE("EventKindFromName inverts EventKindName", "[text]") {
  for (int kind = 0; kind < kEventKindCount; ++kind) {
    CHECK(EventKindFromName(EventKindName(kind)) == kind);
  }
  CHECK(EventKindFromName("birth") == 0);
  CHECK(EventKindFromName("pose") == 10);
  CHECK(EventKindFromName("lifetime") == kEventKindCount - 1);
  CHECK_FALSE(EventKindFromName("Birth").has_value());
  CHECK_FALSE(EventKindFromName("").has_value());
  CHECK_FALSE(EventKindFromName("unknown").has_value());
}

}  // namespace medea
