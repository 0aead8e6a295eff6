#!/bin/sh
# One row per pour of results/sensitivity/medium/*/batches.csv (the N = 10 000 sensitivity
# cases): kappa, kappa_fit and theta at the last batch and averaged over the last fifth of the
# batches (N = 8000-10 000 poured, whatever the batch size), how many batches came to rest, and
# whether the pour ran to its end (summary.json's "complete": 0 for one stopped by the watchdog).
#   sh results/sensitivity/medium_cases.sh > results/sensitivity/medium_cases.csv
# Folders are named POINT-NAME-sSEED; the columns are found by their headers, not by position,
# so that a batches.csv with more columns reads the same.
dir=$(dirname "$0")/medium
echo "point,name,seed,batches,N,at_rest,kappa,kappa_fit,theta_deg,kappa_tail,kappa_fit_tail,theta_deg_tail,tail_batches,complete"
for f in "$dir"/*/batches.csv; do
  case_name=$(basename "$(dirname "$f")")
  point=${case_name%%-*}
  rest=${case_name#*-}
  name=${rest%-s*}
  seed=${rest##*-s}
  complete=0
  grep -q '"complete": *true' "$(dirname "$f")/summary.json" 2>/dev/null && complete=1
  awk -F, -v point="$point" -v name="$name" -v seed="$seed" -v complete="$complete" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i
              if (!("kappa_fit" in col) || !("theta_deg" in col) || !("at_rest" in col)) {
                print FILENAME ": no kappa_fit, theta_deg or at_rest column" > "/dev/stderr"; exit 2 }
              next }
    { n++; N[n] = $col["N"]; k[n] = $col["kappa"]; kf[n] = $col["kappa_fit"]
      th[n] = $col["theta_deg"]; rested += $col["at_rest"] }
    END {
      if (n == 0) exit 0
      first = int(0.8 * n); if (first < 1) first = 1
      for (i = first; i <= n; i++) { m++; sk += k[i]; skf += kf[i]; sth += th[i] }
      printf "%s,%s,%s,%d,%d,%d,%.4f,%.4f,%.2f,%.4f,%.4f,%.2f,%d,%d\n", point, name, seed, n, N[n], rested,
             k[n], kf[n], th[n], sk / m, skf / m, sth / m, m, complete
    }' "$f" || exit $?
done
