// metrics.md M2 (UGAWG linear) on the unit square; `bench_mesher unit_square:linear`.
Include "unit_square.geo";
Field[1] = MathEvalAniso;
Field[1].M11 = "100";
Field[1].M12 = "0";
Field[1].M22 = "1 / (0.001 + 2 * (0.1 - 0.001) * abs(y - 0.5))^2";
Field[1].M13 = "0";
Field[1].M23 = "0";
Field[1].M33 = "1";
Include "bamg.geo";
