#include "algos/esac.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/compute.h"
#include "core/early_termination.h"

namespace aerl {
namespace {

// Stream of the SAC loop's generator and of θ's initial weights.
constexpr std::uint64_t kSacStream = 0xe5ac, kInitStream = 0xe5ad;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// The members' network: the SAC actor's mean network with its actions clipped to [−1, 1], as the
// authors' NeuralNetwork returns the raw mean and their evaluation clips it.
MlpSpec member_spec(const Mlp& sac_policy) {
  MlpSpec spec = sac_policy.spec();
  spec.output = OutputActivation::clip;
  return spec;
}

// The authors' weights_init_: Xavier-uniform weights U(±√(6/(fan_in + fan_out))), zero biases.
void init_xavier(Mlp& net, Rng& rng) {
  std::fill(net.parameters().begin(), net.parameters().end(), 0.0f);
  for (int l = 0; l < net.layer_count(); ++l) {
    MatrixMap w = net.layer(l).weight;
    const double bound = std::sqrt(6.0 / static_cast<double>(w.rows() + w.cols()));
    for (Eigen::Index i = 0; i < w.size(); ++i)
      w.data()[i] = static_cast<float>(rng.uniform(-bound, bound));
  }
}

}  // namespace

void EsacConfig::validate() const {
  require_field(population_size >= 1, "population_size", population_size, "≥ 1");
  require_field(grad_models >= 0 && grad_models <= population_size, "grad_models", grad_models,
                "in [0, population_size]");
  require_field(sigma_init > 0 && std::isfinite(sigma_init), "sigma_init", sigma_init,
                "> 0 and finite");
  require_field(es_lr > 0 && std::isfinite(es_lr), "es_lr", es_lr, "> 0 and finite");
  require_field(amt_clip >= 0 && std::isfinite(amt_clip), "amt_clip", amt_clip, "≥ 0 and finite");
  require_field(amt_interval >= 1, "amt_interval", amt_interval, "≥ 1");
  require_field(sac_every >= 1, "sac_every", sac_every, "≥ 1");
  require_field(sac_episodes >= 0, "sac_episodes", sac_episodes, "≥ 0");
  require_field(epsilon_start >= 0 && epsilon_start <= 1, "epsilon_start", epsilon_start,
                "in [0, 1]");
  require_field(epsilon_final >= 0 && epsilon_final <= 1, "epsilon_final", epsilon_final,
                "in [0, 1]");
  require_field(epsilon_decay > 0 && std::isfinite(epsilon_decay), "epsilon_decay", epsilon_decay,
                "> 0 and finite");
}

ConfigFields EsacConfig::fields() {
  return {config_field("population_size", population_size),
          config_field("grad_models", grad_models),
          config_field("sigma_init", sigma_init),
          config_field("es_lr", es_lr),
          config_field("amt_clip", amt_clip),
          config_field("amt_interval", amt_interval),
          config_field("sac_every", sac_every),
          config_field("sac_episodes", sac_episodes),
          config_field("epsilon_start", epsilon_start),
          config_field("epsilon_final", epsilon_final),
          config_field("epsilon_decay", epsilon_decay)};
}

namespace esac {

std::vector<double> centred_ranks(std::span<const double> returns) {
  const std::size_t n = returns.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return returns[a] < returns[b]; });
  std::vector<double> ranks(n, 0.0);
  if (n < 2) return ranks;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && returns[order[j + 1]] == returns[order[i]]) ++j;
    // Ranks i + 1 … j + 1 shared: their average, minus 1, over n − 1.
    const double rank = (static_cast<double>(i + j) / 2.0) / static_cast<double>(n - 1) - 0.5;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

std::vector<float> gradient(std::span<const std::vector<float>> noise, std::span<const double> plus,
                            std::span<const double> minus, double sigma) {
  const std::size_t members = noise.size();
  std::vector<double> sum(members > 0 ? noise[0].size() : 0, 0.0);
  for (std::size_t m = 0; m < members; ++m) {
    const double weight = plus[m] - minus[m];
    for (std::size_t p = 0; p < sum.size(); ++p) sum[p] += weight * noise[m][p];
  }
  std::vector<float> g(sum.size());
  const double scale = 1.0 / (static_cast<double>(members) * sigma);
  for (std::size_t p = 0; p < g.size(); ++p) g[p] = static_cast<float>(sum[p] * scale);
  return g;
}

double tuned_sigma(double sigma, std::span<const double> ranks, double lr, int pairs, double clip) {
  if (ranks.empty()) return sigma;
  const double best = *std::max_element(ranks.begin(), ranks.end());
  const double mean =
      std::accumulate(ranks.begin(), ranks.end(), 0.0) / static_cast<double>(ranks.size());
  const double d = std::abs(best - mean);
  const double loss = d < 1.0 ? 0.5 * d * d : d - 0.5;
  return sigma + std::clamp(lr / (pairs * sigma) * loss, 0.0, clip);
}

