#include "inpipe/obstacles/obstacle_spec.hpp"

#include <stdexcept>

namespace inpipe::obstacles {

// The names are the ones scenario files use, so they must not change.
std::string to_string(SedimentKind k) {
  switch (k) {
    case SedimentKind::mound: return "mound";
    case SedimentKind::bed: return "bed";
    case SedimentKind::dunes: return "dunes";
  }
  throw std::logic_error("to_string: unknown SedimentKind");
}

std::string to_string(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::step: return "step";
    case ObstacleKind::weld_bead: return "weld_bead";
    case ObstacleKind::debris_block: return "debris_block";
    case ObstacleKind::nodules: return "nodules";
  }
  throw std::logic_error("to_string: unknown ObstacleKind");
}

}  // namespace inpipe::obstacles
