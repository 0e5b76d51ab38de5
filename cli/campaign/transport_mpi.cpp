// Transport over MPI: rank 0 broadcasts the pending job indices; ranks > 0
// send each finished job to rank 0 (tag kResult: 8-byte job index then the
// solution JSON), then a kDone message.
// MPI is initialised only when the process was launched by an MPI starter,
// so a plain `teamtask campaign` never touches MPI.

#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "cli/campaign/transport.hpp"

namespace teamtask::cli::campaign {
namespace {

constexpr int kResult = 1;
constexpr int kDone = 2;

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(var) != nullptr) return true;
  }
  return false;
}

}  // namespace

Transport::Transport() {
  if (!launched_by_mpi()) return;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) MPI_Init(nullptr, nullptr);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Transport::~Transport() {
  if (!mpi_) return;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
}

void Transport::send(std::size_t job, const std::string& solution_json) {
  if (!mpi_ || rank_ == 0) return;
  std::vector<char> buffer(sizeof(std::uint64_t) + solution_json.size());
  const std::uint64_t index = job;
  std::memcpy(buffer.data(), &index, sizeof index);
  std::memcpy(buffer.data() + sizeof index, solution_json.data(), solution_json.size());
  MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
}

bool Transport::broadcast(std::vector<std::size_t>& values, bool abort) {
  if (!mpi_) return !abort;
  constexpr std::uint64_t kAbort = ~std::uint64_t{0};
  std::uint64_t count = abort ? kAbort : values.size();
  MPI_Bcast(&count, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  if (count == kAbort) return false;
  std::vector<std::uint64_t> buffer(values.begin(), values.end());
  buffer.resize(static_cast<std::size_t>(count));
  if (count > 0) {
    MPI_Bcast(buffer.data(), static_cast<int>(count), MPI_UINT64_T, 0, MPI_COMM_WORLD);
  }
  values.assign(buffer.begin(), buffer.end());
  return true;
}

void Transport::poll(const ResultSink& sink) {
  if (!mpi_ || rank_ != 0) return;
  while (true) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) return;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::vector<char> buffer(static_cast<std::size_t>(count));
    MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kDone) {
      ++done_ranks_;
      continue;
    }
    std::uint64_t index = 0;
    std::memcpy(&index, buffer.data(), sizeof index);
    sink(static_cast<std::size_t>(index),
         std::string(buffer.data() + sizeof index, buffer.size() - sizeof index));
  }
}

void Transport::finish(const ResultSink& sink) {
  if (!mpi_) return;
  if (rank_ != 0) {
    char nothing = 0;
    MPI_Send(&nothing, 1, MPI_CHAR, 0, kDone, MPI_COMM_WORLD);
    return;
  }
  while (done_ranks_ < size_ - 1) {
    poll(sink);
    if (done_ranks_ < size_ - 1) {
      MPI_Status status;
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);  // block until one arrives
    }
  }
}

}  // namespace teamtask::cli::campaign