double epsilon(const EsacConfig& config, double clock) {
  return config.epsilon_final +
         (config.epsilon_start - config.epsilon_final) * std::exp(-clock / config.epsilon_decay);
}

}  // namespace esac

EsacAlgorithm::EsacAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env,
                             const EsacConfig& config, Rng rng, EnvFactory make_env)
    : config_((config.validate(), config)),
      env_(env),
      make_env_(std::move(make_env)),
      rng_(rng),
      sac_(std::move(learner), env, Rng(rng_.next_u64(), kSacStream)),
      mother_(member_spec(sac_.learner().policy())),
      best_(mother_.spec()),
      adam_(mother_.parameter_count(), AdamConfig{.learning_rate = config.es_lr}),
      sigma_(config.sigma_init) {
  Rng init(rng_.next_u64(), kInitStream);
  init_xavier(mother_, init);
  hard_copy(best_, mother_);
  for (int m = 0; m < config_.population_size; ++m) bases_.emplace_back(mother_.spec());
  noise_.assign(config_.population_size, std::vector<float>(mother_.parameter_count()));
}

const Mlp& EsacAlgorithm::evaluation_actor() const { return best_; }

long EsacAlgorithm::episodes() const { return sac_.episodes() + pop_episodes_; }

StepAccount EsacAlgorithm::step_account() const {
  StepAccount a = account_;
  a.rl_steps = sac_.step_account().rl_steps;
  return a;
}

std::vector<std::string> EsacAlgorithm::log_columns() const {
  std::vector<std::string> columns{"sigma", "pop_best", "pop_mean"};
  for (std::string& c : StepAccount::columns()) columns.push_back(std::move(c));
  for (std::string& c : sac_.log_columns()) columns.push_back(std::move(c));
  return columns;
}

std::vector<double> EsacAlgorithm::log_values() const {
  double best = kNone, sum = 0.0;
  for (const std::vector<double>* side : {&plus_, &minus_}) {
    for (const double r : *side) {
      best = std::isnan(best) ? r : std::max(best, r);
      sum += r;
    }
  }
  const std::size_t count = plus_.size() + minus_.size();
  std::vector<double> values{sigma_, best, count > 0 ? sum / static_cast<double>(count) : kNone};
  for (double v : step_account().values()) values.push_back(v);
  for (double v : sac_.log_values()) values.push_back(v);
  return values;
}

std::vector<GenerationRecord> EsacAlgorithm::take_generations() {
  return std::exchange(new_generations_, {});
}

