#pragma once
// The pieces every VTK XML file hscell writes shares (.vtp, .vti): the raw appended section's
// blocks and XML-escaped names.
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "common/xml_escape.hpp"

namespace hscell {

static_assert(std::endian::native == std::endian::little, "the VTK writers declare byte_order=\"LittleEndian\"");

// Appends one block of the raw appended section: its byte count (UInt64), then the bytes.
template <class T>
void append_vtk_block(std::string& data, const std::vector<T>& v) {
  const std::uint64_t bytes = v.size() * sizeof(T);
  data.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  if (bytes) data.append(reinterpret_cast<const char*>(v.data()), bytes);
}


}  // namespace hscell
