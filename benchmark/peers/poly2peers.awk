# Converts a Triangle .poly whose segments form one closed loop (no holes) into the domain
# files of the peers: awk -v format=freefem|gmsh -f poly2peers.awk DOMAIN.poly
#   freefem: arrays of the loop's vertices and segment labels, a border C(t=0,1;i) over them
#            oriented counterclockwise (FreeFem++ meshes left of a border), and nn, the number
#            of points per segment of a coarse first mesh (spacing about 0.05).
#   gmsh:    Point, Line, Curve Loop and Plane Surface 1 (Physical Surface 1: triangles only).
# Same vertices and segments as the mesher's input, so every mesher meshes the same polygon.
function fail(msg) { print FILENAME ": " msg > "/dev/stderr"; bad = 1; exit 1 }
{ sub(/#.*/, "") }
NF == 0 { next }
state == 0 { nv = $1; if ($2 != 2) fail("not two-dimensional"); nattr = $3; state = 1; next }
state == 1 { x[$1] = $2; y[$1] = $3; if (++seen == nv) state = 2; next }
state == 2 { ns = $1; state = ns > 0 ? 3 : 4; seen = 0; next }
state == 3 {
  if ($2 in next_of) fail("vertex " $2 " starts two segments: not one consistently oriented loop")
  next_of[$2] = $3; label[$2] = NF > 3 ? $4 : 1; if (first == "") first = $2
  if (++seen == ns) state = 4; next
}
state == 4 { if ($1 != 0) fail("holes are not supported"); state = 5; next }
END {
  if (bad) exit 1
  n = 0; v = first
  do { loop[n++] = v; if (!(v in next_of)) fail("open chain at vertex " v); v = next_of[v] } while (v != first && n <= ns)
  if (n != ns) fail("the segments are not one closed loop")
  area = 0
  for (i = 0; i < n; i++) { a = loop[i]; b = loop[(i + 1) % n]; area += x[a] * y[b] - x[b] * y[a] }
  if (area < 0) { # reverse: counterclockwise, labels follow their segments
    for (i = 0; i < n; i++) { r[i] = loop[n - 1 - i]; rl[i] = label[loop[(2 * n - 2 - i) % n]] }
    for (i = 0; i < n; i++) { loop[i] = r[i]; lab[i] = rl[i] }
  } else for (i = 0; i < n; i++) lab[i] = label[loop[i]]
  if (format == "freefem") {
    xs = ys = ls = ks = ""
    for (i = 0; i <= n; i++) { xs = xs (i ? ", " : "") x[loop[i % n]]; ys = ys (i ? ", " : "") y[loop[i % n]] }
    for (i = 0; i < n; i++) {
      a = loop[i]; b = loop[(i + 1) % n]
      k = int(sqrt((x[b] - x[a]) ^ 2 + (y[b] - y[a]) ^ 2) / 0.05) + 1
      ls = ls (i ? ", " : "") lab[i]; ks = ks (i ? ", " : "") k
    }
    print "// Generated from " FILENAME " by poly2peers.awk."
    print "real[int] xx = [" xs "];"
    print "real[int] yy = [" ys "];"
    print "int[int] lab = [" ls "];"
    print "int[int] nn = [" ks "];"
    print "border C(t = 0, 1; i) { x = xx[i] + t * (xx[i + 1] - xx[i]); y = yy[i] + t * (yy[i + 1] - yy[i]); label = lab[i]; }"
  } else if (format == "gmsh") {
    print "// Generated from " FILENAME " by poly2peers.awk."
    for (i = 0; i < n; i++) print "Point(" i + 1 ") = {" x[loop[i]] ", " y[loop[i]] ", 0};"
    for (i = 0; i < n; i++) print "Line(" i + 1 ") = {" i + 1 ", " (i + 1) % n + 1 "};"
    s = ""; for (i = 1; i <= n; i++) s = s (i > 1 ? ", " : "") i
    print "Curve Loop(1) = {" s "};"
    print "Plane Surface(1) = {1};"
    print "Physical Surface(1) = {1};"
  } else fail("format must be freefem or gmsh")
}
