#pragma once
// A folder owned by one live process: an exclusive flock on "<folder>/.hscell.lock", held as
// long as this object lives and released by the kernel when the process ends in any way
// (kill -9 included), so a stale lock never blocks a later run. Two runs started on the same
// --out once both exited 0 with one's scene.toml beside the other's batches.csv.
#include <filesystem>
#include <string>

namespace hscell {

inline constexpr const char* kLockFile = ".hscell.lock";

class FolderLock {
 public:
  // Throws InputError ("WHAT FOLDER: ...") when another live process holds the folder's lock.
  FolderLock(const std::filesystem::path& folder, const std::string& what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace hscell
