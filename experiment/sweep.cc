#include "experiment/sweep.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

#include "core/data_dir.h"
#include "experiment/config_difference.h"
#include "experiment/run_dir.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;

// One `algos:` entry.
struct Entry {
  std::string label, algo;
  std::vector<std::string> overrides;
};

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
  throw std::invalid_argument("sweep file '" + file.string() + "': " + what);
}

template <class T>
T scalar(const YAML::Node& node, const fs::path& file, const std::string& key) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, key + " has a bad value '" +
                   (node.IsScalar() ? node.Scalar() : std::string("(not a scalar)")) + "' (line " +
                   std::to_string(node.Mark().line + 1) + ")");
  }
}

std::vector<std::string> strings(const YAML::Node& node, const fs::path& file,
                                 const std::string& key) {
  if (!node) return {};
  if (!node.IsSequence()) fail(file, key + " must be a list");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) out.push_back(scalar<std::string>(item, file, key));
  return out;
}

std::vector<Entry> entries(const YAML::Node& node, const fs::path& file) {
  if (!node || !node.IsSequence() || node.size() == 0) fail(file, "algos must be a non-empty list");
  std::vector<Entry> out;
  for (const YAML::Node& item : node) {
    if (item.IsScalar()) {
      const std::string algo = item.Scalar();
      out.push_back({algo, algo, {}});
      continue;
    }
    if (!item.IsMap()) fail(file, "each algos entry is a name or a map {name, algo, set}");
    for (const auto& kv : item) {
      const std::string key = kv.first.as<std::string>();
      if (key != "name" && key != "algo" && key != "set")
        fail(file, "algos entry has an unknown key '" + key + "'");
    }
    if (!item["algo"]) fail(file, "an algos entry needs algo: NAME");
    const std::string algo = scalar<std::string>(item["algo"], file, "algo");
    out.push_back({item["name"] ? scalar<std::string>(item["name"], file, "name") : algo, algo,
                   strings(item["set"], file, "set")});
  }
  return out;
}

std::vector<std::uint64_t> seeds(const YAML::Node& node, const fs::path& file) {
  if (!node) fail(file, "seeds is missing");
  std::vector<std::uint64_t> out;
  if (node.IsScalar()) {
    const auto n = scalar<int>(node, file, "seeds");
    if (n < 1) fail(file, "seeds must be ≥ 1 or a list");
    for (int s = 0; s < n; ++s) out.push_back(static_cast<std::uint64_t>(s));
  } else if (node.IsSequence()) {
    for (const YAML::Node& s : node) out.push_back(scalar<std::uint64_t>(s, file, "seeds"));
  }
  if (out.empty()) fail(file, "seeds must be a count or a non-empty list");
  if (std::set<std::uint64_t>(out.begin(), out.end()).size() != out.size())
    fail(file, "seeds repeat a seed");
  return out;
}

// The count `key` gives env: one number for every env, or a map of env to number.
long per_env_count(const YAML::Node& node, const std::string& env, const fs::path& file,
                   const std::string& key) {
  // (A YAML::Node assigned to copies into the node it refers to: two names, no assignment.)
  const YAML::Node per_env = node.IsMap() ? node[env] : YAML::Node();
  if (node.IsMap() && !per_env) fail(file, key + " gives no value for " + env);
  const long count = scalar<long>(node.IsMap() ? per_env : node, file, key);
  if (count < 1) fail(file, key + " must be ≥ 1 (" + env + ")");
  return count;
}

}  // namespace

fs::path find_sweep_file(const fs::path& file) {
  if (fs::is_regular_file(file) || file.is_absolute()) return file;
  // The shipped sweeps as the docs name them (data/sweeps/X.yml) or by file name alone.
  fs::path within;
  auto part = file.begin();
  if (part != file.end() && *part == "data") ++part;
  for (; part != file.end(); ++part) within /= *part;
  const std::vector<fs::path> candidates{data_dir() / within,
                                         data_path("sweeps") / file.filename()};
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c)) return c;
  }
  return file;
}

