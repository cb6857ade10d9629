// Balanced Latin squares (Williams designs) for counterbalancing the order of a within-subject
// study's conditions: every condition appears once in every row and equally often at every
// position, and every condition follows every other one equally often (first-order carry-over
// balance). For an even number of conditions n that takes n rows; for an odd n, 2n (each row and its
// reverse). E. J. Williams, "Experimental designs balanced for the estimation of residual effects
// of treatments", Australian Journal of Scientific Research A 2 (1949) 149-168.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tov {

/// The rows of the balanced Latin square of `n` conditions (0..n-1), n >= 1: n rows for even n,
/// 2n for odd n. Row r of the first n is (w_j + r) mod n with w = 0, 1, n-1, 2, n-2, ...
std::vector<std::vector<int>> balancedLatinSquare(int n);

/// The row of a `rows`-row square a participant gets: a stable 64-bit FNV-1a hash of the ID modulo
/// rows, so that the same ID always gets the same order on any machine.
int latinSquareRow(const std::string& participant, int rows);

/// FNV-1a, 64 bits, of `text`.
std::uint64_t fnv1a64(const std::string& text);

}  // namespace tov
