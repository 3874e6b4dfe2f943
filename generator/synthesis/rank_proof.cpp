#include "synthesis/rank_proof.hpp"

#include "analysis/rank.hpp"

namespace kinsynth {
namespace {

struct ModelRank {
  int rank = 0;
  int frame_rank = 0;
  double gap = 0.0;
};

ModelRank model_rank(const Model& model, const MeasurementSpec& measurement, const SamplingOptions& sampling) {
  const AggregatedJacobian a = aggregated_jacobian(model, measurement, sampling);
  const RankDecision all = decide_jacobian_rank(a.J);
  ModelRank r;
  r.gap = all.gap;
  if (a.measuring_frame_columns > 0)
    r.frame_rank = decide_jacobian_rank(a.J.rightCols(a.measuring_frame_columns)).rank;
  r.rank = all.rank - r.frame_rank;
  return r;
}

}  // namespace

RankProof prove_reduction(const Model& complete, const Model& reduced, const MeasurementSpec& measurement,
                          const SamplingOptions& sampling) {
  // The same seed and count sample the same configurations for both models
  // (they have the same joints and limits), so both Jacobians see the same poses.
  SamplingOptions same = sampling;
  same.samples = resolved_sample_count(complete, measurement, sampling);
  const ModelRank own = model_rank(reduced, measurement, same);
  const ModelRank full = model_rank(complete, measurement, same);
  RankProof p;
  p.parameters = static_cast<int>(reduced.free_parameters().size());
  p.own_rank = own.rank;
  p.complete_rank = full.rank;
  p.measuring_frame_rank = full.frame_rank;
  p.own_gap = own.gap;
  p.complete_gap = full.gap;
  return p;
}

}  // namespace kinsynth
