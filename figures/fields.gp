# One run's 2-D coarse-grained fields at its last batch with fields (fields/batch_NNNNN.csv,
# output.field_every): the vertical stress sigma_zz over the cell's x-z plane, and the local
# ratios sigma_xx/sigma_zz and sigma_yy/sigma_zz (the side walls' kappa, what the study's
# single kappa averages; nan where sigma_zz is below one diameter's hydrostatic load, left
# blank). Each quadrangle of the map is the mean of its four nodes. The fields are averages over the cell's
# thickness; the maps show the cell (x >= 0 from the spacer, z >= 0 from the plate).
# fields.dat (written by the driver from the CSV): x,z,sigma_zz,ratio_xx_zz,ratio_yy_zz,rho,
# a blank line between rows of the grid.
load figdir.'/common.gp'
fields = datadir.'/fields.dat'
if (term eq 'pdfcairo') {
  set terminal pdfcairo enhanced color size 5in,8in font 'Sans,9' linewidth 1.5
} else {
  if (term eq 'pngcairo') {
    set terminal pngcairo enhanced color size 900,1300 font 'Sans,12' linewidth 1.5
  } else {
    if (term eq 'svg') {
      set terminal svg enhanced size 900,1300 font 'Sans,12' linewidth 1.5
    } else {
      set terminal png size 900,1300
    }
  }
}
set output outfile
unset grid
unset key
set offsets 0, 0, 0, 0
set view map
set pm3d map corners2color mean
set size ratio -1
# The same frame for every map: the cell from the spacer and the plate to the grid's end.
stats fields using 1:2 nooutput
set xrange [0:STATS_max_x]
set yrange [0:STATS_max_y]
set xlabel "x / d (from the spacer)"
set ylabel "z / d"
set multiplot layout 3,1 title sprintf("coarse-grained fields of batch %d (Gaussian kernel, averaged over y)", fields__batch)
set title "σ_{zz} / (m g d^{-2})"
set palette defined (0 '#ffffff', 1 '#fde725', 2 '#35b779', 3 '#31688e', 4 '#440154')
set cbrange [0:*]
splot fields using 1:2:3 with pm3d
set title "local σ_{xx} / σ_{zz} (blank: σ_{zz} < ρ g d)"
# White at 1, an isotropic stress: blue where the vertical stress dominates, red where not.
set palette defined (0 '#2166ac', 1 '#f7f7f7', 2 '#b2182b')
set cbrange [0:2]
splot fields using 1:2:4 with pm3d
set title "local σ_{yy} / σ_{zz}, the side walls' κ (blank: σ_{zz} < ρ g d)"
splot fields using 1:2:5 with pm3d
unset multiplot
