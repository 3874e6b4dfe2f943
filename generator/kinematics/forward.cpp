#include "kinematics/forward.hpp"

#include <fmt/format.h>

#include "error/internal_error.hpp"

namespace kinsynth {

void check_kinematics_arguments(const Model& model, const VectorIn& q, const VectorIn& params) {
  KINSYNTH_ASSERT_INVARIANT(q.size() == static_cast<Eigen::Index>(model.dof()),
                            fmt::format("{} joint values for the {} joints of model '{}'", q.size(), model.dof(),
                                        model.name));
  KINSYNTH_ASSERT_INVARIANT(params.size() == static_cast<Eigen::Index>(model.parameter_count()),
                            fmt::format("{} parameter values for the {} parameters of model '{}'", params.size(),
                                        model.parameter_count(), model.name));
}

Eigen::Isometry3d elementary_transform(Elementary e, double value) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const int a = static_cast<int>(e.axis);
  if (e.motion == Motion::Translation) {
    t.translation()[a] = value;
  } else {
    t.linear() = Eigen::AngleAxisd(value, Eigen::Vector3d::Unit(a)).toRotationMatrix();
  }
  return t;
}

double factor_value(const Model& model, const Factor& f, const VectorIn& q, const VectorIn& params) {
  check_kinematics_arguments(model, q, params);
  switch (f.kind) {
    case Factor::Kind::Parameter:
      return params[static_cast<Eigen::Index>(f.index)];
    case Factor::Kind::Joint: {
      const Joint& j = model.joints[f.index];
      return q[static_cast<Eigen::Index>(f.index)] + params[static_cast<Eigen::Index>(j.offset)];
    }
    case Factor::Kind::Constant:
      return f.value;
  }
  return 0.0;
}

void chain_frames(const Model& model, const VectorIn& q, const VectorIn& params,
                  std::vector<Eigen::Isometry3d>& frames) {
  check_kinematics_arguments(model, q, params);
  frames.resize(model.factors.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    t = t * elementary_transform(f.motion, factor_value(model, f, q, params));
    frames[k] = t;
  }
}

Eigen::Isometry3d forward_kinematics(const Model& model, const VectorIn& q, const VectorIn& params) {
  check_kinematics_arguments(model, q, params);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const Factor& f : model.factors)
    t = t * elementary_transform(f.motion, factor_value(model, f, q, params));
  return t;
}

}  // namespace kinsynth
