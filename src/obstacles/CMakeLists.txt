# Module obstacles: sediment recipes -> OctoMap octrees (and the surface the wheels ride on), and
# discrete wall obstacles -> triangle meshes. Eigen and OctoMap only: no Bullet, FCL or YAML here.
find_package(octomap REQUIRED)

add_library(inpipe_obstacles STATIC
  obstacle_spec.cpp
  sediment.cpp
  sediment_file.cpp
  sediment_surface.cpp
  voxels.cpp
  discrete.cpp)
target_include_directories(inpipe_obstacles PUBLIC ${PROJECT_SOURCE_DIR}/src ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(inpipe_obstacles PUBLIC inpipe_core inpipe_network Eigen3::Eigen ${OCTOMAP_LIBRARIES})
