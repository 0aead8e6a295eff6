# kappa (H at the spacer), kappa_fit (the fitted triangle) and theta of every pour of
# campaigns/sensitivity_medium.toml at N = 10 000, each seed on its own (mean of the last fifth
# of its batches, N = 8000-10 000 poured), against the base pour (box from 110, dashed: the
# two seeds of campaigns/protocol.toml, README of this folder) and the study's 0.51 +- 0.01.
#   sh results/sensitivity/medium_cases.sh > results/sensitivity/medium_cases.csv
#   gnuplot results/sensitivity/medium.gp     (from the repository root)
set terminal pngcairo size 1100,560 font ",11" noenhanced
set output "results/sensitivity/medium.png"
set datafile separator comma
set datafile columnheaders
set xtics ("box 80" 0, "follow" 1, "flat plate, rest" 2, "settle 1e-5" 3, "dt 0.001" 4, \
           "batches of 200" 5, "Gear-3 5e-4" 6)
set xrange [-0.5:6.5]
set ylabel "kappa (last fifth of the batches)"
set yrange [0.46:0.60]
set y2label "theta (deg)"
set y2range [20:28]
set y2tics
set ytics nomirror
set key top left maxrows 3
set grid ytics
set object 1 rect from -0.5,0.50 to 6.5,0.52 fc rgb "#dddddd" fs solid 0.6 noborder behind
set label 1 "grey band: the study's 0.51 +- 0.01 (N = 40 000)" at 3.2,0.464 font ",10"
# the base pour, box from 110, mean of its two seeds over N = 8000-10 000 (this folder's README)
base_kappa = 0.5455
base_kappa_fit = 0.518
base_theta = 24.7
set arrow 1 from -0.5,base_kappa to 6.5,base_kappa nohead dt 2 lc rgb "#1f77b4"
set arrow 2 from -0.5,base_kappa_fit to 6.5,base_kappa_fit nohead dt 2 lc rgb "#d62728"
set arrow 3 from first -0.5, second base_theta to first 6.5, second base_theta nohead dt 3 lc rgb "#2ca02c"
set title "One factor at a time from the study's box release, N = 10 000 (hscell, each seed a point; dashed: the base pour)"
off(s) = (s == 1 ? -0.08 : 0.08)
# a pour the watchdog stopped is left out (its tail is of another size)
done(y) = (column("complete") == 1 ? y : NaN)
plot "results/sensitivity/medium_cases.csv" using ($1+off($3)-0.1):(done(column("kappa_tail"))) with points pt 7 ps 1.3 lc rgb "#1f77b4" title "kappa (H at the spacer)", \
     "" using ($1+off($3)):(done(column("kappa_fit_tail"))) with points pt 5 ps 1.3 lc rgb "#d62728" title "kappa_fit (fitted triangle)", \
     "" using ($1+off($3)+0.1):(done(column("theta_deg_tail"))) axes x1y2 with points pt 9 ps 1.5 lc rgb "#2ca02c" title "theta (right axis)"
