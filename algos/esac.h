#pragma once
/// @file ESAC (Suri, Shi, Plataniotis & Lawryshyn 2020, "Maximum Mutation Reinforcement Learning
/// for Scalable Control"): an evolution-strategies population around a SAC agent.
///
/// The loop follows the authors' code (karush17/esac: main.py, ES.py, parser.py); the ES step
/// and Automatic Mutation Tuning are free functions in `aerl::esac` so that tests can check
/// them against their formulas.

#include <memory>
#include <span>
#include <vector>

#include "algos/actor_critic.h"
#include "algos/algorithm.h"
#include "algos/evolution.h"
#include "algos/off_policy.h"
#include "core/adam.h"
#include "core/env.h"

namespace aerl {

/// ESAC's settings, the authors' defaults (parser.py).
struct EsacConfig {
  int population_size = 10;  ///< Antithetic pairs a generation (2× as many episodes).
  /// Members perturbed around the SAC actor instead of the ES parameters (the "gradient
  /// models", the authors' injection of SAC into the population; Swimmer 1).
  int grad_models = 4;
  double sigma_init = 0.005;  ///< Initial σ of the perturbations (`--mutation`).
  float es_lr = 0.005f;       ///< Adam step size of the ES parameters (`--lr_es`; Ant 0.001).
  double amt_clip = 1e-4;     ///< Automatic Mutation Tuning: σ's step is clipped to [0, this].
  /// AMT runs every amt_interval clock steps (the code's `--log_interval`); the clock is the
  /// authors' step count, the env's time limit per generation.
  long amt_interval = 20'000;
  int sac_every = 5;             ///< SAC plays every this many generations, when ε says so.
  int sac_episodes = 5;          ///< Its episodes then (Hopper, Walker2d, Ant 10; Swimmer 1).
  double epsilon_start = 1.0;    ///< ε(clock) = final + (start − final)·exp(−clock/decay).
  double epsilon_final = 0.1;    ///< ε's limit.
  double epsilon_decay = 1.2e6;  ///< ε's decay, in clock steps.

  /// Throws std::invalid_argument naming the field and value when one is out of range.
  void validate() const;
  /// The named fields.
  ConfigFields fields();
};

/// ESAC's ES step and mutation tuning, on their own for tests.
namespace esac {

/// Centred ranks: (rank − 1)/(n − 1) − 0.5 with the average rank for ties (scipy's rankdata),
/// so the lowest return gets −0.5 and the highest +0.5; 0 for a single return.
std::vector<double> centred_ranks(std::span<const double> returns);

/// The ES gradient estimate g = Σ_m (r̂⁺_m − r̂⁻_m)·ε_m / (n·σ) over the n members' noise
/// `noise` (n rows of P values, the member m's perturbations being ±σ·ε_m) and the centred ranks
/// of their returns `plus` and `minus` (the authors divide by n, the number of pairs).
std::vector<float> gradient(std::span<const std::vector<float>> noise, std::span<const double> plus,
                            std::span<const double> minus, double sigma);

/// Automatic Mutation Tuning: σ + clip(lr/(n·σ)·SmoothL1(max r̂, mean r̂), 0, clip), with
/// SmoothL1(x, y) = ½(x − y)² when |x − y| < 1, else |x − y| − ½.
double tuned_sigma(double sigma, std::span<const double> ranks, double lr, int pairs, double clip);

/// ε(clock) of the SAC episodes' schedule.
double epsilon(const EsacConfig& config, double clock);

}  // namespace esac

/// ESAC's generation loop (the authors' main.py). Generation g (from 1) has the clock g·T, T the
/// env's time limit. Its members are population_size − grad_models copies of the ES parameters θ
/// and grad_models of the SAC actor's mean network; each is evaluated perturbed by +σ·ε and by −σ·ε
/// (one episode each, actions clip(μ(s)), no experience stored: the pair ES.py means, whose second
/// episode runs unperturbed since its saved state dict shares the parameters). Every sac_every
/// generations, with probability ε(clock), SAC plays sac_episodes episodes with its own replay
/// buffer and one update per step, its actions uniformly random while the clock is below its
/// random_steps. Then θ takes an Adam step along the ES gradient of the centred ranks of all 2n
/// returns, and every amt_interval clock steps σ is tuned. The evaluated actor is the generation's
/// best perturbed member. Every episode's steps count (Section 4.2).
class EsacAlgorithm final : public Algorithm {
 public:
  /// ESAC around the SAC `learner`, stepping `env`, all draws from `rng`; with `make_env`, the
  /// members are evaluated on threads() threads (with the same results).
  EsacAlgorithm(std::unique_ptr<ActorCritic> learner, Env& env, const EsacConfig& config, Rng rng,
                EnvFactory make_env = {});

  /// The best member of the last generation (θ before the first).
  [[nodiscard]] const Mlp& evaluation_actor() const override;
  [[nodiscard]] long episodes() const override;
  [[nodiscard]] std::vector<std::string> log_columns() const override;
  [[nodiscard]] std::vector<double> log_values() const override;
  [[nodiscard]] StepAccount step_account() const override;
  [[nodiscard]] std::vector<GenerationRecord> take_generations() override;
  [[nodiscard]] bool between_episodes() const override { return sac_.between_episodes(); }
  void save(StateWriter& out) const override;
  void load(StateReader& in) override;
  [[nodiscard]] ReplayBuffer& replay_buffer() override { return sac_.replay_buffer(); }

  /// The ES parameters θ, as a network of clipped mean actions.
  [[nodiscard]] const Mlp& es_actor() const { return mother_; }
  /// σ now.
  [[nodiscard]] double sigma() const { return sigma_; }
  /// The SAC learner.
  [[nodiscard]] ActorCritic& learner() { return sac_.learner(); }

 private:
  long run_iteration(long max_steps) override;
  // Evaluates the 2n perturbed members into plus_ and minus_, adding their steps to `steps`;
  // false when `max_steps` ended the generation first (it is then left unfinished).
  bool evaluate_members(long max_steps, long& steps);

  EsacConfig config_;
  Env& env_;
  EnvFactory make_env_;
  std::vector<std::unique_ptr<Env>> extra_envs_;
  Rng rng_;
  OffPolicyAlgorithm sac_;
  Mlp mother_, best_;
  Adam adam_;
  double sigma_;
  std::vector<std::vector<float>> noise_;  // ε_m per member
  std::vector<Mlp> bases_;                 // θ or the SAC mean network, per member
  std::vector<double> plus_, minus_;
  StepAccount account_;
  long pop_episodes_ = 0;
  std::vector<GenerationRecord> new_generations_;
};

}  // namespace aerl
