# Side views of a pour at each snapshot batch (output.snapshot_every), drawn from one run's
# folder: side_NNNNN.png per batch beside the figure, which is the last batch; the PDF has a
# page per batch. Data: side/frames.gp and its frame files (campaign/side_view.hpp), the colour
# scale that of the largest pile for every frame, so that colours compare.
load figdir.'/common.gp'
load datadir.'/side/frames.gp'
# A canvas of the pile's own shape (the frame is drawn at one scale in x and z).
aspect = zmax * 1.05 / xmax
h = int(150 + 860 * aspect)
h = h < 420 ? 420 : (h > 1300 ? 1300 : h)
if (term eq 'pngcairo') { set terminal pngcairo enhanced color size 1100,h font 'Sans,12' linewidth 1.5 }
if (term eq 'pdfcairo') { set terminal pdfcairo enhanced color size 7,(7.0 * h / 1100) font 'Sans,9' linewidth 1.5 }
if (term eq 'svg') { set terminal svg enhanced size 1100,h font 'Sans,12' linewidth 1.5 }
set output outfile
unset label 99
load figdir.'/side_axes.gp'
if (term eq 'pdfcairo') {
  do for [k = 1:frames] { load figdir.'/side_frame.gp' }
} else {
  if (term ne 'svg') {
    stem = outfile[1:strlen(outfile) - 4]
    do for [k = 1:frames] {
      set output sprintf("%s_%05d.png", stem, batch(k))
      load figdir.'/side_frame.gp'
    }
  }
  set output outfile
  k = frames
  load figdir.'/side_frame.gp'
}
