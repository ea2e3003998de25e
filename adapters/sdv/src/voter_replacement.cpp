// Voter replacement (AnalysisRequest -> each voter's latest votel), the part of `rapteam sdv`'s
// elapsed_us that is one pass over the votes (docs/sdv.md, "Voter replacement").
#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <rapteam/sdv/json_format.hpp>

#include "voter_hash.hpp"

namespace rapteam::sdv {

namespace {

// Which of the request's per-vote arrays run parallel to `votes` (and so move with them).
struct Parallel {
  bool points;
  bool ids;
  bool hashes;
};

Parallel parallel_arrays(const AnalysisRequest& request) {
  const std::size_t n = request.votes.size();
  return {request.points.size() == n, request.voter_ids.size() == n,
          request.voter_hashes.size() == n};
}

// Moves vote i into the kept slot `to` (a new voter's next slot, or the slot of the voter's
// earlier votel), with its position, number and hash where those are parallel.
void keep(AnalysisRequest& request, Parallel parallel, std::size_t to, std::size_t i) {
  request.votes[to] = std::move(request.votes[i]);
  if (parallel.hashes) {
    request.voter_hashes[to] = request.voter_hashes[i];
  }
  if (parallel.points) {
    request.points[to] = request.points[i];
  }
  if (parallel.ids) {
    request.voter_ids[to] = request.voter_ids[i];
  }
}

void finish(AnalysisRequest& request, Parallel parallel, std::size_t kept) {
  request.votes.resize(kept);
  if (parallel.hashes) {
    request.voter_hashes.resize(kept);
  }
  if (parallel.points) {
    request.points.resize(kept);
  }
  if (parallel.ids) {
    request.voter_ids.resize(kept);
  }
}

// The first vote whose number is not its index (the first repeat), or n: up to there every vote
// is a new voter in its own kept slot, and nothing moves. Eight numbers at a time.
std::size_t leading_new_voters(const std::uint32_t* ids, std::size_t n) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint32_t differ = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      differ |= ids[i + k] ^ static_cast<std::uint32_t>(i + k);
    }
    if (differ != 0) {
      break;
    }
  }
  while (i < n && ids[i] == i) {
    ++i;
  }
  return i;
}

// Voter replacement by number (the parser's voter_ids): voter v's kept slot is v itself, because
// voters are numbered in the order of their first appearance, which is the order of the kept
// slots. So a vote either is its voter's first (number == slots so far: it takes the next slot)
// or replaces slot `number` when its t is as large or larger. No table, one sequential read of
// 4 bytes per vote; the votes themselves are read only from the first repeat on. Returns false,
// having changed nothing, when the numbers are not such a numbering (a request built by hand).
bool replace_voters_numbered(AnalysisRequest& request) {
  const std::uint32_t* const ids = request.voter_ids.data();
  const std::size_t n = request.votes.size();
  const std::size_t first_repeat = leading_new_voters(ids, n);
  if (first_repeat == n) {
    return true;
  }
  // Checked before anything moves: each number is at most the count of voters seen before it.
  std::size_t voters = first_repeat;
  for (std::size_t i = first_repeat; i < n; ++i) {
    if (ids[i] > voters) {
      return false;
    }
    voters += ids[i] == voters ? 1 : 0;
  }
  const Parallel parallel = parallel_arrays(request);
  std::vector<Votel>& votes = request.votes;
  std::size_t kept = first_repeat;
  for (std::size_t i = first_repeat; i < n; ++i) {
    const std::uint32_t id = ids[i];
    if (id == kept) {
      keep(request, parallel, kept, i);  // kept < i: a repeat came before
      ++kept;
    } else if (votes[i].t >= votes[id].t) {
      keep(request, parallel, id, i);
    }
  }
  finish(request, parallel, kept);
  return true;
}

