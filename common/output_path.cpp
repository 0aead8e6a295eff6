#include "common/output_path.hpp"

#include <unistd.h>

#include "common/input_error.hpp"

namespace hscell {

void check_output_file(const std::filesystem::path& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const std::string where = flag + " " + path.string();
  std::error_code ec;
  if (path.empty()) throw_input_error(flag, "needs a file name");
  if (fs::is_directory(path, ec)) throw_input_error(where, "is a folder; give a file name");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) throw_input_error(where, "is not a regular file");
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  if (!fs::is_directory(folder, ec)) throw_input_error(where, "the folder '" + folder.string() + "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0) throw_input_error(where, "the folder '" + folder.string() + "' is not writable");
}

}  // namespace hscell
