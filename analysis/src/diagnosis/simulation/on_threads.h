#pragma once
// Work items side by side on plain threads, each engine on one OpenMP thread of its own.
#include <cstddef>
#include <functional>

namespace ballast::analysis::diagnosis {

// body(m) for every m in [0, count), the items taken in turn by as many plain threads as OpenMP
// would use (this one among them), each running with one OpenMP thread. Plain threads, not an
// OpenMP loop: inside one, every parallel region of the engine opens a nested team, and two
// quick-profile compression tests took 190 and 280 s side by side, against 40 and 51 s so. (Those
// two runs were also wrong, which is how the neighbour search's reliance on getting the threads it
// asked for was found: SolverDeterminism.ARunInsideAnotherParallelRegion...) Called from inside an
// item, it runs the nested items in turn on that item's thread. An exception is kept per item; the
// first is rethrown once every thread has ended.
void on_threads(std::size_t count, const std::function<void(std::size_t)>& body);

}  // namespace ballast::analysis::diagnosis
