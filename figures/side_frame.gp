# One side view: frame k of side/frames.gp (side.gp and movie.gp load it once per frame). The
# grains are seen from the front wall, every layer of the cell's thickness at once, the rear
# drawn first; coloured by their pressure p (the mean normal stress of their contacts), the
# rough bottom grey; black lines join the centres of grain pairs whose normal force is above the
# frame's mean, thicker for 2 and 3 times the mean: the strong force network.
set title sprintf("batch %d: N = %d, seen through the front wall; lines: contacts with f_n above the mean", batch(k), N(k))
plot grains(k) using 1:($5 > 0.5 ? $3 : NaN):4 with circles fs solid 1.0 noborder lc rgb '#bbbbbb' notitle, \
     grains(k) using 1:($5 > 0.5 ? NaN : $3):4:6 with circles fs solid 1.0 noborder lc palette notitle, \
     chains(k) using 1:($5 > 1 && $5 <= 2 ? $2 : NaN):($3 - $1):($4 - $2) with vectors nohead lw 0.6 lc rgb '#60000000' notitle, \
     chains(k) using 1:($5 > 2 && $5 <= 3 ? $2 : NaN):($3 - $1):($4 - $2) with vectors nohead lw 1.5 lc rgb '#a0000000' notitle, \
     chains(k) using 1:($5 > 3 ? $2 : NaN):($3 - $1):($4 - $2) with vectors nohead lw 2.5 lc rgb '#000000' notitle
