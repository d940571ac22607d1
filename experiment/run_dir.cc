#include "experiment/run_dir.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "core/checkpoint.h"

namespace aerl {
namespace {

namespace fs = std::filesystem;

constexpr const char* kConfigFile = "config.json";
constexpr const char* kProgressFile = "progress.csv";
constexpr const char* kGenerationsFile = "sigma.csv";
constexpr const char* kLastCheckpoint = "last.ckpt";
constexpr const char* kBestCheckpoint = "best.ckpt";
constexpr const char* kStateFile = "state.json";
constexpr const char* kSnapshotDir = "snapshot";
// What a run writes, which --force deletes.
constexpr const char* kRunFiles[] = {kConfigFile,     kProgressFile,   kGenerationsFile,
                                     kLastCheckpoint, kBestCheckpoint, kStateFile,
                                     kSnapshotDir};
constexpr RunState kStates[] = {RunState::running, RunState::finished, RunState::interrupted,
                                RunState::failed};

std::vector<std::string> progress_columns() {
  return {"steps", "episodes", "wall_s", "fps", "eval_mean", "eval_std"};
}

// The run files `dir` holds.
std::vector<std::string> run_files_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const char* name : kRunFiles) {
    if (fs::exists(dir / name)) found.emplace_back(name);
  }
  return found;
}

// Column `name` of `table`; throws naming `file` when it has none.
int required_column(const CsvTable& table, const std::string& name, const fs::path& file) {
  const int c = table.column(name);
  if (c < 0) throw std::runtime_error("'" + file.string() + "' has no " + name + " column");
  return c;
}

std::vector<ProgressRow> progress_rows(const CsvTable& table, const fs::path& file) {
  std::vector<int> c;
  for (const std::string& name : progress_columns())
    c.push_back(required_column(table, name, file));
  std::vector<ProgressRow> rows;
  for (const auto& r : table.rows) {
    rows.push_back({static_cast<long>(r[c[0]]), static_cast<long>(r[c[1]]), r[c[2]], r[c[3]],
                    r[c[4]], r[c[5]]});
  }
  return rows;
}

// The step account of the table's row `row`; the columns an algorithm does not log stay 0.
StepAccount step_account(const CsvTable& table, std::size_t row, long steps) {
  StepAccount account{.rl_steps = steps};
  const std::vector<std::string> names = StepAccount::columns();
  long* fields[] = {&account.rl_steps,        &account.pop_steps,       &account.evals_stopped,
                    &account.steps_discarded, &account.pop_steps_saved, &account.generations};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int c = table.column(names[k]);
    if (c >= 0 && !std::isnan(table.rows[row][c]))
      *fields[k] = static_cast<long>(table.rows[row][c]);
  }
  return account;
}

std::vector<GenerationRecord> generation_rows(const fs::path& file) {
  if (!fs::exists(file)) return {};
  const CsvTable table = read_csv_table(file);
  std::vector<int> c;
  for (const std::string& name : GenerationRecord::columns())
    c.push_back(required_column(table, name, file));
  std::vector<GenerationRecord> rows;
  for (const auto& r : table.rows) {
    if (std::isnan(r[c[2]])) continue;
    GenerationRecord g{
        static_cast<long>(r[c[0]]), static_cast<long>(r[c[1]]), {r[c[2]], r[c[3]], r[c[4]]}};
    if (!std::isnan(r[c[5]])) g.increase = r[c[5]] == 1.0;
    rows.push_back(g);
  }
  return rows;
}

}  // namespace

std::string to_string(RunState state) {
  switch (state) {
    case RunState::running:
      return "running";
    case RunState::finished:
      return "finished";
    case RunState::interrupted:
      return "interrupted";
    case RunState::failed:
      return "failed";
  }
  return "unknown";
}

RunDir::RunDir(fs::path dir, Mode mode, bool force) : log_(std::move(dir)), lock_(log_.dir()) {
  const fs::path& at = log_.dir();
  if (mode == Mode::resume) {
    if (!fs::exists(at / kConfigFile)) {
      lock_.remove_on_release();  // a refused call leaves no lock file behind
      throw std::invalid_argument("'" + at.string() + "' holds no run to resume");
    }
    return;
  }
  const std::vector<std::string> found = run_files_in(at);
  if (found.empty()) return;
  if (!force) {
    const std::optional<RunStatus> status = read_status(at);
    std::string what =
        holds_run(at) ? "already holds a run" : "holds a run's files (" + found.front() + ")";
    if (status) what += " (" + to_string(status->state) + ")";
    // A finished run has nothing to resume: only the advice that works is given.
    const bool finished = status && status->state == RunState::finished;
    if (finished) lock_.remove_on_release();  // as the run left it: without a lock file
    throw std::invalid_argument(
        "run directory '" + at.string() + "' " + what + "; choose another --out" +
        (finished ? "" : ", resume it with `aerl train --resume " + at.string() + "`,") +
        (finished ? " or pass --force to replace it" : " or pass --force to start it anew"));
  }
  for (const std::string& name : found) fs::remove_all(at / name);
}

