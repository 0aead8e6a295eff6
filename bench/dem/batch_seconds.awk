# The wall seconds of each batch of a pour, from its log (what `hscell run` prints: a line
# "batch K: N = ..., t = ..., ... (S s, ETA ...)" per batch, S the seconds since the process
# started). A "resuming" line starts a new process, whose first batch counts from its start
# (the checkpoint's load included) and is flagged. A line "# paused S s in batch K" added to the
# log (anywhere, by whoever stopped the process for S seconds, e.g. with SIGSTOP) takes S off
# batch K. Prints batch,N,grains (the batch's),t,seconds,resumed as CSV.
#   awk -f bench/dem/batch_seconds.awk runs/x.log
BEGIN { OFS = ","; last = 0; resumed = 0; prev = 0; rows = 0 }
/^hscell: resuming / { last = 0; resumed = 1; next }
/^# paused [0-9.]+ s in batch [0-9]+/ { paused[$7] += $3; next }
/^batch [0-9]+: N = / {
  if (!match($0, /\(([0-9]+) s, ETA/)) next
  s = substr($0, RSTART + 1, RLENGTH - 1); sub(" s, ETA", "", s)
  b = $2; sub(":", "", b)
  n = $5; sub(",", "", n)
  t = $8; sub(",", "", t)
  ++rows; batch[rows] = b; line[rows] = n OFS n - prev OFS t; secs[rows] = s - last; flag[rows] = resumed
  last = s; resumed = 0; prev = n
}
END {
  print "batch,N,grains,t,seconds,resumed"
  for (r = 1; r <= rows; ++r) print batch[r], line[r], secs[r] - paused[batch[r]], flag[r]
}
