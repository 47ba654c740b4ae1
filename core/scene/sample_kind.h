#pragma once
// How a pixel's sample positions are placed (Option "sampling" "pattern").
// The names are the ones a RIB file writes; the patterns themselves live in
// core/render/sample_pattern.cpp.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reyes {

enum class SampleKind {
  CorrelatedMultiJitter,  // "cmj": Kensler 2013, stratified in 1-D and on the grid
  Jittered,               // "jittered": one uniform point per grid cell (Cook 1986)
  Random,                 // "random": independent uniform points
  SobolOwen,              // "sobol": Owen-scrambled Sobol (0,2)-sequence
};

inline const std::vector<std::pair<std::string_view, SampleKind>>& sampleKindNames() {
  static const std::vector<std::pair<std::string_view, SampleKind>> all = {
      {"cmj", SampleKind::CorrelatedMultiJitter},
      {"jittered", SampleKind::Jittered},
      {"random", SampleKind::Random},
      {"sobol", SampleKind::SobolOwen},
  };
  return all;
}

inline std::optional<SampleKind> sampleKindNamed(std::string_view name) {
  for (auto& [n, kind] : sampleKindNames())
    if (n == name) return kind;
  return std::nullopt;
}

inline std::string_view nameOf(SampleKind kind) {
  for (auto& [n, k] : sampleKindNames())
    if (k == kind) return n;
  return "cmj";
}

}  // namespace reyes
