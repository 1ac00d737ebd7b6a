#include "paper/paper_reproduction.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

#include "io/csv.h"
#include "io/output_dir.h"
#include "paper/paper_figures.h"
#include "sim/parallel_for.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

const char* const kDisturbances[] = {"constant", "sine", "sawtooth", "square"};
const char* const kCsens[] = {"0.13", "0.15", "0.18"};

// SPEC §7: the paper's roll error (max / RMS, rad), section IV; per disturbance: PD, Csens 0.13, 0.15, 0.18.
// For comparison only: nothing is tuned to these.
struct PaperCell {
  double max_rad, rms_rad;
};
const PaperCell kPaperNumbers[4][4] = {
    {{0.326, 0.060}, {0.153, 0.029}, {0.125, 0.017}, {0.090, 0.018}},  // constant
    {{0.394, 0.255}, {0.210, 0.121}, {0.161, 0.098}, {0.130, 0.074}},  // sine
    {{0.241, 0.186}, {0.241, 0.092}, {0.199, 0.073}, {0.156, 0.055}},  // sawtooth
    {{0.575, 0.317}, {0.315, 0.170}, {0.272, 0.128}, {0.190, 0.092}},  // square
};

std::string Num(double v) { return FormatShortest(v); }
std::string Num(const std::optional<double>& v) { return v ? FormatShortest(*v) : std::string(); }

// Three decimals like the paper's table; small values keep two significant digits.
std::string Short(double v) { return std::abs(v) >= 0.01 ? fmt::format("{:.3f}", v) : fmt::format("{:.2g}", v); }

