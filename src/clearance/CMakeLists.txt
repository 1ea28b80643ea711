# Clearance queries (the only module that includes FCL; FCL's octree type brings OctoMap, privately).
add_library(inpipe_clearance STATIC clearance.cpp)
inpipe_module(clearance)
target_link_libraries(inpipe_clearance
  PUBLIC inpipe::core inpipe::network Eigen3::Eigen
  PRIVATE PkgConfig::FCL octomap)
# The header forward-declares octomap::OcTree; users that build trees include OctoMap themselves.
