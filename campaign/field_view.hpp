#pragma once
// The last batch's 2-D fields of a run folder (fields/batch_NNNNN.csv) as the `fields` figure
// reads them: fields.dat, the columns it draws with a blank line between rows of the grid (the
// scans gnuplot's pm3d needs, which a CSV cannot hold), and fields.json (which batch).
#include <filesystem>

namespace hscell::campaign {

namespace fs = std::filesystem;

// False, and no fields.dat in `view`, when the run wrote no fields.
bool write_field_view(const fs::path& run, const fs::path& view);

}  // namespace hscell::campaign
