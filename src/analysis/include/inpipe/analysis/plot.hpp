#pragma once
// Plots for the analysis reports: gnuplot (the project's plotting tool) run on a script written
// next to its data, so that a reader can re-run or edit it.
#include <string>
#include <vector>

namespace inpipe::analysis {

// Throws InputError (<command line>, --plot) naming the package to install when no gnuplot
// executable is on PATH. Call it before any long computation.
void require_gnuplot();

// Writes text to dir/name. Throws InputError (dir, --plot) if it cannot.
void write_plot_file(const std::string& dir, const std::string& name, const std::string& text);

// Writes script to dir/script_name, runs `gnuplot script_name` in dir, and checks that every file
// of png_names exists in dir and is not empty. Throws std::runtime_error otherwise.
void run_gnuplot(const std::string& dir, const std::string& script_name, const std::string& script,
                 const std::vector<std::string>& png_names);

}  // namespace inpipe::analysis
