#include "sweep/journal.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "config/demand.h"
#include "config/input_error.h"
#include "io/kill_point.h"
#include "io/result_folder.h"
#include "io/text_file.h"

namespace xquad {

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

// The parts of an identity by name, in header order.
std::vector<std::pair<const char*, const std::string*>> Parts(const SweepIdentity& id) {
  return {{"version", &id.version}, {"base", &id.base},   {"set", &id.set},
          {"grid", &id.grid},       {"shard", &id.shard}, {"scenarios", &id.scenarios}};
}

Json HeaderJson(const SweepIdentity& id) {
  Json j;
  j["xquad_sweep_journal"] = 1;
  j["fingerprint"] = id.Fingerprint();
  for (const auto& [name, value] : Parts(id)) j[name] = *value;
  return j;
}

// What differs between the journal's header and this sweep, one clause per part; the resolved scenarios only
// when nothing else explains their change.
std::string Changes(const Json& header, const SweepIdentity& id) {
  std::string changes;
  for (const auto& [name, value] : Parts(id)) {
    const std::string was = header.value(name, std::string("?"));
    if (was == *value) continue;
    if (std::string(name) == "version") {
      changes += fmt::format("{}another xquad build ran it (was '{}', is '{}'): results of two builds may not be mixed",
                             changes.empty() ? "" : "; ", was, *value);
    } else if (std::string(name) == "scenarios") {
      if (changes.empty()) changes = "the cases' resolved scenarios: the base scenario, a model file or a default";
    } else {
      changes += fmt::format("{}{} was '{}', is '{}'", changes.empty() ? "" : "; ", name, was, *value);
    }
  }
  return changes;
}

[[noreturn]] void ThrowUnwritable(const std::string& path) {
  throw EnvironmentError(fmt::format("{}: cannot write the sweep journal: {}", path, std::strerror(errno)));
}

void WriteAll(int fd, const std::string& text, const std::string& path) {
  // One write() for the whole line: a kill leaves it whole or absent (a torn tail is dropped on reading).
  const ssize_t n = ::write(fd, text.data(), text.size());
  if (n != static_cast<ssize_t>(text.size())) ThrowUnwritable(path);
}

void Sync(int fd, const std::string& path) {
  if (::fdatasync(fd) != 0) ThrowUnwritable(path);
}

// The journal's bytes; EnvironmentError naming it when it cannot be read (a folder in its place, an I/O error).
std::string ReadJournal(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  std::string text;
  char buf[65536];
  ssize_t n = fd < 0 ? -1 : 0;
  while (fd >= 0 && (n = ::read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(n));
  const int e = errno;
  if (fd >= 0) ::close(fd);
  if (n < 0) throw EnvironmentError(fmt::format("{}: cannot read the sweep journal: {}", path, std::strerror(e)));
  return text;
}

// `text` as a JSON string, as dump() writes it: printable ASCII needs only `"` and `\` escaped (a row of
// results.csv is mostly that, and cheaper so than through the library); anything else goes through the library.
std::string JsonString(const std::string& text) {
  std::string out;
  out.reserve(text.size() + 8);
  out.push_back('"');
  size_t from = 0;  // text[from..i) is still to be copied
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c < 0x20 || c > 0x7e) return Json(text).dump();
    if (c != '"' && c != '\\') continue;
    out.append(text, from, i - from);
    out.push_back('\\');
    from = i;
  }
  out.append(text, from, std::string::npos);
  out.push_back('"');
  return out;
}

}  // namespace

std::string SweepIdentity::Fingerprint() const {
  std::uint64_t h = 1469598103934665603ULL;
  for (const auto& [name, value] : Parts(*this)) {
    for (const char c : std::string(name) + "=" + *value + "\n") {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;
    }
  }
  return fmt::format("{:016x}", h);
}

