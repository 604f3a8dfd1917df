# libFuzzer targets (clang): the mission loader with a capped run of what it loads, the CSV table
# reader, and mission values set by key path (the path Python attribute edits and design
# parameters take) with validation and a capped run. Built with -DMSLV_BUILD_FUZZERS=ON and
# -DMSLV_SANITIZE=address,undefined by scripts/fuzz.sh, which runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MSLV_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()
foreach(target fuzz_mission_loader fuzz_csv_table fuzz_mission_values)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE mslv::mslv)
  target_compile_options(${target} PRIVATE ${MSLV_WARNINGS} -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE MSLV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
