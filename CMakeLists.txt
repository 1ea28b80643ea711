cmake_minimum_required(VERSION 3.22)
project(inpipe LANGUAGES CXX VERSION 0.1.0)

# C++17 everywhere; our flag must win over the -std=c++11 that FCL's pkg-config adds.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# No -ffast-math: results must be reproducible bit for bit.
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet only (NOTES: the single-precision build is what find_package(Bullet) finds).
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)

enable_testing()
find_package(GTest REQUIRED)

# INPIPE_ONLY_MODULES lets a developer configure a subset while other modules are being written,
# e.g. -DINPIPE_ONLY_MODULES="core;control". Empty (the default) builds everything, including
# modules added after a build directory was first configured.
set(INPIPE_ALL_MODULES core network obstacles clearance robot control config physics sim report analysis view cli)
set(INPIPE_ONLY_MODULES "" CACHE STRING "build only these modules (empty: all)")
if(INPIPE_ONLY_MODULES)
  set(INPIPE_MODULES ${INPIPE_ONLY_MODULES})
else()
  set(INPIPE_MODULES ${INPIPE_ALL_MODULES})
endif()
foreach(m IN LISTS INPIPE_MODULES)
  add_subdirectory(src/${m})
endforeach()
add_subdirectory(tests)
if("cli" IN_LIST INPIPE_MODULES)
  add_subdirectory(benches)
endif()
