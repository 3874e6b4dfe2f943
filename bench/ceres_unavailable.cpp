// Built instead of ceres_identification.cpp when Ceres is not installed:
// the Ceres comparisons are then reported as not measured.
#include "ceres_identification.hpp"

namespace kinsynth::bench {

bool ceres_available() { return false; }
std::optional<CeresOutcome> ceres_puma_autodiff() { return std::nullopt; }
std::optional<CeresOutcome> ceres_puma_generated_jacobian() { return std::nullopt; }
std::optional<CeresOutcome> ceres_ur5_relative_autodiff() { return std::nullopt; }

}  // namespace kinsynth::bench
