#include "common/vtk_imagedata.hpp"

#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "common/csv_table.hpp"
#include "common/vtk_appended.hpp"

namespace hscell {

void VtkImageData::point_array(std::string name, int components, std::vector<double> v) {
  if (components < 1 || v.size() != points() * static_cast<std::size_t>(components))
    throw std::invalid_argument("VtkImageData: array " + name + " has " + std::to_string(v.size()) + " values for " +
                                std::to_string(points()) + " points of " + std::to_string(components));
  arrays_.push_back({std::move(name), components, std::move(v)});
}

std::string VtkImageData::xml() const {
  auto triple = [](const auto& a) {
    std::ostringstream o;
    o << format_double(static_cast<double>(a[0])) << ' ' << format_double(static_cast<double>(a[1])) << ' '
      << format_double(static_cast<double>(a[2]));
    return o.str();
  };
  std::ostringstream extent;
  for (std::size_t d = 0; d < 3; ++d) extent << (d ? " " : "") << 0 << ' ' << (dims_[d] ? dims_[d] - 1 : 0);
  std::string data;  // the appended section, after its '_'
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <ImageData WholeExtent=\"" << extent.str() << "\" Origin=\"" << triple(origin_) << "\" Spacing=\""
    << triple(spacing_) << "\">\n";
  if (has_time_)
    x << "    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
      << format_double(time_) << "</DataArray>\n    </FieldData>\n";
  x << "    <Piece Extent=\"" << extent.str() << "\">\n      <PointData>\n";
  for (const Array& a : arrays_) {
    x << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(a.name) << "\" NumberOfComponents=\"" << a.components
      << "\" format=\"appended\" offset=\"" << data.size() << "\"/>\n";
    append_vtk_block(data, a.v);
  }
  x << "      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n"
    << "  <AppendedData encoding=\"raw\">\n   _";
  std::string out = x.str();
  out += data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

}  // namespace hscell