// The table of the common case (fewer than 2^24 votes): buckets of sixteen 32-bit entries, one
// cache line each, holding (8 bits of hash tag, 24 bits of kept index + 1); 0 is empty. A vote
// reads one line, compares all sixteen tags at once and takes the first empty entry, so the only
// branches that depend on the table's contents (a tag that matches, a full bucket) are rarely
// taken, whereas the single-entry linear probing this replaced branched on whether each probed
// entry was empty, an outcome that waits for the probe's cache miss (about a third of the probes
// at the end found an entry in use). Entries fill each bucket from the front
// and are never removed, so the first empty entry is the next free one, and a voter whose bucket
// was full is found in the next bucket that was not.
constexpr int kSlots = 16;
constexpr std::uint32_t kIndexMask = (std::uint32_t{1} << 24) - 1;
// Votes per bucket on average: with 16 entries, about 2.7 % of buckets overflow into the next.
constexpr std::size_t kVotesPerBucket = 10;

struct alignas(64) Bucket {
  std::uint32_t entry[kSlots];
};

struct Scan {
  unsigned match;  // bit j: entry j is occupied and carries the tag
  unsigned empty;  // bit j: entry j is empty
};

Scan scan(const Bucket& bucket, std::uint32_t tag) {
#if defined(__SSE2__)
  const auto* line = reinterpret_cast<const __m128i*>(bucket.entry);
  const __m128i tags = _mm_set1_epi32(static_cast<int>(tag));
  const __m128i high = _mm_set1_epi32(static_cast<int>(~kIndexMask));
  const __m128i zero = _mm_setzero_si128();
  const __m128i e[4] = {_mm_load_si128(line), _mm_load_si128(line + 1), _mm_load_si128(line + 2),
                        _mm_load_si128(line + 3)};
  const auto same = [&](__m128i v) { return _mm_cmpeq_epi32(_mm_and_si128(v, high), tags); };
  const auto none = [&](__m128i v) { return _mm_cmpeq_epi32(v, zero); };
  const __m128i same16 = _mm_packs_epi16(_mm_packs_epi32(same(e[0]), same(e[1])),
                                         _mm_packs_epi32(same(e[2]), same(e[3])));
  const __m128i none16 = _mm_packs_epi16(_mm_packs_epi32(none(e[0]), none(e[1])),
                                         _mm_packs_epi32(none(e[2]), none(e[3])));
  const auto empty = static_cast<unsigned>(_mm_movemask_epi8(none16));
  return {static_cast<unsigned>(_mm_movemask_epi8(same16)) & ~empty, empty};
#else
  Scan out{0, 0};
  for (int j = 0; j < kSlots; ++j) {
    const std::uint32_t e = bucket.entry[j];
    out.empty |= static_cast<unsigned>(e == 0) << j;
    out.match |= static_cast<unsigned>(e != 0 && (e & ~kIndexMask) == tag) << j;
  }
  return out;
#endif
}

void replace_voters_bucketed(AnalysisRequest& request) {
  std::vector<Votel>& votes = request.votes;
  const std::uint64_t* const hashes = request.voter_hashes.data();
  const Parallel parallel = parallel_arrays(request);
  const std::size_t n = votes.size();
  const std::size_t buckets = std::max<std::size_t>(1, (n + kVotesPerBucket - 1) / kVotesPerBucket);
  const std::unique_ptr<Bucket[]> table(new Bucket[buckets]());
  // The bucket from the low 32 bits (multiply-shift onto 0 .. buckets - 1), the tag from the top
  // 8: independent bits of the hash.
  const auto bucket_of = [buckets](std::uint64_t h) {
    return static_cast<std::size_t>(
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(h)) * buckets) >> 32);
  };
  // The buckets land anywhere in a table larger than the cache: the bucket of the vote kAhead
  // votes on is prefetched, so that the misses overlap.
  constexpr std::size_t kAhead = 16;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      __builtin_prefetch(&table[bucket_of(hashes[i + kAhead])], 1);
    }
    const std::uint64_t h = hashes[i];
    const auto tag = static_cast<std::uint32_t>(h >> 56) << 24;
    std::size_t b = bucket_of(h);
    std::size_t slot = n;  // n: a voter not seen before
    for (;;) {
      Bucket& bucket = table[b];
      auto [match, empty] = scan(bucket, tag);
      for (; match != 0 && slot == n; match &= match - 1) {
        const std::size_t index = (bucket.entry[std::countr_zero(match)] & kIndexMask) - 1;
        if (hashes[index] == h && votes[index].voter == votes[i].voter) {
          slot = index;
        }
      }
      if (slot != n) {
        break;
      }
      if (empty != 0) {
        bucket.entry[std::countr_zero(empty)] = tag | static_cast<std::uint32_t>(kept + 1);
        break;
      }
      b = b + 1 == buckets ? 0 : b + 1;
    }
    if (slot == n) {
      if (kept != i) {
        keep(request, parallel, kept, i);
      }
      ++kept;
    } else if (votes[i].t >= votes[slot].t) {
      keep(request, parallel, slot, i);
    }
  }
  finish(request, parallel, kept);
}

