# A project outside enskog's tree that uses the installed package: the check that
# `cmake --install` and find_package(enskog) work (tests/install/check_install.sh).
cmake_minimum_required(VERSION 3.25)
project(enskog_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(enskog 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE enskog::enskog)
target_compile_definitions(consumer PRIVATE ENSKOG_EXECUTABLE="${enskog_EXECUTABLE}")
