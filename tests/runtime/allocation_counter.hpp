// Counts heap allocations made by this program while a scope is active, to
// check that code meant to run from a preallocated workspace allocates
// nothing.
#pragma once

namespace kinsynth::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
};

}  // namespace kinsynth::testing
