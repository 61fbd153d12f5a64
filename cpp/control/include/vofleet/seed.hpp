// Seeds of independent random streams, the same with every standard library and machine.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vofleet {

/// SplitMix64 (Steele, Lea and Flood 2014) of seed + (stream + 1) * golden gamma: the seed of
/// stream `stream` of `seed` (a robot's sensing noise, its symmetry breaking).
std::uint64_t stream_seed(std::uint64_t seed, std::size_t stream);

}  // namespace vofleet
