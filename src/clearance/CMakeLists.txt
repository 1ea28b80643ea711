# Clearance queries (the only module that includes FCL).
find_package(PkgConfig REQUIRED)
# GLOBAL: the pitfall tests in tests/unit/clearance call FCL directly and link the same target.
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET GLOBAL fcl)
find_package(octomap REQUIRED)

# FCL's pkg-config file puts -std=c++11 into the imported target's compile options, which CMake
# places AFTER the -std flag it derives from CMAKE_CXX_STANDARD, so C++11 would win (GCC takes the
# last -std). Strip every -std= from the imported target; CMAKE_CXX_STANDARD 17 then applies alone.
get_target_property(_inpipe_fcl_opts PkgConfig::FCL INTERFACE_COMPILE_OPTIONS)
if(_inpipe_fcl_opts)
  list(FILTER _inpipe_fcl_opts EXCLUDE REGEX "^-std=")
  set_target_properties(PkgConfig::FCL PROPERTIES INTERFACE_COMPILE_OPTIONS "${_inpipe_fcl_opts}")
endif()

add_library(inpipe_clearance STATIC clearance.cpp)
target_link_libraries(inpipe_clearance
  PUBLIC inpipe_core inpipe_network Eigen3::Eigen
         ${OCTOMAP_LIBRARIES}
  PRIVATE PkgConfig::FCL)
target_include_directories(inpipe_clearance PUBLIC ${OCTOMAP_INCLUDE_DIRS})
# The header forward-declares octomap::OcTree; users that build trees include OctoMap themselves.
