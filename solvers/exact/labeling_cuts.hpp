#pragma once
// Internal to the pricing labeling: the subset-row cut state of labels
// (subset_row.hpp; Jepsen et al. 2008, section 4). Per active cut c (sigma_c
// > 0) a label keeps the parity of its visits to S_c in a bit set of its
// own, apart from the label's critical-task set; a visit that makes the
// count even pays sigma_c, so a path pays sigma_c floor(visits / 2). A
// completion of L then pays, for each cut, what the same completion of M
// pays, except on cuts where M is odd and L even (M may pay sigma_c once
// more): M dominates L on score when
//   adjusted(M) - sum_{c: M odd, L even} sigma_c >= adjusted(L).

#include <cstdint>
#include <vector>

#include "solvers/exact/agent_graph.hpp"
#include "solvers/exact/labeling_detail.hpp"
#include "solvers/exact/subset_row.hpp"

namespace teamtask::exact::detail {

class CutParity {
 public:
  /// No cut: every call below is a no-op with penalty 0.
  CutParity(const AgentGraph& g, const CutDuals* duals) : store_(1), scratch_(1, 0) {
    if (duals == nullptr) return;
    charges_.resize(static_cast<std::size_t>(g.num_tasks));
    int bit = 0;
    for (std::size_t c = 0; c < duals->cuts.size(); ++c) {
      if (!(duals->sigma[c] > 0.0)) continue;
      for (const TaskIndex j : duals->cuts[c].tasks) charges_[static_cast<std::size_t>(j)].push_back({bit, duals->sigma[c]});
      sigma_.push_back(duals->sigma[c]);
      ++bit;
    }
    if (bit == 0) {
      charges_.clear();
      return;
    }
    store_ = BitStore(bit);
    scratch_.assign(static_cast<std::size_t>(store_.words()), 0);
  }

  bool active() const { return !sigma_.empty(); }

  /// Scratch parity of a path's first task k.
  void first(TaskIndex k) {
    if (!active()) return;
    std::fill(scratch_.begin(), scratch_.end(), 0);
    visit(k);
  }
  /// Scratch parity of label `parent`'s path extended by k; returns the
  /// sigma paid on that visit.
  double extend(int parent, TaskIndex k) {
    if (!active()) return 0.0;
    const std::uint64_t* p = store_.at(parent);
    std::copy(p, p + store_.words(), scratch_.begin());
    return visit(k);
  }
  /// Stores the scratch parity as the next label's (labels are stored in order).
  void store() {
    if (active()) std::copy(scratch_.begin(), scratch_.end(), store_.add());
  }
  /// sum of sigma_c over cuts where stored label `m` is odd and the scratch
  /// (the label being added) even.
  double odd_over_scratch(int m) const { return active() ? odd(store_.at(m), scratch_.data()) : 0.0; }
  /// sum of sigma_c over cuts where the scratch is odd and stored label `m` even.
  double scratch_over(int m) const { return active() ? odd(scratch_.data(), store_.at(m)) : 0.0; }

 private:
  struct Charge {
    int bit;
    double sigma;
  };

  double visit(TaskIndex k) {
    double paid = 0.0;
    for (const Charge& c : charges_[static_cast<std::size_t>(k)]) {
      const std::uint64_t mask = std::uint64_t{1} << (c.bit & 63);
      std::uint64_t& word = scratch_[static_cast<std::size_t>(c.bit >> 6)];
      if ((word & mask) != 0) paid += c.sigma;  // second visit: even again, pays
      word ^= mask;
    }
    return paid;
  }

  double odd(const std::uint64_t* a, const std::uint64_t* b) const {
    double sum = 0.0;
    for (int w = 0; w < store_.words(); ++w) {
      for (std::uint64_t bits = a[w] & ~b[w]; bits != 0; bits &= bits - 1) {
        sum += sigma_[static_cast<std::size_t>(w * 64 + __builtin_ctzll(bits))];
      }
    }
    return sum;
  }

  std::vector<std::vector<Charge>> charges_;  ///< per task: the active cuts holding it
  std::vector<double> sigma_;                 ///< per bit
  BitStore store_;                            ///< per stored label
  std::vector<std::uint64_t> scratch_;
};

}  // namespace teamtask::exact::detail
