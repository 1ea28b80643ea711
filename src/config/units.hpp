#pragma once
// Internal to the config module: units with their factors to SI, allowed ranges, number text.
#include <limits>
#include <string>

namespace inpipe::config::detail {

// A unit: si = value * mul / div. Factors are split so that decimal values in common units convert
// to the nearest double (82 mm -> 82 / 1000 == 0.082, 14 in -> 14 * 254 / 10000 == 0.3556).
struct Unit {
  std::string name;     // as written in files and messages ("1" or "" when dimensionless)
  double mul = 1.0;
  double div = 1.0;
  std::string si_name;  // the SI unit it converts to
  double to_si(double v) const { return v * mul / div; }
  double from_si(double si) const { return si * div / mul; }
  bool is_si() const { return mul == 1.0 && div == 1.0; }
};
Unit si_unit(const std::string& name);

// An allowed range. Limits are stored in SI, converted from the unit they were stated in.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  Unit stated;  // the unit the limits were stated in (the reference shows them in it)
  bool contains(double si) const;
  // e.g. "in [9, 22] in (= [0.2286, 0.5588] m)", "> 0 kg"; limits shown in `shown`.
  std::string describe(const Unit& shown) const;
};
Range any_value();
Range positive(const Unit& u);
Range non_negative(const Unit& u);
Range closed(double lo, double hi, const Unit& u);       // [lo, hi]
Range open_closed(double lo, double hi, const Unit& u);  // (lo, hi]
Range open(double lo, double hi, const Unit& u);         // (lo, hi)

// The shortest text that reads back as the same double (std::to_chars), e.g. "0.082", "3000".
std::string exact_number(double v);

}  // namespace inpipe::config::detail
