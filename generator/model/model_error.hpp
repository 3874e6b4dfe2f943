// A model that cannot be built or used as given: a duplicate name, a block
// whose rotation cannot be decomposed, a joint table or URDF that does not
// describe a chain. Thrown from the model on up (the builder, kinematics,
// the formats that read models).
#pragma once

#include "error/error.hpp"

namespace kinsynth {

class ModelError : public Error {
 public:
  using Error::Error;
};

}  // namespace kinsynth
