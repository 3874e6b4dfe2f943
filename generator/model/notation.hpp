// How numbers and chains are written, one form everywhere: the model
// language, the reports, the command output and the comments of generated
// code.
#pragma once

#include <string>

#include "model/model.hpp"

namespace kinsynth {

// The shortest decimal that reads back to the same double (std::to_chars),
// so that a printed model parses to the same numbers: 0.25, 1e-06, 90.
std::string format_number(double v);

// Joint values by name, "q1 = 0, q2 = -1.57" (radians and metres, in joint
// order; q holds one value per joint).
std::string format_joint_values(const Model& model, const Eigen::VectorXd& q);

// One factor of the chain: a joint as "Rz(q1)", a parameter by its name
// ("Tx2", a fixed one "Tz1(fixed)"), a constant as "Rx(1.5707963267948966)".
std::string factor_label(const Model& model, const Factor& f);

// The chain in the paper's notation on one line: consecutive parameters of
// one block as "[Tx Ty]_1", joints as "Rz(q1)", fixed terms with "°".
std::string format_chain(const Model& model);

}  // namespace kinsynth
