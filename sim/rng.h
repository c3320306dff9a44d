// Named random streams for the simulation.
//
// Every random draw in the simulator comes from a named stream ("human",
// "sensor-kitchen", ...). RngStreams hands out one std::mt19937_64 per name,
// created on first use and seeded from the scenario seed and the name alone:
//
//   stream seed = splitmix64(splitmix64(scenario seed) ^ fnv1a64(name))
//
// So adding a stream (a new sensor, a new noise source) never changes the
// draws of another stream, and the order in which streams are first used does
// not matter either. std::mt19937_64 is fully specified by the C++ standard;
// the standard distributions are not (their algorithms are the library's
// choice), so the draws that must be reproducible everywhere use the
// hand-written helpers below instead of <random>'s distributions.
#pragma once

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <string_view>

namespace cohabit::sim {

/// 64-bit FNV-1a hash of `bytes` (offset basis 14695981039346656037,
/// prime 1099511628211).
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes) noexcept;

/// Continues a 64-bit FNV-1a hash `h` over more `bytes`.
[[nodiscard]] std::uint64_t fnv1a64(std::uint64_t h, std::string_view bytes) noexcept;

/// SplitMix64 finaliser: a fixed bijective mix of `x`.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x) noexcept;

/// The seed of stream `name` under scenario seed `seed`.
[[nodiscard]] std::uint64_t stream_seed(std::uint64_t seed, std::string_view name) noexcept;

/// A uniform draw in [0, 1) with 53 random bits (one generator call).
[[nodiscard]] double uniform01(std::mt19937_64& gen) noexcept;

/// A normal draw with the given mean and standard deviation (Box-Muller,
/// two generator calls per draw, no cached second value).
[[nodiscard]] double normal(std::mt19937_64& gen, double mean, double sd) noexcept;

/// One generator per name, each seeded from (scenario seed, name).
class RngStreams {
 public:
  /// Streams for the scenario seed `seed`.
  explicit RngStreams(std::uint64_t seed) noexcept : seed_(seed) {}

  /// The generator of stream `name`, created (freshly seeded) on first use.
  /// The reference stays valid for the lifetime of this object.
  std::mt19937_64& stream(std::string_view name);

  /// The scenario seed.
  [[nodiscard]] std::uint64_t seed() const noexcept { return seed_; }

  /// Number of streams created so far.
  [[nodiscard]] std::size_t size() const noexcept { return streams_.size(); }

 private:
  std::uint64_t seed_;
  std::map<std::string, std::mt19937_64, std::less<>> streams_;
};

}  // namespace cohabit::sim
