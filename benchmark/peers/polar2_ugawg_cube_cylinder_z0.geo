// metrics.md M4 (UGAWG polar-2, h0 0.001) on the z = 0 section of the cube-cylinder;
// `bench_mesher ugawg_cube_cylinder_z0:polar2`. ht = 0.1 - 0.075 max(d, 0), d = 10 (0.6 - r),
// as in the FreeFem++ script.
Include "ugawg_cube_cylinder_z0.geo";
r = "sqrt(x^2 + y^2)";
hr = StrCat("(0.001 + 2 * (0.1 - 0.001) * abs(", r, " - 0.5))");
d = StrCat("(10 * (0.6 - ", r, "))");
ht = StrCat("(0.1 - 0.075 * (", d, " + abs(", d, ")) / 2)");
Field[1] = MathEvalAniso;
Field[1].M11 = StrCat("(x^2 / ", hr, "^2 + y^2 / ", ht, "^2) / (x^2 + y^2)");
Field[1].M12 = StrCat("x * y * (1 / ", hr, "^2 - 1 / ", ht, "^2) / (x^2 + y^2)");
Field[1].M22 = StrCat("(y^2 / ", hr, "^2 + x^2 / ", ht, "^2) / (x^2 + y^2)");
Field[1].M13 = "0";
Field[1].M23 = "0";
Field[1].M33 = "1";
Include "bamg.geo";
