#pragma once
// VTK XML PolyData (.vtp) and its time collection (.pvd), the formats ParaView opens natively.
// Arrays go to one raw binary appended block (little-endian, UInt64 byte counts: exact doubles,
// a third of ASCII's size and parsing time). Geometry is points plus either one vertex cell per
// point (so every view shows them, no Glyph filter needed) or line cells between point pairs.
#include <cstdint>
#include <string>
#include <vector>

namespace hscell {

class VtkPolyData {
 public:
  // Points, x y z each.
  explicit VtkPolyData(std::vector<double> xyz) : xyz_(std::move(xyz)) {}
  std::size_t points() const { return xyz_.size() / 3; }

  // One vertex cell per point.
  void vertices() { verts_ = true; }
  // A line cell from point a to point b per pair (flattened: a0 b0 a1 b1 ...).
  void lines(std::vector<std::int64_t> ends) { lines_ = std::move(ends); }
  // Polygon cells, each a list of point indices in order around it.
  void polys(std::vector<std::vector<std::int64_t>> p) { polys_ = std::move(p); }

  // Arrays with `components` values per point, or per cell (vertices or lines, in order).
  void point_array(std::string name, int components, std::vector<double> v) { add(pd_, std::move(name), components, std::move(v)); }
  void point_array(std::string name, int components, std::vector<std::int64_t> v) { add(pd_, std::move(name), components, std::move(v)); }
  void cell_array(std::string name, int components, std::vector<double> v) { add(cd_, std::move(name), components, std::move(v)); }
  void cell_array(std::string name, int components, std::vector<std::int64_t> v) { add(cd_, std::move(name), components, std::move(v)); }
  // ParaView's "TimeValue" field: the simulated time of the frame, also in a file opened alone.
  void time_value(double t) { time_ = t, has_time_ = true; }

  // The whole file.
  std::string xml() const;

 private:
  struct Array {
    std::string name;
    int components;
    std::vector<double> real;
    std::vector<std::int64_t> integer;
    bool is_int;
  };
  static void add(std::vector<Array>& to, std::string name, int components, std::vector<double> v) {
    to.push_back({std::move(name), components, std::move(v), {}, false});
  }
  static void add(std::vector<Array>& to, std::string name, int components, std::vector<std::int64_t> v) {
    to.push_back({std::move(name), components, {}, std::move(v), true});
  }
  std::vector<double> xyz_;
  bool verts_ = false;
  std::vector<std::int64_t> lines_;
  std::vector<std::vector<std::int64_t>> polys_;
  std::vector<Array> pd_, cd_;
  double time_ = 0;
  bool has_time_ = false;
};

// A .pvd collection: one DataSet per frame, its simulated time and file (relative to the .pvd).
struct PvdEntry {
  double time;
  std::string file;
};
std::string pvd_collection(const std::vector<PvdEntry>& frames);
// The entries of a collection pvd_collection wrote (for a resumed run); throws
// std::runtime_error on text it did not write.
std::vector<PvdEntry> parse_pvd_collection(const std::string& text);

}  // namespace hscell
