# The catalog over seeds (label catalog; tests/catalog/README.md): every benches/scenarios file at
# seeds 1-16 against the outcomes pinned in outcomes.csv, in round-robin shards of the study so that
# `ctest -j2` runs two at a time; that the study lists every scenario file; that the README's
# catalog table is the one the pins make.
add_executable(catalog_check catalog_check.cpp)
target_link_libraries(catalog_check PRIVATE inpipe::study inpipe::config inpipe::core)
set(_study ${PROJECT_SOURCE_DIR}/benches/studies/catalog.yaml)
set(_pins ${CMAKE_CURRENT_SOURCE_DIR}/outcomes.csv)
# Assumed: 8 shards, a few minutes each on one core (the measured time is in README.md here).
set(_shards 8)
math(EXPR _last "${_shards} - 1")
foreach(i RANGE 0 ${_last})
  add_test(NAME catalog.Shard${i}of${_shards}
           COMMAND catalog_check run ${_study} ${_pins} ${CMAKE_CURRENT_BINARY_DIR}/shard${i} --shard ${i}/${_shards})
  set_tests_properties(catalog.Shard${i}of${_shards} PROPERTIES LABELS catalog TIMEOUT 3600)
endforeach()
add_test(NAME catalog.EveryScenarioIsInTheStudy
         COMMAND catalog_check list ${_study} ${PROJECT_SOURCE_DIR}/benches/scenarios)
add_test(NAME catalog.ReadmeTableIsThePins COMMAND catalog_check readme ${_pins} ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(catalog.EveryScenarioIsInTheStudy catalog.ReadmeTableIsThePins PROPERTIES LABELS catalog)
