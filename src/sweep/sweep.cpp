#include "sweep/sweep.h"

#include <elf.h>
#include <fmt/format.h>
#include <link.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "config/input_error.h"
#include "config/suggest.h"
#include "io/csv.h"
#include "io/output_dir.h"
#include "io/progress.h"
#include "io/text_file.h"
#include "scenario/scenario_variants.h"
#include "sim/parallel_for.h"
#include "sweep/journal.h"
#include "sweep/sweep_plot.h"
#include "xquad/version.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

const char* const kAxes[] = {"roll", "pitch", "yaw"};
const char* const kAxisMetrics[] = {"max_abs_error_rad", "rms_error_rad", "settling_time_s", "settling_to_final_s",
                                    "steady_state_error_rad"};

}  // namespace

std::vector<std::string> SweepMetricColumns() {
  std::vector<std::string> c;
  for (const char* a : kAxes) {
    for (const char* m : kAxisMetrics) c.push_back(fmt::format("{}_{}", a, m));
  }
  for (const char* m :
       {"rotor_rms_deviation_radps", "saturated_steps", "tau_est_rms_error_x_Nm", "tau_est_rms_error_y_Nm", "steps"}) {
    c.emplace_back(m);
  }
  // Added later, after the first columns so that those keep their places.
  for (const char* a : kAxes) {
    for (const char* m : {"iae_rad_s", "itae_rad_s2"}) c.push_back(fmt::format("{}_{}", a, m));
  }
  for (const char* m : {"time_saturated_s", "tau_rms_x_Nm", "tau_rms_y_Nm", "tau_rms_z_Nm", "position_max_error_m",
                        "position_rms_error_m", "controller_delay_steps"}) {
    c.emplace_back(m);
  }
  return c;
}

namespace {

// FNV-1a 64 of every case's fully resolved scenario (its ScenarioToJson text and a newline): two shards merge only
// if they ran the same cases.
std::string SweepFingerprint(const std::vector<Scenario>& scenarios, const ScenarioVariants& variants) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Scenario& s : scenarios) {
    for (const char c : variants.JsonText(s) + "\n") {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;
    }
  }
  return fmt::format("{:016x}", h);
}

// sweep.json: which sweep, which shard, which cases, and the plot section (so that merge can draw it).
std::string ShardRecord(const std::string& name, const std::string& fingerprint, long long case_count, int k, int n,
                        const std::vector<long long>& cases, const SweepPlot& plot) {
  nlohmann::ordered_json j;
  j["sweep"] = name;
  j["fingerprint"] = fingerprint;
  j["case_count"] = case_count;
  j["shard"] = fmt::format("{}/{}", k, n);
  j["cases"] = cases;
  if (!plot.x.empty()) j["plot"] = SweepPlotJson(plot);
  return j.dump(2) + "\n";
}

// FNV-1a 64 of the file `path`'s bytes, 16 hex digits ("?" when it cannot be read).
std::string FileHash(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "?";
  std::uint64_t h = 1469598103934665603ULL;
  char buf[65536];
  while (f.read(buf, sizeof buf) || f.gcount() > 0) {
    for (std::streamsize i = 0; i < f.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ULL;
    }
  }
  return fmt::format("{:016x}", h);
}

// The GNU build ID note of a loaded object (the linker's hash of what it linked), in hex; empty without one.
std::string NoteBuildId(const dl_phdr_info& info) {
  for (int i = 0; i < info.dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info.dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    // Name and desc are padded to the segment's alignment: 4, or 8 in a segment of 8-aligned notes (as ld.so reads
    // them). Sizes are compared with what is left of the segment, never by forming a pointer past it.
    const size_t align = ph.p_align == 8 ? 8 : 4;
    const auto pad = [align](size_t n) { return (n + align - 1) & ~(align - 1); };
    const char* p = reinterpret_cast<const char*>(info.dlpi_addr + ph.p_vaddr);
    size_t left = ph.p_memsz;
    while (left >= sizeof(ElfW(Nhdr))) {
      const auto* n = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const size_t name_size = pad(n->n_namesz), desc_size = pad(n->n_descsz);
      if (left - sizeof *n < name_size || left - sizeof *n - name_size < desc_size) break;
      const char* name = p + sizeof *n;
      const char* desc = name + name_size;
      if (n->n_type == NT_GNU_BUILD_ID && n->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        std::string id;
        for (ElfW(Word) k = 0; k < n->n_descsz; ++k) id += fmt::format("{:02x}", static_cast<unsigned char>(desc[k]));
        return id;
      }
      p = desc + desc_size;
      left -= sizeof *n + name_size + desc_size;
    }
  }
  return "";
}

