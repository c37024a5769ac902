#pragma once
// How many items a loop needs before threads share it: starting a parallel region and meeting at
// its barrier costs microseconds, more than a small scene's whole step (and far more when the cores
// are shared with other work, as OpenMP threads then wait for a descheduled partner). Apart from
// parallel.h, which runs the loops, so that code built without OpenMP (the clump cloud) can ask
// whether threads will share a scene.
#include <cstddef>

namespace ballast::dem {

inline constexpr std::ptrdiff_t min_parallel_pairs = 2048;  // cheap items: pairs, sphere checks
inline constexpr std::ptrdiff_t min_parallel_bodies = 256;  // ~10x the work: clumps, list rows

}  // namespace ballast::dem
