# Comparison: the DEM bottom pressure sigma_b(N) of the base case with the Janssen law fitted
# to it (hscell fit janssen-sqrt: sigma_b = y_sat (1 - exp(-sqrt(N)/l)), band = 1 standard error)
# and the continuum heap model (hscell model heap --from-run: the run's theta, packing, kappa).
# A fit that did not converge (small piles: no saturation yet) or a missing model is said so in
# the key instead of drawn.
load figdir.'/common.gp'
fitc = datadir.'/fits/janssen_sigma_b.csv'
heap = datadir.'/models/heap.csv'
set title "σ_b(N): DEM, Janssen fit and continuum heap model (w = 6, μ_p = μ_w = 0.5)"
set xlabel "N"
set ylabel "σ_b / (m g d^{-2})"
set key below
if (has_janssen_sigma_b) {
  ft = sprintf("Janssen fit: σ_{sat} = %.3g ± %.2g, l = %.3g ± %.2g √N;  %s", \
       janssen_sigma_b__p_y_sat, janssen_sigma_b__e_y_sat, janssen_sigma_b__p_l, janssen_sigma_b__e_l, \
       fit_quality("janssen_sigma_b"))
} else {
  ft = "Janssen fit: did not converge (no saturation in this range of N)"
  fitc = '+'
}
ht = has_heap ? "continuum heap model (--from-run)" : "continuum heap model: not computed"
if (!has_heap) { heap = '+' }
# A curve that is not there gets no key entry (a key names only what is drawn): what is missing
# is said in the plot's empty upper left, where sigma_b(N) never rises.
missing = (has_janssen_sigma_b ? "" : ft) . (has_janssen_sigma_b || has_heap ? "" : "\n") . (has_heap ? "" : ht)
if (strlen(missing) > 0) set label 2 missing at graph 0.02, graph 0.95 left tc rgb '#666666'
if (!has_janssen_sigma_b) ft = ""
if (!has_heap) ht = ""
set xrange [0:*]
plot (has_janssen_sigma_b ? fitc : '+') using (has_janssen_sigma_b ? column("N") : NaN):(has_janssen_sigma_b ? column("sigma_b") - column("sigma_b_stderr") : NaN):(has_janssen_sigma_b ? column("sigma_b") + column("sigma_b_stderr") : NaN) \
          with filledcurves fs transparent solid 0.25 lc rgb hue(1) notitle, \
     (has_janssen_sigma_b ? fitc : '+') using (has_janssen_sigma_b ? column("N") : NaN):(has_janssen_sigma_b ? column("sigma_b") : NaN) with lines lw 2 lc rgb hue(1) title ft, \
     heap using (has_heap ? column("N") : NaN):(has_heap ? column("sigma_b") : NaN) with lines lw 2 dt 2 lc rgb hue(2) title ht, \
     curves using "N":"sigma_b":"sigma_b_err" with yerrorbars pt 4 lc rgb '#000000' title "DEM"
