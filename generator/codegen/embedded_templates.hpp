// The files of templates/, compiled into the generator so that it needs no
// data files at run time.
#pragma once

#include <string_view>

namespace kinsynth {

// The text of templates/<file_name>; throws CodegenError for an unknown name.
std::string_view template_text(std::string_view file_name);

}  // namespace kinsynth
