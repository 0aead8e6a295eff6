# Fig. 6: Janssen coefficient kappa = sigma_v / sigma_b against N, w = 6, mu_p = mu_w = 0.5,
# with the study's value at N = 40 000 for reference.
load figdir.'/common.gp'
set title "Janssen coefficient κ = σ_v / σ_b against N (w = 6, μ_p = μ_w = 0.5)"
set xlabel "N"
set ylabel "κ"
set key below
set yrange [0:*]
plot curves using "N":"kappa":"kappa_err" with yerrorlines pt 4 lc rgb hue(1) title "DEM (this run)", \
     0.51 with lines dt 2 lc rgb '#888888' title "study: κ = 0.51 ± 0.01 at N = 40 000"
