# The base pour with the study's release (box from cell.height = 110; sleeping grains with
# relax_time = 2) against the exact base pour with the follow release (results/study_w6):
# kappa, kappa_fit and theta against N, with the study's kappa = 0.51 +- 0.01 at N = 40 000.
#   gnuplot -e "box='results/study_w6_box_sleep/batches.csv'; follow='results/study_w6/batches.csv'; outfile='results/study_w6_box_sleep/kappa_N.png'" results/study_w6_box_sleep/kappa_N.gp
if (!exists("outfile")) outfile = 'kappa_N.png'
set terminal pngcairo enhanced color size 1100,450 font 'Sans,11' linewidth 1.5
set output outfile
set encoding utf8
set datafile separator comma
set datafile missing 'nan'
set grid lc rgb '#dddddd'
set key bottom right box opaque samplen 2
set multiplot layout 1,2 title "Base pour (w = 6, μ_p = μ_w = 0.5), one run each"
set xlabel "N"
set xrange [0:40000]
set ylabel "κ"
set yrange [0.4:0.7]
set key top left
set object 1 rect from 38500,0.50 to 40000,0.52 fc rgb '#888888' fs solid 0.4 noborder
plot box using "N":"kappa" with linespoints pt 6 ps 0.5 lc rgb '#d55e00' title "box release: κ (H at the spacer)", \
     box using "N":"kappa_fit" with linespoints pt 7 ps 0.5 lc rgb '#009e73' title "box release: κ_{fit} (fitted H)", \
     follow using "N":"kappa" with lines lc rgb '#0072b2' title "follow release, exact: κ", \
     0.51 with lines dt 2 lc rgb '#888888' title "study: 0.51 ± 0.01 at 40 000"
unset object 1
set key bottom right
set ylabel "θ (deg)"
set yrange [5:30]
plot box using "N":"theta_deg" with linespoints pt 6 ps 0.5 lc rgb '#d55e00' title "box release", \
     follow using "N":"theta_deg" with lines lc rgb '#0072b2' title "follow release, exact"
unset multiplot
