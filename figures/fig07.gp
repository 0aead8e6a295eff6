# fig07: sigma_b against N, w = 6, one curve per wall friction mu_w (symbols as the study:
# square, circle, up and down triangles, plus for mu_w = 0.1, 0.3, 0.5, 0.7, 0.9).
load figdir.'/common.gp'
set title "Bottom pressure σ_b against N for several μ_w (w = 6, μ_p = 0.5)"
set xlabel "N"
set ylabel "σ_b / (m g d^{-2})"
plot for [i=1:nfam] curves using "N":(pick("wall.mu", word(fam, i) + 0, "sigma_b")):"sigma_b_err" \
     with yerrorlines pt sym(i) lc rgb hue(i) title sprintf("μ_w = %s", word(fam, i))
