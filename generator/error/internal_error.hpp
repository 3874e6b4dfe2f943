// Internal invariants, kept apart from user errors: a condition that holds
// whatever the input unless kinsynth itself is wrong (matrix sizes agreed
// between stages, parameter counts of a model and its vectors). A violation
// throws InternalError, which names the condition and the source location
// and asks for a report; user errors are the other subclasses of Error.
//
//   KINSYNTH_ASSERT_INVARIANT(q.size() == model.dof(), "one joint value per joint");
//
// The message is evaluated only when the condition fails.
#pragma once

#include <string>

#include "error/error.hpp"

namespace kinsynth {

// Where an invariant is checked. std::source_location would do, but the
// clang 14 of the fuzz and sanitizer builds cannot compile libstdc++'s.
struct SourcePlace {
  const char* file;
  int line;
  const char* function;
};

class InternalError : public Error {
 public:
  InternalError(const std::string& condition, const std::string& message, SourcePlace where);

  const SourcePlace& where() const noexcept { return where_; }

  // "kinsynth: internal error at FILE:LINE in FUNCTION: ..., please report".
  std::string diagnostic() const override;
  // 3: neither the input nor the command line is at fault.
  int exit_status() const noexcept override { return 3; }

 private:
  SourcePlace where_;
};

}  // namespace kinsynth

#define KINSYNTH_ASSERT_INVARIANT(condition, message)                                                   \
  do {                                                                                                  \
    if (!(condition))                                                                                   \
      throw ::kinsynth::InternalError(#condition, (message), ::kinsynth::SourcePlace{__FILE__, __LINE__, __func__}); \
  } while (false)
