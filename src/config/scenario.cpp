#include "config/scenario.hpp"

namespace inpipe::config {

std::string to_string(FlowDirection d) { return d == FlowDirection::against ? "against" : "with"; }

std::string to_string(RescueMode m) {
  switch (m) {
    case RescueMode::off: return "off";
    case RescueMode::reactive: return "reactive";
    case RescueMode::predictive: return "predictive";
  }
  return "?";
}

std::string to_string(Localization l) { return l == Localization::odometry ? "odometry" : "ground_truth"; }

}  // namespace inpipe::config
