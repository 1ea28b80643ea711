#pragma once
// The Sobol' low-discrepancy sequence (Sobol' 1967) with the direction numbers of Joe & Kuo (2008,
// their table new-joe-kuo-6.21201, dimensions 2-25), in natural order: the integer coordinate of
// point i in dimension d is the XOR of the direction numbers v_{d,b} over the set bits b of i, so
// point i is computed directly from i (no recurrence over earlier points). Dimension 1 is the van
// der Corput sequence. Randomized by a digital shift (an XOR with random bits per dimension), which
// keeps the sequence's stratification and makes each shifted copy an unbiased, independent design.
#include <cstdint>
#include <vector>

namespace inpipe::stats {

constexpr int kSobolMaxDimension = 25;
constexpr int kSobolBits = 52;  // points are multiples of 2^-52

// The primitive polynomial and initial direction numbers of dimension d (2 <= d <= 25): degree s,
// the coefficients a (bits a_1 .. a_{s-1}, highest first) and m_1 .. m_s.
struct SobolDirection {
  int degree;
  unsigned coefficients;
  std::vector<unsigned> m;
};
const SobolDirection& sobol_direction(int dimension);

// The integer coordinate (in units of 2^-52) of point `index` in dimension 1 <= dimension <= 25;
// std::invalid_argument outside that range or for index >= 2^52.
std::uint64_t sobol_integer(std::uint64_t index, int dimension);

// (sobol_integer(index, d) XOR shift + 1/2) 2^-52: in (0, 1), never 0 or 1; shift < 2^52.
double sobol_unit(std::uint64_t index, int dimension, std::uint64_t shift);

}  // namespace inpipe::stats
