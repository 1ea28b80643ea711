// consumer [SCENARIO.yaml] OUT_DIR: runs one scenario through an installed inpipe's library and
// writes its run directory, as `inpipe run SCENARIO --out OUT_DIR` does.
#include <iostream>
#include <string>

#include "inpipe/config/load.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/report/run_files.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: consumer [SCENARIO.yaml] OUT_DIR\n";
    return 2;
  }
  try {
    const inpipe::config::Scenario sc =
        argc == 3 ? inpipe::config::load_scenario_file(argv[1]) : inpipe::config::default_scenario();
    const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
    const inpipe::sim::RunResult result = inpipe::sim::run(assets);
    inpipe::report::write_run_dir(argv[argc - 1], assets, result, inpipe::config::write_resolved_yaml(assets.scenario));
    std::cout << "outcome " << inpipe::sim::to_string(result.outcome) << "\n";
  } catch (const inpipe::InputError& e) {
    std::cerr << "consumer: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
