# Fixed-point math: ns/op of our Q16.16 functions against std:: in float and double and
# against Debian's libfixmath (libfixmath-dev, a benchmark-only peer), plus each one's max
# error in LSB as user counters. libfixmath joins when its header and library are found.
find_path(LIBFIXMATH_INCLUDE_DIR libfixmath/fix16.h)
find_library(LIBFIXMATH_LIBRARY NAMES libfixmath liblibfixmath.a)
teleop_add_bench(bench_fixed_math SOURCES bench_fixed_math.cpp)
if(LIBFIXMATH_INCLUDE_DIR AND LIBFIXMATH_LIBRARY)
  target_include_directories(bench_fixed_math SYSTEM PRIVATE ${LIBFIXMATH_INCLUDE_DIR})
  target_link_libraries(bench_fixed_math PRIVATE ${LIBFIXMATH_LIBRARY})
  target_compile_definitions(bench_fixed_math PRIVATE TELEOP_HAVE_LIBFIXMATH=1)
endif()
