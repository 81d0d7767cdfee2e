// Independent evidence for the tests: the sites nearest to p, each measuring with its own
// metric, by exact comparison of d_v(p)^2 over all sites (ascending indices; several on a tie).
#ifndef AVD_TEST_BRUTE_FORCE_H
#define AVD_TEST_BRUTE_FORCE_H

#include <cstddef>
#include <vector>

template <class Site, class Point>
std::vector<std::size_t> brute_force_owners(const std::vector<Site>& s, const Point& p) {
  std::vector<std::size_t> best{0};
  auto d = s[0].squared_distance(p);
  for (std::size_t i = 1; i < s.size(); ++i) {
    const auto e = s[i].squared_distance(p);
    if (e < d) { d = e; best = {i}; }
    else if (e == d) best.push_back(i);
  }
  return best;
}

#endif
