# Side-view filmstrip of a walk from an ode-runner --record trajectory: the
# 13 links drawn as boxes (side outline) at regular times, each frame shifted
# right by `gap` metres and centred on the body. Output: polygons for gnuplot
# "with lines lc variable" (x, y, colour: 1 left legs and body, 2 right legs).
#   awk -v from=100 -v every=0.5 -v frames=8 -f filmstrip.awk walk.tsv
BEGIN {
  FS = "\t"; if (gap == "") gap = 0.75
  # half sizes (x, y) of each link in its own frame, m
  hx["body"] = 0.225; hy["body"] = 0.075
  hx["thigh"] = 0.025; hy["thigh"] = 0.075
  hx["shin"] = 0.025; hy["shin"] = 0.075
  hx["paw"] = 0.04; hy["paw"] = 0.025
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  t = $col["t_s"]
  k = (t - from) / every
  if (k < -1e-6 || k > frames - 1 + 1e-6 || (k - int(k + 0.5))^2 > 1e-6) next
  k = int(k + 0.5)
  shift = k * gap + $col["x_m"]   # the walk goes toward -x: draw -x to the right
  n = split("body FL_thigh FL_shin FL_paw RL_thigh RL_shin RL_paw FR_thigh FR_shin FR_paw RR_thigh RR_shin RR_paw", links, " ")
  for (j = n; j >= 1; j--) {       # right legs first, so the left side is drawn on top
    name = links[j]; kind = name; sub(/^.._/, "", kind)
    colour = (name ~ /^(FR|RR)_/) ? 2 : 1
    cx = $col[name "_x"]; cy = $col[name "_y"]
    w = $col[name "_qw"]; qx = $col[name "_qx"]; qy = $col[name "_qy"]; qz = $col[name "_qz"]
    ex = 1 - 2 * (qy * qy + qz * qz); ey = 2 * (qx * qy + w * qz)      # local x axis, world x/y
    fx = 2 * (qx * qy - w * qz);      fy = 1 - 2 * (qx * qx + qz * qz)  # local y axis
    a = hx[kind]; b = hy[kind]
    for (c = 0; c <= 4; c++) {
      sx = (c == 1 || c == 2) ? 1 : -1; sy = (c >= 2 && c <= 3) ? 1 : -1
      px = cx + sx * a * ex + sy * b * fx
      py = cy + sx * a * ey + sy * b * fy
      printf "%.5f\t%.5f\t%d\n", shift - px, py, colour
    }
    print ""
  }
}
