# fig11: kappa against the wall friction mu_w at the largest N, w = 6, mu_p = 0.5.
load figdir.'/common.gp'
stats results using "N" nooutput
set title sprintf("Janssen coefficient κ against μ_w (N = %.0f, w = 6, μ_p = 0.5)", STATS_max)
set xlabel "μ_w"
set ylabel "κ"
set key below
plot results using "wall.mu":"kappa":"kappa_err" with yerrorlines pt 4 lc rgb hue(1) title "DEM"