// Index of the row of `disturbance` with `label`, or -1.
int Find(const std::vector<PaperRun>& runs, const std::string& disturbance, const std::string& label) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].disturbance == disturbance && runs[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::vector<PaperRun> PaperRuns() {
  std::vector<PaperRun> runs;
  for (int d = 0; d < 4; ++d) {
    PaperRun pd;
    pd.disturbance = kDisturbances[d];
    pd.controller = "pd";
    pd.label = "PD";
    pd.overrides = {{"controller.type", "pd"}};
    pd.paper_max_abs_error_rad = kPaperNumbers[d][0].max_rad;
    pd.paper_rms_error_rad = kPaperNumbers[d][0].rms_rad;
    runs.push_back(pd);
    for (int c = 0; c < 3; ++c) {
      PaperRun afc;
      afc.disturbance = kDisturbances[d];
      afc.controller = "pd_afc";
      afc.afc_form = "paper";
      afc.csens = kCsens[c];
      afc.label = fmt::format("PDAFC {}", kCsens[c]);
      afc.overrides = {{"controller.type", "pd_afc"}, {"controller.afc.form", "paper"},
                       {"controller.afc.csens", kCsens[c]}};
      afc.paper_max_abs_error_rad = kPaperNumbers[d][c + 1].max_rad;
      afc.paper_rms_error_rad = kPaperNumbers[d][c + 1].rms_rad;
      runs.push_back(afc);
    }
    // Ours: the classic torque-form loop at its defaults (gain 1, I_N = I, 50 Hz filters).
    PaperRun torque;
    torque.disturbance = kDisturbances[d];
    torque.controller = "pd_afc";
    torque.afc_form = "torque";
    torque.afc_gain = "1";
    torque.label = "AFC torque, gain 1";
    torque.overrides = {{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"},
                        {"controller.afc.gain", "1"}};
    runs.push_back(torque);
  }
  return runs;
}

std::string PaperScenarioPath(const std::string& disturbance) {
  return (fs::path(XQUAD_SCENARIOS_DIR) / "paper" / (disturbance + ".yaml")).string();
}

std::vector<ClaimCheck> CheckClaims(const std::vector<PaperRun>& runs, const std::vector<PaperRunOutcome>& out) {
  auto at = [&](const std::string& d, const std::string& label) -> const RunResult& {
    const int i = Find(runs, d, label);
    if (i < 0) throw std::logic_error("paper reproduction: no row " + d + " / " + label);
    return out[i].result;
  };
  std::vector<ClaimCheck> claims;

  // 1. PDAFC beats PD in every case: lower max and lower RMS than PD, all four cases, all three Csens.
  {
    ClaimCheck c{"PDAFC beats PD in every case (lower max and lower RMS roll error, 4 disturbances x 3 Csens)",
                 true, ""};
    std::vector<std::string> fails;
    int wins = 0;
    for (const char* d : kDisturbances) {
      const RunResult& pd = at(d, "PD");
      for (const char* cs : kCsens) {
        const RunResult& r = at(d, fmt::format("PDAFC {}", cs));
        if (r.roll.max_abs_error_rad < pd.roll.max_abs_error_rad && r.roll.rms_error_rad < pd.roll.rms_error_rad) {
          ++wins;
        } else {
          fails.push_back(fmt::format("{} Csens {} (max {} vs PD {}, RMS {} vs PD {})", d, cs,
                                      Short(r.roll.max_abs_error_rad), Short(pd.roll.max_abs_error_rad),
                                      Short(r.roll.rms_error_rad), Short(pd.roll.rms_error_rad)));
        }
      }
    }
    c.holds = fails.empty();
    c.evidence = fmt::format("{} of 12 pairs better in both", wins);
    if (!fails.empty()) c.evidence += fmt::format("; not: {}", fmt::join(fails, "; "));
    claims.push_back(c);
  }

  // 2. Csens 0.15 is the best of the three for the constant case (lowest RMS).
  {
    std::string best;
    double best_rms = 0.0;
    std::vector<std::string> values;
    for (const char* cs : kCsens) {
      const double rms = at("constant", fmt::format("PDAFC {}", cs)).roll.rms_error_rad;
      values.push_back(fmt::format("{} -> {}", cs, Short(rms)));
      if (best.empty() || rms < best_rms) { best = cs; best_rms = rms; }
    }
    claims.push_back({"Csens 0.15 is the best of the three for the constant disturbance (lowest RMS)",
                      best == "0.15", fmt::format("RMS by Csens: {}; best {}", fmt::join(values, ", "), best)});
  }

  // 3. Csens 0.15 "can stable in 5 s" in the constant case: within the settling band for good by t = 5 s.
  {
    const RunResult& r = at("constant", "PDAFC 0.15");
    const auto& ts = r.roll.settling_time_s;
    claims.push_back({"PDAFC 0.15 settles within 5 s under the constant disturbance (|e| <= 0.01 rad from then on)",
                      ts.has_value() && *ts <= 5.0,
                      ts ? fmt::format("settling time {} s", Short(*ts))
                         : fmt::format("never settles: steady-state error {} rad",
                                       Short(r.roll.steady_state_error_rad.value_or(0.0)))});
  }

  // 4. Csens 0.18 gives the lowest RMS for each fluctuating disturbance (of PD and the three Csens).
  for (const char* d : {"sine", "sawtooth", "square"}) {
    std::string best;
    double best_rms = 0.0;
    for (const char* label : {"PD", "PDAFC 0.13", "PDAFC 0.15", "PDAFC 0.18"}) {
      const double rms = at(d, label).roll.rms_error_rad;
      if (best.empty() || rms < best_rms) { best = label; best_rms = rms; }
    }
    claims.push_back({fmt::format("PDAFC 0.18 gives the lowest RMS roll error under the {} disturbance", d),
                      best == "PDAFC 0.18",
                      fmt::format("lowest: {} ({} rad); PDAFC 0.18: {} rad", best, Short(best_rms),
                                  Short(at(d, "PDAFC 0.18").roll.rms_error_rad))});
  }
  return claims;
}

std::string PaperTableCsv(const std::vector<PaperRun>& runs, const std::vector<PaperRunOutcome>& out) {
  std::string text =
      "disturbance,controller,afc_form,csens,afc_gain,status,max_abs_error_rad,rms_error_rad,settling_time_s,"
      "settling_to_final_s,steady_state_error_rad,yaw_max_abs_error_rad,tau_est_rms_error_x_Nm,"
      "paper_max_abs_error_rad,paper_rms_error_rad\n";
  for (size_t i = 0; i < runs.size(); ++i) {
    const PaperRun& p = runs[i];
    const RunResult& r = out[i].result;
    text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", p.disturbance, p.controller, p.afc_form,
                        p.csens, p.afc_gain, RunStatusName(r.status), Num(r.roll.max_abs_error_rad),
                        Num(r.roll.rms_error_rad), Num(r.roll.settling_time_s), Num(r.roll.settling_to_final_s),
                        Num(r.roll.steady_state_error_rad), Num(r.yaw.max_abs_error_rad),
                        Num(r.tau_est_rms_error_x_Nm), Num(p.paper_max_abs_error_rad), Num(p.paper_rms_error_rad));
  }
  return text;
}

std::string PaperTableMarkdown(const std::vector<PaperRun>& runs, const std::vector<PaperRunOutcome>& out) {
  std::vector<std::string> labels;  // column order: first appearance
  for (const PaperRun& p : runs) {
    if (std::find(labels.begin(), labels.end(), p.label) == labels.end()) labels.push_back(p.label);
  }
  std::string md =
      "# Tamami et al. 2014, section IV, reproduced\n\n"
      "Roll error e = 0 - roll (rad) over 15 s, dt = 0.001 s, Bullet plant, translation locked; each row is\n"
      "`xquad run scenarios/paper/<disturbance>.yaml` with the controller of its column. PDAFC = the paper's\n"
      "eqs. 19-23 read literally (`controller.afc.form: paper`); \"AFC torque\" = the classic torque-form loop\n"
      "(ours, not in the paper). Each cell: ours / paper (ours / paper as a ratio).\n";
  // One table: a row per disturbance, a column per controller, `cell` the text of one run.
  auto table = [&](const std::string& title, auto cell) {
    md += fmt::format("\n## {}\n\n| disturbance | {} |\n|---|", title, fmt::join(labels, " | "));
    for (size_t i = 0; i < labels.size(); ++i) md += "---|";
    md += "\n";
    for (const char* d : kDisturbances) {
      md += fmt::format("| {} |", d);
      for (const std::string& label : labels) {
        const int i = Find(runs, d, label);
        md += i < 0 ? " |" : " " + cell(runs[i], out[i].result) + " |";
      }
      md += "\n";
    }
  };
  // Ours beside the paper's, with the ratio.
  auto versus = [](double ours, const std::optional<double>& theirs, const RunResult& r) {
    std::string cell = Short(ours);
    if (r.status != RunStatus::kOk) cell += fmt::format(" ({})", RunStatusName(r.status));
    return cell + (theirs ? fmt::format(" / {} ({:.2f})", Short(*theirs), ours / *theirs) : " / -");
  };
  table("Max |roll error| (rad)", [&](const PaperRun& p, const RunResult& r) {
    return versus(r.roll.max_abs_error_rad, p.paper_max_abs_error_rad, r);
  });
  table("RMS roll error (rad)", [&](const PaperRun& p, const RunResult& r) {
    return versus(r.roll.rms_error_rad, p.paper_rms_error_rad, r);
  });
  // Our extra numbers: steady error, settling, yaw drift (the paper form's chatter drives yaw).
  table("Ours only: steady-state roll error (rad, mean of the last second) / settling time (s, |e| <= 0.01 rad)"
        " / max |yaw error| (rad)",
        [](const PaperRun&, const RunResult& r) {
          return fmt::format("{} / {} / {}", Short(r.roll.steady_state_error_rad.value_or(0.0)),
                             r.roll.settling_time_s ? Short(*r.roll.settling_time_s) : std::string("never"),
                             Short(r.yaw.max_abs_error_rad));
        });

  md += "\n## The paper's claims, in our runs\n\n";
  for (const ClaimCheck& c : CheckClaims(runs, out)) {
    md += fmt::format("- {}: **{}**. {}.\n", c.claim, c.holds ? "holds" : "does not hold", c.evidence);
  }
  md += "\nFigures: fig_constant.png, fig_sine.png, fig_sawtooth.png, fig_square.png (paper Figs. 7-10),\n"
        "fig_afc_chatter.png (the paper form's w_afc and the yaw drift it drives). Each has its data (.csv) and\n"
        "gnuplot script (.gp) beside it.\n";
  return md;
}

PaperSummary ReproducePaper(const PaperOptions& opt, const std::atomic<int>* stop) {
  const std::vector<PaperRun> runs = PaperRuns();
  // Load every scenario first, serially: bad input stops us before anything runs or is written.
  std::vector<Scenario> scenarios;
  scenarios.reserve(runs.size());
  for (const PaperRun& p : runs) scenarios.push_back(LoadScenario(PaperScenarioPath(p.disturbance), p.overrides));

  std::vector<PaperRunOutcome> outcomes(runs.size());
  std::mutex progress_mutex;
  int done = 0;
  const int n = static_cast<int>(runs.size());
  ParallelFor(n, opt.jobs, [&](int i) {
    PaperTraceSink sink(&outcomes[i].trace, StepCount(scenarios[i]), scenarios[i].physics.dt_s);
    outcomes[i].result = Simulate(scenarios[i], &sink, stop);
    if (opt.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      std::fprintf(stderr, "\rpaper: %d/%d runs done (last: %s, %s)%s", done, n, runs[i].disturbance.c_str(),
                   runs[i].label.c_str(), done == n ? "\n" : "          ");
      std::fflush(stderr);
    }
  });

  PaperSummary summary;
  summary.runs = n;
  for (const PaperRunOutcome& o : outcomes) {
    if (o.result.status == RunStatus::kDiverged) ++summary.diverged;
    if (o.result.status == RunStatus::kInterrupted) summary.interrupted = true;
  }
  if (summary.interrupted) return summary;  // a stopped reproduction leaves the previous results as they were

  summary.claims = CheckClaims(runs, outcomes);
  OutputDir out(opt.out_dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(out.Staged(name), std::ios::binary);
    f << text;
    if (!f.flush()) throw std::runtime_error("cannot write " + out.Staged(name));
  };
  write("paper_table.csv", PaperTableCsv(runs, outcomes));
  write("paper_table.md", PaperTableMarkdown(runs, outcomes));
  WritePaperFigures(runs, outcomes, fs::path(out.Staged("paper_table.md")).parent_path().string(), opt.figures);
  out.Commit();
  return summary;
}

}  // namespace xquad
