# Fuzzing harnesses over the loaders (README.md here). Every build replays each harness's seed
# corpus (the repository's own files) and its regression inputs (regressions/<harness>/), label
# fuzz-replay. A build with INPIPE_FUZZ (clang, libFuzzer) also makes each harness a fuzzer and
# runs it briefly with a fixed seed and a fixed count of inputs, label fuzz.
add_library(inpipe_fuzz_targets STATIC targets.cpp)
target_link_libraries(inpipe_fuzz_targets PUBLIC inpipe::config inpipe::network inpipe::obstacles inpipe::study)
target_compile_definitions(inpipe_fuzz_targets PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fuzz_replay replay.cpp)
target_link_libraries(fuzz_replay PRIVATE inpipe_fuzz_targets)

# The seed corpus of each harness: the repository's files of that kind (directories are read
# recursively), and hand-written ones where the repository keeps none (seeds/).
set(src ${PROJECT_SOURCE_DIR})
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(seeds_scenario ${src}/benches/scenarios ${src}/tests/data)
set(seeds_robot ${src}/robots ${src}/tests/data/config)
set(seeds_network ${src}/pipes)
set(seeds_study ${src}/benches/studies)
set(seeds_mc_study ${src}/benches/studies)
set(seeds_recipe ${src}/obstacles)
file(GLOB seeds_octree ${src}/obstacles/*.bt)
set(seeds_journal ${here}/seeds/journal)
set(seeds_meta ${here}/seeds/meta)
set(INPIPE_FUZZ_HARNESSES scenario robot network study mc_study recipe octree journal meta)

# How many inputs the short libFuzzer run of each harness tries, its seeds included (fixed, with a
# fixed seed: the same inputs every run). Chosen so that a run takes well under a minute (the
# scenario harness, the slowest, does about 60 inputs/s under ASan on a loaded core); the longer
# run is in README.md.
set(INPIPE_FUZZ_RUNS 2000 CACHE STRING "inputs each harness's ctest fuzz run tries")
# A backstop, not the measure of the run: run_fuzz.sh fails the test when this time ends the run
# before its count. Per input, a unit running longer than INPIPE_FUZZ_UNIT_TIMEOUT seconds is a
# finding (libFuzzer writes it as timeout-*), reached long before a runaway allocation would meet
# libFuzzer's RSS limit, whose report walks the whole heap and can take minutes at 2 GB.
set(INPIPE_FUZZ_MAX_SECONDS 600 CACHE STRING "time after which a ctest fuzz run is stopped and fails")
set(INPIPE_FUZZ_UNIT_TIMEOUT 20 CACHE STRING "seconds one input may take in a ctest fuzz run")

foreach(h IN LISTS INPIPE_FUZZ_HARNESSES)
  set(inputs ${seeds_${h}})
  if(EXISTS ${here}/regressions/${h})
    list(APPEND inputs ${here}/regressions/${h})
  endif()
  add_test(NAME fuzz.Replay.${h} COMMAND fuzz_replay ${h} ${inputs})
  set_tests_properties(fuzz.Replay.${h} PROPERTIES LABELS fuzz-replay)

  if(INPIPE_FUZZ)
    add_executable(fuzz_${h} libfuzzer_entry.cpp)
    target_compile_definitions(fuzz_${h} PRIVATE INPIPE_FUZZ_TARGET=${h})
    target_link_libraries(fuzz_${h} PRIVATE inpipe_fuzz_targets)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    # The seed files, as libFuzzer's list (it writes nothing into a directory it is not given).
    set(files "")
    foreach(s IN LISTS inputs)
      if(IS_DIRECTORY ${s})
        file(GLOB_RECURSE more LIST_DIRECTORIES false ${s}/*)
        list(SORT more)
        list(APPEND files ${more})
      else()
        list(APPEND files ${s})
      endif()
    endforeach()
    string(REPLACE ";" "," files "${files}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${h}.txt "${files}")
    set(work ${CMAKE_CURRENT_BINARY_DIR}/findings_${h})
    file(MAKE_DIRECTORY ${work})
    # The scratch directory is fixed (targets.cpp, scratch_dir) so that the run is the same every time.
    add_test(NAME fuzz.${h}
             COMMAND ${here}/run_fuzz.sh $<TARGET_FILE:fuzz_${h}> ${INPIPE_FUZZ_RUNS} ${INPIPE_FUZZ_MAX_SECONDS}
                     ${CMAKE_CURRENT_BINARY_DIR}/scratch_${h}
                     -seed_inputs=@${CMAKE_CURRENT_BINARY_DIR}/seeds_${h}.txt -timeout=${INPIPE_FUZZ_UNIT_TIMEOUT}
                     -artifact_prefix=${work}/)
    set_tests_properties(fuzz.${h} PROPERTIES LABELS fuzz)
  endif()
endforeach()

# `--target fuzz_tests`: what the tests of this directory run.
add_custom_target(fuzz_tests)
add_dependencies(fuzz_tests fuzz_replay)
if(INPIPE_FUZZ)
  foreach(h IN LISTS INPIPE_FUZZ_HARNESSES)
    add_dependencies(fuzz_tests fuzz_${h})
  endforeach()
endif()