// The version and which build of it: the build IDs of the running executable and of the library that holds this
// code, or hashes of their files where one has no ID. A rebuilt xquad may give other numbers (the version string
// stays the same across rebuilds), so a sweep resumed by another build would mix two programs' results. The IDs
// are read from memory: hashing the files costs milliseconds at every sweep's start.
std::string BuildIdentity() {
  struct Found {
    std::uintptr_t here;
    std::string exe, lib, lib_path;
    bool first = true, same = false;
  } f{reinterpret_cast<std::uintptr_t>(&NoteBuildId), {}, {}, {}};
  ::dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* found = static_cast<Found*>(data);
        const bool exe = found->first;  // the executable is listed first (dl_iterate_phdr(3))
        found->first = false;
        bool holds = false;
        for (int i = 0; i < info->dlpi_phnum; ++i) {
          const ElfW(Phdr)& ph = info->dlpi_phdr[i];
          const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
          holds = holds || (ph.p_type == PT_LOAD && found->here >= start && found->here < start + ph.p_memsz);
        }
        if (exe) found->exe = NoteBuildId(*info);
        if (holds) {
          found->same = exe;
          found->lib = NoteBuildId(*info);
          found->lib_path = info->dlpi_name != nullptr ? info->dlpi_name : "";
        }
        return holds ? 1 : 0;
      },
      &f);
  const std::string exe = f.exe.empty() ? FileHash("/proc/self/exe") : f.exe;
  std::string id = fmt::format("{} build {}", kVersion, exe);
  if (!f.same) id += "+" + (f.lib.empty() ? FileHash(f.lib_path) : f.lib);
  return id;
}

// What --resume checks: the sweep as resolved (its base, set and grid, every case's scenario), this shard
// and the program's build.
SweepIdentity ResumeIdentity(const Sweep& s, const std::string& scenarios_fingerprint, const SweepOptions& opt) {
  SweepIdentity id;
  static const std::string build = BuildIdentity();
  id.version = build;
  std::error_code ec;
  const fs::path base = fs::weakly_canonical(s.base_path, ec);  // the same file from another folder
  id.base = ec ? s.base_path : base.string();
  for (const Override& o : s.set)
    id.set += fmt::format("{}{}={}", id.set.empty() ? "" : "; ", o.key_path, o.yaml_value);
  for (const GridAxis& g : s.grid) {
    id.grid += fmt::format("{}{}=[{}]", id.grid.empty() ? "" : "; ", g.key_path, fmt::join(g.values, ", "));
  }
  id.shard = fmt::format("{}/{}", opt.shard_index, opt.shard_count);
  id.scenarios = scenarios_fingerprint;
  return id;
}

