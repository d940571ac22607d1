#include "report/report_figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "core/stats.h"
#include "report/learning_curves.h"

namespace aerl {
namespace {

using Json = nlohmann::ordered_json;

// A file-name part: letters, digits, '.' and '-' kept, every other run of characters one '-'.
std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-';
    if (keep)
      out += c;
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

// Series names: the label, and the budget when the env has rows of several budgets.
std::string series_name(const ReportRow& row, bool several_budgets) {
  return several_budgets ? row.label + " (" + budget_text(row.budget) + ")" : row.label;
}

// A curve as the script draws it; `colour` indexes the palette, one per row of the env, so that a
// variant has one colour in every figure.
Json curve_series(const std::string& name, std::size_t colour,
                  const std::vector<CurvePoint>& curve) {
  Json x = Json::array(), mean = Json::array(), lo = Json::array(), hi = Json::array();
  for (const CurvePoint& p : curve) {
    x.push_back(p.x);
    mean.push_back(p.mean);
    lo.push_back(p.band.lo);
    hi.push_back(p.band.hi);
  }
  return {{"name", name}, {"colour", colour}, {"x", x}, {"mean", mean}, {"lo", lo}, {"hi", hi}};
}

// The figure files so far, so that two labels with one slug get distinct names.
class FileNames {
 public:
  std::string make(const std::string& stem) {
    std::string name = slug(stem);
    for (int k = 2; taken_.contains(name); ++k) name = slug(stem) + "-" + std::to_string(k);
    taken_.insert(name);
    return name + ".png";
  }

 private:
  std::set<std::string> taken_;
};

// True when the runs of `rows` do not all have the same value of config key `key`.
bool differ_in(const std::vector<const ReportRow*>& rows, const std::string& key) {
  std::set<std::string> values;
  for (const ReportRow* row : rows) {
    for (const RunRecord* r : row->runs)
      values.insert(r->config.value(key, nlohmann::json()).dump());
  }
  return values.size() > 1;
}

// An ablation figure: the config keys it varies (the first decides whether variants differ) and
// its words.
struct Ablation {
  std::vector<std::string> keys;
  std::string file, title, caption;
};

const std::vector<Ablation>& ablations() {
  static const std::vector<Ablation> list{
      {{"adaptive_sigma", "sigma_init", "sigma_upper_init", "sigma_lower_init"},
       "ablation-sigma",
       "adaptive σ and fixed σ",
       "with adaptive and with fixed σ (the paper's Fig. 3b)"},
      {{"early_termination"},
       "ablation-early-termination",
       "with and without early termination",
       "with and without early termination (the paper's Fig. 4)"}};
  return list;
}

// `rows` in groups whose runs' configs are equal but for `keys`, in the order of their first row.
std::vector<std::vector<const ReportRow*>> alike_but(const std::vector<const ReportRow*>& rows,
                                                     const std::vector<std::string>& keys) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ReportRow*>> groups;
  for (const ReportRow* row : rows) {
    nlohmann::json rest = row->runs.front()->config;
    for (const std::string& k : keys) rest.erase(k);
    const std::string text = rest.dump();
    if (!groups.contains(text)) order.push_back(text);
    groups[text].push_back(row);
  }
  std::vector<std::vector<const ReportRow*>> out;
  for (const std::string& text : order) out.push_back(groups[text]);
  return out;
}

// One environment's rows and what every figure of it shares: the common grids, the colours, the
// file names so far and the band's words.
struct EnvFigures {
  const std::string& env;
  const std::vector<const ReportRow*>& rows;
  const BootstrapSettings& settings;
  FileNames& files;
  std::vector<ReportFigure>& out;
  const ScoreTarget* target = nullptr;  // the time-to-score target, if the env has one
  bool several_budgets = false;
  std::vector<double> steps, walls;

  static constexpr const char* kBand =
      "mean over seeds, shaded: 95% bootstrap interval of the mean";

  [[nodiscard]] std::size_t colour(const ReportRow* row) const {
    return static_cast<std::size_t>(std::find(rows.begin(), rows.end(), row) - rows.begin());
  }
  [[nodiscard]] std::string name(const ReportRow& row) const {
    return series_name(row, several_budgets);
  }

  // The mean curves of `members` against `axis`.
  [[nodiscard]] Json curves(const std::vector<const ReportRow*>& members, CurveAxis axis) const {
    Json series = Json::array();
    for (const ReportRow* row : members) {
      series.push_back(
          curve_series(name(*row), colour(row),
                       mean_curve(row->runs, axis, axis == CurveAxis::steps ? steps : walls,
                                  eval_score, settings)));
    }
    return Json{{"kind", "curves"},
                {"x_label", axis == CurveAxis::steps ? "environment steps" : "wall-clock seconds"},
                {"y_label", "evaluation return (5 episodes, no noise)"},
                {"series", series}};
  }

  // The learning curves against steps and against wall-clock seconds (the paper's Fig. 2), with
  // the target score drawn as a line.
  void add_learning_curves() {
    std::string band = kBand;
    Json by_steps = curves(rows, CurveAxis::steps), by_wall = curves(rows, CurveAxis::wall_s);
    if (target != nullptr) {
      const Json line{{"score", target->score}, {"source", target->source}};
      by_steps["target"] = line;
      by_wall["target"] = line;
      band += "; dashed: the time-to-score table's target (" + target->source + ")";
    }
    out.push_back(
        {files.make("curves-steps-" + env), env, env + ": learning curves",
         "Evaluation return against environment steps (every individual's counted); " + band + ".",
         by_steps});
    out.push_back({files.make("curves-wall-" + env), env,
                   env + ": learning curves against wall-clock",
                   "Evaluation return against wall-clock seconds; " + band + ".", by_wall});
  }

