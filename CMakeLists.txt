cmake_minimum_required(VERSION 3.20)
# The version is single-sourced here: pyproject.toml reads it from this line (scikit-build-core
# regex provider), and the extension and mslv-run get it as MSLV_VERSION.
project(mslv VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Trajectory simulation engine for multi-stage micro-satellite launch vehicles")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A pip build (scikit-build-core sets SKBUILD) builds the Python extension and mslv-run only.
if(SKBUILD)
  set(BUILD_SHARED_LIBS OFF)  # the extension module carries the library
  set(MSLV_DEFAULT_TESTS OFF)
  set(MSLV_DEFAULT_PYTHON ON)
else()
  set(MSLV_DEFAULT_TESTS ON)
  set(MSLV_DEFAULT_PYTHON OFF)
endif()
option(MSLV_BUILD_TESTS "Build the C++ tests" ${MSLV_DEFAULT_TESTS})
option(MSLV_BUILD_CLI "Build the mslv-run command" ON)
option(MSLV_BUILD_PYTHON "Build the Python extension module (bindings/)" ${MSLV_DEFAULT_PYTHON})
option(MSLV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# Sanitizer builds (scripts/sanitize.sh): e.g. -DMSLV_SANITIZE=address,undefined instruments every
# target (library, tests, CLI, fuzzers) and compiles toml++ into the loader from its headers, so
# that the parser is instrumented too.
set(MSLV_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
# toml++ compiled into the loader from its headers instead of linked as libtomlplusplus: one
# runtime dependency fewer (scripts/build-wheel.sh uses it; sanitizer and fuzzer builds imply it).
option(MSLV_TOML_HEADER_ONLY "Compile toml++ from its headers (no libtomlplusplus at run time)" OFF)
option(MSLV_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)
if(MSLV_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the library, not only the targets
endif()
if(MSLV_SANITIZE)
  add_compile_options(-fsanitize=${MSLV_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MSLV_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # gcc 12 under -fsanitize reports false maybe-uninitialized inside std::function/std::regex
    # (Catch2); the release build keeps the warning.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's libsundials-dev (shared), or an optimised static build from scripts/build-sundials.sh
# (-DSUNDIALS_DIR=PREFIX/lib/cmake/sundials): whichever the SUNDIALS package found provides.
find_package(SUNDIALS REQUIRED)
# CVODES (CVODE with forward sensitivities) serves plain and sensitivity runs alike.
if(TARGET SUNDIALS::cvodes_shared)
  set(MSLV_SUNDIALS_LIBS SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared)
elseif(TARGET SUNDIALS::cvodes_static)
  set(MSLV_SUNDIALS_LIBS SUNDIALS::cvodes_static SUNDIALS::nvecserial_static)
else()
  message(FATAL_ERROR "the SUNDIALS package at ${SUNDIALS_DIR} has no CVODES library")
endif()
message(STATUS "mslv: SUNDIALS ${SUNDIALS_VERSION} from ${SUNDIALS_DIR} (${MSLV_SUNDIALS_LIBS})")
find_package(tomlplusplus REQUIRED)

set(MSLV_WARNINGS -Wall -Wextra)
if(MSLV_WARNINGS_AS_ERRORS)
  list(APPEND MSLV_WARNINGS -Werror)
endif()

# The US76 upper atmosphere is integrated once, at build time, by a host tool whose output the
# library compiles in (src/us76_atmosphere.cpp): no process pays the 2 ms integration. The tool is
# built without the sanitizer and fuzzer flags (a plain host program; its output is data).
# The integration is compiled without floating-point contraction (no fused multiply-add even with
# -march flags), so that the tool and the tests, which compile it again to check the table, get
# the same bits.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/us76_upper_integration.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
add_executable(us76_table_gen src/tools/us76_table_gen.cpp src/us76_upper_integration.cpp)
set_target_properties(us76_table_gen PROPERTIES COMPILE_OPTIONS "" LINK_OPTIONS "")
target_include_directories(us76_table_gen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(us76_table_gen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(us76_table_gen PRIVATE Eigen3::Eigen)
target_compile_options(us76_table_gen PRIVATE ${MSLV_WARNINGS})
set(MSLV_US76_TABLE ${PROJECT_BINARY_DIR}/generated/us76_upper_table.inc)
add_custom_command(OUTPUT ${MSLV_US76_TABLE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/generated
  COMMAND us76_table_gen ${MSLV_US76_TABLE}
  DEPENDS us76_table_gen
  COMMENT "Integrating the US76 upper atmosphere into ${MSLV_US76_TABLE}"
  VERBATIM)

add_library(mslv
  src/adams_integrator.cpp
  src/cvode_integrator.cpp
  src/us76_atmosphere.cpp
  ${MSLV_US76_TABLE}
  src/dryden_turbulence.cpp
  src/nvector_kernels.cpp
  src/simulation.cpp
  src/model_factory.cpp
  src/mission_validation.cpp
  src/mission_loader.cpp
  src/mission_parameters.cpp
  src/sensitivity.cpp
  src/targeting.cpp
  src/batch.cpp
  src/dispersion.cpp
  src/campaign.cpp
  src/drop_body.cpp
  src/mission_archive.cpp
  src/csv_table.cpp
  src/input_file.cpp
  src/output_writers.cpp
  src/c_api.cpp
  src/realtime_pacer.cpp
  src/version.cpp)
# The integrator and the vector kernels evaluate each floating-point expression as written (no
# fused multiply-add where -march allows one), so that mslv's Adams engine and CVODES give the
# same bits (src/adams_integrator.hpp).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/adams_integrator.cpp src/nvector_kernels.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
endif()
add_library(mslv::mslv ALIAS mslv)
set_target_properties(mslv PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME mslv)
target_compile_features(mslv PUBLIC cxx_std_17)
# include/mslv/version.hpp is configured from the project version into the build tree.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/mslv/version.hpp @ONLY)
target_include_directories(mslv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# -DBUILD_SHARED_LIBS=ON builds libmslv.so: SUNDIALS and toml++ stay private (a consumer needs
# neither their headers nor, with a static SUNDIALS, their libraries), and a version script
# exports only the C++ API (namespace mslv) and the C API (mslv_*).
get_target_property(MSLV_LIBRARY_TYPE mslv TYPE)
if(MSLV_LIBRARY_TYPE STREQUAL "SHARED_LIBRARY")
  set_target_properties(mslv PROPERTIES VERSION ${PROJECT_VERSION}
                        SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    target_link_options(mslv PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/mslv.map")
    set_property(TARGET mslv APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/mslv.map)
  endif()
endif()
target_link_libraries(mslv
  PUBLIC Eigen3::Eigen
  PRIVATE ${MSLV_SUNDIALS_LIBS})
if(MSLV_SANITIZE OR MSLV_BUILD_FUZZERS OR MSLV_TOML_HEADER_ONLY)
  # toml++ from its headers (TOML_HEADER_ONLY defaults to 1), instrumented with the rest.
  get_target_property(MSLV_TOML_INCLUDES tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(mslv SYSTEM PRIVATE ${MSLV_TOML_INCLUDES})
else()
  target_link_libraries(mslv PRIVATE tomlplusplus::tomlplusplus)
endif()
target_include_directories(mslv PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_compile_options(mslv PRIVATE ${MSLV_WARNINGS})
target_compile_definitions(mslv PRIVATE MSLV_VERSION="${PROJECT_VERSION}")
# Including simulation.hpp costs about 7 s of parsing and template instantiation (most of a
# library file's compile time, at any -O level): parsed once per build into a precompiled header.
target_precompile_headers(mslv PRIVATE <mslv/simulation/simulation.hpp> <mslv/io/mission_loader.hpp>)

if(MSLV_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  add_executable(mslv-run src/cli/mslv_run.cpp)
  target_link_libraries(mslv-run PRIVATE mslv::mslv CLI11::CLI11)
  target_compile_options(mslv-run PRIVATE ${MSLV_WARNINGS})
  target_compile_definitions(mslv-run PRIVATE MSLV_VERSION="${PROJECT_VERSION}")
  if(SKBUILD)
    install(TARGETS mslv-run RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  else()
    install(TARGETS mslv-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()

# ---- Python extension (pip install . builds it through scikit-build-core) -------------------
if(MSLV_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE
    bindings/module.cpp
    bindings/bind_errors.cpp
    bindings/bind_mission.cpp
    bindings/lifetime.cpp
    bindings/bind_guidance.cpp
    bindings/bind_simulation.cpp
    bindings/bind_io.cpp
    bindings/bind_analysis.cpp)
  target_link_libraries(_core PRIVATE mslv::mslv)
  target_compile_options(_core PRIVATE ${MSLV_WARNINGS})
  # Every binding file includes bindings.hpp (pybind11 and the engine's headers): parsed once.
  target_precompile_headers(_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bindings/bindings.hpp)
  target_compile_definitions(_core PRIVATE MSLV_VERSION="${PROJECT_VERSION}")
  if(SKBUILD)
    install(TARGETS _core LIBRARY DESTINATION mslv)
    install(DIRECTORY data/ DESTINATION mslv/data)
  endif()
endif()

# ---- install + package config (the C++ library; not part of a wheel) -----------------------
if(NOT SKBUILD)
  install(TARGETS mslv EXPORT mslvTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/mslv DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${PROJECT_BINARY_DIR}/include/mslv/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mslv)
  install(EXPORT mslvTargets NAMESPACE mslv:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mslv)
  if(MSLV_LIBRARY_TYPE STREQUAL "STATIC_LIBRARY")
    set(MSLV_STATIC_LIBRARY TRUE)
  else()
    set(MSLV_STATIC_LIBRARY FALSE)
  endif()
  include(CMakePackageConfigHelpers)
  configure_package_config_file(cmake/mslvConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mslvConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mslv)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mslvConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mslvConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mslvConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mslv)
  install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mslv)
endif()

if(MSLV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)  # built and run by the tests
  add_test(NAME example_testbed_loop
           COMMAND testbed_loop ${PROJECT_SOURCE_DIR}/data/missions/mslv_default.toml --quiet)
endif()

option(MSLV_BUILD_BENCH "Build the benchmark program bench_mslv (bench/, docs/performance.md)" ON)
add_subdirectory(bench)

if(MSLV_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
