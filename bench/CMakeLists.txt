# Benchmarks (see docs/performance.md). Built with the project unless
# MSLV_BUILD_BENCH is OFF; never in a pip (scikit-build-core) build.
if(NOT MSLV_BUILD_BENCH OR SKBUILD)
  return()
endif()

add_executable(bench_mslv bench_mslv.cpp)
find_package(Threads REQUIRED)
target_link_libraries(bench_mslv PRIVATE mslv::mslv Threads::Threads)
target_compile_options(bench_mslv PRIVATE ${MSLV_WARNINGS})
