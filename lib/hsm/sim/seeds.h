#pragma once
// The simulator's seeded random streams. Every random choice of `hsm simulate` derives from
// SimulateOptions::seed, so a run is the same whatever the thread count:
//  * the people's days: SampleDay(world, day, seed) (world.h);
//  * random calls (days.h): Mix(Mix(seed, kCallSalt), day), one draw
//    HashUniform01(., tick * 4096 + person) per present person and tick;
//  * sensing draws (sensing.h): Mix(Mix(seed, kSensingSalt + policy), day) for a tick's
//    observation (stream 0), Mix(that, stream) for the arrival looks (streams 1..arrival_looks)
//    and the looks while driving (kDriveStream + i for the i-th of a tick), one draw
//    HashUniform01(., tick * 4096 + person) per person seen.
#include <cstdint>

namespace hsm::sim {

constexpr uint64_t kCallSalt = 0xca11;
constexpr uint64_t kSensingSalt = 0x5e75e;
constexpr uint64_t kDriveStream = 1000;

// Mixes integers into one 64-bit seed (SplitMix64 finaliser over a running hash).
inline uint64_t Mix(uint64_t a, uint64_t b) {
  uint64_t z = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace hsm::sim
