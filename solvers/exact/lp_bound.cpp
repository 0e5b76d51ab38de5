// `lp-bound`: the LP relaxation of the column formulation by column
// generation (column_generation.hpp), with a feasible solution from the
// master MIP over the generated columns (or SGA's when better).

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/exact.hpp"
#include "solvers/exact/phases.hpp"
#include "solvers/exact/solution_build.hpp"
#include "solvers/exact/tolerance.hpp"

namespace teamtask::exact {

Solution lp_bound(const Problem& problem, const Options& given) {
  // The LP relaxation of the plain set packing: no cuts (they are exact's).
  Options options = given;
  options.cuts = Cuts::none;
  require_exact_moving(problem, "lp-bound");
  require_exact_scores(problem, "lp-bound");
  detail::check(options);
  const Deadline deadline = detail::make_deadline(options);
  detail::Context ctx = detail::start(problem, options, PrimalStart::sga);
  detail::enumerate_pool(ctx, options, deadline);
  detail::throw_if_stopped(deadline, "lp-bound");
  const RootResult root = detail::root(problem, ctx, options, deadline.share(0.85));
  detail::throw_if_stopped(deadline, "lp-bound");
  if (deadline.remaining() > 0.02) {
    std::vector<Column> columns = root.columns;
    detail::keep_best(columns, root.pi, detail::column_cap(options, columns.size()));
    detail::improve(problem, ctx, options, columns, deadline.remaining(), "lp-bound");
  } else {
    ctx.time_limited = true;
  }

  detail::throw_if_stopped(deadline, "lp-bound");
  Solution out = ctx.incumbent;
  out.method = "lp-bound";
  out.status = Status::bound_only;
  require_consistent(root.bound, out.objective, "lp-bound: the Lagrangian bound");
  out.bound = root.bound;
  out.stats.runtime_s = deadline.elapsed();
  out.stats.extra["lp_value"] = root.lp_value;
  out.stats.extra["cg_rounds"] = root.rounds;
  out.stats.extra["cg_pricing_passes"] = static_cast<double>(root.passes);
  out.stats.extra["converged"] = root.converged ? 1.0 : 0.0;
  out.stats.extra["root_columns"] = static_cast<double>(root.columns.size());
  out.stats.extra["labels"] = static_cast<double>(ctx.labels);
  out.stats.extra["mip_nodes"] = static_cast<double>(ctx.mip_nodes);
  detail::record_limits(out, options, ctx);
  return out;
}

}  // namespace teamtask::exact
