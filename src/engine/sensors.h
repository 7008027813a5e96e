// Sensing: the eight proximity rays and the landmark inputs (docs/model.md, "Proximity
// sensors" and "Inputs").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "engine/robot_table.h"
#include "engine/neighbour_snapshot.h"
#include "engine/world.h"

namespace medea {

// Fills out[0..8) with distance / range in [0, 1] along rays at 0, 45, ..., 315 degrees from
// the heading, cast from the body edge; 1 means nothing within range. Rays see walls, obstacles
// and other robots.
//
// When `within` is given, the same pass also appends to it the robots whose centre lies within
// radio_radius of self's (self excluded), in snapshot order: the receivers of its broadcast.
// When `nearby` is given, the pass also lists the robots whose centre may lie within
// nearby->radius of self's (see NearbyRobots).
// REQUIRES: snapshot holds the current positions; within == nullptr or
// radio_radius <= sensor_range + 2 * robot radius; likewise nearby->radius.
struct NearbyRobots;
void SenseProximity(const World& world, const RobotTable& robots,
                    const NeighbourSnapshot& snapshot, RobotId self, double* out,
                    double radio_radius = 0.0, std::vector<RobotId>* within = nullptr,
                    NearbyRobots* nearby = nullptr);

// Every robot (self excluded) whose centre lies within `radius` of self's, and a few more a
// little beyond (the test is in single precision with a margin), in snapshot order: the
// candidates for the contact tests of self's next move (see Simulation::HandleSteps). Only the
// first kCapacity are stored; when count exceeds it the list is incomplete and must not be used.
struct NearbyRobots {
  static constexpr std::uint32_t kCapacity = 24;
  static constexpr std::uint32_t kRoom = kCapacity + 8;  // what `ids` must hold: kernels store 8 at a time
  double radius = 0;
  RobotId* ids = nullptr;
  std::uint32_t count = 0;
};

// The kernels that can run the robot pass of SenseProximity (engine/neighbour_rays.h), named by
// the single-precision lanes their filter takes at a time: 4 (SSE2, NEON: everywhere), 8 on
// x86-64 CPUs with AVX2, and with AVX-512 (F, VL, BW, DQ) 8 on 256-bit registers with its mask
// registers and compress. Every kernel gives the same readings and
// receivers, bit for bit (tests compare them).
enum class SensingKernel { k4Lanes, k8LanesAvx2, k8LanesAvx512 };
const char* SensingKernelName(SensingKernel kernel);

// The kernels this machine can run, the widest first (the default). And SenseProximity with a
// chosen one.
std::vector<SensingKernel> SensingKernels();

// The kernel SenseProximity uses: the default, or the one ForceSensingKernel chose. Fixed at the
// first call of SenseProximity.
SensingKernel ActiveSensingKernel();
// Names for people and the MEDEA_SENSING_KERNEL variable: "4", "avx2", "avx512".
const char* SensingKernelKey(SensingKernel kernel);
// Makes SenseProximity use the kernel named `key` (SensingKernelKey), which gives the same
// readings: for measuring and testing each kernel on one machine. Fails, saying which kernels
// this machine runs, for an unknown name or a kernel this CPU or build cannot run.
// REQUIRES: called before any simulation senses (SenseProximity keeps its first choice).
Result<SensingKernel> ForceSensingKernel(std::string_view key);
void SenseProximityWithKernel(SensingKernel kernel, const World& world, const RobotTable& robots,
                              const NeighbourSnapshot& snapshot, RobotId self, double* out,
                              double radio_radius = 0.0, std::vector<RobotId>* within = nullptr,
                              NearbyRobots* nearby = nullptr);

// The landmark inputs of robots ids[0, n): the bearing of target relative to the heading / pi in
// [-1, 1], and the distance / the arena's diagonal, capped at 1, written to out[i * stride] and
// out[i * stride + 1]. All robots at once, so that the bearings' Atan2 and WrapAngle run as
// array code without branches (numeric/angle_arrays.h): the same bits as one by one.
struct LandmarkScratch {
  std::vector<double> dx, dy, bearing;
};
void SenseLandmark(const World& world, const RobotTable& robots, const RobotId* ids, std::size_t n,
                   Vec2 target, double* out, std::size_t stride, LandmarkScratch* scratch);

}  // namespace medea
