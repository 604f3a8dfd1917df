find_package(Catch2 REQUIRED)
file(GLOB MSLV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp)
add_executable(mslv_tests ${MSLV_TEST_SOURCES})
target_link_libraries(mslv_tests PRIVATE mslv::mslv Catch2::Catch2)
target_compile_options(mslv_tests PRIVATE ${MSLV_WARNINGS})
target_compile_definitions(mslv_tests PRIVATE
  MSLV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MSLV_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME cpp_tests COMMAND mslv_tests)
