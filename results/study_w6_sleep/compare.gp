# The base pour with sleeping grains against the exact one, batch by batch: kappa, theta,
# sigma_b and sigma_v against N, with the study's kappa = 0.51 at N = 40 000.
#   gnuplot -e "exact='results/study_w6/batches.csv'; sleeping='results/study_w6_sleep/batches.csv'; outfile='results/study_w6_sleep/compare.png'" results/study_w6_sleep/compare.gp
if (!exists("outfile")) outfile = 'compare.png'
set terminal pngcairo enhanced color size 1100,800 font 'Sans,11' linewidth 1.5
set output outfile
set encoding utf8
set datafile separator comma
set datafile missing 'nan'
set grid lc rgb '#dddddd'
set key bottom right box opaque samplen 2
set multiplot layout 2,2 title "Base pour (w = 6, μ_p = μ_w = 0.5), one run each: exact against sleeping grains"
set xlabel "N"
set xrange [0:40000]
set ylabel "κ = σ_v / σ_b"
set yrange [0.4:0.7]
plot exact using "N":"kappa" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"kappa" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title "sleeping", \
     0.51 with lines dt 2 lc rgb '#888888' title "study, N = 40 000"
set ylabel "θ (deg)"
set yrange [15:30]
plot exact using "N":"theta_deg" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"theta_deg" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title "sleeping"
set ylabel "σ_b (m g / d^2)"
set yrange [0:*]
plot exact using "N":"sigma_b" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"sigma_b" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title "sleeping"
set ylabel "σ_v (m g / d^2)"
plot exact using "N":"sigma_v" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"sigma_v" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title "sleeping"
unset multiplot
