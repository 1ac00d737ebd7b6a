#pragma once
// Result folders: files are written to a staging folder and moved into place only on Commit, so a
// failed run leaves the previous results as they were.

#include <string>

namespace xquad {

class OutputDir {
 public:
  /// Creates a fresh staging folder beside `dir` (and `dir`'s parent folders). Throws InputError naming
  /// `named_by` (the option or argument that gave the folder, e.g. "--out") when `dir` is a file, and
  /// EnvironmentError when the folders cannot be made.
  OutputDir(const std::string& dir, const std::string& named_by);
  /// Removes the staging folder unless committed.
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Where to write `file_name` before Commit.
  std::string Staged(const std::string& file_name) const;
  /// Creates the folder if needed and moves every staged file into it, replacing files of the same name;
  /// throws EnvironmentError when the file system refuses.
  void Commit();
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::string named_by_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace xquad
