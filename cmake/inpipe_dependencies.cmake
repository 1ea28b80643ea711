# The third-party packages inpipe's modules link, found the same way by the build and by
# inpipeConfig.cmake (an installed inpipe's static libraries need them at link time).
# All are Debian 12 packages (scripts/install-deps.sh).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(yaml-cpp)
find_dependency(nlohmann_json 3)
find_dependency(Threads)
find_dependency(octomap)
find_dependency(PkgConfig)
# Double-precision Bullet only (the single-precision build is what find_package(Bullet) finds).
if(NOT TARGET PkgConfig::BULLET64)
  pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET GLOBAL bullet-float64)
endif()
if(NOT TARGET PkgConfig::FCL)
  pkg_check_modules(FCL REQUIRED IMPORTED_TARGET GLOBAL fcl)
  # FCL's pkg-config file puts -std=c++11 into the imported target's compile options, which CMake
  # places after the -std flag it derives from CMAKE_CXX_STANDARD, so C++11 would win (GCC takes
  # the last -std). Strip every -std= from the imported target.
  get_target_property(_inpipe_fcl_opts PkgConfig::FCL INTERFACE_COMPILE_OPTIONS)
  if(_inpipe_fcl_opts)
    list(FILTER _inpipe_fcl_opts EXCLUDE REGEX "^-std=")
    set_target_properties(PkgConfig::FCL PROPERTIES INTERFACE_COMPILE_OPTIONS "${_inpipe_fcl_opts}")
  endif()
endif()
