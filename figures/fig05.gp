# Fig. 5: front (or rear) wall normal stress sigma_v (triangles), bottom pressure sigma_b
# (squares) and the normal stress on the spacer sigma_s (circles) against N, w = 6.
load figdir.'/common.gp'
set title "Wall normal stresses against N (w = 6)"
set xlabel "N"
set ylabel "stress / (m g d^{-2})"
plot curves using "N":"sigma_v":"sigma_v_err" with yerrorlines pt 8 lc rgb hue(1) title "σ_v", \
     curves using "N":"sigma_b":"sigma_b_err" with yerrorlines pt 4 lc rgb hue(2) title "σ_b", \
     curves using "N":"sigma_s":"sigma_s_err" with yerrorlines pt 6 lc rgb hue(3) title "σ_s"
