#include "io/output_dir.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "config/input_error.h"
#include "io/kill_point.h"
#include "io/result_folder.h"
#include "io/text_file.h"

namespace xquad {

namespace fs = std::filesystem;

namespace {

// An open descriptor on the folder `path` holding an exclusive flock, or -1 when another process holds it
// (errno EWOULDBLOCK) or it cannot be opened.
int LockFolder(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

// Whether xquad made the folder `dir`: it holds the marker, written first thing into every staging folder.
// A folder that merely has a staging folder's name may be a user's (".site.staging-2").
bool IsXquads(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / kResultMarker, ec));
}

// Removes a folder of xquad's with its marker last, so that a kill part-way leaves a folder that still says it is
// xquad's, which the next command's cleanup finishes (marker first, the rest would look like a user's folder and
// stay). `kill_point` names a test kill point after the first entry has gone.
void RemoveMarkedFolder(const fs::path& dir, const char* kill_point = nullptr) {
  std::error_code ec;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename() != kResultMarker) entries.push_back(it->path());
  }
  if (ec) return;
  for (size_t i = 0; i < entries.size(); ++i) {
    fs::remove_all(entries[i], ec);
    if (ec) return;  // the marker stays with what is left: the next command tries again
    if (i == 0 && kill_point != nullptr) TestKillPoint(kill_point);
  }
  fs::remove_all(dir, ec);
}

// Staging folders beside ours that nobody holds: left by a killed process. A sweep's is kept while it holds
// a journal (it can be resumed). One without the marker is not xquad's and is left alone, unless empty (a
// kill between making it and marking it).
void RemoveStaleStaging(const fs::path& parent, const std::string& own) {
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == own || !IsStagingName(name) || it->is_symlink(ec) || !it->is_directory(ec)) continue;
    const int fd = LockFolder(it->path().string());
    if (fd < 0) continue;  // alive, or not ours to open
    std::error_code ignored;
    if (!IsXquads(it->path())) {
      if (fs::is_empty(it->path(), ignored)) fs::remove(it->path(), ignored);
    } else if (!fs::exists(it->path() / kSweepJournal, ignored)) {
      RemoveMarkedFolder(it->path());
    }
    ::close(fd);
  }
}

// Flushes the file or folder `p` to the disk. Why: a rename is atomic in the names a process sees, but the
// disk may store the new names before the files' data (delayed allocation on ext4, XFS): after a power loss
// the swapped-in folder could hold empty or short files. So Commit syncs every staged file and folder, then
// swaps, then syncs the parent (which holds the swapped names), and only then removes the old folder. (No
// test can cut the power; the order is what this comment promises.)
void SyncPath(const fs::path& p, const std::string& named_by, const std::string& dir) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    throw EnvironmentError(
        fmt::format("{}: {}: cannot flush {} to the disk: {}", named_by, dir, p.string(), std::strerror(e)));
  }
  ::close(fd);
}

// Every file and folder under `dir`, then `dir` itself; not a sweep's journal, which goes once the folder is swapped in.
void SyncTree(const fs::path& dir, const std::string& named_by, const std::string& dir_named) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path() == dir / kSweepJournal) continue;
    if (!it->is_symlink(ec) && (it->is_regular_file(ec) || it->is_directory(ec))) {
      SyncPath(it->path(), named_by, dir_named);
    }
  }
  SyncPath(dir, named_by, dir_named);
}

// Where Commit moves the old folder aside on a file system without RENAME_EXCHANGE: ".LEAF.previous",
// outside the staging folders' names.
fs::path PreviousPath(const fs::path& target) {
  return target.parent_path() / fmt::format(".{}.previous", target.filename().string());
}

// XQUAD_TEST_NO_EXCHANGE=1 makes Commit take the two-rename way, as on a file system without RENAME_EXCHANGE.
bool TestNoExchange() {
  static const bool no = [] {
    const char* env = std::getenv("XQUAD_TEST_NO_EXCHANGE");
    return env != nullptr && std::string(env) == "1";
  }();
  return no;
}

