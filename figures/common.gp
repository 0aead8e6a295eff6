# Shared by every figure script. The driver (hscell plot / hscell campaign) passes:
#   datadir  the campaign group folder (results.csv, curves.csv, fits/, models/)
#   figdir   this folder
#   term     pngcairo | pdfcairo | svg | png
#   outfile  the file to write
#   fam      (figures with one curve per parameter value) the values, e.g. "0.1 0.3 0.5"
#   <stem>__<key>, <stem>__p_<param>, <stem>__e_<param>: numbers from the fit JSONs it reads
#   single_seed  1 when every point comes from one seed: its error bars are zero, said on the figure
# Run by hand:  gnuplot -e "datadir='runs/study-quick/base'; figdir='figures'; term='pngcairo'; outfile='f.png'" figures/fig03.gp
if (!exists("term")) term = 'pngcairo'
if (!exists("outfile")) outfile = 'figure.png'
if (!exists("datadir")) datadir = '.'
set encoding utf8
if (term eq 'pdfcairo') {
  set terminal pdfcairo enhanced color size 5in,3.5in font 'Sans,9' linewidth 1.5
} else {
  if (term eq 'pngcairo') {
    set terminal pngcairo enhanced color size 900,630 font 'Sans,12' linewidth 1.5
  } else {
    if (term eq 'svg') {
      set terminal svg enhanced size 900,630 font 'Sans,12' linewidth 1.5
    } else {
      set terminal png size 900,630
    }
  }
}
set output outfile
set datafile separator comma
set datafile missing 'nan'
set grid lc rgb '#dddddd'
# Keys go below the plot, never over a data point (a key inside covered points and curves).
set key below nobox samplen 2 spacing 1.1 height 1
# Points at the ends of an autoscaled axis sit inside the frame, not on it.
set offsets graph 0.03, graph 0.03, 0, 0
set border lw 1
set pointsize 1.3
set errorbars small

if (exists("single_seed") && single_seed) \
  set label 99 "one seed per point: no error bars" at screen 0.01, screen 0.985 left font ",9" tc rgb '#666666'

# What a fit's key says of its quality (the numbers of its JSON, <stem>__chi2 etc.). With the
# y errors given, chi2/dof more than 3 standard deviations (sqrt(2/dof)) above 1 is a poor fit,
# said on the figure; with errors taken from the scatter (errors_scaled) chi2/dof is 1 by
# construction and is not printed as if it tested anything.
chi2_dof(stem) = value(stem.'__dof') > 0 ? value(stem.'__chi2') / value(stem.'__dof') : NaN
poor_fit(stem) = !value(stem.'__errors_scaled') && chi2_dof(stem) > 1 + 3 * sqrt(2.0 / value(stem.'__dof'))
fit_quality(stem) = value(stem.'__errors_scaled') ? "errors from the scatter" : \
  (poor_fit(stem) ? sprintf("POOR FIT: χ^2/dof = %.3g", chi2_dof(stem)) : sprintf("χ^2/dof = %.2g", chi2_dof(stem)))

results = datadir.'/results.csv'
curves = datadir.'/curves.csv'

# The study's symbols, in the order of its captions: square, circle, up and down triangles,
# plus, star, asterisk (open, as in the study).
sym(i) = word("4 6 8 10 1 3 2 12 14", ((i - 1) % 9) + 1) + 0
hue(i) = word("#0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #000000 #f0e442 #999999", ((i - 1) % 9) + 1)
near(a, b) = abs(a - b) <= 1e-9 * (abs(b) > 1 ? abs(b) : 1)
# Row filter: the y column where column `key` equals v, else undefined (not drawn).
pick(key, v, y) = near(column(key), v) ? column(y) : NaN
if (!exists("fam")) fam = ''
nfam = words(fam)
