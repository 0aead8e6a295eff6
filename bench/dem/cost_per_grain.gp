# Wall seconds per poured grain against N (log-log), each batch of the study's base pour, exact
# and with sleeping grains: OUT/cost_per_grain.csv from bench/dem/cost_per_grain.sh (a batch that
# began a resumed process, flagged, includes the checkpoint's load and is left out).
# Usage: gnuplot -e "in='bench/results/cost_per_grain.csv'; out='bench/results/cost_per_grain.png'" bench/dem/cost_per_grain.gp
if (!exists("in")) in = 'bench/results/cost_per_grain.csv'
if (!exists("out")) out = 'bench/results/cost_per_grain.png'
set terminal pngcairo size 900,600 font ",11"
set output out
set datafile separator ","
set logscale xy
set xrange [400:50000]
set xlabel "grains poured N"
set ylabel "wall ms per poured grain (one thread)"
set key top left
set grid
set title "The study's base pour, box release: what each batch costs as the pile grows"
ok(e) = strcol(1) eq e && $7 == 0 && $6 > 0
plot in using (ok("exact") ? $3 : NaN):(1000 * $6 / $4) with linespoints pt 7 title "exact (every grain stepped)", \
     in using (ok("sleep") ? $3 : NaN):(1000 * $6 / $4) with linespoints pt 5 title "sleeping grains (force 0.5, wake 1.0, relax 2)", \
     x > 3000 ? 1000 * 0.0104 * (x / 5000.0)**1.5 : NaN with lines dt 2 lc rgb "gray" title "N^{1.5}"
