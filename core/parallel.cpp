#include "core/parallel.hpp"

#include <thread>

namespace gnp {

namespace {
int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}
}  // namespace

parallel_executor::parallel_executor(int threads)
    : m_threads(resolve_threads(threads)), m_arena(m_threads) {}

}  // namespace gnp
