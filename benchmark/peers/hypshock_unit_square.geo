// metrics.md M5 (hyperbolic shock, delta 0.6, h 0.1) on the unit square;
// `bench_mesher unit_square:hypshock`. The metric is spelled out from named sub-expressions.
Include "unit_square.geo";
s = "((1 - tanh((2 * x - sin(5 * y)) / 0.6)^2) / 0.6)";
g1 = StrCat("(2 * ", s, " + 3 * x^2 + y^2)");
g2 = StrCat("(-5 * ", s, " * cos(5 * y) + 2 * x * y)");
k = StrCat("(1 - 1 / (", g1, "^2 + ", g2, "^2))");
Field[1] = MathEvalAniso;
Field[1].M11 = StrCat("100 * (1 + ", k, " * ", g1, "^2)");
Field[1].M12 = StrCat("100 * ", k, " * ", g1, " * ", g2);
Field[1].M22 = StrCat("100 * (1 + ", k, " * ", g2, "^2)");
Field[1].M13 = "0";
Field[1].M23 = "0";
Field[1].M33 = "1";
Include "bamg.geo";
