// Counts the program's heap allocations, for proofs that code allocates
// nothing: operator new and malloc are replaced by counting versions (under
// AddressSanitizer, which owns both, its allocator's hook counts instead).
// Link malloc_counter.cpp into a test program of its own: the replacement
// is global.
#pragma once

namespace kinsynth::testing {

// Allocations since the program started.
long heap_allocations();

// Whether allocations are seen at all (false only if AddressSanitizer
// refused the hook).
bool heap_allocations_counted();

}  // namespace kinsynth::testing
