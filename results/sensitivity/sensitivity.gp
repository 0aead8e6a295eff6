# kappa (H at the spacer) and kappa_fit (the fitted triangle) of each point of
# campaigns/sensitivity.toml at N = 3000, mean and standard error of 3 seeds, against the
# study's 0.51 +- 0.01 (N = 40 000); theta on the right axis.
#   gnuplot results/sensitivity/sensitivity.gp     (from the repository root)
set terminal pngcairo size 1100,560 font ",11" noenhanced
set output "results/sensitivity/sensitivity.png"
set datafile separator comma
set datafile columnheaders
set xtics rotate by -35 left
set xtics ("follow 110" 0, "box 110" 1, "box 60" 2, "rest" 3, "top" 4, "flat, rest" 5, \
           "batch 200" 6, "dt 0.001" 7, "Gear-3 5e-4" 8, "settle 1e-5" 9)
set xrange [-0.5:9.5]
set ylabel "kappa"
set yrange [0.43:0.62]
set y2label "theta (deg)"
set y2range [10:28]
set y2tics
set ytics nomirror
set key top left
set grid ytics
set object 1 rect from -0.5,0.50 to 9.5,0.52 fc rgb "#dddddd" fs solid 0.6 noborder behind
set label 1 "grey band: the study's 0.51 +- 0.01 (N = 40 000)" at 4.6,0.4365 font ",10"
set title "Protocol sensitivity at N = 3000 (hscell, 3 seeds each)"
plot "results/sensitivity/results.csv" using ($1-0.12):"kappa":"kappa_err" with yerrorbars pt 7 lc rgb "#1f77b4" title "kappa (H at the spacer)", \
     "" using ($1+0.12):"kappa_fit":"kappa_fit_err" with yerrorbars pt 5 lc rgb "#d62728" title "kappa_fit (fitted triangle)", \
     "" using 1:"theta_deg":"theta_deg_err" axes x1y2 with yerrorbars pt 9 ps 1.2 lc rgb "#2ca02c" title "theta (right axis)"
