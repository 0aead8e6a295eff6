#pragma once
// The orders a run can sort its particles in for locality (run.sort_order).

namespace hscell::dem {

// How cell_order runs through the cells. morton: along a Z-order curve, near in space near in
// memory in all three directions. slabs: slab after slab across the grid's longest side (then
// row by row within a slab), so that a run of indices is a block of the cell between two planes:
// threads, each given a run, then share only the grains beside one plane (the halves of a
// 10 003-grain pile share 462 pairs in slabs, 1037 along the curve).
enum class SortOrder { morton, slabs };
inline constexpr const char* kSortOrderNames = "morton|slabs";

}  // namespace hscell::dem
