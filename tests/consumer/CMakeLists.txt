# A project outside inpipe's tree that uses an installed inpipe the way a downstream project would:
# find_package(inpipe) from the install prefix, link inpipe:: targets, run a scenario.
# Built and run by tests/consumer/check_install.cmake (ctest: install.ConsumerProject).
cmake_minimum_required(VERSION 3.22)
project(inpipe_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(inpipe 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE inpipe::sim inpipe::config inpipe::report)
