#include "sim/rng.h"

#include <cmath>
#include <numbers>

namespace cohabit::sim {

std::uint64_t fnv1a64(std::uint64_t h, std::string_view bytes) noexcept {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  return fnv1a64(14695981039346656037ULL, bytes);
}

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t stream_seed(std::uint64_t seed, std::string_view name) noexcept {
  return splitmix64(splitmix64(seed) ^ fnv1a64(name));
}

double uniform01(std::mt19937_64& gen) noexcept {
  return static_cast<double>(gen() >> 11) * 0x1.0p-53;
}

double normal(std::mt19937_64& gen, double mean, double sd) noexcept {
  const double u1 = 1.0 - uniform01(gen);  // (0, 1]: log() stays finite
  const double u2 = uniform01(gen);
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return mean + sd * z;
}

std::mt19937_64& RngStreams::stream(std::string_view name) {
  auto it = streams_.find(name);
  if (it == streams_.end()) {
    it = streams_.emplace(std::string(name), std::mt19937_64(stream_seed(seed_, name))).first;
  }
  return it->second;
}

}  // namespace cohabit::sim
