cmake_minimum_required(VERSION 3.20)
project(mslv VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Trajectory simulation engine for multi-stage micro-satellite launch vehicles")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MSLV_BUILD_TESTS "Build the C++ tests" ON)
option(MSLV_BUILD_CLI "Build the mslv-run command" ON)
option(MSLV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(tomlplusplus REQUIRED)

set(MSLV_WARNINGS -Wall -Wextra)
if(MSLV_WARNINGS_AS_ERRORS)
  list(APPEND MSLV_WARNINGS -Werror)
endif()

add_library(mslv
  src/cvode_integrator.cpp
  src/simulation.cpp
  src/model_factory.cpp
  src/mission_validation.cpp
  src/mission_loader.cpp
  src/csv_table.cpp
  src/output_writers.cpp)
add_library(mslv::mslv ALIAS mslv)
set_target_properties(mslv PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME mslv)
target_compile_features(mslv PUBLIC cxx_std_17)
target_include_directories(mslv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mslv
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared tomlplusplus::tomlplusplus)
target_compile_options(mslv PRIVATE ${MSLV_WARNINGS})
target_compile_definitions(mslv PRIVATE MSLV_VERSION="${PROJECT_VERSION}")

if(MSLV_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  add_executable(mslv-run src/cli/mslv_run.cpp)
  target_link_libraries(mslv-run PRIVATE mslv::mslv CLI11::CLI11)
  target_compile_options(mslv-run PRIVATE ${MSLV_WARNINGS})
  target_compile_definitions(mslv-run PRIVATE MSLV_VERSION="${PROJECT_VERSION}")
  install(TARGETS mslv-run RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---- install + package config -------------------------------------------------------------
install(TARGETS mslv EXPORT mslvTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mslv DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mslvTargets NAMESPACE mslv:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mslv)
get_target_property(MSLV_LIBRARY_TYPE mslv TYPE)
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

if(MSLV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