// A Commit killed between its two renames left the old folder at ".LEAF.previous": with no folder in place,
// it goes back; with the new one in place, it is the replaced run, and goes when it is xquad's.
void RecoverPrevious(const fs::path& target, const std::string& named_by, const std::string& dir) {
  const fs::path previous = PreviousPath(target);
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(previous, ec))) return;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(previous.c_str(), target.c_str()) != 0) {
      throw EnvironmentError(fmt::format("{}: {}: cannot move the earlier results back from {}: {}", named_by, dir,
                                         previous.string(), std::strerror(errno)));
    }
    std::fprintf(stderr, "%s: moved the earlier results back from %s (a command was killed while replacing them)\n",
                 dir.c_str(), previous.string().c_str());
  } else if (IsXquads(previous) || ForeignEntries(previous).empty()) {
    RemoveMarkedFolder(previous);
  } else {
    throw EnvironmentError(fmt::format("{}: {}: {} is in the way: it is not xquad's (no {} in it); move it away",
                                       named_by, dir, previous.string(), kResultMarker));
  }
}

}  // namespace

OutputDir::OutputDir(const std::string& dir, const std::string& named_by, Staging kind)
    : dir_(dir), named_by_(named_by), kind_(kind) {
  fs::path target = fs::path(dir_).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();  // "out/" names "out"
  const std::string leaf = target.filename().string();
  if (leaf.empty() || leaf == "." || leaf == "..") {
    throw InputError(fmt::format("error: {}: '{}': name the result folder itself (not '.' or '..')", named_by_, dir_));
  }
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const auto fail = [&](const std::string& why) {
    return EnvironmentError(fmt::format("{}: {}: {}", named_by_, dir_, why));
  };
  RecoverPrevious(parent / leaf, named_by_, dir_);
  CheckReplaceable();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw fail(fmt::format("cannot make the folders above it: {}", ec.message()));

  staging_ = (parent / StagingName(leaf, kind_ == Staging::kFresh ? static_cast<long>(::getpid()) : 0)).string();
  RemoveStaleStaging(parent, fs::path(staging_).filename().string());
  if (fs::exists(fs::symlink_status(staging_, ec)) && !IsXquads(staging_) && !fs::is_empty(staging_, ec)) {
    throw fail(fmt::format("{} is in the way: it is not xquad's (no {} in it); move it away", staging_, kResultMarker));
  }
  if (kind_ == Staging::kFresh) fs::remove_all(staging_, ec);  // a dead process that had our pid
  fs::create_directory(staging_, ec);
  if (ec) throw fail(fmt::format("cannot write there: {}", ec.message()));
  // Marked first thing, so that a cleanup after a kill knows the folder is xquad's (Commit rewrites it).
  if (!IsXquads(staging_)) WriteTextFile(Staged(kResultMarker), ResultMarkerText());
  lock_fd_ = LockFolder(staging_);
  if (lock_fd_ < 0 && errno == EWOULDBLOCK) {
    throw fail(
        fmt::format("another xquad process is writing this folder (it holds {}); wait for it to finish or "
                    "choose another {}",
                    staging_, named_by_));
  }
  if (lock_fd_ < 0) throw fail(fmt::format("cannot open {}: {}", staging_, std::strerror(errno)));
}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!committed_ && kind_ == Staging::kFresh) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string OutputDir::Staged(const std::string& file_name) const { return (fs::path(staging_) / file_name).string(); }

void OutputDir::CheckReplaceable() const {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir_, ec);
  if (fs::is_symlink(st)) {
    throw EnvironmentError(fmt::format(
        "{}: {}: is a symbolic link; xquad replaces result folders whole: give the folder itself", named_by_, dir_));
  }
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw EnvironmentError(fmt::format("{}: {}: exists and is not a folder", named_by_, dir_));
  }
  const std::vector<std::string> foreign = ForeignEntries(dir_);
  if (foreign.empty()) return;
  std::string names;
  for (size_t i = 0; i < foreign.size() && i < 3; ++i) names += (i ? ", " : "") + foreign[i];
  if (foreign.size() > 3) names += fmt::format(" and {} more", foreign.size() - 3);
  std::error_code ignored;
  const std::string whose = fs::exists(fs::path(dir_) / kResultMarker, ignored)
                                ? fmt::format("not listed in its {} marker", kResultMarker)
                                : fmt::format("and no {} marker", kResultMarker);
  throw EnvironmentError(
      fmt::format("{}: {}: holds files that xquad did not write ({}) {}; refusing to replace it: "
                  "choose another folder, or move those files away",
                  named_by_, dir_, names, whose));
}

