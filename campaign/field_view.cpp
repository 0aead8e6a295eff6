#include "campaign/field_view.hpp"

#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/csv_table.hpp"

namespace hscell::campaign {

bool write_field_view(const fs::path& run, const fs::path& view) {
  std::error_code ec;
  fs::remove(view / "fields.dat", ec);
  fs::remove(view / "fields.json", ec);
  int last = -1;
  fs::path file;
  static const std::regex name("batch_([0-9]{5})\\.csv");
  if (fs::is_directory(run / "fields", ec))
    for (const auto& e : fs::directory_iterator(run / "fields")) {
      std::smatch m;
      const std::string f = e.path().filename().string();
      if (!std::regex_match(f, m, name)) continue;
      if (const int b = std::stoi(m[1].str()); b > last) last = b, file = e.path();
    }
  if (last < 0) return false;
  const CsvTable t = CsvTable::read(file);
  static const char* cols[] = {"x", "z", "sigma_zz", "ratio_xx_zz", "ratio_yy_zz", "rho"};
  std::string out = "# " + file.string() + "\n# x,z,sigma_zz,ratio_xx_zz,ratio_yy_zz,rho\n";
  std::vector<std::size_t> at;
  for (const char* c : cols) at.push_back(t.column_index(c));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (r > 0 && t.at(r, at[1]) != t.at(r - 1, at[1])) out += "\n";
    for (std::size_t c = 0; c < at.size(); ++c) out += (c ? "," : "") + format_double(t.at(r, at[c]));
    out += "\n";
  }
  fs::create_directories(view);
  write_file_atomic(view / "fields.dat", out);
  write_file_atomic(view / "fields.json", nlohmann::json{{"batch", last}}.dump() + "\n");
  return true;
}

}  // namespace hscell::campaign
