#include "paper/paper_reproduction.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "config/data_dir.h"
#include "io/csv.h"
#include "io/output_dir.h"
#include "io/progress.h"
#include "io/text_file.h"
#include "paper/paper_figures.h"
#include "sim/parallel_for.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

const char* const kDisturbances[] = {"constant", "sine", "sawtooth", "square"};
const char* const kCsens[] = {"0.13", "0.15", "0.18"};

// The paper's roll error (max / RMS, rad), section IV; per disturbance: PD, Csens 0.13, 0.15, 0.18.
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

// Three decimals like the paper's table; small values keep two significant digits.
std::string Short(double v) { return std::abs(v) >= 0.01 ? fmt::format("{:.3f}", v) : fmt::format("{:.2g}", v); }

// Index of the row of `disturbance` with `label`, or -1.
int Find(const std::vector<PaperRun>& runs, const std::string& disturbance, const std::string& label) {
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].disturbance == disturbance && runs[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

// The runs and what they gave, looked up by disturbance and column label.
struct Results {
  const std::vector<PaperRun>& runs;
  const std::vector<PaperRunOutcome>& out;

  const RunResult& At(const std::string& disturbance, const std::string& label) const {
    const int i = Find(runs, disturbance, label);
    if (i < 0) throw std::logic_error("paper reproduction: no row " + disturbance + " / " + label);
    return out[static_cast<size_t>(i)].result;
  }
};

// PDAFC beats PD in every case: lower max and lower RMS than PD, all four cases, all three Csens.
ClaimCheck AfcBeatsPd(const Results& res) {
  std::vector<std::string> fails;
  int wins = 0;
  for (const char* d : kDisturbances) {
    const RunResult& pd = res.At(d, "PD");
    for (const char* cs : kCsens) {
      const RunResult& r = res.At(d, fmt::format("PDAFC {}", cs));
      if (r.roll.max_abs_error_rad < pd.roll.max_abs_error_rad && r.roll.rms_error_rad < pd.roll.rms_error_rad) {
        ++wins;
      } else {
        fails.push_back(fmt::format("{} Csens {} (max {} vs PD {}, RMS {} vs PD {})", d, cs,
                                    Short(r.roll.max_abs_error_rad), Short(pd.roll.max_abs_error_rad),
                                    Short(r.roll.rms_error_rad), Short(pd.roll.rms_error_rad)));
      }
    }
  }
  std::string evidence = fmt::format("{} of 12 pairs better in both", wins);
  if (!fails.empty()) evidence += fmt::format("; not: {}", fmt::join(fails, "; "));
  return {"PDAFC beats PD in every case (lower max and lower RMS roll error, 4 disturbances x 3 Csens)", fails.empty(),
          evidence};
}

// Csens 0.15 is the best of the three for the constant case (lowest RMS).
ClaimCheck Csens015BestUnderConstant(const Results& res) {
  std::string best;
  double best_rms = 0.0;
  std::vector<std::string> values;
  for (const char* cs : kCsens) {
    const double rms = res.At("constant", fmt::format("PDAFC {}", cs)).roll.rms_error_rad;
    values.push_back(fmt::format("{} -> {}", cs, Short(rms)));
    if (best.empty() || rms < best_rms) {
      best = cs;
      best_rms = rms;
    }
  }
  return {"Csens 0.15 is the best of the three for the constant disturbance (lowest RMS)", best == "0.15",
          fmt::format("RMS by Csens: {}; best {}", fmt::join(values, ", "), best)};
}

// Csens 0.15 "can stable in 5 s" in the constant case: within the settling band for good by t = 5 s.
ClaimCheck Csens015SettlesIn5s(const Results& res) {
  const RunResult& r = res.At("constant", "PDAFC 0.15");
  const std::optional<double>& ts = r.roll.settling_time_s;
  const std::string evidence =
      ts ? fmt::format("settling time {} s", Short(*ts))
         : fmt::format("never settles: steady-state error {} rad", Short(r.roll.steady_state_error_rad.value_or(0.0)));
  return {"PDAFC 0.15 settles within 5 s under the constant disturbance (|e| <= 0.01 rad from then on)",
          ts.has_value() && *ts <= 5.0, evidence};
}

// Csens 0.18 gives the lowest RMS for a fluctuating disturbance (of PD and the three Csens).
ClaimCheck Csens018LowestRms(const Results& res, const std::string& disturbance) {
  std::string best;
  double best_rms = 0.0;
  for (const char* label : {"PD", "PDAFC 0.13", "PDAFC 0.15", "PDAFC 0.18"}) {
    const double rms = res.At(disturbance, label).roll.rms_error_rad;
    if (best.empty() || rms < best_rms) {
      best = label;
      best_rms = rms;
    }
  }
  return {fmt::format("PDAFC 0.18 gives the lowest RMS roll error under the {} disturbance", disturbance),
          best == "PDAFC 0.18",
          fmt::format("lowest: {} ({} rad); PDAFC 0.18: {} rad", best, Short(best_rms),
                      Short(res.At(disturbance, "PDAFC 0.18").roll.rms_error_rad))};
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
      afc.overrides = {
          {"controller.type", "pd_afc"}, {"controller.afc.form", "paper"}, {"controller.afc.csens", kCsens[c]}};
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
    torque.overrides = {{"controller.type", "pd_afc"}, {"controller.afc.form", "torque"}, {"controller.afc.gain", "1"}};
    runs.push_back(torque);
  }
  return runs;
}

