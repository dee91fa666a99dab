#pragma once
// Counts malloc calls while g_counting is set, through glibc's __libc_malloc underneath (so Eigen and
// operator new alike): for tests that a code path allocates nothing. It defines malloc: include it in
// one source file per test binary.
#include <cstddef>

extern "C" void* __libc_malloc(std::size_t size);

namespace {
long g_allocations = 0;
bool g_counting = false;
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