// 2^24 votes or more (beyond the 96 MiB input limit of the command, but possible for a request
// built by hand): open addressing with 64-bit entries (32 bits of tag, 32 of kept index + 1), at
// most two thirds full, the first probe of the vote 16 places ahead prefetched.
void replace_voters_wide(AnalysisRequest& request) {
  constexpr std::uint64_t kWideIndexMask = (std::uint64_t{1} << 32) - 1;
  std::vector<Votel>& votes = request.votes;
  const std::uint64_t* const hashes = request.voter_hashes.data();
  const Parallel parallel = parallel_arrays(request);
  const std::size_t n = votes.size();
  const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(n + n / 2, 16));
  const std::unique_ptr<std::uint64_t[]> table(new std::uint64_t[capacity]());
  const std::size_t mask = capacity - 1;
  constexpr std::size_t kAhead = 16;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) {
      __builtin_prefetch(&table[hashes[i + kAhead] & mask], 1);
    }
    const std::uint64_t h = hashes[i];
    const std::uint64_t tag = (h >> 32) << 32;
    std::size_t slot = n;
    for (std::size_t at = h & mask;; at = (at + 1) & mask) {
      const std::uint64_t entry = table[at];
      if (entry == 0) {
        table[at] = tag | (kept + 1);
        break;
      }
      const std::size_t index = static_cast<std::size_t>(entry & kWideIndexMask) - 1;
      if ((entry & ~kWideIndexMask) == tag && hashes[index] == h &&
          votes[index].voter == votes[i].voter) {
        slot = index;
        break;
      }
    }
    if (slot == n) {
      if (kept != i) {
        keep(request, parallel, kept, i);
      }
      ++kept;
    } else if (votes[i].t >= votes[slot].t) {
      keep(request, parallel, slot, i);
    }
  }
  finish(request, parallel, kept);
}

}  // namespace

void replace_voters(AnalysisRequest& request) {
  const std::size_t n = request.votes.size();
  if (request.voter_ids.size() == n && replace_voters_numbered(request)) {
    return;
  }
  // By name: a request without (usable) voter numbers. Numbers that were given but wrong are
  // replaced by the right ones afterwards.
  const bool numbered = request.voter_ids.size() == n;
  request.voter_ids.clear();
  std::vector<std::uint64_t>& hashes = request.voter_hashes;
  if (hashes.size() != n) {
    hashes.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      hashes[i] = detail::name_hash(request.votes[i].voter);
    }
  }
  if (n < kIndexMask) {
    replace_voters_bucketed(request);
  } else {
    replace_voters_wide(request);
  }
  if (numbered) {
    request.voter_ids.resize(request.votes.size());
    std::iota(request.voter_ids.begin(), request.voter_ids.end(), std::uint32_t{0});
  }
}

}  // namespace rapteam::sdv
