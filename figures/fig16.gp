# fig16: sigma_v against N, one curve per cell thickness w (the study: 4 square, 6 circle,
# 8 up triangle, 10 down triangle, 12 star, 14 plus, 18 asterisk), mu_p = mu_w = 0.5.
load figdir.'/common.gp'
set title "Front/rear wall stress σ_v against N for several w (μ_p = μ_w = 0.5)"
set xlabel "N"
set ylabel "σ_v / (m g d^{-2})"
wsym(w) = (w == 4) ? 4 : (w == 6) ? 6 : (w == 8) ? 8 : (w == 10) ? 10 : (w == 12) ? 3 : (w == 14) ? 1 : (w == 18) ? 2 : 12
plot for [i=1:nfam] curves using "N":(pick("cell.w", word(fam, i) + 0, "sigma_v")):"sigma_v_err" \
     with yerrorlines pt wsym(word(fam, i) + 0) lc rgb hue(i) title sprintf("w = %s", word(fam, i))
