# Comparison: the DEM's vertical stress against depth below the free surface (profile.csv of
# each seed, coarse-grained near the spacer, averaged row by row: profiles.csv) with the
# continuum Janssen slab model for the same cell (hscell model slab --from-run: the run's w,
# mu_w, measured kappa and bulk density) and the hydrostatic line rho g z it would follow
# without wall friction. Depth down, as in the study's silo pictures.
load figdir.'/common.gp'
profiles = datadir.'/profiles.csv'
slab = datadir.'/models/slab.csv'
stats results using "packing_fraction" nooutput
rho = STATS_max * 6.0 / pi
set title "σ_{zz} against depth: DEM (coarse-grained) and the Janssen slab model"
set xlabel "σ_{zz} / (m g d^{-2})"
set ylabel "depth below the free surface z / d"
set yrange [*:*] reverse
set xrange [0:*]
set key below
st = has_slab ? "Janssen slab model (w, μ_w, κ, ρ of the run)" : "Janssen slab model: not computed"
if (!has_slab) { slab = '+' }
# A model that is not there is said in a label, not as a key entry with no curve.
if (!has_slab) { set label 2 st at graph 0.97, graph 0.05 right tc rgb '#666666'; st = "" }
plot profiles using (column("point") == 0 ? column("sigma_zz") : NaN):"z":"sigma_zz_err" with xerrorbars pt 6 ps 0.6 lc rgb hue(1) title (single_seed ? "DEM, near the spacer" : "DEM, near the spacer (mean of seeds)"), \
     slab using (has_slab ? column("sigma_zz") : NaN):(has_slab ? column("z") : NaN) with lines lw 2 lc rgb hue(2) title st, \
     profiles using (column("point") == 0 ? rho * column("z") : NaN):"z" with lines dt 2 lc rgb '#888888' title sprintf("hydrostatic ρ g z, ρ = %.3g m d^{-3}", rho)