bool EsacAlgorithm::evaluate_members(long max_steps, long& steps) {
  const int members = config_.population_size;
  const int count = 2 * members;
  const long episode = env_.spec().max_episode_steps;
  std::vector<std::uint64_t> seeds(count);
  for (std::uint64_t& seed : seeds) seed = rng_.next_u64();
  std::vector<Evaluation> results(count);
  const bool parallel = threads() > 1 && make_env_ && (max_steps - steps) / episode >= count;
  const int workers = parallel ? std::min(threads(), count) : 1;
  while (static_cast<int>(extra_envs_.size()) + 1 < workers) extra_envs_.push_back(make_env_());
  const int obs = static_cast<int>(env_.spec().observation_space.size());
  const int act = static_cast<int>(env_.spec().action_space.size());
  std::vector<std::exception_ptr> errors(count);
  std::vector<char> done(count, 0);
  bool cut = false;
#pragma omp parallel num_threads(workers)
  {
    const int w = omp_get_thread_num();
    Env& env = w == 0 ? env_ : *extra_envs_[w - 1];
    // Nothing is stored: the staged transitions go to a buffer that is never read.
    ReplayBuffer staging(static_cast<std::size_t>(episode), obs, act),
        unused(static_cast<std::size_t>(episode), obs, act);
    StepAverage average;
    Mlp net(mother_.spec());
    const Actor actor = [&](auto o, auto a) { net.forward(o, a); };
#pragma omp for schedule(dynamic, 1)
    for (int k = 0; k < count; ++k) {
      try {
        const int m = k / 2;
        const float scale = static_cast<float>(k % 2 == 0 ? sigma_ : -sigma_);
        const std::span<const float> base = bases_[m].parameters();
        const std::span<float> theta = net.parameters();
        for (std::size_t p = 0; p < theta.size(); ++p) theta[p] = base[p] + scale * noise_[m][p];
        // One after another, the budget may cut an evaluation: the later ones are then skipped.
        const long left = parallel ? kUnlimited : max_steps - steps;
        if (!cut && left > 0) {
          results[k] = evaluate_with_early_termination(env, seeds[k], actor, {false, 0}, average,
                                                       staging, unused, left);
          done[k] = 1;
          if (!parallel) {
            steps += results[k].steps;
            cut = results[k].cut;
          }
        }
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  }
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
  for (int k = 0; k < count; ++k) {
    account_.pop_steps += results[k].steps;
    pop_episodes_ += done[k];
  }
  if (parallel) {
    for (const Evaluation& e : results) steps += e.steps;
  }
  // A generation the budget ended in: an evaluation cut, or later ones never run.
  if (cut || std::count(done.begin(), done.end(), 0) > 0) return false;
  plus_.assign(members, 0.0);
  minus_.assign(members, 0.0);
  for (int k = 0; k < count; ++k) (k % 2 == 0 ? plus_ : minus_)[k / 2] = results[k].fitness;
  return true;
}

long EsacAlgorithm::run_iteration(long max_steps) {
  const long generation = account_.generations + 1;
  const double clock = static_cast<double>(generation * env_.spec().max_episode_steps);
  // The members: θ, then the SAC actor's mean network (grad_models of them), each with its ε.
  const int members = config_.population_size;
  const Mlp& sac_policy = sac_.learner().policy();
  for (int m = 0; m < members; ++m) {
    const std::span<const float> from =
        m < members - config_.grad_models ? mother_.parameters() : sac_policy.parameters();
    std::copy(from.begin(), from.end(), bases_[m].parameters().begin());
    for (float& e : noise_[m]) e = static_cast<float>(rng_.normal());
  }
  long steps = 0;
  if (!evaluate_members(max_steps, steps)) return steps;

  // SAC's episodes (main.py: every fifth generation's clock, when a draw is below ε), at random
  // while the clock is below SAC's random_steps (main.py: `args.start_steps > total_numsteps`).
  if (generation % config_.sac_every == 0 && rng_.uniform() < esac::epsilon(config_, clock)) {
    sac_.set_random_actions(clock < static_cast<double>(sac_.learner().base_config().random_steps));
    for (int e = 0; e < config_.sac_episodes; ++e) {
      do {
        if (steps == max_steps) return steps;
        steps += sac_.iterate(max_steps - steps);
      } while (!sac_.between_episodes());
    }
  }

  // The ES step on the centred ranks of all 2n returns, in the authors' order (+, − by member).
  std::vector<double> returns;
  for (int m = 0; m < members; ++m) returns.insert(returns.end(), {plus_[m], minus_[m]});
  const std::vector<double> ranks = esac::centred_ranks(returns);
  std::vector<double> rank_plus(members), rank_minus(members);
  for (int m = 0; m < members; ++m) {
    rank_plus[m] = ranks[2 * m];
    rank_minus[m] = ranks[2 * m + 1];
  }
  std::vector<float> descent = esac::gradient(noise_, rank_plus, rank_minus, sigma_);
  for (float& g : descent) g = -g;  // Adam descends; the ES estimate is an ascent direction
  adam_.step(mother_.parameters(), descent);

  // The generation's best member is what is evaluated.
  const auto best =
      static_cast<int>(std::max_element(returns.begin(), returns.end()) - returns.begin());
  const int m = best / 2;
  const float scale = static_cast<float>(best % 2 == 0 ? sigma_ : -sigma_);
  const std::span<const float> base = bases_[m].parameters();
  const std::span<float> to = best_.parameters();
  for (std::size_t p = 0; p < to.size(); ++p) to[p] = base[p] + scale * noise_[m][p];

  new_generations_.push_back({account_.generations,
                              step_account().rl_steps + account_.pop_steps,
                              {sigma_, kNone, kNone},
                              std::nullopt});
  ++account_.generations;
  // Automatic Mutation Tuning, for the generations after this one.
  if (static_cast<long>(clock) % config_.amt_interval == 0) {
    sigma_ = esac::tuned_sigma(sigma_, ranks, config_.es_lr, members, config_.amt_clip);
  }
  return steps;
}

void EsacAlgorithm::save(StateWriter& out) const {
  if (!new_generations_.empty()) throw std::logic_error("EsacAlgorithm::save inside a generation");
  out.section("esac");
  sac_.save(out);
  rng_.save(out);
  out.put(mother_.parameters());
  out.put(best_.parameters());
  adam_.save(out);
  out.put(sigma_);
  account_.save(out);
  out.put(pop_episodes_);
  out.put(plus_);
  out.put(minus_);
}

void EsacAlgorithm::load(StateReader& in) {
  in.section("esac");
  sac_.load(in);
  rng_.load(in);
  in.get(mother_.parameters());
  in.get(best_.parameters());
  adam_.load(in);
  in.get(sigma_);
  account_.load(in);
  in.get(pop_episodes_);
  in.get(plus_);
  in.get(minus_);
}

}  // namespace aerl
