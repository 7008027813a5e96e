# The Cap'n Proto schema of a medea event log (docs/log_format.md; constants and the byte
# grammar around these messages are in events/log_format.h).
#
# Evolution rules (docs/log_format.md, "Versioning"), checked in review:
# - Field numbers (@N) and union members only grow. A field is never renumbered, retyped or
#   reused; a retired field stays here as a comment ("# @5 retired: ...") so its number is
#   never taken again.
# - Adding a field or an event kind is a minor version bump (kFormatMinor): older readers ignore
#   unknown fields and skip unknown event kinds. Anything an older reader would misread is a
#   major bump.
# - Defaults matter: a reader of an older log sees the default for a field the log lacks, so a
#   new genome-id field defaults to kNoGenome (0xffffffffffffffff), not 0.

@0x9f8653b21de85477;

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("medea::schema");

# The body of the file header (after magic, version, length).
struct Header {
  engineVersion @0 :Text;
  scenarioText @1 :Text;     # canonical scenario text (scenario/scenario_text.h)
  scenarioHash @2 :UInt64;   # ScenarioTextHash(scenarioText)
  seed @3 :UInt64;
  poseEvery @4 :UInt32;      # steps between pose samples; 0 = no poses
  provenance @5 :Text;       # free text, empty by default; diff ignores it
  # (1.2) A branch (`medea run --from`): the run went on from a snapshot of another log.
  parentLogHash @6 :UInt64;  # LogFileHash of the parent log; 0: not a branch
  branchTime @7 :Int64;      # the parent snapshot's time, where this log's events begin
  branchGeneration @8 :UInt32;  # that snapshot's generation (checkpoints before it)
}

# Values match the C++ enums in events/event.h.
enum BirthCause {
  initial @0;
  selection @1;
  restart @2;
  injected @3;
}

enum SelectionKind {
  random @0;
  kinTournament @1;
}

enum EnvironmentChangeKind {
  sunMove @0;
  setupSwitch @1;
  pressure @2;
}

struct Birth {
  time @0 :Int64;
  robot @1 :UInt32;
  genome @2 :UInt64;
  parent @3 :UInt64;
  depth @4 :UInt32;
  sigma @5 :Float64;
  cause @6 :BirthCause;
  weights @7 :List(Float64);
}

struct Reception {
  time @0 :Int64;
  receiver @1 :UInt32;
  sender @2 :UInt32;
  genome @3 :UInt64;
  sigma @4 :Float64;
}

struct Selection {
  time @0 :Int64;
  robot @1 :UInt32;
  endedGenome @2 :UInt64;
  candidates @3 :UInt32;
  chosen @4 :UInt64;
  method @5 :SelectionKind;
}

struct Inactive {
  time @0 :Int64;
  robot @1 :UInt32;
  endedGenome @2 :UInt64;
  inactiveGenerations @3 :UInt32;
}

struct Restart {
  time @0 :Int64;
  robot @1 :UInt32;
  inactiveGenerations @2 :UInt32;
}

struct Death {
  time @0 :Int64;
  robot @1 :UInt32;
  genome @2 :UInt64;
}

struct Revival {
  time @0 :Int64;
  robot @1 :UInt32;
  energy @2 :Float64;
}

struct Harvest {
  time @0 :Int64;
  robot @1 :UInt32;
  item @2 :UInt32;
  amount @3 :Float64;
  gained @4 :Float64;
  altruismCost @5 :Float64;
  regrowAt @6 :Int64;
}

struct EnvironmentChange {
  time @0 :Int64;
  kind @1 :EnvironmentChangeKind;
  value @2 :Float64;
}

struct Checkpoint {
  time @0 :Int64;
  digest @1 :UInt64;
  activeRobots @2 :UInt32;
}

struct Pose {
  time @0 :Int64;
  robot @1 :UInt32;
  x @2 :Float64;
  y @3 :Float64;
  heading @4 :Float64;
}

struct Lifetime {
  time @0 :Int64;
  robot @1 :UInt32;
  genome @2 :UInt64;
  activeSteps @3 :UInt32;
  cellsVisited @4 :UInt32;
  energyHarvested @5 :Float64;
  energyConsumed @6 :Float64;
}

# One event. The union ordinal of each member equals the index of its alternative in
# medea::Event (events/event.h); both only grow, in step.
struct Event {
  union {
    birth @0 :Birth;
    reception @1 :Reception;
    selection @2 :Selection;
    inactive @3 :Inactive;
    restart @4 :Restart;
    death @5 :Death;
    revival @6 :Revival;
    harvest @7 :Harvest;
    environmentChange @8 :EnvironmentChange;
    checkpoint @9 :Checkpoint;
    pose @10 :Pose;
    lifetime @11 :Lifetime;
  }
}

# The payload of an events frame (tag kFrameEvents), before compression.
struct EventFrame {
  events @0 :List(Event);
}

# The payload of a snapshot frame (tag kFrameSnapshot, since 1.1): the engine's model state right
# after the checkpoint at `time` (engine/state_codec.h), from which the run can go on.
struct Snapshot {
  time @0 :Int64;
  generation @1 :UInt32;   # checkpoints of the run so far, this one included
  state @2 :Data;
}

# The payload of the trailer frame (tag kFrameTrailer): the log is complete.
struct Trailer {
  eventCount @0 :UInt64;   # events in the whole log
  frameCount @1 :UInt64;   # events frames in the whole log (the trailer not included)
}
