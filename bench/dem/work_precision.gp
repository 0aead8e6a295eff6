# Error in the restitution coefficient against run time per collision (log-log), Verlet and
# Gear-3, grain-grain and grain-wall: bench/results/work_precision.csv from bench_dem_work_precision.
# Usage: gnuplot -e "in='bench/results/work_precision.csv'; out='bench/results/work_precision.png'" bench/dem/work_precision.gp
if (!exists("in")) in = 'bench/results/work_precision.csv'
if (!exists("out")) out = 'bench/results/work_precision.png'
set terminal pngcairo size 900,600 font ",11"
set output out
set datafile separator ","
set logscale xy
set xlabel "run time per collision (us)"
set ylabel "relative error of the restitution coefficient e_n"
set key top right
set grid
set title "Work-precision of one contact: dt = t_c/10 ... t_c/200 (points left to right)"
plot in using (strcol(1) eq "grain-grain" && strcol(2) eq "verlet" ? $7 : NaN):5 with linespoints pt 7 title "grain-grain, Verlet", \
     in using (strcol(1) eq "grain-grain" && strcol(2) eq "gear3" ? $7 : NaN):5 with linespoints pt 5 title "grain-grain, Gear-3", \
     in using (strcol(1) eq "grain-wall" && strcol(2) eq "verlet" ? $7 : NaN):5 with linespoints pt 6 title "grain-wall, Verlet", \
     in using (strcol(1) eq "grain-wall" && strcol(2) eq "gear3" ? $7 : NaN):5 with linespoints pt 4 title "grain-wall, Gear-3"
