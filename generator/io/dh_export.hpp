// A model written as a Denavit-Hartenberg table (standard or modified), in
// the model language's `dh` form with the base and tool transforms as
// constant chains around the table, so that it reads back as a MODEL.
//
// The table's frames are built from the joint axis lines at q = 0 (common
// normals), so any serial model has one; it is unfit where consecutive axes
// are nearly but not exactly parallel: the common normal runs off to a
// distance of the order of (offset / angle), and a small change of the
// geometry moves d by a large amount (the paper's section 1). There the
// standard table is refused, naming the joints and the parameter, and the
// modified form uses Hayati's extra rotation Ry(beta) about the parallel
// direction instead (written as explicit chain factors).
#pragma once

#include <string>

#include "model/model.hpp"
#include "model/model_error.hpp"

namespace kinsynth {

class DhExportError : public ModelError {
 public:
  using ModelError::ModelError;
};

// Throws DhExportError for a standard table with nearly parallel axes.
std::string standard_dh_text(const Model& model);
// Modified DH (Craig), Hayati's beta where consecutive axes are nearly parallel.
std::string modified_dh_text(const Model& model);

}  // namespace kinsynth
