# Benchmark executables: they print their figures; nothing here is a test.
add_executable(bench_tick bench_tick.cpp)
target_link_libraries(bench_tick PRIVATE inpipe::sim inpipe::config)
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE inpipe::network)
add_executable(bench_clearance bench_clearance.cpp)
target_link_libraries(bench_clearance PRIVATE inpipe::clearance inpipe::sim inpipe::config)
add_executable(bench_network_tick bench_network_tick.cpp)
target_link_libraries(bench_network_tick PRIVATE inpipe::sim inpipe::config)
# Negotiation rate against obstacle height per obstacle kind and rescue mode (benches/studies/).
# Sharded and resumable, like monte_carlo (the runner of src/study).
add_executable(obstacle_sweep obstacle_sweep.cpp)
target_link_libraries(obstacle_sweep PRIVATE inpipe::study inpipe::config)
# Monte Carlo over uncertain parameters, sharded and resumable (benches/studies/monte_carlo*.yaml).
add_executable(monte_carlo monte_carlo.cpp)
target_link_libraries(monte_carlo PRIVATE inpipe::study inpipe::config)
# Trials per minute on 1 and 2 threads (the thread pool of core/parallel.hpp).
add_executable(bench_trials bench_trials.cpp)
target_link_libraries(bench_trials PRIVATE inpipe::study inpipe::sim inpipe::config)
# Per-tick contact points, triangles and joint-limit impulses over a stretch of a run (diagnostics).
add_executable(contact_probe contact_probe.cpp)
target_link_libraries(contact_probe PRIVATE inpipe::sim inpipe::config)
# A physics tick on each contact path (mesh/analytic wall, Bullet's solver/the direct solve), side by side.
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE inpipe::sim inpipe::config)
# The design study: a robot family searched with NLopt over the study runner (docs/design-study.md).
add_executable(design_study design_study.cpp)
target_link_libraries(design_study PRIVATE inpipe::design inpipe::study inpipe::config)
# Compliant retraction over seeds (docs/physics-findings.md section 9; benches/remeasure/run.sh explore9).
add_executable(compliance_sweep remeasure/compliance_sweep.cpp)
target_link_libraries(compliance_sweep PRIVATE inpipe::sim inpipe::config)
# Balancing on two wheels over seeds (docs/physics-findings.md section 9; benches/remeasure/balance.sh).
add_executable(balance_sweep remeasure/balance_sweep.cpp)
target_link_libraries(balance_sweep PRIVATE inpipe::sim inpipe::config inpipe::control)
# An arm held by its string across a tee's opening (docs/physics-findings.md section 8, "Tees").
add_executable(held_arm remeasure/held_arm.cpp)
target_link_libraries(held_arm PRIVATE inpipe::sim inpipe::config)
# Robots of any topology (a fourth arm, a second ring) driven without the stabilizer
# (sim/passive_drive.hpp; docs/design-study.md, "Topologies").
add_executable(topology_drive topology_drive.cpp)
target_link_libraries(topology_drive PRIVATE inpipe::sim inpipe::config inpipe::stats)
