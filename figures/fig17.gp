# Fig. 17: Janssen coefficient kappa (open squares, left axis) and angle of repose theta
# (filled squares, right axis) against the cell thickness w, mu_p = mu_w = 0.5.
load figdir.'/common.gp'
set title "κ and θ against the cell thickness w (μ_p = μ_w = 0.5)"
set xlabel "w / d"
set ylabel "κ"
set y2label "θ (degrees)"
set ytics nomirror
set y2tics
set key below
plot results using "cell.w":"kappa":"kappa_err" axes x1y1 with yerrorlines pt 4 lc rgb hue(1) title "κ", \
     results using "cell.w":"theta_deg":"theta_deg_err" axes x1y2 with yerrorlines pt 5 lc rgb hue(2) title "θ"
