// The remeasure benches' main(): bad input (a scenario directory or file that does not load)
// exits 2 with the loader's message, any other exception exits 1, naming the program.
#pragma once

#include <cstdio>
#include <exception>

#include "inpipe/core/error.hpp"

namespace inpipe::remeasure {

template <class Body>
int guarded_main(const char* program, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace inpipe::remeasure