SweepJournal::SweepJournal(const std::string& staging_dir, const SweepIdentity& id, bool resume,
                           const std::string& out_dir)
    : path_((fs::path(staging_dir) / kSweepJournal).string()) {
  std::error_code ec;
  const std::string text = fs::exists(fs::symlink_status(path_, ec)) ? ReadJournal(path_) : std::string();
  // Read back what a previous run finished: the header, then whole lines (the last may be torn by a kill).
  size_t good = 0;
  bool header_ok = false;
  for (size_t start = 0; start < text.size();) {
    const size_t nl = text.find('\n', start);
    if (nl == std::string::npos) break;
    const Json line =
        Json::parse(text.begin() + static_cast<long>(start), text.begin() + static_cast<long>(nl), nullptr, false);
    if (line.is_discarded() || !line.is_object()) break;
    if (!header_ok) {
      if (!line.contains("xquad_sweep_journal")) break;
      if (resume && line.value("fingerprint", std::string()) != id.Fingerprint()) {
        throw InputError(fmt::format(
            "error: --resume: {}: the sweep changed since its interrupted run ({}); run it without --resume to "
            "start over (its {} finished cases are then discarded), or restore the sweep as it was",
            out_dir, Changes(line, id), std::count(text.begin(), text.end(), '\n') - 1));
      }
      header_ok = true;
    } else {
      // A line that is not a finished case (no kill writes one; a hand edit might) ends the journal like a
      // torn one: the cases from there on run again.
      const auto c = line.find("case");
      const auto status = line.find("status");
      const auto row = line.find("row");
      if (c == line.end() || !c->is_number_integer() || status == line.end() || !status->is_string() ||
          row == line.end() || !row->is_string()) {
        break;
      }
      finished_[c->get<long long>()] = {status->get<std::string>(), row->get<std::string>()};
    }
    good = start = nl + 1;
  }
  if (resume && header_ok) {
    resumed_ = static_cast<long long>(finished_.size());
    std::fprintf(stderr, "sweep: resuming %s: %lld cases finished before\n", out_dir.c_str(), resumed_);
  } else {
    if (resume) std::fprintf(stderr, "sweep: %s: nothing to resume; running every case\n", out_dir.c_str());
    if (!resume && header_ok && !finished_.empty()) {
      std::fprintf(stderr, "sweep: %s: discarding %zu finished cases of an interrupted run (--resume keeps them)\n",
                   out_dir.c_str(), finished_.size());
    }
    finished_.clear();
    good = 0;
    for (fs::directory_iterator it(staging_dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename() != kResultMarker) fs::remove_all(it->path(), ec);  // the marker says it is xquad's
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(good)) != 0 || ::lseek(fd_, 0, SEEK_END) < 0) {
    throw EnvironmentError(fmt::format("{}: cannot write the sweep journal: {}", path_, std::strerror(errno)));
  }
  if (good == 0) WriteAll(fd_, HeaderJson(id).dump() + "\n", path_);
  last_sync_ = std::chrono::steady_clock::now();
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

bool SweepJournal::Has(long long index) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return finished_.count(index) != 0;
}

const JournalEntry& SweepJournal::Entry(long long index) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = finished_.find(index);
  XQ_DEMAND(it != finished_.end(), "sweep journal: case not finished");
  return it->second;
}

void SweepJournal::Record(long long index, const JournalEntry& entry) {
  // {"case":N,"status":...,"row":...} as dump() writes the object.
  const std::string line = fmt::format("{{\"case\":{},\"status\":{},\"row\":{}}}\n", index, JsonString(entry.status),
                                       JsonString(entry.row));
  const std::lock_guard<std::mutex> lock(mutex_);
  WriteAll(fd_, line, path_);
  // A kill loses no written line (the kernel holds it); a sync guards against a crash of the machine. One per case
  // would cost more than a short case itself: the first case finished kSyncInterval after the last sync syncs.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= kSyncInterval) {
    Sync(fd_, path_);
    last_sync_ = now;
  }
  finished_[index] = entry;
  TestKillPoint("journaled");  // a case on disk, the sweep not finished
}

}  // namespace xquad
