// Include before any Eigen header: GCC 12 reports false -Wmaybe-uninitialized (-O3) and
// -Wuninitialized (-O1, sanitizer builds) inside Eigen's AVX-512 packet code under
// -march=native (avx512fintrin.h: "__Y may be used uninitialized", from _mm512_undefined_ps).
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
