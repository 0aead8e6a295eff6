# Fig. 2: the geometry of the pile (L, H, theta as measured) and the wall normal stresses.
load figdir.'/common.gp'
unset label 99  # the last state's numbers, written out: no error bars to miss
stats results using "L" nooutput
L = STATS_max
stats results using "H" nooutput
H = STATS_max
stats results using "theta_deg" nooutput
th = STATS_max
stats results using "sigma_b" nooutput
sb = STATS_max
stats results using "sigma_v" nooutput
sv = STATS_max
stats results using "sigma_s" nooutput
ss = STATS_max
stats results using "kappa" nooutput
k = STATS_max
stats results using "cell.w" nooutput
w = STATS_max
set title sprintf("Pile geometry and wall normal stresses (w = %g, last batch)", w)
set xlabel "x / d (along the cell, spacer at x = 0)"
set ylabel "z / d"
set size ratio -1
set xrange [-0.35*L:1.15*L]
set yrange [-0.45*H:1.35*H]
unset key
unset grid
set object 1 polygon from 0,0 to 0,H to L,0 to 0,0 fs solid 0.35 fc rgb '#e69f00' lw 1.5
set arrow 1 from -0.3*L,0 to 1.1*L,0 nohead lw 3 lc rgb '#444444'
set arrow 2 from 0,0 to 0,1.3*H nohead lw 3 lc rgb '#444444'
set label 1 "bottom" at 1.05*L, -0.06*H right
set label 2 "spacer" at -0.02*L, 1.25*H right
# L and H
set arrow 3 from 0,-0.18*H to L,-0.18*H heads size 0.4*H/10,20 lc rgb '#000000'
set label 3 sprintf("L = %.1f", L) at L/2, -0.26*H center
set arrow 4 from -0.08*L,0 to -0.08*L,H heads lc rgb '#000000'
set label 4 sprintf("H = %.1f", H) at -0.1*L, H/2 right
set label 5 sprintf("θ = %.1f°", th) at 0.72*L, 0.06*H left
# Stresses: sigma_b on the bottom, sigma_s on the spacer, sigma_v on front and rear walls.
do for [i=1:4] {
  set arrow (10+i) from i*L/5, -0.02*H to i*L/5, -0.12*H lw 2 lc rgb '#d55e00' size screen 0.01,25
  set arrow (20+i) from -0.02*L, i*H/5 to -0.1*L, i*H/5 lw 2 lc rgb '#009e73' size screen 0.01,25
}
set label 6 sprintf("σ_b = %.3g", sb) at L/2, -0.38*H center tc rgb '#d55e00'
set label 7 sprintf("σ_s = %.3g", ss) at -0.12*L, 1.1*H right tc rgb '#009e73'
set label 8 sprintf("σ_v = %.3g on the front and rear walls (normal to the page)", sv) at 0.25*L, 1.2*H left tc rgb '#0072b2'
set label 9 sprintf("κ = σ_v / σ_b = %.3f", k) at 0.25*L, 1.08*H left tc rgb '#0072b2'
set label 10 "⊙" at L/5, H/3 center font ',20' tc rgb '#0072b2'
plot 1/0 notitle
