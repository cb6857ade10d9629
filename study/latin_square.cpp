#include "study/latin_square.hpp"

#include <stdexcept>

namespace tov {

std::vector<std::vector<int>> balancedLatinSquare(int n) {
  if (n < 1) throw std::invalid_argument("a Latin square needs at least one condition");
  // The first row, 0, 1, n-1, 2, n-2, ...: its successive differences are distinct modulo n (for
  // even n), so that over the n shifts every ordered pair is adjacent exactly once.
  std::vector<int> first;
  for (int j = 0; j < n; ++j) first.push_back(j == 0 ? 0 : j % 2 == 1 ? (j + 1) / 2 : n - j / 2);
  std::vector<std::vector<int>> rows;
  for (int r = 0; r < n; ++r) {
    std::vector<int> row;
    for (int c : first) row.push_back((c + r) % n);
    rows.push_back(row);
  }
  if (n % 2 == 1)  // odd n: the reverses balance the carry-over
    for (std::size_t r = 0; r < static_cast<std::size_t>(n); ++r) rows.emplace_back(rows[r].rbegin(), rows[r].rend());
  return rows;
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

int latinSquareRow(const std::string& participant, int rows) {
  if (rows < 1) throw std::invalid_argument("a Latin square has at least one row");
  return static_cast<int>(fnv1a64(participant) % static_cast<std::uint64_t>(rows));
}

}  // namespace tov
