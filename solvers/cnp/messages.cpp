#include "solvers/cnp/messages.hpp"

namespace teamtask::cnp {

const char* to_string(Performative p) {
  switch (p) {
    case Performative::cfp: return "cfp";
    case Performative::propose: return "propose";
    case Performative::refuse: return "refuse";
    case Performative::accept_proposal: return "accept-proposal";
    case Performative::reject_proposal: return "reject-proposal";
    case Performative::inform_done: return "inform-done";
    case Performative::failure: return "failure";
    case Performative::query_ref: return "query-ref";
    case Performative::inform_ref: return "inform-ref";
    case Performative::inform_transfer: return "inform-transfer";
  }
  return "?";
}

const char* stats_key(Performative p) {
  switch (p) {
    case Performative::cfp: return "messages_cfp";
    case Performative::propose: return "messages_propose";
    case Performative::refuse: return "messages_refuse";
    case Performative::accept_proposal: return "messages_accept_proposal";
    case Performative::reject_proposal: return "messages_reject_proposal";
    case Performative::inform_done: return "messages_inform_done";
    case Performative::failure: return "messages_failure";
    case Performative::query_ref: return "messages_query_ref";
    case Performative::inform_ref: return "messages_inform_ref";
    case Performative::inform_transfer: return "messages_inform_transfer";
  }
  return "messages_unknown";
}

long long message_bytes(const Message& m) {
  constexpr long long kHeader = 20;
  switch (m.type) {
    case Performative::cfp: return kHeader + 88;
    case Performative::propose: return kHeader + 12;
    case Performative::refuse: return kHeader + 5;
    case Performative::accept_proposal: return kHeader + 16;
    case Performative::reject_proposal: return kHeader + 4;
    case Performative::inform_done: return kHeader + 12;
    case Performative::failure: return kHeader + 4;
    case Performative::inform_transfer: return kHeader + 12;
    case Performative::query_ref:
    case Performative::inform_ref:
      return kHeader + 4 + 4 * static_cast<long long>(m.tasks.size());
  }
  return kHeader;
}

}  // namespace teamtask::cnp
