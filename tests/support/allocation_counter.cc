#include "allocation_counter.h"

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define SKATE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SKATE_ASAN 1
#endif
#endif

namespace {
thread_local bool counting = false;
thread_local std::int64_t allocations = 0;
inline void Note() {
  if (counting) ++allocations;
}
}  // namespace

#ifdef SKATE_ASAN
// AddressSanitizer owns malloc: interposing it here would mix two allocators (a block from
// __libc_malloc freed by ASan's free aborts). Its allocator calls this hook for every
// allocation instead, whatever the path (malloc, operator new, aligned, realloc).
#include <sanitizer/allocator_interface.h>

namespace {
void OnMalloc(const volatile void*, std::size_t) { Note(); }
void OnFree(const volatile void*) {}
[[maybe_unused]] const int kHooksInstalled =
    __sanitizer_install_malloc_and_free_hooks(&OnMalloc, &OnFree);
}  // namespace
#else
extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t n, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

extern "C" {
void* malloc(size_t size) {
  Note();
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  Note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  Note();
  return __libc_realloc(p, size);
}
void* memalign(size_t alignment, size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  Note();
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
void* aligned_alloc(size_t alignment, size_t size) {
  Note();
  return __libc_memalign(alignment, size);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace skate::test {
AllocationCounter::AllocationCounter() {
  allocations = 0;
  counting = true;
}
AllocationCounter::~AllocationCounter() { counting = false; }
std::int64_t AllocationCounter::count() const { return allocations; }
}  // namespace skate::test
