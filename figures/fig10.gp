# fig10: sigma_v against the wall friction mu_w at the largest N, w = 6, mu_p = 0.5.
load figdir.'/common.gp'
stats results using "N" nooutput
set title sprintf("Front/rear wall stress σ_v against μ_w (N = %.0f, w = 6, μ_p = 0.5)", STATS_max)
set xlabel "μ_w"
set ylabel "σ_v / (m g d^{-2})"
set key below
plot results using "wall.mu":"sigma_v":"sigma_v_err" with yerrorlines pt 4 lc rgb hue(1) title "DEM"
