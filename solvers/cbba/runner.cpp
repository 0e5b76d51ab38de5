// The synchronous round loop of docs/spec.md §3: build (all agents), publish, deliver
// each neighbour's message in ascending sender id, release; until a round
// changes nothing or the round limit is hit.

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "model/error.hpp"
#include "net/graph.hpp"
#include "scoring/path_score.hpp"
#include "solvers/cbba/agent_state.hpp"
#include "solvers/cbba/bundle.hpp"
#include "solvers/cbba/cbba.hpp"
#include "solvers/cbba/consensus.hpp"
#include "solvers/cbba/mailbox.hpp"
#include "solvers/cbba/plans.hpp"
#include "solvers/cbba/release.hpp"
#include "solvers/cbba/thread_pool.hpp"

namespace teamtask::cbba {

std::vector<std::string> Options::validate() const {
  std::vector<std::string> problems;
  if (threads < 1) problems.emplace_back("cbba: threads must be >= 1");
  if (max_rounds < 0) problems.emplace_back("cbba: max_rounds must be >= 0 (0: default)");
  if (copied_rows_pairs < 0) problems.emplace_back("cbba: copied_rows_pairs must be >= 0");
  if (dense_slot_tasks < 0) problems.emplace_back("cbba: dense_slot_tasks must be >= 0");
  return problems;
}

long long default_max_rounds(const Problem& problem) {
  const long long nmin = std::min<long long>(
      problem.num_tasks(), static_cast<long long>(problem.max_bundle()) * problem.num_agents());
  const long long diameter = std::max(1, net::Graph::of(problem).diameter());
  return std::max(1000LL, 4 * nmin * diameter + 10);
}

long long message_bytes(const Problem& problem, long long entries) {
  return 16 + 4 + entries * (4 + 4 + 8) + static_cast<long long>(problem.num_agents()) * 8;
}

long long full_message_bytes(const Problem& problem) {
  return 16 + static_cast<long long>(problem.num_tasks()) * (4 + 8) +
         static_cast<long long>(problem.num_agents()) * 8;
}

namespace {

/// Everything one agent owns: its CBBA state and its receiver memory.
struct Agent {
  AgentState state;
  ReceiverMemory memory;
  ConsensusCounters counters;
  long long additions = 0;      ///< tasks added by bundle building, all rounds
  long long stale_released = 0;  ///< tasks released as stale choices (release_stale), all rounds
  long long round_start = 0;    ///< event clock at the start of the current round
  long long delivery_start = 0;  ///< event clock at the start of the current delivery phase
};

/// The delivery phase of one agent in `round`: its neighbours' messages in
/// ascending sender id. With Rows::staged its writes are staged
/// (AgentState::begin_staging): its rows stay as published until every agent
/// has read them; with Rows::copied the messages hold copies and the writes
/// go to the rows directly (mailbox.hpp).
void delivery_phase(const net::Graph& graph, Agent& agent, const std::vector<Message>& outbox,
                    Stamp round, const Options& options) {
  AgentState& state = agent.state;
  const std::vector<AgentIndex>& neighbours = graph.neighbours(state.self());
  // Log entries older than every neighbour's mark are needed by nobody.
  if (!neighbours.empty()) {
    const long long oldest = *std::min_element(agent.memory.mark.begin(), agent.memory.mark.end());
    if (oldest >= 0) state.trim_log(std::min(oldest, outbox[state.self()].published_events));
  }
  agent.delivery_start = state.events();
  // Scratch of this thread: one agent's delivery never spans threads.
  thread_local AgentState::StagedRows staged;
  const bool staging = outbox[state.self()].rows == Rows::staged;
  if (staging) state.begin_staging(staged);
  for (std::size_t slot = 0; slot < neighbours.size(); ++slot) {
    // With many agents each message is a cache miss: fetch the next ones early
    // (the header two messages ahead, the own list of the next).
    if (slot + 2 < neighbours.size()) __builtin_prefetch(&outbox[neighbours[slot + 2]]);
    if (slot + 1 < neighbours.size()) __builtin_prefetch(outbox[neighbours[slot + 1]].own.data());
    receive(state, agent.memory, static_cast<int>(slot), outbox[neighbours[slot]], round,
            options.scan, agent.counters);
  }
  if (staging) state.end_staging();
}

/// After every agent's delivery phase: its staged rows take effect, then
/// release (eq. 2.7-2.8).
void release_phase(Agent& agent, Stamp round, const Options& options) {
  AgentState& state = agent.state;
  state.apply_staged();
  release_outbid(state);
  if (options.release_stale) {
    agent.stale_released += release_stale(state, agent.delivery_start, options.bid_warping);
  }
  if (state.complete_since == kNever &&
      std::all_of(state.s().begin(), state.s().end(), [](Stamp x) { return x > 0; })) {
    state.complete_since = round;
  }
}

}  // namespace

Solution solve(const Problem& problem, const Options& options) {
  if (const auto problems = options.validate(); !problems.empty()) {
    throw std::invalid_argument(problems.front());
  }
  const net::Graph graph = net::Graph::of(problem);
  if (!graph.connected()) {
    throw UnsupportedError("network", "cbba: the communication network of instance '" + problem.name() +
                           "' is disconnected; CBBA needs a connected network (docs/spec.md §3)");
  }
  const auto started = std::chrono::steady_clock::now();
  const int na = problem.num_agents();
  const long long max_rounds =
      options.max_rounds > 0 ? options.max_rounds : default_max_rounds(problem);

  std::vector<Agent> agents;
  agents.reserve(static_cast<std::size_t>(na));
  std::vector<Message> outbox(static_cast<std::size_t>(na));
  long long pairs = 0;  // directed neighbour pairs = messages per round
  for (AgentIndex i = 0; i < na; ++i) {
    agents.push_back(
        Agent{.state = AgentState(problem, i, options.dense_slot_tasks), .memory = {}, .counters = {}});
    agents.back().memory.init(problem, graph, i);
    init_message(problem, agents.back().state, outbox[i], rows_for(problem, options.copied_rows_pairs));
    pairs += static_cast<long long>(graph.neighbours(i).size());
  }

  std::vector<std::vector<InsertionRecord>> logs(options.record_insertions ? na : 0);
  for (std::size_t i = 0; i < logs.size(); ++i) {
    agents[i].state.instrument(scoring::InsertionTiming::optimal, &logs[i]);
  }

  ThreadPool pool(std::min(options.threads, std::max(1, na)));
  std::vector<char> changed(static_cast<std::size_t>(na), 0);
  std::vector<long long> sent_bytes(static_cast<std::size_t>(na), 0);  // this round, per sender
  long long bytes = 0;
  long long last_changed = 0;
  long long executed = 0;
  bool converged = false;
  for (Stamp round = 1; round <= max_rounds; ++round) {
    if (options.stop != nullptr && options.stop->load(std::memory_order_relaxed)) {
      throw Interrupted("cbba: stopped by the caller at round " + std::to_string(round));
    }
    executed = round;
    // Phase 1: bundle building and publication of (z, y, s), per agent.
    pool.parallel_for(na, [&](int i) {
      Agent& agent = agents[static_cast<std::size_t>(i)];
      agent.round_start = agent.state.events();
      agent.additions += build_bundle(problem, agent.state, options.bid_warping);
      agent.state.s_mut()[i] = round;  // an agent's information about itself is current
      publish(agent.state, round, outbox[static_cast<std::size_t>(i)]);
      sent_bytes[static_cast<std::size_t>(i)] = message_bytes(
          problem, static_cast<long long>(outbox[static_cast<std::size_t>(i)].delta.size()));
    });
    for (AgentIndex i = 0; i < na; ++i) {
      bytes += sent_bytes[static_cast<std::size_t>(i)] * static_cast<long long>(graph.neighbours(i).size());
    }
    if (options.on_publish) options.on_publish(round, sent_bytes);
    // Phase 2: message delivery, per receiver, then (once every message is
    // read) release.
    pool.parallel_for(na, [&](int i) {
      delivery_phase(graph, agents[static_cast<std::size_t>(i)], outbox, round, options);
    });
    pool.parallel_for(na, [&](int i) {
      Agent& agent = agents[static_cast<std::size_t>(i)];
      release_phase(agent, round, options);
      changed[static_cast<std::size_t>(i)] = agent.state.events() != agent.round_start;
    });
    const auto moved = static_cast<int>(std::count(changed.begin(), changed.end(), char{1}));
    if (options.on_round) options.on_round(round, moved);
    if (moved == 0) {
      converged = true;
      break;
    }
    last_changed = round;
  }

  Solution solution{.instance = problem.name(),
                    .method = "cbba",
                    .status = converged ? Status::converged : Status::not_converged};
  long long decisions = 0;
  long long additions = 0;
  long long stale_released = 0;
  std::vector<const AgentState*> states;
  for (AgentIndex i = 0; i < na; ++i) {
    states.push_back(&agents[static_cast<std::size_t>(i)].state);
    decisions += agents[static_cast<std::size_t>(i)].counters.decisions;
    additions += agents[static_cast<std::size_t>(i)].additions;
    stale_released += agents[static_cast<std::size_t>(i)].stale_released;
  }
  // Stopped at the round limit: agents may still disagree. Each contested
  // task stays with the agent whose own bid beats the others' (docs/spec.md §3), and
  // every plan is made feasible, so even a not_converged result is a valid
  // solution (its status says it is not CBBA's fixed point).
  // Plans are built by fixed-time insertions and cut only at their tail
  // (release), so a converged CBBA plan is the state it was built in and
  // needs no repair; `repairs` counts the agents whose plan a repair changed
  // (tests check it stays 0 on converged runs).
  ExtractedPlans extracted = extract_plans(problem, states, /*resolve=*/!converged);
  solution.plans = std::move(extracted.plans);
  const int conflicts_dropped = extracted.conflicts;
  const int repairs = extracted.repairs;
  solution.objective = scoring::objective(problem, solution.plans);
  for (auto& log : logs) solution.insertions.insert(solution.insertions.end(), log.begin(), log.end());
  solution.stats.extra["conflicts_dropped"] = static_cast<double>(conflicts_dropped);
  solution.stats.extra["repairs"] = static_cast<double>(repairs);
  solution.stats.rounds = last_changed;
  solution.stats.messages = pairs * executed;
  solution.stats.bytes = bytes;
  solution.stats.extra["full_table_bytes"] = static_cast<double>(pairs * executed * full_message_bytes(problem));
  solution.stats.extra["rounds_executed"] = static_cast<double>(executed);
  solution.stats.extra["decisions"] = static_cast<double>(decisions);
  solution.stats.extra["bundle_additions"] = static_cast<double>(additions);
  solution.stats.extra["stale_releases"] = static_cast<double>(stale_released);
  solution.stats.extra["diameter"] = static_cast<double>(graph.diameter());
  solution.options["bid_warping"] = options.bid_warping ? "true" : "false";
  solution.options["max_rounds"] = std::to_string(max_rounds);
  solution.options["release_stale"] = options.release_stale ? "true" : "false";
  solution.options["scan"] = options.scan == ConsensusScan::sparse ? "sparse" : "exhaustive";
  solution.stats.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return solution;
}

}  // namespace teamtask::cbba
