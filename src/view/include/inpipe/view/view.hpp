#pragma once
// `inpipe view`: one self-contained HTML page (three.js inlined, the run's data embedded as JSON)
// that replays a run directory written by `inpipe run` (trajectory.csv + resolved.yaml, and
// summary.json when present), and a headless-Chromium screenshot of it.
#include <string>

namespace inpipe::view {

// The page for RUN_DIR. Throws InputError naming the file for a missing directory or file and for a
// malformed trajectory.csv or resolved.yaml.
std::string build_html(const std::string& run_dir);

// Writes build_html(run_dir) to out_file. Throws InputError if it cannot be written.
void write_html(const std::string& run_dir, const std::string& out_file);

// The Chromium executable (PATH lookup of chromium, chromium-browser); empty if there is none.
std::string find_chromium();

// Renders html_file headless at 1280x800, seeked and paused at t_s, into png_file.
// Throws InputError naming the Debian package `chromium` when Chromium is missing, and
// std::runtime_error if it ran but wrote no screenshot.
void render_png(const std::string& html_file, const std::string& png_file, double t_s);

// Chromium's --dump-dom of html_file?t=t_s (the DOM after the page's scripts ran).
std::string dump_dom(const std::string& html_file, double t_s);

}  // namespace inpipe::view
