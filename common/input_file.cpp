#include "common/input_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "common/input_error.hpp"

namespace hscell {

std::string read_input_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw_input_error(path.string(), std::string(std::filesystem::is_directory(status) ? "is a directory" : "is not a regular file") +
                                         ", not a " + what);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw_input_error(path.string(), "cannot open " + what);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace hscell
