# Checks bearing_load_margin.csv against static_loads.csv of the same run (both in the run's
# output units): load = |(load x, load y)|, utilisation = load / capacity, margin = 1 -
# utilisation, capacity as given (`caps`: comma-separated, in the output unit), to 1e-12.
# usage: awk -F, -v caps=250,200 -f check_margins.awk static_loads.csv bearing_load_margin.csv
function near(a, b) { d = a - b; if (d < 0) d = -d; s = a < 0 ? -a : a; t = b < 0 ? -b : b; if (t > s) s = t
                      return d <= 1e-12 * (s > 1e-300 ? s : 1e-300) }
function fail(msg) { print "check_margins: " msg > "/dev/stderr"; bad = 1 }
NR == FNR { if (FNR > 1) { lx[$1] = $3; ly[$1] = $4; order[++n] = $1 }; next }
FNR == 1 { if ($1 != "bearing" || $3 !~ /^load \[/ || $4 !~ /^capacity \[/ || $5 != "utilisation [-]" || $6 != "margin [-]")
             fail("unexpected header: " $0); next }
{
  rows++
  if ($1 != order[rows]) fail("row " rows ": bearing " $1 ", static_loads has " order[rows])
  ncap = split(caps, c, ",")
  cap = ncap == 1 ? c[1] : c[rows]
  load = sqrt(lx[$1] * lx[$1] + ly[$1] * ly[$1])
  if (!near($3, load)) fail($1 ": load " $3 " != |static load| " load)
  if (!near($4, cap)) fail($1 ": capacity " $4 " != " cap)
  if (!near($5, load / cap)) fail($1 ": utilisation " $5 " != " load / cap)
  if (!near($6, 1 - load / cap)) fail($1 ": margin " $6 " != " 1 - load / cap)
  printf "  %s: load %.17g, capacity %s, utilisation %.17g (static_loads: %.17g)\n", $1, $3, $4, $5, load / cap
}
END { if (rows != n || n == 0) fail(rows " margin rows for " n " bearings"); exit bad }