void RunDir::set_state(RunState state, const std::string& reason) const {
  nlohmann::ordered_json json{{"state", to_string(state)}};
  if (!reason.empty()) json["reason"] = reason;
  log_.write(kStateFile, json.dump(2) + "\n");
  // A finished run is left without its lock file; a run that may go on keeps it.
  if (state == RunState::finished) lock_.remove_on_release();
}

void RunDir::resume_progress(const std::vector<std::string>& algorithm_columns, std::size_t rows) {
  std::vector<std::string> columns = progress_columns();
  columns.insert(columns.end(), algorithm_columns.begin(), algorithm_columns.end());
  progress_.emplace(log_.resume_table(kProgressFile, columns, rows));
}

void RunDir::resume_generations(std::size_t rows) {
  generations_.emplace(log_.resume_table(kGenerationsFile, GenerationRecord::columns(), rows));
}

void RunDir::write_config(const nlohmann::ordered_json& config) const {
  log_.write(kConfigFile, config.dump(2) + "\n");
}

void RunDir::start_progress(const std::vector<std::string>& algorithm_columns) {
  std::vector<std::string> columns = progress_columns();
  columns.insert(columns.end(), algorithm_columns.begin(), algorithm_columns.end());
  progress_.emplace(log_.table(kProgressFile, columns));
}

void RunDir::append_progress(const ProgressRow& row, const std::vector<double>& algorithm_values) {
  std::vector<double> values{static_cast<double>(row.steps),
                             static_cast<double>(row.episodes),
                             row.wall_s,
                             row.fps,
                             row.eval_mean,
                             row.eval_std};
  values.insert(values.end(), algorithm_values.begin(), algorithm_values.end());
  progress_->append(values);
}

void RunDir::start_generations() {
  generations_.emplace(log_.table(kGenerationsFile, GenerationRecord::columns()));
}

void RunDir::append_generations(const std::vector<GenerationRecord>& generations) {
  for (const GenerationRecord& g : generations) generations_->append(g.values());
}

void RunDir::save_checkpoints(const Mlp& actor, const std::string& env_id, bool best,
                              const ObservationNormalizer* normalizer) const {
  save_checkpoint(path() / kLastCheckpoint, actor, env_id, normalizer);
  if (best) save_checkpoint(path() / kBestCheckpoint, actor, env_id, normalizer);
}

bool holds_run(const fs::path& dir) { return fs::exists(dir / kProgressFile); }

bool has_evaluation(const fs::path& dir) {
  std::ifstream in(dir / kProgressFile);
  std::string header, row;
  return std::getline(in, header) && std::getline(in, row) && !row.empty();
}

std::optional<RunStatus> read_status(const fs::path& dir) {
  std::ifstream in(dir / kStateFile);
  if (!in) return std::nullopt;
  RunStatus status{.locked = is_locked(dir)};
  try {
    const nlohmann::json json = nlohmann::json::parse(in);
    const std::string state = json.at("state").get<std::string>();
    const auto* known = std::find_if(std::begin(kStates), std::end(kStates),
                                     [&](RunState s) { return to_string(s) == state; });
    if (known == std::end(kStates)) throw std::runtime_error("unknown state '" + state + "'");
    status.state = *known;
    status.reason = json.value("reason", "");
  } catch (const std::exception& error) {
    throw std::runtime_error("'" + (dir / kStateFile).string() + "': " + error.what());
  }
  return status;
}

RunRecord read_run(const fs::path& dir) {
  const fs::path config_file = dir / kConfigFile, progress_file = dir / kProgressFile;
  std::ifstream in(config_file);
  if (!in) throw std::runtime_error("cannot read '" + config_file.string() + "'");
  RunRecord r{.dir = dir};
  try {
    const nlohmann::json config = nlohmann::json::parse(in);
    r.env = config.at("env").get<std::string>();
    r.algo = config.at("algo").get<std::string>();
    r.seed = config.at("seed").get<std::uint64_t>();
    r.config = config.at("config");
    r.budget = r.config.at("steps").get<long>();
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error("'" + config_file.string() + "': " + error.what());
  }
  const CsvTable progress = read_csv_table(progress_file);
  if (progress.rows.empty())
    throw std::runtime_error("'" + progress_file.string() + "' has no evaluation yet");
  r.progress = progress_rows(progress, progress_file);
  r.population = progress.column(StepAccount::columns()[1]) >= 0;
  for (std::size_t i = 0; i < r.progress.size(); ++i)
    r.accounts.push_back(step_account(progress, i, r.progress[i].steps));
  r.steps = r.accounts.back();
  r.generations = generation_rows(dir / kGenerationsFile);
  return r;
}

}  // namespace aerl
