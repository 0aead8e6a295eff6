# fig13: sigma_v against N, w = 6, one curve per grain friction mu_p, at mu_w = 0.5 (symbols
# as the study: square, circle, up and down triangles, plus for mu_p = 0.1 ... 0.9).
load figdir.'/common.gp'
muw = 0.5
set title sprintf("Front/rear wall stress σ_v against N for several μ_p (w = 6, μ_w = %g)", muw)
set xlabel "N"
set ylabel "σ_v / (m g d^{-2})"
plot for [i=1:nfam] curves using "N":(near(column("wall.mu"), muw) ? pick("contact.mu", word(fam, i) + 0, "sigma_v") : NaN):"sigma_v_err" \
     with yerrorlines pt sym(i) lc rgb hue(i) title sprintf("μ_p = %s", word(fam, i))
