#pragma once
// Numbers in input-error messages: 10 significant digits, so that the value the user wrote is
// recognisable ("0.3556", "1e-07") without the noise of a full round trip.
#include <string>

namespace inpipe {

std::string message_number(double value);

}  // namespace inpipe
