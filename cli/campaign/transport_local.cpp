// Transport without MPI support: always a single process of rank 0.

#include "cli/campaign/transport.hpp"

namespace teamtask::cli::campaign {

Transport::Transport() = default;
Transport::~Transport() = default;
void Transport::send(std::size_t /*job*/, const std::string& /*solution_json*/) {}
void Transport::poll(const ResultSink& /*sink*/) {}
bool Transport::broadcast(std::vector<std::size_t>& /*values*/, bool abort) { return !abort; }
void Transport::finish(const ResultSink& /*sink*/) {}

}  // namespace teamtask::cli::campaign
