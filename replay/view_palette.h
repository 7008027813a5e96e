// The colours of the replay page and of `medea frame`'s stills: one definition, written into
// every page's metadata, so a still matches the page it came from.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace medea::palette {

// By ViewState (replay/view_recording.h).
inline constexpr std::array<std::string_view, 4> kState = {"#2e9e4f", "#e0a526", "#8a8f99",
                                                           "#c8323c"};
inline constexpr std::array<std::string_view, 4> kStateNames = {"active", "listening", "deaf",
                                                                "dead"};
// Branch b of the final population's tree gets kBranches[b % size]: well-separated hues
// (Tableau 10 without its grey, which is kNoBranch's).
inline constexpr std::array<std::string_view, 9> kBranches = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
    "#8c564b", "#e377c2", "#bcbd22", "#17becf"};
inline constexpr std::string_view kNoBranch = "#b9bec7";
// Sigma and energy, low to high (viridis stops).
inline constexpr std::array<std::string_view, 5> kRamp = {"#440154", "#3b528b", "#21918c",
                                                          "#5ec962", "#fde725"};
inline constexpr std::string_view kBackground = "#fbfbf8";
inline constexpr std::string_view kWall = "#2b2b2b";
inline constexpr std::string_view kObstacle = "#5a5a5a";
inline constexpr std::string_view kSun = "#f5c518";
inline constexpr std::string_view kFood = "#7cc242";
inline constexpr std::string_view kFoodAway = "#d9ead0";
inline constexpr std::string_view kRadio = "#6aa6ff";
inline constexpr std::string_view kRay = "#d6336c";

// Position t in [0, 1] on kRamp, linear in RGB between stops, as "#rrggbb".
std::array<char, 8> RampColour(double t);
// The colour of sigma on kRamp: log scale between sigma_min and sigma_max.
double SigmaRampPosition(double sigma, double sigma_min, double sigma_max);

}  // namespace medea::palette
