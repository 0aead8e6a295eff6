# Fig. 14: Janssen coefficient kappa against the grain friction mu_p, one curve per wall
# friction mu_w (the study: 0.05 square, 0.3 circle, 0.5 triangle, 1.0 plus).
load figdir.'/common.gp'
set title "κ against μ_p for several μ_w (w = 6)"
set xlabel "μ_p"
set ylabel "κ"
set key below
plot for [i=1:nfam] results using "contact.mu":(pick("wall.mu", word(fam, i) + 0, "kappa")):"kappa_err" \
     with yerrorlines pt sym(i) lc rgb hue(i) title sprintf("μ_w = %s", word(fam, i))
