// The proof that a reduced model is complete and irreducible for a rig: its
// parameter count equals its own rank, which equals the complete model's.
#pragma once

#include "analysis/aggregated_jacobian.hpp"
#include "analysis/measurement.hpp"
#include "model/model.hpp"

namespace kinsynth {

struct RankProof {
  int parameters = 0;      // free parameters of the reduced model
  int own_rank = 0;        // rank of the reduced model's aggregated Jacobian
  int complete_rank = 0;   // rank of the complete model's
  // Relative measurements: the measuring frame's six columns are in both
  // Jacobians; the ranks above count the model's share (rank minus the rank
  // of those columns alone).
  int measuring_frame_rank = 0;
  double own_gap = 0.0;       // sigma_r / sigma_{r+1} of the reduced model (infinity: full rank)
  double complete_gap = 0.0;  // the same for the complete model
  bool holds() const { return parameters == own_rank && own_rank == complete_rank; }
};

RankProof prove_reduction(const Model& complete, const Model& reduced, const MeasurementSpec& measurement,
                          const SamplingOptions& sampling);

}  // namespace kinsynth
