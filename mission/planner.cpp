#include "mission/planner.hpp"

#include <map>
#include <stdexcept>

#include <sstream>

#include "net/network.hpp"
#include "solvers/registry.hpp"

namespace teamtask::mission {
namespace {

/// The plans of `solution` (of request_problem) in the scenario's indices.
PlanDecision decision_of(const Scenario& s, const PlanRequest& r, const Problem& problem,
                         const Solution& solution) {
  PlanDecision d;
  d.plans.resize(r.agents.size());
  for (AgentIndex k = 0; k < problem.num_agents(); ++k) {
    const AgentPlan& plan = solution.plans[static_cast<std::size_t>(k)];
    for (std::size_t m = 0; m < plan.path.size(); ++m) {
      d.plans[static_cast<std::size_t>(k)].push_back(
          {.task = s.instance().task_index(problem.task(plan.path[m]).id), .start = plan.times[m]});
    }
  }
  d.messages = solution.stats.messages.value_or(0);
  d.bytes = solution.stats.bytes.value_or(0);
  if (const auto it = solution.stats.extra.find("simulated_time_s"); it != solution.stats.extra.end())
    d.agreement_s = it->second;
  return d;
}

/// A registered method run on the request's static instance.
class MethodPlanner : public Planner {
 public:
  MethodPlanner(std::string name, std::string method, Grouping grouping)
      : name_(std::move(name)), method_(std::move(method)), grouping_(grouping) {}
  std::string name() const override { return name_; }
  Grouping grouping() const override { return grouping_; }

  PlanDecision plan(const Scenario& s, const PlanRequest& r) override {
    const bool decentralised = grouping_ == Grouping::radio;
    const Problem problem = request_problem(s, r, !decentralised);
    std::map<std::string, std::string> options;
    const ScenarioNetwork& radio = s.data().network;
    if (decentralised && timed_radio(s)) {
      options["latency"] = radio.latency;
      if (radio.bandwidth > 0.0) options["bandwidth"] = methods_number(radio.bandwidth);
    }
    if (decentralised && method_ != "cbba" && radio.loss > 0.0)
      options["loss"] = methods_number(radio.loss);
    if (method_ == "cnp") {
      std::string managers;
      for (std::size_t m = 0; m < r.tasks.size(); ++m) {
        if (r.finder[m] == kNone) continue;
        managers += (managers.empty() ? "" : " ") +
                    std::to_string(s.instance().task(r.tasks[m]).id) + ":" +
                    std::to_string(s.instance().agent(r.finder[m]).id);
      }
      if (!managers.empty()) options["manager"] = managers;
    }
    PlanDecision d = decision_of(s, r, problem, methods::solve(problem, method_, options));
    if (decentralised && !timed_radio(s)) d.agreement_s = 0.0;
    if (!decentralised) d.agreement_s.reset();
    return d;
  }

 private:
  static std::string methods_number(double v) {
    std::ostringstream out;
    out.precision(17);
    out << v;
    return out.str();
  }
  std::string name_;
  std::string method_;
  Grouping grouping_;
};

}  // namespace

bool timed_radio(const Scenario& s) {
  const net::Latency latency = net::parse_latency(s.data().network.latency);
  return net::mean(latency) > 0.0;
}

std::vector<std::string> planner_names() { return {"static", "cbba", "acbba", "cnp", "central"}; }

std::unique_ptr<Planner> make_planner(const std::string& name) {
  if (name == "static") return std::make_unique<MethodPlanner>("static", "sga", Grouping::once);
  if (name == "central") return std::make_unique<MethodPlanner>("central", "sga", Grouping::station);
  if (name == "acbba") return make_continuous_acbba();
  if (name == "cbba" || name == "cnp")
    return std::make_unique<MethodPlanner>(name, name, Grouping::radio);
  std::string all;
  for (const std::string& n : planner_names()) all += (all.empty() ? "" : ", ") + n;
  throw std::invalid_argument("planner: expected one of " + all + ", got '" + name + "'");
}

Problem request_problem(const Scenario& s, const PlanRequest& r, bool full_network) {
  const Problem& p = s.instance();
  Problem::Data d = p.data();
  d.agents.clear();
  for (std::size_t k = 0; k < r.agents.size(); ++k) {
    Agent a = p.agent(r.agents[k]);
    if (a.return_by) a.return_to = a.home();
    a.start = r.from[k];
    a.avail = r.ready[k];
    d.agents.push_back(a);
  }
  d.tasks.clear();
  for (const TaskIndex j : r.tasks) d.tasks.push_back(p.task(j));
  d.network = {};
  if (!full_network && r.agents.size() > 1) {
    d.network.kind = Network::Kind::edges;
    for (const auto& [a, b] : r.links) d.network.edges.emplace_back(p.agent(a).id, p.agent(b).id);
  }
  return Problem(std::move(d));
}

}  // namespace teamtask::mission
