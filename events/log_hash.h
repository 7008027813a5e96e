// The identity of a log file, as a branch's header records its parent's (events/log_format.h):
// 64-bit FNV-1a over every byte of the file. Not a cryptographic hash: it tells a log from
// another log or from a later state of the same file, not from a forgery.
#pragma once

#include <cstdint>
#include <string>

#include "common/result.h"

namespace medea {

// Fails (naming the file) when it cannot be read to its end.
Result<std::uint64_t> LogFileHash(const std::string& path);

}  // namespace medea
