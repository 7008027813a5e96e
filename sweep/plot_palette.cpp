#include "sweep/plot_palette.h"

#include <array>
#include <cstdint>

namespace medea {
namespace {

constexpr std::array<const char*, kPaletteSize> kColours = {
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#882255", "#000000", "#999999"};

std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::map<std::string, std::string> LevelColours(const std::string& column,
                                                const std::vector<std::string>& levels) {
  std::map<std::string, std::string> colours;
  std::array<bool, kPaletteSize> taken{};
  std::size_t used = 0;
  for (const std::string& level : levels) {
    std::size_t slot = Fnv1a(column + "=" + level) % kPaletteSize;
    // More values than colours: the later ones share (the legend still tells them apart).
    if (used == kPaletteSize) {
      taken.fill(false);
      used = 0;
    }
    while (taken[slot]) slot = (slot + 1) % kPaletteSize;
    taken[slot] = true;
    ++used;
    colours[level] = kColours[slot];
  }
  return colours;
}

}  // namespace medea
