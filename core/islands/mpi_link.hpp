#pragma once
// The MPI transport: one island per rank of MPI_COMM_WORLD (built with -DGNP_WITH_MPI=ON).
//
// `all_gather` is MPI_Iallgather of the sizes then MPI_Iallgatherv of the bytes, polled with
// MPI_Test against a deadline (islands.timeout_seconds): when a rank has died and the others
// would wait forever, they throw island_failure instead, and the command line calls
// MPI_Abort. Errors of MPI calls are returned (MPI_ERRORS_RETURN), not fatal, and thrown.
// Only the thread that created the session calls MPI.

#include <memory>

#include "core/islands/island_link.hpp"

namespace gnp {

/// True when this process was started by mpirun/mpiexec (Open MPI or PMI environment).
bool launched_by_mpi() noexcept;

/// True when this gnp was built with the MPI transport.
bool mpi_transport_built() noexcept;

/// MPI_Init_thread on construction, MPI_Finalize on destruction. Throws input_error when gnp
/// was built without MPI.
class mpi_session {
 public:
  mpi_session();
  ~mpi_session();
  mpi_session(const mpi_session&) = delete;
  mpi_session& operator=(const mpi_session&) = delete;

  std::size_t rank() const noexcept { return m_rank; }
  std::size_t size() const noexcept { return m_size; }
  /// A link of this rank to the others.
  std::unique_ptr<island_link> link(double timeout_seconds) const;
  /// Ends every rank of the job (MPI_Abort).
  [[noreturn]] static void abort(int status);

 private:
  std::size_t m_rank = 0, m_size = 1;
};

}  // namespace gnp
