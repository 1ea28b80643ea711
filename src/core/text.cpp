#include "inpipe/core/text.hpp"

#include <sstream>

namespace inpipe {

std::string message_number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace inpipe
