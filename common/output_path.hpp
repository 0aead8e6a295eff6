#pragma once
// An output file named on the command line, checked before any work is done: a fit that ran
// and then could not write (--out naming a folder, or a folder that does not exist) ended with
// a raw filesystem error, exit 1, and its other output already written.
#include <filesystem>
#include <string>

namespace hscell {

// Throws InputError ("FLAG PATH: ...") unless PATH can be written as a file: not a directory,
// in an existing folder hscell may write in.
void check_output_file(const std::filesystem::path& path, const std::string& flag);

}  // namespace hscell
