# Fig. 3: length L (triangles) and height H (circles) of the pile against sqrt(N), w = 6.
load figdir.'/common.gp'
set title "Pile size against √N (w = 6)"
set xlabel "N^{1/2}"
set ylabel "L / d,  H / d"
set key below
plot curves using (sqrt(column("N"))):"L":"L_err" with yerrorlines pt 8 lc rgb hue(1) title "L", \
     curves using (sqrt(column("N"))):"H":"H_err" with yerrorlines pt 6 lc rgb hue(2) title "H"
