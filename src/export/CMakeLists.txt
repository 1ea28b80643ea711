# inpipe_export: the robot (and, with a scenario, its pipe network and obstacles) written for other
# simulators: MJCF for MuJoCo, URDF, and the meshes they reference as binary STL.
add_library(inpipe_export STATIC description.cpp mesh_files.cpp mjcf.cpp urdf.cpp xml_text.cpp export.cpp)
inpipe_module(export)
target_link_libraries(inpipe_export PUBLIC inpipe::sim inpipe::config inpipe::network inpipe::obstacles inpipe::robot inpipe::core)