void OutputDir::CopyExisting(const std::vector<std::string>& except, const std::string& activity) {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) return;
  if (::stat(dir_.c_str(), &copied_) == 0) copied_while_ = activity;
  try {
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      bool skip = name == kResultMarker || IsStagingName(name);
      for (const std::string& x : except) skip = skip || name == x;
      if (!skip)
        fs::copy(e.path(), fs::path(staging_) / name, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    }
  } catch (const fs::filesystem_error& e) {
    throw EnvironmentError(fmt::format("{}: {}: cannot copy it for staging: {}", named_by_, dir_, e.what()));
  }
}

void OutputDir::Commit() {
  TestKillPoint("commit");  // every file staged, nothing moved yet
  const auto fail = [&](const std::string& what) {
    return EnvironmentError(
        fmt::format("{}: {}: cannot move the results into place: {}: {}", named_by_, dir_, what, std::strerror(errno)));
  };
  CheckReplaceable();  // it may have changed while we ran (a refusal keeps a sweep's journal: it can resume)
  struct stat now {};
  if (!copied_while_.empty() &&
      (::stat(dir_.c_str(), &now) != 0 || now.st_dev != copied_.st_dev || now.st_ino != copied_.st_ino)) {
    // Another command replaced the folder after we copied it: swapping ours in would bring the older run back.
    throw EnvironmentError(
        fmt::format("{}: {}: {} changed while {} (another command replaced it); left as it is: "
                    "run the command again",
                    named_by_, dir_, named_by_, copied_while_));
  }
  std::error_code ec;
  std::vector<std::string> written = ListFiles(staging_);
  written.erase(std::remove(written.begin(), written.end(), kSweepJournal), written.end());
  WriteTextFile(Staged(kResultMarker), ResultMarkerText(written));  // what the next command may replace
  fs::path target = fs::path(dir_).lexically_normal();
  if (!target.has_filename()) target = target.parent_path();
  if (!target.has_parent_path()) target = fs::path(".") / target;
  SyncTree(staging_, named_by_, dir_);  // the new run on the disk before its name is
  std::string old;                      // where the replaced folder ends up, to be removed
  if (::rename(staging_.c_str(), target.c_str()) != 0) {
    if (errno != EEXIST && errno != ENOTEMPTY && errno != EISDIR) throw fail("rename");
    TestKillPoint("exchange");  // about to swap
    if (!TestNoExchange() && ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      old = staging_;
    } else if (TestNoExchange() || errno == EINVAL || errno == ENOSYS) {
      // A file system without RENAME_EXCHANGE: move the old folder aside, then the new one in (two steps).
      // Aside under a name no cleanup removes: a kill between the two leaves it there, and the next command
      // for this folder moves it back (see the constructor).
      old = PreviousPath(target);
      if (::rename(target.c_str(), old.c_str()) != 0) throw fail("rename");
      TestKillPoint("aside");  // the old folder aside, no folder in place
      if (::rename(staging_.c_str(), target.c_str()) != 0) {
        const int e = errno;
        ::rename(old.c_str(), target.c_str());  // put the old one back
        errno = e;
        throw fail("rename");
      }
    } else {
      throw fail("renameat2 RENAME_EXCHANGE");
    }
    TestKillPoint("exchanged");  // the new folder in place, the old one beside it
  }
  committed_ = true;
  SyncPath(target.parent_path(), named_by_, dir_);  // the swap on the disk before the old run goes
  // A finished sweep's journal is not part of its results; dropped only now, so that a swap that fails or
  // is killed leaves a sweep that can resume. (Killed just here, the journal stays in the result folder,
  // where it counts as xquad's.)
  fs::remove(target / kSweepJournal, ec);
  if (!old.empty()) RemoveMarkedFolder(old, "removing");  // failing to is not a failed run: the next command retries
}

}  // namespace xquad