std::string PaperScenarioPath(const std::string& disturbance) {
  return (fs::path(DataDir()) / "scenarios" / "paper" / (disturbance + ".yaml")).string();
}

std::vector<ClaimCheck> CheckClaims(const std::vector<PaperRun>& runs, const std::vector<PaperRunOutcome>& out) {
  const Results results{runs, out};
  std::vector<ClaimCheck> claims = {AfcBeatsPd(results), Csens015BestUnderConstant(results),
                                    Csens015SettlesIn5s(results)};
  for (const char* d : {"sine", "sawtooth", "square"}) claims.push_back(Csens018LowestRms(results, d));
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
                        p.csens, p.afc_gain, RunStatusName(r.status), FormatShortest(r.roll.max_abs_error_rad),
                        FormatShortest(r.roll.rms_error_rad), ShortestOrEmpty(r.roll.settling_time_s),
                        ShortestOrEmpty(r.roll.settling_to_final_s), ShortestOrEmpty(r.roll.steady_state_error_rad),
                        FormatShortest(r.yaw.max_abs_error_rad), ShortestOrEmpty(r.tau_est_rms_error_x_Nm),
                        ShortestOrEmpty(p.paper_max_abs_error_rad), ShortestOrEmpty(p.paper_rms_error_rad));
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
  table("RMS roll error (rad)",
        [&](const PaperRun& p, const RunResult& r) { return versus(r.roll.rms_error_rad, p.paper_rms_error_rad, r); });
  // Our extra numbers: steady error, settling, yaw drift (the paper form's chatter drives yaw).
  table(
      "Ours only: steady-state roll error (rad, mean of the last second) / settling time (s, |e| <= 0.01 rad)"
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
  md +=
      "\nFigures: fig_constant.png, fig_sine.png, fig_sawtooth.png, fig_square.png (paper Figs. 7-10),\n"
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

  OutputDir out(opt.out_dir, "--out");  // a bad --out fails here, before the runs
  std::vector<PaperRunOutcome> outcomes(runs.size());
  const int n = static_cast<int>(runs.size());
  Progress progress("paper", n, "runs", opt.progress);
  ParallelFor(n, opt.jobs, [&](int i) {
    PaperTraceSink sink(&outcomes[i].trace, StepCount(scenarios[i]), scenarios[i].physics.dt_s);
    outcomes[i].result = Simulate(scenarios[i], &sink, stop);
    progress.Done(fmt::format("{}, {}", runs[i].disturbance, runs[i].label));
  });

  PaperSummary summary;
  summary.runs = n;
  for (const PaperRunOutcome& o : outcomes) {
    if (o.result.status == RunStatus::kDiverged) ++summary.diverged;
    if (o.result.status == RunStatus::kInterrupted) summary.interrupted = true;
  }
  if (summary.interrupted) return summary;  // a stopped reproduction leaves the previous results as they were

  summary.claims = CheckClaims(runs, outcomes);
  WriteTextFile(out.Staged("paper_table.csv"), PaperTableCsv(runs, outcomes));
  WriteTextFile(out.Staged("paper_table.md"), PaperTableMarkdown(runs, outcomes));
  WritePaperFigures(runs, outcomes, fs::path(out.Staged("paper_table.md")).parent_path().string(), opt.figures);
  out.Commit();
  return summary;
}

}  // namespace xquad
