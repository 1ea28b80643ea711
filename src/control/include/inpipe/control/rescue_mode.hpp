#pragma once
// Which self-rescue runs (control/rescue_machine.hpp): none, the paper's reactive machine, or the
// reactive machine with FCL look-ahead. Plain data, shared with the scenario (config::RescueMode).
namespace inpipe::control {

enum class RescueMode { off, reactive, predictive };

}  // namespace inpipe::control
