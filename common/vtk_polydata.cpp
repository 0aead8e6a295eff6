#include "common/vtk_polydata.hpp"

#include <cstring>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "common/csv_table.hpp"
#include "common/vtk_appended.hpp"

namespace hscell {

std::string VtkPolyData::xml() const {
  const std::size_t n = points();
  std::string data;  // the appended section, after its '_'
  std::ostringstream x;
  auto array_tag = [&](const char* type, const std::string& name, int components) {
    x << "        <DataArray type=\"" << type << "\" Name=\"" << xml_escape(name) << "\" NumberOfComponents=\"" << components
      << "\" format=\"appended\" offset=\"" << data.size() << "\"/>\n";
  };
  auto arrays = [&](const char* tag, const std::vector<Array>& list) {
    x << "      <" << tag << ">\n";
    for (const Array& a : list) {
      array_tag(a.is_int ? "Int64" : "Float64", a.name, a.components);
      a.is_int ? append_vtk_block(data, a.integer) : append_vtk_block(data, a.real);
    }
    x << "      </" << tag << ">\n";
  };
  // Cells as VTK XML stores them: all point indices in a row, and where each cell ends.
  auto cells = [&](const char* tag, const std::vector<std::vector<std::int64_t>>& list) {
    std::vector<std::int64_t> connectivity, offsets;
    for (const auto& c : list) {
      connectivity.insert(connectivity.end(), c.begin(), c.end());
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
    x << "      <" << tag << ">\n";
    array_tag("Int64", "connectivity", 1);
    append_vtk_block(data, connectivity);
    array_tag("Int64", "offsets", 1);
    append_vtk_block(data, offsets);
    x << "      </" << tag << ">\n";
  };
  const std::size_t nverts = verts_ ? n : 0, nlines = lines_.size() / 2;
  std::vector<std::vector<std::int64_t>> verts, lines;
  for (std::size_t i = 0; i < nverts; ++i) verts.push_back({static_cast<std::int64_t>(i)});
  for (std::size_t c = 0; c < nlines; ++c) lines.push_back({lines_[2 * c], lines_[2 * c + 1]});
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <PolyData>\n";
  if (has_time_)
    x << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
      << format_double(time_) << "</DataArray>\n    </FieldData>\n";
  x << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << nverts << "\" NumberOfLines=\"" << nlines
    << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << polys_.size() << "\">\n";
  arrays("PointData", pd_);
  arrays("CellData", cd_);
  x << "      <Points>\n";
  array_tag("Float64", "Points", 3);
  append_vtk_block(data, xyz_);
  x << "      </Points>\n";
  if (nverts) cells("Verts", verts);
  if (nlines) cells("Lines", lines);
  if (!polys_.empty()) cells("Polys", polys_);
  x << "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  std::string out = x.str();
  out += data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<PvdEntry>& frames) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const PvdEntry& f : frames)
    x << "    <DataSet timestep=\"" << format_double(f.time) << "\" group=\"\" part=\"0\" file=\"" << xml_escape(f.file)
      << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  return x.str();
}

std::vector<PvdEntry> parse_pvd_collection(const std::string& text) {
  std::vector<PvdEntry> out;
  static const std::regex entry("<DataSet timestep=\"([^\"]*)\" group=\"\" part=\"0\" file=\"([^\"]*)\"/>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator(); ++it) {
    const std::string t = (*it)[1].str();
    std::size_t used = 0;
    const double time = std::stod(t, &used);
    if (used != t.size()) throw std::runtime_error("not a time: " + t);
    out.push_back({time, (*it)[2].str()});
  }
  if (text.find("</Collection>") == std::string::npos) throw std::runtime_error("not a whole .pvd collection");
  return out;
}

}  // namespace hscell