Sweep read_sweep(const fs::path& given) {
  const fs::path file = find_sweep_file(given);
  if (!fs::is_regular_file(file)) {
    throw std::invalid_argument("sweep file '" + given.string() + "' not found, here or in " +
                                data_path("sweeps").string());
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    fail(file, e.what());
  }
  if (!root.IsMap()) fail(file, "must be a map (root, envs, algos, seeds, steps)");
  static const std::set<std::string> known{"root",  "envs", "algos",   "seeds",
                                           "steps", "set",  "presets", "eval_every"};
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (!known.contains(key))
      fail(file, "unknown key '" + key +
                     "' (known: root, envs, algos, seeds, steps, eval_every, set, presets)");
  }
  if (!root["root"]) fail(file, "root is missing");
  Sweep sweep{.root = scalar<std::string>(root["root"], file, "root")};
  const std::vector<std::string> envs = strings(root["envs"], file, "envs");
  if (envs.empty()) fail(file, "envs must be a non-empty list");
  const std::vector<Entry> algos = entries(root["algos"], file);
  if (!root["steps"]) fail(file, "steps is missing");
  const std::vector<std::string> common = strings(root["set"], file, "set");
  const std::string presets =
      root["presets"] ? scalar<std::string>(root["presets"], file, "presets") : "";
  std::set<std::string> labels;
  for (const Entry& e : algos) {
    if (!labels.insert(e.label).second)
      fail(file, "two algos entries are labelled '" + e.label + "'; name them apart");
    if (e.label.find('/') != std::string::npos)
      fail(file, "an entry's name may not hold '/': " + e.label);
  }
  for (const std::uint64_t seed : seeds(root["seeds"], file)) {
    for (const std::string& env : envs) {
      const long steps = per_env_count(root["steps"], env, file, "steps");
      const long eval_every =
          root["eval_every"] ? per_env_count(root["eval_every"], env, file, "eval_every") : 0;
      for (const Entry& e : algos) {
        SweepJob job{.label = e.label,
                     .spec = {.algo = e.algo,
                              .env = env,
                              .seed = seed,
                              .steps = steps,
                              .eval_every = eval_every,
                              .overrides = common,
                              .presets = presets}};
        job.spec.overrides.insert(job.spec.overrides.end(), e.overrides.begin(), e.overrides.end());
        job.dir = sweep.root / (e.label + "-" + env + "-s" + std::to_string(seed));
        try {
          resolve_config(job.spec);
        } catch (const std::invalid_argument& error) {
          fail(file, "job " + job.id() + ": " + error.what());
        }
        sweep.jobs.push_back(std::move(job));
      }
    }
  }
  return sweep;
}

JobPlan plan_job(const SweepJob& job, bool force) {
  const fs::path config_file = job.dir / "config.json";
  const std::optional<RunStatus> status =
      fs::exists(job.dir / "state.json") ? read_status(job.dir) : std::nullopt;
  if (status && status->locked) return {JobAction::busy, "another process runs it"};
  if (!fs::exists(config_file)) {
    if (holds_run(job.dir) && !force)
      return {JobAction::conflict, "it holds progress.csv but no config.json"};
    return {JobAction::start, ""};
  }
  std::string difference;
  try {
    const nlohmann::json recorded = nlohmann::json::parse(std::ifstream(config_file));
    const nlohmann::json wanted{{"algo", job.spec.algo},
                                {"env", job.spec.env},
                                {"seed", job.spec.seed},
                                {"config", resolve_config(job.spec)}};
    for (const char* key : {"algo", "env", "seed", "config"}) {
      const std::string d = first_difference(recorded.value(key, nlohmann::json()), wanted[key]);
      if (!d.empty()) {
        difference = std::string(key) + " " + d;
        break;
      }
    }
  } catch (const nlohmann::json::exception& error) {
    difference = "its config.json cannot be read: " + std::string(error.what());
  }
  if (!difference.empty()) {
    if (force) return {JobAction::start, ""};
    return {JobAction::conflict,
            "it holds a run of another configuration (" + difference + "); --force starts it anew"};
  }
  if (status && status->state == RunState::finished) return {JobAction::done, ""};
  if (status && status->state == RunState::failed)
    return {JobAction::resume, "it failed: " + status->reason};
  return {JobAction::resume, ""};
}

std::vector<SweepJob> shard(const std::vector<SweepJob>& jobs, int index, int count) {
  if (count < 1 || index < 0 || index >= count) {
    throw std::invalid_argument("--shard " + std::to_string(index) + "/" + std::to_string(count) +
                                ": expected i/n with n ≥ 1 and 0 ≤ i < n");
  }
  std::vector<SweepJob> out;
  for (std::size_t k = static_cast<std::size_t>(index); k < jobs.size();
       k += static_cast<std::size_t>(count)) {
    out.push_back(jobs[k]);
  }
  return out;
}

}  // namespace aerl
