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

# What is built besides the library, the inpipe CLI and the bench executables:
option(INPIPE_BUILD_TESTS "build the test suite (needs GoogleTest)" ON)
option(INPIPE_WITH_VIEW "build 'inpipe view', the HTML replay (needs npm at build time for three.js)" ON)
# The sanitizer build of .ci/run's asan step (clang only): every target with ASan and UBSan (any
# report fatal) and libFuzzer's coverage instrumentation, and the loaders' fuzzers (tests/fuzz).
option(INPIPE_FUZZ "build with ASan, UBSan and the libFuzzer harnesses of tests/fuzz (clang)" OFF)
if(INPIPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "INPIPE_FUZZ needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                        "(Debian packages clang-14 libclang-rt-14-dev: scripts/install-deps.sh --sanitizers)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/inpipe_module.cmake)
include(cmake/inpipe_dependencies.cmake)

# The modules, bottom layer first; each is a static library inpipe::<module> whose public headers
# live under src/<module>/include/inpipe/<module>/ (docs/architecture.md has the map).
set(INPIPE_MODULES core stats network obstacles clearance robot control physics config sim report analysis study export design)
if(INPIPE_WITH_VIEW)
  list(APPEND INPIPE_MODULES view)
endif()
foreach(m IN LISTS INPIPE_MODULES)
  add_subdirectory(src/${m})
endforeach()
add_subdirectory(src/cli)
add_subdirectory(benches)
# The Python package (python/): built when pybind11 and the Python headers are found.
option(INPIPE_WITH_PYTHON "build the Python bindings (needs pybind11-dev and python3-dev)" ON)
if(INPIPE_WITH_PYTHON)
  add_subdirectory(python)
endif()

# One target that links every module, for projects that do not want to pick.
add_library(inpipe_all INTERFACE)
set_target_properties(inpipe_all PROPERTIES EXPORT_NAME inpipe)
foreach(m IN LISTS INPIPE_MODULES)
  target_link_libraries(inpipe_all INTERFACE inpipe_${m})
endforeach()
add_library(inpipe::inpipe ALIAS inpipe_all)
install(TARGETS inpipe_all EXPORT inpipeTargets)

# find_package(inpipe) from an installed prefix: lib/cmake/inpipe/inpipeConfig.cmake.
include(CMakePackageConfigHelpers)
set(INPIPE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/inpipe)
install(EXPORT inpipeTargets NAMESPACE inpipe:: DESTINATION ${INPIPE_CMAKE_DIR})
configure_package_config_file(cmake/inpipeConfig.cmake.in ${PROJECT_BINARY_DIR}/inpipeConfig.cmake
                              INSTALL_DESTINATION ${INPIPE_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/inpipeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/inpipeConfig.cmake ${PROJECT_BINARY_DIR}/inpipeConfigVersion.cmake
              cmake/inpipe_dependencies.cmake
        DESTINATION ${INPIPE_CMAKE_DIR})
install(FILES LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(INPIPE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
