#include "kinematics/forward.hpp"

namespace kinsynth {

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

double factor_value(const Model& model, const Factor& f, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& params) {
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

void chain_frames(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& params,
                  std::vector<Eigen::Isometry3d>& frames) {
  frames.resize(model.factors.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < model.factors.size(); ++k) {
    const Factor& f = model.factors[k];
    t = t * elementary_transform(f.motion, factor_value(model, f, q, params));
    frames[k] = t;
  }
}

Eigen::Isometry3d forward_kinematics(const Model& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& params) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (const Factor& f : model.factors)
    t = t * elementary_transform(f.motion, factor_value(model, f, q, params));
  return t;
}

}  // namespace kinsynth
