#pragma once
// VTK XML ImageData (.vti): a regular grid of points with arrays on them, which ParaView opens
// natively and draws as a slice or contour with no filter. Arrays go to one raw binary appended
// block, as the .vtp writer does (little-endian, UInt64 byte counts, exact doubles). Points are
// ordered x fastest, then y, then z, VTK's order.
#include <array>
#include <string>
#include <vector>

namespace hscell {

class VtkImageData {
 public:
  VtkImageData(std::array<double, 3> origin, std::array<double, 3> spacing, std::array<std::size_t, 3> dims)
      : origin_(origin), spacing_(spacing), dims_(dims) {}
  std::size_t points() const { return dims_[0] * dims_[1] * dims_[2]; }
  // `components` values per point, in the points' order; std::invalid_argument on a wrong size.
  void point_array(std::string name, int components, std::vector<double> v);
  // ParaView's "TimeValue" field.
  void time_value(double t) { time_ = t, has_time_ = true; }
  std::string xml() const;

 private:
  struct Array {
    std::string name;
    int components;
    std::vector<double> v;
  };
  std::array<double, 3> origin_, spacing_;
  std::array<std::size_t, 3> dims_;
  std::vector<Array> arrays_;
  double time_ = 0;
  bool has_time_ = false;
};

}  // namespace hscell