  // Ablations: variants of one AERL algorithm and budget that differ in the ablated keys alone.
  void add_ablations() {
    std::map<std::pair<std::string, long>, std::vector<const ReportRow*>> variants;
    for (const ReportRow* row : rows) {
      if (row->algo.starts_with("aerl")) variants[{row->algo, row->budget}].push_back(row);
    }
    for (const auto& [key, members] : variants) {
      const std::string& algo = key.first;
      for (const Ablation& a : ablations()) {
        for (const std::vector<const ReportRow*>& group : alike_but(members, a.keys)) {
          if (!differ_in(group, a.keys.front())) continue;
          out.push_back(
              {files.make(a.file + "-" + env + "-" + algo + "-" + budget_text(key.second)), env,
               env + ": " + algo + ", " + a.title,
               "The variants of " + algo + " " + a.caption + "; " + kBand + ".",
               curves(group, CurveAxis::steps)});
        }
      }
    }
  }

  // σ, u and l of each seed's generations, a figure per row that has them (the paper's Fig. 3c).
  void add_sigma_paths() {
    for (const ReportRow* row : rows) {
      Json panels = Json::array();
      bool bounds = false;  // Algorithm 1's u and l (AERL); ESAC and PDERL record σ alone
      for (const RunRecord* r : row->runs) {
        if (r->generations.empty()) continue;
        Json x = Json::array(), sigma = Json::array(), upper = Json::array(), lower = Json::array();
        for (const GenerationRecord& g : r->generations) {
          x.push_back(g.steps);
          sigma.push_back(g.strength.sigma);
          upper.push_back(g.strength.upper);
          lower.push_back(g.strength.lower);
          bounds = bounds || std::isfinite(g.strength.upper);
        }
        panels.push_back({{"name", "seed " + std::to_string(r->seed)},
                          {"x", x},
                          {"sigma", sigma},
                          {"upper", upper},
                          {"lower", lower}});
      }
      if (panels.empty()) continue;
      out.push_back({files.make("sigma-" + env + "-" + name(*row)),
                     env,
                     env + ": σ of " + name(*row),
                     bounds ? "σ, its upper bound u and lower bound l (Algorithm 1) at each EA "
                              "generation, by seed (the paper's Fig. 3c)."
                            : "The mutation strength at each EA generation, by seed: ESAC's σ, "
                              "PDERL's mean |Δw| of its proximal mutations.",
                     {{"kind", "sigma"}, {"x_label", "environment steps"}, {"panels", panels}}});
    }
  }

  // Where the steps went, for the variants with a population (the paper's Fig. 5).
  void add_step_shares() {
    Json shares = Json::array(), totals = Json::array();
    for (const ReportRow* row : rows) {
      if (!row->saved_fraction) continue;
      shares.push_back(
          curve_series(name(*row), colour(row),
                       mean_curve(row->runs, CurveAxis::steps, steps, rl_step_share, settings)));
      std::vector<double> rl, pop, saved;
      for (const RunRecord* r : row->runs) {
        rl.push_back(static_cast<double>(r->steps.rl_steps));
        pop.push_back(static_cast<double>(r->steps.pop_steps));
        saved.push_back(static_cast<double>(r->steps.pop_steps_saved));
      }
      totals.push_back({{"name", name(*row)},
                        {"rl_steps", mean_std(rl).mean},
                        {"pop_steps", mean_std(pop).mean},
                        {"pop_steps_saved", mean_std(saved).mean}});
    }
    if (totals.empty()) return;
    out.push_back({files.make("steps-" + env),
                   env,
                   env + ": the RL actor's and the population's steps",
                   "Above: the RL actor's share of the steps taken so far (" + std::string(kBand) +
                       "). Below: steps of the RL actor and of the population, and the population "
                       "steps early "
                       "termination saved, mean over seeds (the paper's Fig. 5).",
                   {{"kind", "steps"},
                    {"x_label", "environment steps"},
                    {"shares", shares},
                    {"totals", totals}}});
  }
};

}  // namespace

std::vector<ReportFigure> report_figures(const std::vector<ReportRow>& rows,
                                         const BootstrapSettings& settings,
                                         const std::map<std::string, ScoreTarget>& targets) {
  std::vector<std::string> envs;
  std::map<std::string, std::vector<const ReportRow*>> by_env;
  for (const ReportRow& row : rows) {
    if (!by_env.contains(row.env)) envs.push_back(row.env);
    by_env[row.env].push_back(&row);
  }
  std::vector<ReportFigure> figures;
  FileNames files;
  for (const std::string& env : envs) {
    EnvFigures f{
        .env = env, .rows = by_env[env], .settings = settings, .files = files, .out = figures};
    std::vector<const RunRecord*> env_runs;
    std::set<long> budgets;
    for (const ReportRow* row : f.rows) {
      env_runs.insert(env_runs.end(), row->runs.begin(), row->runs.end());
      budgets.insert(row->budget);
    }
    f.several_budgets = budgets.size() > 1;
    if (const auto t = targets.find(env); t != targets.end()) f.target = &t->second;
    f.steps = step_grid(env_runs);
    f.walls = wall_grid(env_runs);
    f.add_learning_curves();
    f.add_ablations();
    f.add_sigma_paths();
    f.add_step_shares();
  }
  return figures;
}

nlohmann::ordered_json figures_json(const std::vector<ReportFigure>& figures) {
  Json list = Json::array();
  for (const ReportFigure& f : figures) {
    Json entry{{"file", f.file}, {"title", f.title}};
    for (const auto& [key, value] : f.drawing.items()) entry[key] = value;
    list.push_back(entry);
  }
  return {{"figures", list}};
}

}  // namespace aerl
