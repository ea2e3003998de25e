// One bit per lattice centre of a layer: rows are lattice x indices, bits within a row lattice y
// indices (so bit order is the search's lexicographic order).
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rapteam::camera::detail {

class NodeMask {
 public:
  NodeMask() = default;
  NodeMask(std::size_t rows, std::size_t columns)
      : rows_(rows), columns_(columns), words_((columns + 63) / 64), bits_(rows * words_, 0) {}

  std::size_t rows() const { return rows_; }
  std::size_t columns() const { return columns_; }
  bool test(std::size_t p, std::size_t q) const {
    return (bits_[p * words_ + q / 64] >> (q % 64)) & 1U;
  }
  void set(std::size_t p, std::size_t q) {
    bits_[p * words_ + q / 64] |= std::uint64_t{1} << (q % 64);
  }
  void clear() { std::fill(bits_.begin(), bits_.end(), 0); }
  /// Sets every real bit.
  void fill() {
    for (std::size_t p = 0; p < rows_; ++p) {
      std::fill(row(p), row(p) + words_, ~std::uint64_t{0});
      row(p)[words_ - 1] &= last_word_mask();
    }
  }
  /// True when every bit set here is set in `other` (same shape).
  bool subset_of(const NodeMask& other) const {
    for (std::size_t i = 0; i < bits_.size(); ++i) {
      if ((bits_[i] & ~other.bits_[i]) != 0) {
        return false;
      }
    }
    return true;
  }
  bool row_empty(std::size_t p) const {
    const auto* w = &bits_[p * words_];
    return std::all_of(w, w + words_, [](std::uint64_t x) { return x == 0; });
  }
  std::uint64_t* row(std::size_t p) { return &bits_[p * words_]; }
  const std::uint64_t* row(std::size_t p) const { return &bits_[p * words_]; }
  std::size_t words() const { return words_; }
  /// Bits of the last word that are real columns.
  std::uint64_t last_word_mask() const {
    const std::size_t used = columns_ - (words_ - 1) * 64;
    return used == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << used) - 1;
  }

  /// Rows [p0, p1] |= other's.
  void or_rows(const NodeMask& other, std::size_t p0, std::size_t p1) {
    for (std::size_t i = p0 * words_; i < (p1 + 1) * words_; ++i) {
      bits_[i] |= other.bits_[i];
    }
  }
  /// Each set bit spreads to the bits within `r` columns of it, in rows [p0, p1].
  void dilate_columns(std::size_t r, std::size_t p0, std::size_t p1) {
    for (std::size_t step = 0; step < r; ++step) {
      for (std::size_t p = p0; p <= p1; ++p) {
        std::uint64_t* w = row(p);
        std::uint64_t carry_up = 0;  // bit shifted in from the word below
        for (std::size_t i = 0; i < words_; ++i) {
          const std::uint64_t x = w[i];
          const std::uint64_t from_above = i + 1 < words_ ? w[i + 1] << 63 : 0;
          w[i] = x | (x << 1) | carry_up | (x >> 1) | from_above;
          carry_up = x >> 63;
        }
        w[words_ - 1] &= last_word_mask();
      }
    }
  }
  /// Each set row spreads to the rows within `r` of it; rows [p0, p1] hold every set bit, and the
  /// range grows by r on each side (clamped), returned through p0 and p1. In place, one row step
  /// at a time (Algorithm 2's pyramids grow by about one row per layer, so r is almost always 1):
  /// row p becomes the OR of the old rows p - 1, p and p + 1, with the old row p - 1 kept in
  /// `tmp`; rows with nothing around them are skipped.
  void dilate_rows(std::size_t r, std::size_t& p0, std::size_t& p1,
                   std::vector<std::uint64_t>& tmp) {
    tmp.resize(2 * words_);
    std::uint64_t* previous = tmp.data();  // old row p - 1
    std::uint64_t* current = previous + words_;
    for (std::size_t step = 0; step < r; ++step) {
      const std::size_t lo = p0 > 0 ? p0 - 1 : 0;
      const std::size_t hi = std::min(rows_ - 1, p1 + 1);
      bool previous_empty = true;
      for (std::size_t p = lo; p <= hi; ++p) {
        std::uint64_t* w = row(p);
        const bool empty = row_empty(p);
        const bool next_empty = p + 1 > hi || row_empty(p + 1);
        if (empty && previous_empty && next_empty) {
          continue;  // stays empty; it is the next row's empty "previous"
        }
        if (!empty) {
          std::copy(w, w + words_, current);
        }
        if (!previous_empty) {
          for (std::size_t i = 0; i < words_; ++i) {
            w[i] |= previous[i];
          }
        }
        if (!next_empty) {
          const std::uint64_t* next = row(p + 1);
          for (std::size_t i = 0; i < words_; ++i) {
            w[i] |= next[i];
          }
        }
        if (!empty) {
          std::swap(previous, current);
        }
        previous_empty = empty;
      }
      p0 = lo;
      p1 = hi;
    }
  }
  /// First and last set bit of a non-empty row.
  std::size_t first_set(std::size_t p) const {
    for (std::size_t i = 0; i < words_; ++i) {
      if (const std::uint64_t w = bits_[p * words_ + i]) {
        return i * 64 + static_cast<std::size_t>(std::countr_zero(w));
      }
    }
    return columns_;
  }
  std::size_t last_set(std::size_t p) const {
    for (std::size_t i = words_; i-- > 0;) {
      if (const std::uint64_t w = bits_[p * words_ + i]) {
        return i * 64 + 63 - static_cast<std::size_t>(std::countl_zero(w));
      }
    }
    return 0;
  }
  std::size_t count_row(std::size_t p) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < words_; ++i) {
      n += static_cast<std::size_t>(std::popcount(bits_[p * words_ + i]));
    }
    return n;
  }

 private:
  std::size_t rows_ = 0, columns_ = 0, words_ = 0;
  std::vector<std::uint64_t> bits_;
};

}  // namespace rapteam::camera::detail
