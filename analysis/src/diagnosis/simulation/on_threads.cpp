#include "on_threads.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include <omp.h>

namespace ballast::analysis::diagnosis {

void on_threads(std::size_t count, const std::function<void(std::size_t)>& body) {
  std::vector<std::exception_ptr> failed(count);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    omp_set_num_threads(1);
    for (std::size_t m; (m = next++) < count;) {
      try {
        body(m);
      } catch (...) {
        failed[m] = std::current_exception();
      }
    }
  };
  const int threads_before = omp_get_max_threads();
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(count, static_cast<std::size_t>(threads_before)); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  omp_set_num_threads(threads_before);
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
}

}  // namespace ballast::analysis::diagnosis
