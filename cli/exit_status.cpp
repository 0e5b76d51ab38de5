#include "cli/exit_status.hpp"

#include <stdexcept>

#include "model/error.hpp"

namespace teamtask::cli {

int report_error(const std::exception& e, std::ostream& err) {
  const bool bad_input = dynamic_cast<const InputError*>(&e) != nullptr ||
                         dynamic_cast<const UnsupportedError*>(&e) != nullptr ||
                         dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
  if (dynamic_cast<const MethodFailed*>(&e) != nullptr) {
    err << "teamtask: error: " << e.what() << "\n";
    return kExitMethodFailed;
  }
  if (bad_input) {
    err << "teamtask: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  err << "teamtask: internal error: " << e.what() << "\n";
  return kExitInternalError;
}

}  // namespace teamtask::cli
