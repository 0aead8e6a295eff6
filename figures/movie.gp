# The side views of every snapshot batch as one animated GIF (gnuplot's own gif terminal,
# libgd: no encoder needed), 0.6 s a frame, the last held for 3 s; what each frame shows is
# side_frame.gp's.
load figdir.'/common.gp'
load datadir.'/side/frames.gp'
aspect = zmax * 1.05 / xmax
h = int(200 + 780 * aspect)
h = h < 400 ? 400 : (h > 1200 ? 1200 : h)
set terminal gif animate delay 60 loop 0 size 1000,h font 'Sans,11'
set output outfile
unset label 99
load figdir.'/side_axes.gp'
do for [k = 1:frames] { load figdir.'/side_frame.gp' }
k = frames
do for [r = 1:4] { load figdir.'/side_frame.gp' }
