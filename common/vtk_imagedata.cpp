#include "common/vtk_imagedata.hpp"

#include <bit>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "common/csv_table.hpp"

namespace hscell {

static_assert(std::endian::native == std::endian::little, "the .vti writer declares byte_order=\"LittleEndian\"");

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
    // Names are ours (field names), never user text: no XML escaping needed.
    x << "        <DataArray type=\"Float64\" Name=\"" << a.name << "\" NumberOfComponents=\"" << a.components
      << "\" format=\"appended\" offset=\"" << data.size() << "\"/>\n";
    const std::uint64_t bytes = a.v.size() * sizeof(double);
    data.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    if (bytes) data.append(reinterpret_cast<const char*>(a.v.data()), bytes);
  }
  x << "      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n"
    << "  <AppendedData encoding=\"raw\">\n   _";
  std::string out = x.str();
  out += data;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

}  // namespace hscell
