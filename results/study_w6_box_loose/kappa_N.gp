# The base pour with the study's release (box from cell.height = 110) and sleeping grains at the
# looser thresholds (sleep.force = 0.5, wake_force = 1.0, relax_time = 2), against the same pour
# with the default thresholds (results/study_w6_box_sleep) and exact (no sleeping, to the N it
# reached): kappa_fit and theta against N, with the study's kappa = 0.51 +- 0.01 at N = 40 000.
#   gnuplot -e "loose='results/study_w6_box_loose/batches.csv'; sorted='results/study_w6_box_loose/sorted/batches.csv'; defaults='results/study_w6_box_sleep/batches.csv'; exact='results/study_w6_box_loose/exact/batches.csv'; outfile='results/study_w6_box_loose/kappa_N.png'" results/study_w6_box_loose/kappa_N.gp
if (!exists("outfile")) outfile = 'kappa_N.png'
set terminal pngcairo enhanced color size 1100,450 font 'Sans,11' linewidth 1.5
set output outfile
set encoding utf8
set datafile separator comma
set datafile missing 'nan'
set grid lc rgb '#dddddd'
set multiplot layout 1,2 title "Base pour (w = 6, μ_p = μ_w = 0.5), box release, one run each"
set xlabel "N"
set xrange [0:40000]
set ylabel "κ_{fit}"
set yrange [0.4:0.7]
set key bottom right box opaque samplen 2
set object 1 rect from 38500,0.50 to 40000,0.52 fc rgb '#888888' fs solid 0.4 noborder
plot exact using "N":"kappa_fit" with lines lw 2 lc rgb '#0072b2' title "exact", \
     defaults using "N":"kappa_fit" with linespoints pt 6 ps 0.5 lc rgb '#d55e00' title "sleeping, default thresholds", \
     loose using "N":"kappa_fit" with linespoints pt 7 ps 0.5 lc rgb '#009e73' title "sleeping, looser thresholds", \
     sorted using "N":"kappa_fit" with lines lc rgb '#cc79a7' title "looser, sorted (run.sort\\_every = 20)", \
     0.51 with lines dt 2 lc rgb '#888888' title "study: 0.51 ± 0.01 at 40 000"
unset object 1
set ylabel "θ (deg)"
set yrange [5:30]
plot exact using "N":"theta_deg" with lines lw 2 lc rgb '#0072b2' title "exact", \
     defaults using "N":"theta_deg" with linespoints pt 6 ps 0.5 lc rgb '#d55e00' title "sleeping, default thresholds", \
     loose using "N":"theta_deg" with linespoints pt 7 ps 0.5 lc rgb '#009e73' title "sleeping, looser thresholds", \
     sorted using "N":"theta_deg" with lines lc rgb '#cc79a7' title "looser, sorted"
unset multiplot
