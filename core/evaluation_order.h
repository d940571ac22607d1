#pragma once
/// @file Evaluations that Algorithm 2 runs one after another, run at once with the same results.

#include <atomic>
#include <memory>

namespace aerl {

/// The order of `count` evaluations that share Algorithm 2's `avg`. Run one after another,
/// evaluation k sees at step t the average as evaluations 0…k−1 left it; the same holds when they
/// run on several threads if k reads or updates `avg` at step t only once every earlier
/// evaluation has passed step t or ended (each touches avg[t] only at its own step t). Taking
/// evaluations in increasing order (the lowest unfinished one always runs) cannot deadlock.
class EvaluationOrder {
 public:
  /// `count` evaluations, none started.
  explicit EvaluationOrder(int count);

  /// Blocks until every evaluation before `k` has passed step `t` or ended.
  void wait_turn(int k, int t) const;
  /// Evaluation `k` is done with step `t`: it read and updated avg[t].
  void passed(int k, int t);
  /// Evaluation `k` ended: it touches avg no more.
  void ended(int k);

 private:
  std::unique_ptr<std::atomic<int>[]> progress_;  // last step passed, or kEnded
};

/// Evaluation `index`'s place in `order`; a null order means the evaluation runs alone.
struct EvaluationTurn {
  EvaluationOrder* order = nullptr;  ///< The evaluations run at once, or null.
  int index = 0;                     ///< This evaluation's place among them.
};

}  // namespace aerl
