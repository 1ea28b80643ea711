# The loop (run.cpp) is one file per phase over the run's state (run_state.hpp): start, sense,
# estimate, decide (with self_rescue), actuate, record, and the monitors.
add_library(inpipe_sim STATIC stance.cpp assets.cpp passive_drive.cpp run_spec.cpp run.cpp start.cpp sense.cpp estimate.cpp
            decide.cpp self_rescue.cpp actuate.cpp record.cpp monitors.cpp two_wheel.cpp wall_gaps.cpp
            physics_drive.cpp analytic_wall.cpp route_map.cpp insertion.cpp folded.cpp)
inpipe_module(sim)
target_link_libraries(inpipe_sim PUBLIC inpipe::core inpipe::config inpipe::network inpipe::obstacles inpipe::robot inpipe::control inpipe::physics inpipe::clearance)
