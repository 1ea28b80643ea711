#include "config/scenario.hpp"

namespace inpipe::config {

std::string to_string(FlowDirection d) { return d == FlowDirection::against ? "against" : "with"; }

std::string to_string(RescueMode m) {
  switch (m) {
    case RescueMode::off: return "off";
  }
  return "?";
}

}  // namespace inpipe::config
