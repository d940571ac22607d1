// learner_update_dump: builds a TD3, DDPG, SAC or PPO learner from a seed and a configuration,
// makes random minibatches and applies ActorCritic::update(const TransitionBatch&) to them one
// after another, writing every network's parameters before the first update and after each one,
// with the batches (and SAC's noise draws and log α), as one JSON document.
// tests/torch/test_learner_updates.py repeats the same updates in PyTorch. With --algo pderl it
// writes PDERL's operators instead (test_pderl_operators.py): the sensitivity of an actor over a
// batch of states, and one distillation step of a child towards its parents' Q-filtered actions.
//   0: success; 2: bad usage or bad input (one line on stderr); 1: an internal error.

#include <CLI/CLI.hpp>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "algos/ddpg.h"
#include "algos/pderl.h"
#include "algos/ppo_learner.h"
#include "algos/sac.h"
#include "algos/td3.h"
#include "core/gaussian_head.h"
#include "core/mlp.h"
#include "core/replay_buffer.h"
#include "core/rng.h"

namespace {

using nlohmann::ordered_json;

/// What the command line asks for.
struct Options {
  std::string algo;
  std::uint64_t seed = 0;
  int obs_dim = 17;
  int act_dim = 6;
  int updates = 2;
  double reward_std = 1.0;
  double terminal_fraction = 0.1;
  std::vector<std::string> overrides;
  int head = 0;
  std::string out;
};

/// The learner and its resolved configuration as JSON.
struct Learner {
  std::unique_ptr<aerl::ActorCritic> learner;
  ordered_json config;
};

ordered_json config_json(aerl::ConfigFields fields) {
  ordered_json j = ordered_json::object();
  for (const aerl::ConfigField& f : fields) j[f.name] = f.get();
  return j;
}

template <class Config, class Algo>
Learner make(const Options& o) {
  Config config;
  aerl::ConfigFields fields = config.fields();
  for (const std::string& assignment : o.overrides) aerl::apply_override(fields, assignment);
  config.validate();
  Learner l{std::make_unique<Algo>(o.obs_dim, o.act_dim, config, aerl::Rng(o.seed)),
            config_json(config.fields())};
  return l;
}

Learner make_learner(const Options& o) {
  if (o.algo == "td3") return make<aerl::Td3Config, aerl::Td3>(o);
  if (o.algo == "ddpg") return make<aerl::DdpgConfig, aerl::Ddpg>(o);
  if (o.algo == "sac") return make<aerl::SacConfig, aerl::Sac>(o);
  throw std::invalid_argument("unknown --algo '" + o.algo + "'; expected td3, ddpg or sac");
}

ordered_json spec_json(const aerl::MlpSpec& spec) {
  return {{"sizes", spec.sizes},
          {"hidden", aerl::to_string(spec.hidden)},
          {"output", aerl::to_string(spec.output)},
          {"layer_norm", spec.layer_norm}};
}

ordered_json floats(std::span<const float> values) {
  return ordered_json(std::vector<float>(values.begin(), values.end()));
}

// Every network's parameter buffer, in core/mlp.h's layout.
ordered_json parameters_json(const aerl::ActorCritic& l) {
  ordered_json critics = ordered_json::array(), targets = ordered_json::array();
  for (int i = 0; i < l.critic_count(); ++i) {
    critics.push_back(floats(l.critic(i).parameters()));
    targets.push_back(floats(l.target_critic(i).parameters()));
  }
  ordered_json j{
      {"actor", floats(l.actor().parameters())}, {"critics", critics}, {"target_critics", targets}};
  if (l.has_target_actor()) j["target_actor"] = floats(l.target_actor().parameters());
  if (const auto* sac = dynamic_cast<const aerl::Sac*>(&l)) j["log_alpha"] = sac->log_alpha();
  return j;
}

// The columns of `m` (one sample each) as a list of rows.
ordered_json samples_json(const aerl::Matrix& m) {
  ordered_json rows = ordered_json::array();
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    rows.push_back(floats({m.col(c).data(), static_cast<std::size_t>(m.rows())}));
  return rows;
}

// A minibatch of `n` transitions: observations and actions uniform in [-1, 1], rewards
// N(0, reward_std²), a `terminal_fraction` share of them terminated.
aerl::TransitionBatch random_batch(int n, const Options& o, aerl::Rng& rng) {
  aerl::TransitionBatch b{aerl::Matrix(o.obs_dim, n), aerl::Matrix(o.act_dim, n),
                          aerl::Matrix(o.obs_dim, n), Eigen::RowVectorXf(n), Eigen::RowVectorXf(n)};
  for (aerl::Matrix* m : {&b.obs, &b.action, &b.next_obs}) {
    for (float& v : m->reshaped()) v = static_cast<float>(rng.uniform(-1, 1));
  }
  for (int i = 0; i < n; ++i) {
    b.reward[i] = static_cast<float>(o.reward_std * rng.normal());
    b.not_done[i] = rng.uniform() < o.terminal_fraction ? 0.0f : 1.0f;
  }
  return b;
}

ordered_json batch_json(const aerl::TransitionBatch& b) {
  return {{"obs", samples_json(b.obs)},
          {"action", samples_json(b.action)},
          {"next_obs", samples_json(b.next_obs)},
          {"reward", floats({b.reward.data(), static_cast<std::size_t>(b.reward.size())})},
          {"not_done", floats({b.not_done.data(), static_cast<std::size_t>(b.not_done.size())})}};
}

// `n` samples of the Gaussian policy head (core/gaussian_head.h): network outputs [μ; log σ] with
// log σ partly outside SAC's clamp, noise ε, and SquashedGaussian's actions and log-densities; and
// the diagonal Gaussian's log-density and entropy at points x around a mean.
ordered_json head_json(int n, const Options& o) {
  aerl::Rng rng(o.seed, 2);
  const auto fill = [&](aerl::Matrix& m, double lo, double hi) {
    for (float& v : m.reshaped()) v = static_cast<float>(rng.uniform(lo, hi));
  };
  aerl::Matrix out(2 * o.act_dim, n), eps(o.act_dim, n), mean(o.act_dim, n), x(o.act_dim, n);
  // μ in [−1.5, 1.5], log σ in [−30, 30] (both clamps are met) and ε in [−0.3, 0.3]: |u| < 3.7,
  // where float32 still resolves 1 − tanh²(u) (at saturation it rounds to 0 and log π to the
  // epsilon's, in any float32 implementation).
  fill(out, -1.5, 1.5);
  out.bottomRows(o.act_dim).array() *= 20.0f;
  fill(eps, -0.3, 0.3);
  fill(mean, -2, 2);
  fill(x, -4, 4);
  Eigen::VectorXf log_std(o.act_dim);
  for (float& v : log_std) v = static_cast<float>(rng.uniform(-2, 1));
  aerl::SquashedGaussian head;
  head.sample(aerl::ConstMatrixMap(out.data(), out.rows(), n), eps);
  const Eigen::RowVectorXf log_prob = aerl::gaussian_log_prob(mean, log_std, x);
  return {{"out", samples_json(out)},
          {"eps", samples_json(eps)},
          {"action", samples_json(head.action())},
          {"squashed_log_prob", floats({head.log_prob().data(), static_cast<std::size_t>(n)})},
          {"mean", samples_json(mean)},
          {"log_std", floats({log_std.data(), static_cast<std::size_t>(log_std.size())})},
          {"x", samples_json(x)},
          {"log_prob", floats({log_prob.data(), static_cast<std::size_t>(n)})},
          {"entropy", aerl::gaussian_entropy(log_std)}};
}

void write(const ordered_json& doc, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << doc.dump() << '\n';
  if (!out.flush()) throw std::runtime_error("error writing '" + path + "'");
}

// PPO: a learner from the seed, a rollout of n_steps transitions (n_envs 1) with observations and
// actions uniform in [-1, 1], advantages and returns N(0, 1), values N(0, 1) and old log-densities
// the current policy's plus N(0, 0.3²) (so that some ratios leave the clip range), then train()
// on it; the parameters before and after, the rollout and each epoch's minibatch order.
ordered_json ppo_json(const Options& o) {
  aerl::PpoConfig config;
  aerl::ConfigFields fields = config.fields();
  for (const std::string& assignment : o.overrides) aerl::apply_override(fields, assignment);
  config.validate();
  aerl::Rng init_rng(o.seed);
  aerl::PpoLearner learner(o.obs_dim, o.act_dim, config, init_rng);
  aerl::Rng rng(o.seed, 1);
  aerl::RolloutBuffer rollout(config.n_steps, 1, o.obs_dim, o.act_dim);
  for (aerl::Matrix* m : {&rollout.obs, &rollout.action})
    for (float& v : m->reshaped()) v = static_cast<float>(rng.uniform(-1, 1));
  for (Eigen::RowVectorXf* v : {&rollout.advantage, &rollout.returns, &rollout.value})
    for (float& x : *v) x = static_cast<float>(rng.normal());
  const aerl::Matrix mean =
      learner.mean(aerl::ConstMatrixMap(rollout.obs.data(), o.obs_dim, rollout.size()));
  rollout.log_prob = aerl::gaussian_log_prob(mean, learner.log_std(), rollout.action);
  for (float& x : rollout.log_prob) x += static_cast<float>(0.3 * rng.normal());
  const auto parameters = [&] {
    return ordered_json{{"actor", floats(learner.actor().parameters())},
                        {"critic", floats(learner.critic().parameters())},
                        {"log_std", floats({learner.log_std().data(),
                                            static_cast<std::size_t>(learner.log_std().size())})}};
  };
  const auto row = [](const Eigen::RowVectorXf& v) {
    return floats({v.data(), static_cast<std::size_t>(v.size())});
  };
  ordered_json doc{{"algo", "ppo"},
                   {"obs_dim", o.obs_dim},
                   {"act_dim", o.act_dim},
                   {"config", config_json(config.fields())},
                   {"actor_spec", spec_json(learner.actor().spec())},
                   {"critic_spec", spec_json(learner.critic().spec())},
                   {"initial", parameters()},
                   {"rollout",
                    {{"obs", samples_json(rollout.obs)},
                     {"action", samples_json(rollout.action)},
                     {"value", row(rollout.value)},
                     {"log_prob", row(rollout.log_prob)},
                     {"advantage", row(rollout.advantage)},
                     {"returns", row(rollout.returns)}}}};
  const aerl::PpoStats stats = learner.train(rollout, rng);
  doc["updates"] = ordered_json::array({{{"order", learner.last_order()},
                                         {"after", parameters()},
                                         {"clip_fraction", stats.clip_fraction}}});
  return doc;
}

// PDERL's operators on ERL's actor shape (tanh, layer norm) and a DDPG critic: the actor's
// sensitivity over 64 random states; two parents, a critic and a child (a copy of the second
// parent) with a memory of 96 states, and the child after one distillation step on them all.
ordered_json pderl_json(const Options& o) {
  aerl::Rng rng(o.seed);
  aerl::DdpgConfig ddpg;
  ddpg.base.actor_hidden = {24, 16};
  ddpg.base.critic_hidden = {32, 24};
  ddpg.base.actor_activation = aerl::Activation::tanh;
  ddpg.base.critic_activation = aerl::Activation::elu;
  ddpg.base.actor_layer_norm = ddpg.base.critic_layer_norm = {true};
  aerl::Ddpg learner(o.obs_dim, o.act_dim, ddpg, aerl::Rng(o.seed, 1));
  aerl::Mlp actor(learner.actor().spec()), first(actor.spec()), second(actor.spec());
  for (aerl::Mlp* net : {&actor, &first, &second}) net->init(rng);
  aerl::Mlp critic = learner.critic(0);
  const auto states = [&](int n) {
    aerl::Matrix m(o.obs_dim, n);
    for (float& v : m.reshaped()) v = static_cast<float>(rng.uniform(-2, 2));
    return m;
  };
  const aerl::Matrix mutation_states = states(64);
  const std::vector<float> sensitivity = aerl::pderl::sensitivity(actor, mutation_states);
  const aerl::Matrix memory_states = states(96);
  aerl::GeneticMemory memory(96, o.obs_dim);
  for (Eigen::Index c = 0; c < memory_states.cols(); ++c)
    memory.add({memory_states.col(c).data(), static_cast<std::size_t>(o.obs_dim)});
  aerl::PderlConfig config;
  config.distillation_epochs = 1;
  config.distillation_batch = 96;  // one minibatch: the whole memory, in an order of no effect
  aerl::Mlp child = second;
  aerl::Rng distill_rng(o.seed, 2);
  aerl::pderl::distill(child, first, second, critic, memory, config, distill_rng);
  return {{"algo", "pderl"},
          {"actor_spec", spec_json(actor.spec())},
          {"critic_spec", spec_json(critic.spec())},
          {"actor", floats(actor.parameters())},
          {"mutation_states", samples_json(mutation_states)},
          {"sensitivity", sensitivity},
          {"first", floats(first.parameters())},
          {"second", floats(second.parameters())},
          {"critic", floats(critic.parameters())},
          {"memory_states", samples_json(memory_states)},
          {"distillation_lr", config.distillation_lr},
          {"child_after", floats(child.parameters())}};
}

void run(const Options& o) {
  if (o.head > 0) return write(head_json(o.head, o), o.out);
  if (o.algo == "pderl") return write(pderl_json(o), o.out);
  if (o.algo == "ppo") return write(ppo_json(o), o.out);
  Learner l = make_learner(o);
  aerl::ActorCritic& learner = *l.learner;
  ordered_json doc{{"algo", o.algo},
                   {"seed", o.seed},
                   {"obs_dim", o.obs_dim},
                   {"act_dim", o.act_dim},
                   {"config", l.config},
                   {"actor_spec", spec_json(learner.actor().spec())},
                   {"critic_spec", spec_json(learner.critic(0).spec())},
                   {"initial", parameters_json(learner)},
                   {"updates", ordered_json::array()}};
  // The batches come from their own stream of the seed, apart from the learner's.
  aerl::Rng batch_rng(o.seed, 1);
  const int n = learner.base_config().batch_size;
  for (int k = 0; k < o.updates; ++k) {
    const aerl::TransitionBatch batch = random_batch(n, o, batch_rng);
    learner.update(batch);
    ordered_json update{{"batch", batch_json(batch)}, {"after", parameters_json(learner)}};
    if (const auto* sac = dynamic_cast<const aerl::Sac*>(&learner))
      update["noise"] = {samples_json(sac->noise(0)), samples_json(sac->noise(1))};
    doc["updates"].push_back(update);
  }
  write(doc, o.out);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "learner_update_dump: one TD3, DDPG or SAC learner from a seed and a configuration, updated "
      "on\n"
      "random minibatches; writes the parameters before and after each update and the batches\n"
      "(JSON) for the numerical check against PyTorch.",
      "learner_update_dump"};
  app.failure_message(CLI::FailureMessage::simple);
  Options o;
  app.add_option(
      "--algo", o.algo,
      "Learner: td3, ddpg, sac or ppo, or pderl for PDERL's operators (required unless --head)");
  app.add_option("--head", o.head,
                 "Instead of updates: this many samples of the Gaussian policy head, with "
                 "--act-dim dimensions")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "Seed of the networks' initialisation and of the batches")
      ->capture_default_str();
  app.add_option("--obs-dim", o.obs_dim, "Observation width")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--act-dim", o.act_dim, "Action width")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--updates", o.updates, "Updates to apply, each on a fresh batch")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--reward-std", o.reward_std, "Standard deviation of the batches' rewards")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--terminal-fraction", o.terminal_fraction,
                 "Share of the transitions marked terminated")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--set", o.overrides,
                 "Config override key=value (the learner's preset keys), repeatable");
  app.add_option("--out", o.out, "JSON file to write")->required();
  try {
    app.parse(argc, argv);
    if (o.head == 0 && o.algo.empty()) throw std::invalid_argument("--algo is required");
    run(o);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "learner_update_dump: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "learner_update_dump: " << e.what() << '\n';
    return 2;
  } catch (const std::runtime_error& e) {
    std::cerr << "learner_update_dump: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "learner_update_dump: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
