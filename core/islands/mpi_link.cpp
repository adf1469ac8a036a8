#include "core/islands/mpi_link.hpp"

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <thread>

#include "core/error.hpp"

#ifdef GNP_WITH_MPI
#include <mpi.h>
#endif

namespace gnp {

bool launched_by_mpi() noexcept {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#ifdef GNP_WITH_MPI

bool mpi_transport_built() noexcept {
  return true;
}

namespace {

void check(int status, const char* call) {
  if (status == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(status, text, &length);
  throw island_failure(std::string(call) + " failed: " + std::string(text, length));
}

class mpi_link final : public island_link {
 public:
  mpi_link(std::size_t rank, std::size_t size, double timeout)
      : m_rank(rank), m_size(size), m_timeout(timeout) {}
  std::size_t index() const noexcept override { return m_rank; }
  std::size_t count() const noexcept override { return m_size; }

  std::vector<std::string> all_gather(const std::string& mine) override {
    std::uint64_t n = mine.size();
    std::vector<std::uint64_t> sizes(m_size);
    MPI_Request req;
    check(MPI_Iallgather(&n, 1, MPI_UINT64_T, sizes.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD, &req),
          "MPI_Iallgather");
    wait(req);
    std::vector<int> counts(m_size), displs(m_size);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < m_size; ++i) {
      if (total + sizes[i] > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
        throw island_failure("an island exchange exceeds 2 GiB");
      displs[i] = static_cast<int>(total);
      counts[i] = static_cast<int>(sizes[i]);
      total += sizes[i];
    }
    std::string buffer(total, '\0');
    check(MPI_Iallgatherv(mine.data(), static_cast<int>(n), MPI_BYTE, buffer.data(), counts.data(),
                          displs.data(), MPI_BYTE, MPI_COMM_WORLD, &req),
          "MPI_Iallgatherv");
    wait(req);
    std::vector<std::string> out(m_size);
    for (std::size_t i = 0; i < m_size; ++i)
      out[i] = buffer.substr(static_cast<std::size_t>(displs[i]), sizes[i]);
    return out;
  }

 private:
  void wait(MPI_Request& req) const {
    const auto start = std::chrono::steady_clock::now();
    const auto deadline = start + std::chrono::duration<double>(m_timeout);
    auto pause = std::chrono::microseconds(20);
    for (;;) {
      int done = 0;
      check(MPI_Test(&req, &done, MPI_STATUS_IGNORE), "MPI_Test");
      if (done) return;
      if (std::chrono::steady_clock::now() > deadline)
        throw island_failure("island " + std::to_string(m_rank) +
                             ": the other ranks did not answer within " +
                             std::to_string(m_timeout) + " s (has a rank died?)");
      std::this_thread::sleep_for(pause);
      pause = std::min(pause * 2, std::chrono::microseconds(2000));
    }
  }

  std::size_t m_rank, m_size;
  double m_timeout;
};

}  // namespace

mpi_session::mpi_session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  m_rank = static_cast<std::size_t>(rank);
  m_size = static_cast<std::size_t>(size);
}

mpi_session::~mpi_session() {
  MPI_Finalize();
}

std::unique_ptr<island_link> mpi_session::link(double timeout_seconds) const {
  return std::make_unique<mpi_link>(m_rank, m_size, timeout_seconds);
}

void mpi_session::abort(int status) {
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);
}

#else

bool mpi_transport_built() noexcept {
  return false;
}

mpi_session::mpi_session() {
  throw input_error("mpirun",
                    "this gnp was built without the MPI transport; rebuild with "
                    "-DGNP_WITH_MPI=ON (or run the islands in one process with "
                    "`gnp run --islands K`)");
}

mpi_session::~mpi_session() = default;

std::unique_ptr<island_link> mpi_session::link(double) const {
  return nullptr;
}

void mpi_session::abort(int status) {
  std::_Exit(status);
}

#endif

}  // namespace gnp
