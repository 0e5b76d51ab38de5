// Every built-in campaign preset pairs each exact method only with instances
// it accepts (the score-kind and L_t rules of solvers/exact), so that no
// preset job fails by refusal: a campaign config's `when` filters are data,
// and this is their test.

#include <gtest/gtest.h>

#include "cli/campaign/config.hpp"
#include "cli/campaign/jobs.hpp"
#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/assignment.hpp"

namespace teamtask::cli::campaign {
namespace {

TEST(Presets, ExactMethodsOnlyMeetInstancesTheyAccept) {
  for (const std::string& name : preset_names()) {
    SCOPED_TRACE(name);
    const Config config = preset(name);
    const std::vector<InstanceEntry> instances = expand_instances(config, "unused");
    std::vector<std::string> skipped;
    const std::vector<MethodEntry> methods = resolve_methods(config, true, skipped);
    const std::vector<Job> jobs = expand_jobs(instances, methods, "unused");
    EXPECT_FALSE(jobs.empty());
    for (const Job& job : jobs) {
      const std::string& method = methods[job.method].spec.method;
      const Problem& p = instances[job.instance].problem;
      if (method == "exact" || method == "lp-bound") {
        EXPECT_NO_THROW(exact::require_exact_scores(p, method)) << p.name();
      } else if (method == "assignment") {
        EXPECT_NO_THROW(exact::detail::require_assignment(p, method)) << p.name();
      }
    }
  }
}

}  // namespace
}  // namespace teamtask::cli::campaign
