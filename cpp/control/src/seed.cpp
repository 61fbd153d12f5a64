#include "vofleet/seed.hpp"

namespace vofleet {

std::uint64_t stream_seed(std::uint64_t seed, std::size_t stream) {
  // SplitMix64: one step from the state seed + (stream + 1) * gamma.
  std::uint64_t z = seed + (static_cast<std::uint64_t>(stream) + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace vofleet
