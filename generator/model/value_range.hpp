// The range of values a model may hold.
#pragma once

namespace kinsynth {

// The largest magnitude of a length (m) or an angle (rad) a model may hold:
// 10 km or some 1600 turns, beyond any arm, and small enough that squares and
// products of such values stay far from overflow in the analysis.
inline constexpr double max_model_magnitude = 1e4;

}  // namespace kinsynth
