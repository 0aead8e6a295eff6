# Comparison: kappa(w) against the study's claim that kappa depends on w below about 8 d and
# not above: the mean of kappa over w >= 8 is drawn as the plateau, the study's kappa = 0.51 at
# w = 6 (N = 40 000) as a reference point, and w = 8 as a dashed line.
load figdir.'/common.gp'
stats results using (column("cell.w") >= 8 ? column("kappa") : NaN) nooutput
plateau = STATS_mean
plateau_err = STATS_records > 1 ? STATS_stddev / sqrt(STATS_records) : 0
stats results using "cell.w" nooutput
wmax = STATS_max
set title "κ against w and the study's claim (dependence below ≈ 8 d)"
set xlabel "w / d"
set ylabel "κ"
set key below
set xrange [0:wmax + 2]
set arrow 1 from 8, graph 0 to 8, graph 1 nohead dt 2 lc rgb '#888888'
set label 1 "w = 8 d" at 8, graph 0.95 offset 0.5,0
set object 1 rect from 8, plateau - plateau_err to wmax + 2, plateau + plateau_err fs transparent solid 0.2 noborder fc rgb hue(2)
# Comma-separated like every table here: common.gp sets the separator to a comma, and a
# space-separated block was read as no points (the study's point never appeared).
$study << EOD
6,0.51,0.01
EOD
plot results using "cell.w":"kappa":"kappa_err" with yerrorlines pt 4 lc rgb hue(1) title "DEM", \
     (x >= 8 ? plateau : 1/0) with lines lw 2 lc rgb hue(2) title sprintf("mean κ over w ≥ 8: %.3f ± %.3f", plateau, plateau_err), \
     $study using 1:2:3 with yerrorbars pt 7 ps 1.6 lc rgb '#d55e00' title "study: κ = 0.51 ± 0.01 (w = 6, N = 40 000)"
