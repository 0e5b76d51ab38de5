// Re-timing with Ipopt (interior point) for smooth rewards (exponential,
// gaussian revisit) and concave piecewise-linear ones (as epigraph variables,
// see retime_lp.cpp). Variables: tau_1..tau_m, then one r per piecewise task.
// The objective is concave when every smooth reward is concave on its
// window, and then Ipopt's KKT point is the optimum; otherwise it is a local
// optimum (callers start it from a good point and mark it not proved).
// Ipopt 3.11 with MUMPS is not thread-safe (docs/dependencies.md): every
// solve holds one process-wide mutex.

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "timing/retime.hpp"

namespace teamtask::timing::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

std::mutex ipopt_mutex;

/// c(t), c'(t), c''(t) of a smooth reward.
struct Derivatives {
  double f = 0.0, df = 0.0, d2f = 0.0;
};

Derivatives derivatives(const Task& task, double t) {
  const ScoreFunction& s = task.score;
  Derivatives d;
  if (s.kind == ScoreFunction::Kind::exponential) {
    d.f = reward_at(task, t);
    d.df = -task.discount * d.f;
    d.d2f = task.discount * task.discount * d.f;
    return d;
  }
  for (const ScorePeak& p : s.peaks) {  // gaussian revisit
    const double x = (t - p.time) / p.width;
    const double phi = task.value * p.weight * std::exp(-0.5 * x * x);
    d.f += phi;
    d.df += -x * phi / p.width;
    d.d2f += (x * x - 1.0) * phi / (p.width * p.width);
  }
  return d;
}

struct Cut {
  int task_pos;  ///< k
  int epi;       ///< column of r
  double a, b;   ///< r <= a * tau_k + b
};

class RetimeNlp : public Ipopt::TNLP {
 public:
  RetimeNlp(const Problem& problem, const Chain& chain, std::span<const double> start)
      : problem_(problem), chain_(chain), start_(start.begin(), start.end()) {
    const int m = chain.size();
    epi_.assign(m, -1);
    int next = m;
    for (int k = 0; k < m; ++k) {
      const Task& task = problem.task(chain.tasks[k]);
      if (smooth(task)) continue;
      epi_[k] = next++;
      const std::vector<ScorePoint> bp = reward_breakpoints(task);
      if (bp.size() == 1) cuts_.push_back({k, epi_[k], 0.0, bp[0].r});
      for (std::size_t s = 1; s < bp.size(); ++s) {
        const double a = (bp[s].r - bp[s - 1].r) / (bp[s].t - bp[s - 1].t);
        cuts_.push_back({k, epi_[k], a, bp[s - 1].r - a * bp[s - 1].t});
      }
    }
    n_ = next;
  }

  std::vector<double> solution;
  bool succeeded = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = n_;
    m = chain_.size() - 1 + static_cast<Index>(cuts_.size());
    nnz_jac = 2 * (chain_.size() - 1) + 2 * static_cast<Index>(cuts_.size());
    nnz_h = chain_.size();
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    const int len = chain_.size();
    for (Index v = 0; v < n; ++v) {
      x_l[v] = -2e19;
      x_u[v] = 2e19;
    }
    for (int k = 0; k < len; ++k) {
      x_l[k] = chain_.lower[k];
      x_u[k] = chain_.upper[k];
    }
    for (int k = 0; k + 1 < len; ++k) {
      g_l[k] = chain_.gap[k];
      g_u[k] = 2e19;
    }
    for (Index c = len - 1; c < m; ++c) {
      g_l[c] = -2e19;
      g_u[c] = cuts_[static_cast<std::size_t>(c - (len - 1))].b;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    const int len = chain_.size();
    for (int k = 0; k < len; ++k) x[k] = start_.empty() ? chain_.lower[k] : start_[k];
    for (int k = 0; k < len; ++k) {
      if (epi_[k] >= 0) x[epi_[k]] = reward_at(problem_.task(chain_.tasks[k]), x[k]);
    }
    (void)n;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    obj = 0.0;
    for (int k = 0; k < chain_.size(); ++k) {
      obj -= epi_[k] >= 0 ? x[epi_[k]] : derivatives(problem_.task(chain_.tasks[k]), x[k]).f;
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    for (int k = 0; k < chain_.size(); ++k) {
      if (epi_[k] >= 0) {
        grad[epi_[k]] = -1.0;
      } else {
        grad[k] = -derivatives(problem_.task(chain_.tasks[k]), x[k]).df;
      }
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const int len = chain_.size();
    for (int k = 0; k + 1 < len; ++k) g[k] = x[k + 1] - x[k];
    for (std::size_t c = 0; c < cuts_.size(); ++c) {
      g[len - 1 + static_cast<int>(c)] = x[cuts_[c].epi] - cuts_[c].a * x[cuts_[c].task_pos];
    }
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* row, Index* col, Number* val) override {
    const int len = chain_.size();
    Index e = 0;
    auto put = [&](Index r, Index c, double v) {
      if (val == nullptr) {
        row[e] = r;
        col[e] = c;
      } else {
        val[e] = v;
      }
      ++e;
    };
    for (int k = 0; k + 1 < len; ++k) {
      put(k, k + 1, 1.0);
      put(k, k, -1.0);
    }
    for (std::size_t c = 0; c < cuts_.size(); ++c) {
      put(len - 1 + static_cast<int>(c), cuts_[c].epi, 1.0);
      put(len - 1 + static_cast<int>(c), cuts_[c].task_pos, -cuts_[c].a);
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* row, Index* col, Number* val) override {
    for (int k = 0; k < chain_.size(); ++k) {
      if (val == nullptr) {
        row[k] = k;
        col[k] = k;
      } else {
        val[k] = epi_[k] >= 0 ? 0.0 : -obj_factor * derivatives(problem_.task(chain_.tasks[k]), x[k]).d2f;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    succeeded = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    solution.assign(x, x + n);
  }

 private:
  const Problem& problem_;
  const Chain& chain_;
  std::vector<double> start_;
  std::vector<int> epi_;
  std::vector<Cut> cuts_;
  Index n_ = 0;
};

}  // namespace

Retimed retime_ipopt(const Problem& problem, const Chain& chain, std::span<const double> start) {
  const int m = chain.size();
  Retimed out{.times = start.empty() ? chain.lower : std::vector<double>(start.begin(), start.end()),
              .proved = false, .method = RetimeMethod::ipopt};
  if (m == 0) return out;
  Ipopt::SmartPtr<RetimeNlp> nlp = new RetimeNlp(problem, chain, out.times);
  {
    const std::lock_guard<std::mutex> lock(ipopt_mutex);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetNumericValue("tol", 1e-10);
    app->Options()->SetIntegerValue("max_iter", 500);
    if (app->Initialize("") == Ipopt::Solve_Succeeded) app->OptimizeTNLP(nlp);
  }
  if (nlp->succeeded) {
    // Interior-point iterates satisfy the constraints up to Ipopt's
    // tolerance: clamp and push forwards so the times are feasible exactly.
    out.times.assign(nlp->solution.begin(), nlp->solution.begin() + m);
    make_feasible(chain, out.times);
  }
  out.reward = total_reward(problem, chain, out.times);
  return out;
}

}  // namespace teamtask::timing::detail
