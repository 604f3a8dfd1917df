# A downstream project: finds the installed mslv package and links mslv::mslv.
cmake_minimum_required(VERSION 3.20)
project(mslv_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mslv REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mslv::mslv)
