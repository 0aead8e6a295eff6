# The frame and colour scale every side view shares (side.gp, movie.gp): one scale in x and z
# over the largest pile, the pressure colours of frames.gp's pmax.
set datafile separator whitespace
unset grid
unset key
set offsets 0, 0, 0, 0
set size ratio -1
set xrange [0:xmax]
set yrange [0:zmax * 1.05]
set xlabel "x / d (from the spacer)"
set ylabel "z / d"
set cblabel "p / (m g d^{-2})"
set cbrange [0:pmax]
set palette defined (0 '#fde725', 1 '#35b779', 2 '#31688e', 3 '#440154')