std::string CsvField(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

long long CaseCount(const Sweep& s) {
  long long n = 1;
  for (const GridAxis& g : s.grid) n *= static_cast<long long>(g.values.size());
  return n;
}

namespace {

// The index into each axis's values of case `index`. The last key varies fastest: peel indices off from the end.
std::vector<size_t> CaseIndices(const Sweep& s, long long index) {
  std::vector<size_t> k(s.grid.size());
  for (size_t j = s.grid.size(); j-- > 0;) {
    const long long n = static_cast<long long>(s.grid[j].values.size());
    k[j] = static_cast<size_t>(index % n);
    index /= n;
  }
  return k;
}

}  // namespace

std::vector<std::string> CaseValues(const Sweep& s, long long index) {
  const std::vector<size_t> k = CaseIndices(s, index);
  std::vector<std::string> v(s.grid.size());
  for (size_t j = 0; j < s.grid.size(); ++j) v[j] = s.grid[j].values[k[j]];
  return v;
}

namespace {

// The grid's overrides of case `index`, each with its source.
std::vector<Override> GridOverrides(const Sweep& s, long long index) {
  std::vector<Override> o;
  const std::vector<size_t> k = CaseIndices(s, index);
  for (size_t j = 0; j < s.grid.size(); ++j) {
    const GridAxis& g = s.grid[j];
    // The value's own place in the file, so that an error about it points there.
    o.push_back({g.key_path, g.values[k[j]], k[j] < g.sources.size() ? g.sources[k[j]] : std::string("sweep grid")});
  }
  return o;
}

}  // namespace

std::vector<Override> CaseOverrides(const Sweep& s, long long index) {
  std::vector<Override> o = s.set;
  const std::vector<Override> grid = GridOverrides(s, index);
  o.insert(o.end(), grid.begin(), grid.end());
  return o;
}

std::vector<std::string> ResultsColumns(const Sweep& s) {
  std::vector<std::string> c = {"case"};
  for (const GridAxis& g : s.grid) c.push_back(g.key_path);
  c.emplace_back("status");
  for (const std::string& m : SweepMetricColumns()) c.push_back(m);
  return c;
}

namespace {

// ",v": a metric as FormatShortest writes it, an empty optional as nothing; appended in place, a row has 40 of them.
void AppendNumber(std::string* row, double v) {
  char buf[32];
  row->push_back(',');
  row->append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
void AppendNumber(std::string* row, const std::optional<double>& v) {
  if (v) {
    AppendNumber(row, *v);
  } else {
    row->push_back(',');
  }
}
void AppendCount(std::string* row, long long v) {
  char buf[24];
  row->push_back(',');
  row->append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

std::string ResultsRow(const Sweep& s, long long index, const RunResult& r) {
  std::string row = std::to_string(index);
  for (const std::string& v : CaseValues(s, index)) row += "," + CsvField(v);
  row += ',';
  row += RunStatusName(r.status);
  for (const AxisMetrics* m : {&r.roll, &r.pitch, &r.yaw}) {
    AppendNumber(&row, m->max_abs_error_rad);
    AppendNumber(&row, m->rms_error_rad);
    AppendNumber(&row, m->settling_time_s);
    AppendNumber(&row, m->settling_to_final_s);
    AppendNumber(&row, m->steady_state_error_rad);
  }
  AppendNumber(&row, r.rotor_rms_deviation_radps);
  AppendCount(&row, r.saturated_steps);
  AppendNumber(&row, r.tau_est_rms_error_x_Nm);
  AppendNumber(&row, r.tau_est_rms_error_y_Nm);
  AppendCount(&row, r.steps);
  for (const AxisMetrics* m : {&r.roll, &r.pitch, &r.yaw}) {
    AppendNumber(&row, m->iae_rad_s);
    AppendNumber(&row, m->itae_rad_s2);
  }
  AppendNumber(&row, r.time_saturated_s);
  for (const double tau : r.tau_rms_Nm) AppendNumber(&row, tau);
  AppendNumber(&row, r.position_max_error_m);
  AppendNumber(&row, r.position_rms_error_m);
  AppendCount(&row, r.delay_steps);
  return row;
}

SweepSummary RunSweep(const Sweep& sweep, const SweepOptions& opt, const std::atomic<int>* stop) {
  const long long n = CaseCount(sweep);
  if (n > kMaxSweepCases)
    throw InputError(fmt::format("error: sweep {}: {} cases, more than {}", sweep.name, n, kMaxSweepCases));
  std::vector<Scenario> scenarios;
  scenarios.reserve(static_cast<size_t>(n));
  // The base scenario, its model and `set` resolved once; each case decodes only the sections its grid keys reach.
  std::vector<std::string> grid_keys;
  for (const GridAxis& g : sweep.grid) grid_keys.push_back(g.key_path);
  ScenarioVariants variants(sweep.base_path, sweep.set, grid_keys);
  for (long long i = 0; i < n; ++i) {
    try {
      scenarios.push_back(variants.Load(GridOverrides(sweep, i)));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} (sweep case {})", e.what(), i));
    }
  }

  // This shard's cases, in case order.
  std::vector<long long> cases;
  for (long long i = opt.shard_index; i < n; i += opt.shard_count) cases.push_back(i);
  const long long m = static_cast<long long>(cases.size());
  const std::string out_dir = opt.out_dir.empty() ? (fs::path("results") / sweep.name).string() : opt.out_dir;
  // A bad --out, or another sweep writing there, fails here, before hours of runs.
  OutputDir out(out_dir, "--out", Staging::kResumable);
  const std::string fingerprint = SweepFingerprint(scenarios, variants);
  SweepJournal journal(out.staging_dir(), ResumeIdentity(sweep, fingerprint, opt), opt.resume, out_dir);

  std::vector<long long> todo;
  for (long long c : cases) {
    if (!journal.Has(c)) todo.push_back(c);
  }
  std::atomic<bool> interrupted{false};
  Progress progress(fmt::format("sweep {}", sweep.name), static_cast<long long>(todo.size()), "cases", opt.progress);
  ParallelFor(static_cast<int>(todo.size()), opt.jobs, [&](int j) {
    const long long c = todo[static_cast<size_t>(j)];
    const RunResult r = Simulate(scenarios[static_cast<size_t>(c)], nullptr, stop);
    if (r.status == RunStatus::kInterrupted) {
      interrupted = true;
    } else {
      journal.Record(c, {RunStatusName(r.status), ResultsRow(sweep, c, r)});
    }
    progress.Done();
  });

  SweepSummary summary;
  summary.cases = m;
  summary.resumed = journal.resumed();
  summary.out_dir = out_dir;
  summary.interrupted = interrupted;
  if (summary.interrupted) return summary;  // the staging folder keeps the journal: --resume goes on from there

  std::vector<std::string> rows;
  rows.reserve(cases.size());
  for (long long c : cases) {
    const JournalEntry& e = journal.Entry(c);
    if (e.status == RunStatusName(RunStatus::kDiverged)) ++summary.diverged;
    rows.push_back(e.row);
  }
  std::string csv = fmt::format("{}\n", fmt::join(ResultsColumns(sweep), ","));
  for (const std::string& r : rows) csv += r + "\n";

  WriteTextFile(out.Staged("results.csv"), csv);
  WriteTextFile(out.Staged("sweep.json"),
                ShardRecord(sweep.name, fingerprint, n, opt.shard_index, opt.shard_count, cases, sweep.plot));
  if (!sweep.plot.x.empty() && opt.shard_count == 1) {
    WriteSweepPlot(sweep.name, sweep.plot, ResultsColumns(sweep), rows,
                   fs::path(out.Staged("results.csv")).parent_path().string(), opt.figures);
  }
  out.Commit();
  return summary;
}

std::pair<int, int> ParseShard(const std::string& text) {
  int k = -1, n = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &k, &slash, &n, &extra) != 3 || slash != '/' || n < 1 || k < 0 || k >= n) {
    throw InputError(fmt::format("error: --shard: '{}': expected K/N with 0 <= K < N (K counts from 0)", text));
  }
  return {k, n};
}

void MergeSweepResults(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool figures) {
  for (const std::string& dir : shard_dirs) {
    std::error_code ec;
    if (fs::equivalent(dir, out_dir, ec)) {
      throw InputError(fmt::format("error: --out: {}: is one of the shard folders; merge into a new folder", out_dir));
    }
  }
  nlohmann::json first;
  std::string header;
  std::map<long long, std::string> rows;  // case -> its results.csv line
  for (const std::string& dir : shard_dirs) {
    const std::string record_path = (fs::path(dir) / "sweep.json").string();
    const std::string csv_path = (fs::path(dir) / "results.csv").string();
    if (!fs::is_regular_file(record_path) || !fs::is_regular_file(csv_path)) {
      throw InputError(fmt::format("error: {}: not a sweep result folder (needs sweep.json and results.csv)", dir));
    }
    nlohmann::json record;
    try {
      record = nlohmann::json::parse(ReadTextFile(record_path));
      (void)record.at("fingerprint").get<std::string>();
      (void)record.at("case_count").get<long long>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("error: {}: not a sweep record: {}", record_path, e.what()));
    }
    if (first.is_null()) first = record;
    if (record["fingerprint"] != first["fingerprint"] || record["case_count"] != first["case_count"]) {
      throw InputError(fmt::format("error: {}: shard {} of sweep '{}' ({}) is not from the same sweep as {} ({})", dir,
                                   record.value("shard", "?"), record.value("sweep", "?"),
                                   record["fingerprint"].get<std::string>(), shard_dirs.front(),
                                   first["fingerprint"].get<std::string>()));
    }
    std::istringstream lines(ReadTextFile(csv_path));
    std::string line;
    std::getline(lines, line);
    if (header.empty()) header = line;
    if (line != header)
      throw InputError(fmt::format("error: {}: its columns differ from {}'s", csv_path, shard_dirs.front()));
    while (std::getline(lines, line)) {
      const long long c = std::atoll(line.substr(0, line.find(',')).c_str());
      if (!rows.emplace(c, line).second) {
        throw InputError(fmt::format("error: {}: case {} is also in an earlier folder", csv_path, c));
      }
    }
  }
  const long long n = first["case_count"].get<long long>();
  for (long long c = 0; c < n; ++c) {
    if (rows.find(c) == rows.end()) {
      throw InputError(
          fmt::format("error: merge: case {} of {} is in none of the folders (is a shard missing?)", c, n));
    }
  }
  if (static_cast<long long>(rows.size()) != n) throw InputError("error: merge: case numbers beyond the sweep's cases");

  SweepPlot plot;
  if (first.contains("plot")) {
    try {
      plot = SweepPlotFromJson(first["plot"]);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fmt::format("error: {}/sweep.json: plot: {}", shard_dirs.front(), e.what()));
    }
  }

  std::string csv = header + "\n";
  std::vector<long long> cases;
  std::vector<std::string> lines;
  for (const auto& [c, line] : rows) {
    csv += line + "\n";
    cases.push_back(c);
    lines.push_back(line);
  }
  OutputDir out(out_dir, "--out");
  WriteTextFile(out.Staged("results.csv"), csv);
  const std::string name = first.value("sweep", "");
  WriteTextFile(out.Staged("sweep.json"), ShardRecord(name, first["fingerprint"], n, 0, 1, cases, plot));
  // The merged rows are the unsharded rows, so the plot is the one an unsharded run draws.
  if (!plot.x.empty()) {
    std::vector<std::string> columns;
    std::istringstream fields(header);
    for (std::string f; std::getline(fields, f, ',');) columns.push_back(f);
    WriteSweepPlot(name, plot, columns, lines, fs::path(out.Staged("results.csv")).parent_path().string(), figures);
  }
  out.Commit();
}

}  // namespace xquad
