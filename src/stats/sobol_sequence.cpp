#include "inpipe/stats/sobol_sequence.hpp"

#include <array>
#include <stdexcept>

namespace inpipe::stats {

namespace {
// Joe & Kuo (2008), new-joe-kuo-6.21201: dimension d = 2 .. 25 as {s, a, {m_1 .. m_s}}.
const std::vector<SobolDirection>& table() {
  static const std::vector<SobolDirection> t = {
      {1, 0, {1}},
      {2, 1, {1, 3}},
      {3, 1, {1, 3, 1}},
      {3, 2, {1, 1, 1}},
      {4, 1, {1, 1, 3, 3}},
      {4, 4, {1, 3, 5, 13}},
      {5, 2, {1, 1, 5, 5, 17}},
      {5, 4, {1, 1, 5, 5, 5}},
      {5, 7, {1, 1, 7, 11, 19}},
      {5, 11, {1, 1, 5, 1, 1}},
      {5, 13, {1, 1, 1, 3, 11}},
      {5, 14, {1, 3, 5, 5, 31}},
      {6, 1, {1, 3, 3, 9, 7, 49}},
      {6, 13, {1, 1, 1, 15, 21, 21}},
      {6, 16, {1, 3, 1, 13, 27, 49}},
      {6, 19, {1, 1, 1, 15, 7, 5}},
      {6, 22, {1, 3, 1, 15, 13, 25}},
      {6, 25, {1, 1, 5, 5, 19, 61}},
      {7, 1, {1, 3, 7, 11, 23, 15, 103}},
      {7, 4, {1, 3, 7, 13, 13, 15, 69}},
      {7, 7, {1, 1, 3, 13, 7, 35, 63}},
      {7, 8, {1, 3, 5, 9, 1, 25, 53}},
      {7, 14, {1, 3, 1, 13, 9, 35, 107}},
      {7, 19, {1, 3, 1, 5, 27, 61, 31}},
  };
  return t;
}

using Directions = std::array<std::uint64_t, kSobolBits>;  // v_{d,1} .. v_{d,52} in units of 2^-52

// Bratley & Fox's recurrence: m_k = 2 a_1 m_{k-1} ^ 4 a_2 m_{k-2} ^ ... ^ 2^(s-1) a_{s-1} m_{k-s+1}
// ^ 2^s m_{k-s} ^ m_{k-s}; v_k = m_k / 2^k.
Directions directions(int dimension) {
  Directions v{};
  if (dimension == 1) {
    for (int k = 1; k <= kSobolBits; ++k) v[k - 1] = std::uint64_t(1) << (kSobolBits - k);
    return v;
  }
  const SobolDirection& dir = table()[dimension - 2];
  const int s = dir.degree;
  std::vector<std::uint64_t> m(kSobolBits + 1, 0);
  for (int k = 1; k <= s && k <= kSobolBits; ++k) m[k] = dir.m[k - 1];
  for (int k = s + 1; k <= kSobolBits; ++k) {
    std::uint64_t x = m[k - s] ^ (m[k - s] << s);
    for (int q = 1; q < s; ++q)
      if ((dir.coefficients >> (s - 1 - q)) & 1u) x ^= m[k - q] << q;
    m[k] = x;
  }
  for (int k = 1; k <= kSobolBits; ++k) v[k - 1] = m[k] << (kSobolBits - k);
  return v;
}

const std::vector<Directions>& all_directions() {
  static const std::vector<Directions> all = [] {
    std::vector<Directions> d;
    for (int dim = 1; dim <= kSobolMaxDimension; ++dim) d.push_back(directions(dim));
    return d;
  }();
  return all;
}
}  // namespace

const SobolDirection& sobol_direction(int dimension) {
  if (dimension < 2 || dimension > kSobolMaxDimension)
    throw std::invalid_argument("sobol_direction: dimension must be in 2 .. 25");
  return table()[dimension - 2];
}

std::uint64_t sobol_integer(std::uint64_t index, int dimension) {
  if (dimension < 1 || dimension > kSobolMaxDimension)
    throw std::invalid_argument("sobol_integer: dimension must be in 1 .. 25");
  if (index >> kSobolBits) throw std::invalid_argument("sobol_integer: index must be < 2^52");
  const Directions& v = all_directions()[dimension - 1];
  std::uint64_t x = 0;
  for (int b = 0; index; ++b, index >>= 1)
    if (index & 1u) x ^= v[b];
  return x;
}

double sobol_unit(std::uint64_t index, int dimension, std::uint64_t shift) {
  if (shift >> kSobolBits) throw std::invalid_argument("sobol_unit: shift must be < 2^52");
  return (double(sobol_integer(index, dimension) ^ shift) + 0.5) * 0x1.0p-52;
}

}  // namespace inpipe::stats
