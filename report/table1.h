#pragma once
/// @file The report's Table 1: each row's final scores over seeds — mean ± std and the
/// interquartile mean with a bootstrap interval, as rliable reports them — beside the paper's
/// and the RL Baselines3 Zoo's published scores with the budgets they were measured at.

#include <vector>

#include "report/bootstrap.h"
#include "report/published_scores.h"
#include "report/run_records.h"
#include "report/text_table.h"

namespace aerl {

/// The interquartile mean of a row's final evaluations and its percentile bootstrap interval.
struct IqmEstimate {
  double iqm = 0.0;             ///< interquartile_mean of the seeds' final evaluations.
  ConfidenceInterval interval;  ///< bootstrap_interval of it over the seeds.
};

/// The IQM estimate of `row`'s final evaluations.
IqmEstimate final_iqm(const ReportRow& row, const BootstrapSettings& settings = {});

/// Table 1: env, algorithm, budget, seeds, the steps of the final evaluations (the budget, or
/// each seed's steps flagged "unfinished" or "past the budget"), mean ± std, IQM [CI], the
/// paper's Table 1 entry (its algorithm, mean ± std, budget or "budget not stated", and for its
/// robot rows "MuJoCo engine" beside a Bullet robot, "task version not stated" beside a MuJoCo
/// task), the Zoo's entry ("–" where there is none) and whether the mean lies within the paper's
/// mean ± 2 std, below or above it ("–" without a paper entry or beside another engine's).
TextTable table1(const std::vector<ReportRow>& rows, const PublishedScores& published,
                 const BootstrapSettings& settings = {});

}  // namespace aerl
