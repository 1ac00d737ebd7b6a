#pragma once
// The journal of a sweep's finished cases, in its staging folder: a sweep stopped (a signal, a kill, a crash)
// resumes with `--resume` from the cases it had finished, and ends with the same bytes as an uninterrupted one.
//
// JSON Lines: a header {"xquad_sweep_journal": 1, "fingerprint": ..., and the parts it hashes}, then one
// {"case": N, "status": ..., "row": <the results.csv line>} per finished case, each written whole with one write
// (a kill of the program loses none). It is synced to the disk by the first case that finishes kSyncInterval or
// more after the journal was opened or last synced: a crash of the machine loses at most the cases that finished
// within kSyncInterval of that moment, which a resume runs again.

#include <chrono>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace xquad {

/// What a resumed sweep must share with the interrupted one; each part compared on its own, so that a
/// refusal can say which changed.
struct SweepIdentity {
  std::string version;    ///< the program's version and build (the build IDs of its executable and library)
  std::string base;       ///< the base scenario's path
  std::string set;        ///< the `set` overrides, "key=value" joined by "; "
  std::string grid;       ///< the grid, "key=[v, ...]" joined by "; "
  std::string shard;      ///< "K/N"
  std::string scenarios;  ///< hash of every case's resolved scenario (edits of the base or model files)
  /// FNV-1a 64 of every part, as 16 hex digits.
  std::string Fingerprint() const;
};

/// A finished case as it goes into results.csv.
struct JournalEntry {
  std::string status;  ///< ok | diverged
  std::string row;     ///< the results.csv line, no newline
};

class SweepJournal {
 public:
  /// Opens the journal in `staging_dir` for the sweep `id` writing into `out_dir` (named in messages).
  /// `resume`: reads the finished cases of an earlier run, and throws InputError (naming --resume, what
  /// changed and what to do) when that run was another sweep. Otherwise, or when there is nothing to resume,
  /// empties the staging folder and starts a new journal. Throws EnvironmentError when it cannot be written.
  SweepJournal(const std::string& staging_dir, const SweepIdentity& id, bool resume, const std::string& out_dir);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  /// Cases read back from an earlier run.
  long long resumed() const { return resumed_; }
  /// Whether case `index` is finished.
  bool Has(long long index) const;
  /// The finished case `index` (must be Has).
  const JournalEntry& Entry(long long index) const;
  /// Appends a finished case, and syncs the journal when its last sync is kSyncInterval old; safe from several
  /// threads.
  void Record(long long index, const JournalEntry& entry);

  /// Least time between two syncs of the journal.
  static constexpr std::chrono::seconds kSyncInterval{1};

 private:
  std::string path_;
  int fd_ = -1;
  std::chrono::steady_clock::time_point last_sync_;  // or when the journal was opened
  long long resumed_ = 0;
  mutable std::mutex mutex_;
  std::map<long long, JournalEntry> finished_;
};

}  // namespace xquad
