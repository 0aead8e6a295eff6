# What a stretch of a sleeping pour cost per grain that was stepped, from one CSV of
# bench_dem_sleep_timeline: all stages' wall seconds at the last row, divided by the integral
# over simulated time of the grains not frozen (trapezoids between rows). Prints
#   t_end,stage_s,nonfrozen_grain_tau,us_per_grain_tau,pair_s,neighbors_s,integrate_s,gather_s,walls_s,builds
#   awk -F, -f bench/dem/timeline_cost.awk timeline.csv
NR == 1 { for (c = 1; c <= NF; ++c) col[$c] = c; next }
/^#/ { next }
{
  t = $col["t"]; awake = $col["grains"] - $col["frozen"]
  if (rows++) area += 0.5 * (awake + last_awake) * (t - last_t)
  last_t = t; last_awake = awake
  stages = $col["integrate"] + $col["neighbors"] + $col["pair_forces"] + $col["gather"] + $col["walls"]
  pair = $col["pair_forces"]; nb = $col["neighbors"]; integ = $col["integrate"]; ga = $col["gather"]; wa = $col["walls"]
  builds = $col["builds"]
}
END {
  if (area <= 0) { print "timeline_cost.awk: fewer than two rows" > "/dev/stderr"; exit 1 }
  printf "%.1f,%.2f,%.0f,%.1f,%.2f,%.2f,%.2f,%.2f,%.2f,%d\n", last_t, stages, area, 1e6 * stages / area, pair, nb, integ, ga, wa, builds
}
