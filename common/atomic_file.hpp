#pragma once
// Outputs are never seen half-written: write to "<path>.tmp.<pid>", fsync, rename.
#include <filesystem>
#include <fstream>
#include <string>

namespace hscell {

void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Puts a written file's content on disk (best effort: a file that cannot be opened is skipped).
void fsync_path(const std::filesystem::path& p);

// A file that only appears under its name when commit() is called; abandoned otherwise.
class AtomicOfstream {
 public:
  explicit AtomicOfstream(std::filesystem::path path);
  ~AtomicOfstream();
  AtomicOfstream(const AtomicOfstream&) = delete;
  AtomicOfstream& operator=(const AtomicOfstream&) = delete;

  std::ofstream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace hscell
