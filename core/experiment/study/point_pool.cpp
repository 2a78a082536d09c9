#include "core/experiment/study/point_pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace wmr::study {

std::string LocalTransport::describe() const {
  return std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
}

void LocalTransport::run(const std::vector<int>& todo, const PointWork& work, const PointDone& done,
                         std::stop_token stop) {
  std::atomic<std::size_t> next{0};
  std::mutex doneMutex;
  std::exception_ptr failure;
  std::stop_source failed;  // a point that threw stops the others
  const auto loop = [&] {
    while (!stop.stop_requested() && !failed.stop_requested()) {
      const std::size_t k = next++;
      if (k >= todo.size()) return;
      try {
        // Either stop ends the point: the caller's or a failure elsewhere.
        std::stop_source mine;
        std::stop_callback a(stop, [&] { mine.request_stop(); });
        std::stop_callback b(failed.get_token(), [&] { mine.request_stop(); });
        const std::optional<std::string> payload = work(todo[k], mine.get_token());
        if (!payload) continue;
        std::lock_guard lock(doneMutex);
        if (!failure) done(todo[k], *payload);
      } catch (...) {
        std::lock_guard lock(doneMutex);
        if (!failure) failure = std::current_exception();
        failed.request_stop();
        return;
      }
    }
  };
  const int n = int(std::min<std::size_t>(std::size_t(threads_), todo.size()));
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(loop);
    if (n > 0) loop();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace wmr::study
