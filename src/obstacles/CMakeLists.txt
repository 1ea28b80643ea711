# Module obstacles: sediment recipes -> OctoMap octrees (and the surface the wheels ride on), and
# discrete wall obstacles -> triangle meshes. Eigen and OctoMap only: no Bullet, FCL or YAML here.
add_library(inpipe_obstacles STATIC
  obstacle_spec.cpp
  sediment.cpp
  sediment_file.cpp
  sediment_surface.cpp
  voxels.cpp
  discrete.cpp)
inpipe_module(obstacles)
# OctoMap stays inside: public headers forward-declare octomap::OcTree and octomap::OcTreeKey.
target_link_libraries(inpipe_obstacles PUBLIC inpipe::core inpipe::network Eigen3::Eigen PRIVATE octomap)
