# Fig. 1: the simulation box (the base case's cell, from results.csv) with the final pile.
load figdir.'/common.gp'
unset label 99  # a schematic: no error bars to miss
stats results using "cell.w" nooutput
w = STATS_max
stats results using "cell.length" nooutput
Lc = STATS_max
stats results using "cell.height" nooutput
Hc = STATS_max
stats results using "L" nooutput
L = STATS_max
stats results using "H" nooutput
H = STATS_max
stats results using "pour.box_length" nooutput
bl = STATS_max
set title sprintf("Simulation box: Hele-Shaw cell w = %g, length %g, height %g (units of d)", w, Lc, Hc)
# The cell is w = 6 thick and tens of d long: tick labels along y and an x label under the axis
# ran into each other and into the x ticks, so the axes are named by labels placed clear of them.
unset xlabel
unset ylabel
set ytics (0, sprintf("w = %g", w) w) offset 1.5,0
set zlabel "z (up)" rotate parallel
set xrange [0:Lc]
set yrange [0:w]
set zrange [0:Hc]
set view 62, 28, 1, 1
set view equal xyz
unset key
set xyplane at 0
set ticslevel 0
unset grid
# Walls: spacer x = 0 (closed), front y = 0 and rear y = w, bottom z = 0; open side at x = length.
e = "nohead lw 1.5 lc rgb '#444444'"
set arrow 1 from 0,0,0 to Lc,0,0 @e
set arrow 2 from 0,w,0 to Lc,w,0 @e
set arrow 3 from 0,0,0 to 0,w,0 @e
set arrow 4 from Lc,0,0 to Lc,w,0 @e
set arrow 5 from 0,0,0 to 0,0,Hc @e
set arrow 6 from 0,w,0 to 0,w,Hc @e
set arrow 7 from 0,0,Hc to 0,w,Hc @e
set arrow 8 from Lc,0,0 to Lc,0,Hc nohead dt 2 lc rgb '#888888'
set arrow 9 from Lc,w,0 to Lc,w,Hc nohead dt 2 lc rgb '#888888'
set arrow 10 from 0,0,Hc to Lc,0,Hc nohead dt 2 lc rgb '#888888'
set arrow 11 from 0,w,Hc to Lc,w,Hc nohead dt 2 lc rgb '#888888'
# The release box at the spacer, near the top.
set object 1 polygon from 0,0,Hc-1 to bl,0,Hc-1 to bl,w,Hc-1 to 0,w,Hc-1 to 0,0,Hc-1 fs solid 0.3 fc rgb '#e69f00'
set label 1 "release box" at bl, w, Hc-1 offset 1,0
set label 2 "spacer (x = 0)" at 0, w, Hc/2 offset 1,0
set label 3 "open side" at Lc, 0, Hc/3 right offset -1,0
set label 4 "x along the cell; front wall y = 0, rear wall y = w" at screen 0.5, screen 0.08 center
# The pile: a wedge of length L and height H at the spacer (measured, last batch).
set object 2 polygon from 0,0,0 to 0,0,H to L,0,0 to 0,0,0 fs transparent solid 0.5 fc rgb '#0072b2'
set object 3 polygon from 0,w,0 to 0,w,H to L,w,0 to 0,w,0 fs transparent solid 0.5 fc rgb '#0072b2'
set object 4 polygon from 0,0,H to L,0,0 to L,w,0 to 0,w,H to 0,0,H fs transparent solid 0.3 fc rgb '#56b4e9'
set label 5 sprintf("pile: L = %.1f, H = %.1f", L, H) at L/2, 0, H/2 offset 1,1
splot '+' using (0):(0):(0) with points pt 0 notitle
