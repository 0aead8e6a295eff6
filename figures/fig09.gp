# fig09: sigma_b against the wall friction mu_w at the largest N, w = 6, mu_p = 0.5.
load figdir.'/common.gp'
stats results using "N" nooutput
set title sprintf("Bottom pressure σ_b against μ_w (N = %.0f, w = 6, μ_p = 0.5)", STATS_max)
set xlabel "μ_w"
set ylabel "σ_b / (m g d^{-2})"
set key below
plot results using "wall.mu":"sigma_b":"sigma_b_err" with yerrorlines pt 4 lc rgb hue(1) title "DEM"
