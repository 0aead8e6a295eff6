#pragma once
// Reading a file the user named (scene, campaign, CSV table, LAMMPS data, checkpoint) whole.
#include <filesystem>
#include <string>

namespace hscell {

// The file's bytes. InputError "path: cannot open <what>" when it cannot be read, and
// "path: is not a regular file" for a directory, FIFO or device: /dev/zero or a pipe given as
// a scene would otherwise be read for ever.
std::string read_input_file(const std::filesystem::path& path, const std::string& what);

}  // namespace hscell
