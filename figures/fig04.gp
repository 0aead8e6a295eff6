# Fig. 4: front (or rear) wall normal force F_v (triangles), apparent weight F_b (squares) and
# the normal force on the spacer F_s (circles) against N, w = 6.
load figdir.'/common.gp'
set title "Wall normal forces against N (w = 6)"
set xlabel "N"
set ylabel "force / (m g)"
plot curves using "N":"F_v":"F_v_err" with yerrorlines pt 8 lc rgb hue(1) title "F_v", \
     curves using "N":"F_b":"F_b_err" with yerrorlines pt 4 lc rgb hue(2) title "F_b", \
     curves using "N":"F_s":"F_s_err" with yerrorlines pt 6 lc rgb hue(3) title "F_s", \
     curves using "N":"N" with lines dt 2 lc rgb '#888888' title "N m g (weight)"
