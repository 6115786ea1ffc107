# A program built against an installed Volumetrics (cmake --install), as a user's project would be:
# find_package(Volumetrics) and the namespaced targets. Built and run by tests/install/install_test.sh.
cmake_minimum_required(VERSION 3.25)
project(volumetrics_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Volumetrics 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Volumetrics::backend Volumetrics::io)
