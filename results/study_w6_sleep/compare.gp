# The base pour with sleeping grains against the exact one, batch by batch: kappa, theta,
# sigma_b and sigma_v against N, with the study's kappa = 0.51 at N = 40 000. Optional: a second
# sleeping run (`second`), and the legend's names of the two (`name`, `name2`).
#   gnuplot -e "exact='results/study_w6/batches.csv'; sleeping='results/study_w6_sleep/batches.csv'; outfile='results/study_w6_sleep/compare.png'" results/study_w6_sleep/compare.gp
if (!exists("outfile")) outfile = 'compare.png'
if (!exists("name")) name = 'sleeping'
if (!exists("name2")) name2 = 'sleeping, second run'
has2 = exists("second")
# The second run's part of each plot command (empty without it), expanded as a macro.
series2(col) = has2 ? sprintf(", second using \"N\":\"%s\" with linespoints pt 8 ps 0.6 lc rgb '#009e73' title name2", col) : ""
K2 = series2("kappa"); T2 = series2("theta_deg"); B2 = series2("sigma_b"); V2 = series2("sigma_v")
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
     sleeping using "N":"kappa" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title name @K2, \
     0.51 with lines dt 2 lc rgb '#888888' title "study, N = 40 000"
set ylabel "θ (deg)"
set yrange [15:30]
plot exact using "N":"theta_deg" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"theta_deg" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title name @T2
set ylabel "σ_b (m g / d^2)"
set yrange [0:*]
plot exact using "N":"sigma_b" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"sigma_b" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title name @B2
set ylabel "σ_v (m g / d^2)"
plot exact using "N":"sigma_v" with linespoints pt 4 ps 0.6 lc rgb '#0072b2' title "exact", \
     sleeping using "N":"sigma_v" with linespoints pt 6 ps 0.6 lc rgb '#d55e00' title name @V2
unset multiplot
