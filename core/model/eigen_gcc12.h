// Include before any Eigen header: GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's
// AVX-512 packet code (avx512fintrin.h, "__Y may be used uninitialized") under -march=native.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
