find_package(Catch2 REQUIRED)
file(GLOB MSLV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
# The build-time US76 integration (not in the library) is compiled into the tests, which check the
# library's table against it; the vector kernels' test needs SUNDIALS' headers (src/ is private).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")  # as for the build tool (CMakeLists.txt)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/us76_upper_integration.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
add_executable(mslv_tests ${MSLV_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/src/us76_upper_integration.cpp)
target_include_directories(mslv_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mslv_tests PRIVATE mslv::mslv Catch2::Catch2 ${MSLV_SUNDIALS_LIBS})
target_compile_options(mslv_tests PRIVATE ${MSLV_WARNINGS})
# Most of a test file's compile time is parsing and instantiating these headers (about 7 s each at
# any -O level): compiled once into a precompiled header, the test build takes half as long.
# test_main.cpp defines CATCH_CONFIG_MAIN before its include and the US76 integration has its own
# floating-point options, so both are compiled without it.
target_precompile_headers(mslv_tests PRIVATE <algorithm> <cmath> <string> <vector>
  ${CMAKE_CURRENT_SOURCE_DIR}/cpp/catch_compat.hpp <mslv/io/mission_loader.hpp> <mslv/simulation/mission.hpp>
  <mslv/simulation/simulation.hpp>)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_main.cpp ${PROJECT_SOURCE_DIR}/src/us76_upper_integration.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# test_main.cpp is Catch's runner alone (no test code): optimising it was the longest single compile
# of the test build (44 s with gcc -O3, 87 s with clang's instrumented -O1); at -O0 it builds in a
# fraction of that and runs no test slower.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_main.cpp PROPERTIES COMPILE_OPTIONS -O0)
endif()
target_compile_definitions(mslv_tests PRIVATE
  MSLV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MSLV_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Under sanitizers the tests tagged [slow] are left out (each repeats, over many more flights, code
# paths that other tests cover; 45 s of the instrumented run): the plain build runs them all.
# The tests run as two ctest entries that `ctest --parallel 2` runs side by side, split by source
# file (Catch's -# tags each test with its file's name): the files below took half of the
# instrumented run's 108 s (test_sensitivities alone 33 s); every other file, new ones included,
# is in the second half.
set(MSLV_TEST_FIRST_HALF test_sensitivities test_snapshot test_wind test_missions test_linearisation)
set(MSLV_TEST_ONLY "")
set(MSLV_TEST_REST "")
if(MSLV_SANITIZE)
  set(MSLV_TEST_NOT_SLOW "~[slow]")
else()
  set(MSLV_TEST_NOT_SLOW "")
endif()
foreach(f IN LISTS MSLV_TEST_FIRST_HALF)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/${f}.cpp)
    message(FATAL_ERROR "tests/CMakeLists.txt: MSLV_TEST_FIRST_HALF names ${f}, which is not in tests/cpp/")
  endif()
  list(APPEND MSLV_TEST_ONLY "[#${f}]~[.]${MSLV_TEST_NOT_SLOW}")
  string(APPEND MSLV_TEST_REST "~[#${f}]")
endforeach()
list(JOIN MSLV_TEST_ONLY "," MSLV_TEST_ONLY)
# ~[.]: hidden tests stay hidden (a filter would otherwise select them); -w NoTests: a half that
# selects nothing fails instead of passing silently.
add_test(NAME cpp_tests_1 COMMAND mslv_tests "-#" -w NoTests "${MSLV_TEST_ONLY}")
add_test(NAME cpp_tests_2 COMMAND mslv_tests "-#" -w NoTests "~[.]${MSLV_TEST_NOT_SLOW}${MSLV_TEST_REST}")

if(TARGET mslv-run)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:mslv-run>
           ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  # The hostile corpus (malformed missions, tables, command lines): exit 2, a message naming what
  # the user wrote, no output, no input changed. Standard-library Python only.
  find_program(MSLV_VALGRIND valgrind)
  if(MSLV_VALGRIND AND NOT MSLV_SANITIZE)
    add_test(NAME valgrind_missions COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/valgrind_missions.sh
             $<TARGET_FILE:mslv-run> ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/valgrind_work)
  endif()
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME hostile_corpus
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/hostile_corpus.py $<TARGET_FILE:mslv-run>)
  endif()
endif()
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -DGENERATOR=${CMAKE_GENERATOR}
                 -DSANITIZE=${MSLV_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

# The C API from a C program (C99, no C++ in the test itself).
enable_language(C)
add_executable(test_c_api c/test_c_api.c)
set_target_properties(test_c_api PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                      LINKER_LANGUAGE CXX)
target_link_libraries(test_c_api PRIVATE mslv::mslv)
target_compile_options(test_c_api PRIVATE -Wall -Wextra -pedantic-errors $<$<BOOL:${MSLV_WARNINGS_AS_ERRORS}>:-Werror>)
add_test(NAME c_api COMMAND test_c_api ${CMAKE_CURRENT_BINARY_DIR})

# A shared libmslv (the sanitizer build) exports only its API.
get_target_property(MSLV_TESTED_LIBRARY_TYPE mslv TYPE)
find_program(MSLV_NM nm)
if(MSLV_TESTED_LIBRARY_TYPE STREQUAL "SHARED_LIBRARY" AND MSLV_NM AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_test(NAME exported_symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/exported_symbols.sh $<TARGET_FILE:mslv>)
endif()
