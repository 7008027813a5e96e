// RobotStream: one of a robot's random streams, for the span of one use.
//
// The robot table keeps each per-robot stream as its counter alone (8 bytes instead of a whole
// RandomStream): a stream's draws are a pure function of (seed, purpose, robot, counter), so this
// rebuilds the stream from them and writes the counter back when it goes. The draws are the ones
// a stream kept whole would give.
#pragma once

#include <cstdint>

#include "common/ids.h"
#include "numeric/random_stream.h"

namespace medea {

class RobotStream {
 public:
  RobotStream(std::uint64_t seed, RandomPurpose purpose, RobotId r, std::uint64_t& counter)
      : stream_(seed, purpose, r), counter_(counter) {
    stream_.set_counter(counter);
  }
  ~RobotStream() { counter_ = stream_.counter(); }
  RobotStream(const RobotStream&) = delete;
  RobotStream& operator=(const RobotStream&) = delete;

  RandomStream& operator*() { return stream_; }

 private:
  RandomStream stream_;
  std::uint64_t& counter_;
};

}  // namespace medea
