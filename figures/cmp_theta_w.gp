# Comparison: the angle of repose theta(w) with both fitted laws and their AIC (the smaller is
# preferred): Courrech du Pont et al. (sin th - sin th_inf)/cos th = 1 - (w/B)(1 - exp(-B/w)),
# and the exponential law th = th_inf (1 + alpha exp(-w/Delta)). Bands: 1 standard error. A law
# whose fit did not converge is named in a label, not drawn.
load figdir.'/common.gp'
cc = datadir.'/fits/theta_courrech.csv'
ce = datadir.'/fits/theta_exponential.csv'
set title "Angle of repose against w: two laws fitted (μ_p = μ_w = 0.5)"
set xlabel "w / d"
set ylabel "θ (degrees)"
set key below
if (has_theta_courrech) {
  tc = sprintf("Courrech du Pont: θ_∞ = %.1f°, B = %.2g;  AIC = %.1f, %s", theta_courrech__p_theta_inf, theta_courrech__p_B, \
       theta_courrech__aic, fit_quality("theta_courrech"))
} else { tc = "Courrech du Pont: fit did not converge"; cc = '+' }
if (has_theta_exponential) {
  te = sprintf("exponential: θ_∞ = %.1f°, α = %.2g, Δ = %.2g;  AIC = %.1f, %s", theta_exponential__p_theta_inf, \
       theta_exponential__p_alpha, theta_exponential__p_Delta, theta_exponential__aic, fit_quality("theta_exponential"))
} else { te = "exponential: fit did not converge"; ce = '+' }
if (has_theta_courrech && has_theta_exponential) {
  best = theta_courrech__aic < theta_exponential__aic ? "Courrech du Pont" : "exponential"
  neither = poor_fit("theta_courrech") && poor_fit("theta_exponential") ? "; both laws miss the data" : ""
  set label 1 sprintf("smaller AIC: %s (ΔAIC = %.1f)%s", best, abs(theta_courrech__aic - theta_exponential__aic), neither) \
      at graph 0.97, graph 0.68 right
}
hc = has_theta_courrech
he = has_theta_exponential
# A law that did not converge is said in a label, not as a key entry with no curve.
missing = (hc ? "" : tc) . (hc || he ? "" : "\n") . (he ? "" : te)
if (strlen(missing) > 0) set label 2 missing at graph 0.97, graph 0.95 right tc rgb '#666666'
if (!hc) tc = ""
if (!he) te = ""
plot cc using (hc ? column("cell.w") : NaN):(hc ? column("theta_deg") - column("theta_deg_stderr") : NaN):(hc ? column("theta_deg") + column("theta_deg_stderr") : NaN) \
          with filledcurves fs transparent solid 0.2 lc rgb hue(1) notitle, \
     cc using (hc ? column("cell.w") : NaN):(hc ? column("theta_deg") : NaN) with lines lw 2 lc rgb hue(1) title tc, \
     ce using (he ? column("cell.w") : NaN):(he ? column("theta_deg") - column("theta_deg_stderr") : NaN):(he ? column("theta_deg") + column("theta_deg_stderr") : NaN) \
          with filledcurves fs transparent solid 0.2 lc rgb hue(2) notitle, \
     ce using (he ? column("cell.w") : NaN):(he ? column("theta_deg") : NaN) with lines lw 2 dt 2 lc rgb hue(2) title te, \
     results using "cell.w":"theta_deg":"theta_deg_err" with yerrorbars pt 5 lc rgb '#000000' title "DEM"
