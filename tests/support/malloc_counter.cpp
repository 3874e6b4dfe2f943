#include "support/malloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
long allocations = 0;
}

#if defined(__SANITIZE_ADDRESS__)
#define KINSYNTH_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define KINSYNTH_ADDRESS_SANITIZER 1
#endif
#endif

#if defined(KINSYNTH_ADDRESS_SANITIZER)
// AddressSanitizer owns malloc and operator new; replacing them would stop
// it at start-up. Its allocator reports every allocation to a hook instead.
// clang ships the declaration in a header; GCC's runtime has the function
// but not the header, so it is declared here when the header is missing.
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif
namespace {
void count_allocation(const volatile void*, std::size_t) { ++allocations; }
// The runtime refuses a null hook (it returns 0 and installs neither), so
// frees get a hook that does nothing.
void ignore_free(const volatile void*) {}
const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
namespace {
const int hooks_installed = 1;
}  // namespace
#if defined(__GLIBC__)
// glibc's own entry point, so that malloc itself can be counted too.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}
namespace {
void* raw_allocate(std::size_t size) { return __libc_malloc(size); }
}  // namespace
#else
namespace {
void* raw_allocate(std::size_t size) { return std::malloc(size); }
}  // namespace
#endif

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = raw_allocate(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace kinsynth::testing {

long heap_allocations() { return allocations; }

bool heap_allocations_counted() { return hooks_installed != 0; }

}  // namespace kinsynth::testing
