#include "replay/view_palette.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace medea::palette {
namespace {

int HexDigit(char c) { return c <= '9' ? c - '0' : c - 'a' + 10; }
int Channel(std::string_view hex, int channel) {
  return HexDigit(hex[1 + 2 * channel]) * 16 + HexDigit(hex[2 + 2 * channel]);
}

}  // namespace

std::array<char, 8> RampColour(double t) {
  if (!(t >= 0.0)) t = 0.0;  // NaN too
  t = std::min(t, 1.0);
  const double position = t * static_cast<double>(kRamp.size() - 1);
  const std::size_t low = std::min(static_cast<std::size_t>(position), kRamp.size() - 2);
  const double f = position - static_cast<double>(low);
  std::array<char, 8> out{};
  int rgb[3];
  for (int c = 0; c < 3; ++c) {
    const double a = Channel(kRamp[low], c);
    const double b = Channel(kRamp[low + 1], c);
    rgb[c] = static_cast<int>(std::lround(a + (b - a) * f));
  }
  std::snprintf(out.data(), out.size(), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return out;
}

double SigmaRampPosition(double sigma, double sigma_min, double sigma_max) {
  if (!(sigma_max > sigma_min) || !(sigma_min > 0.0) || !(sigma > 0.0)) return 0.0;
  const double t = (std::log(sigma) - std::log(sigma_min)) /
                   (std::log(sigma_max) - std::log(sigma_min));
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace medea::palette
