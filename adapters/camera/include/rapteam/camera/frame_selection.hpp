// Choosing one camera frame for many requests: the lattice-based approximation algorithms of
// seed 002 (Algorithm 1, exhaustive lattice search; Algorithm 2, the branch-and-bound-like layer
// search), with the guarantee of Theorem 1.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <rapteam/camera/lattice.hpp>
#include <rapteam/camera/problem.hpp>

namespace rapteam::camera {

enum class Algorithm {
  exhaustive_lattice,  // Algorithm 1: evaluate every lattice frame
  branch_and_bound,    // Algorithm 2: layers top-down, skipping frames Corollary 1 rules out
};

/// How s(c) is computed at the lattice frames. Both give the same values up to rounding.
enum class Evaluation {
  raster,  // a whole layer at once, from the requests' boundaries (fast; see docs)
  clip,    // per frame, per request: bounding-box reject, else clip the polygon (the naive way)
};

/// Which frames Algorithm 2 skips once a frame c fails the test of Corollary 1 (eq. 20).
enum class Pruning {
  /// Exactly the lattice frames contained in c (the pyramid of eq. 21), in every lower layer.
  /// Sound: the result is always the lattice optimum, so Theorem 1 holds.
  contained_frames,
  /// contained_frames, and also Lemma 1's bound itself: a frame inside an evaluated frame b is
  /// skipped while s(b) z_b / z, the most it can score, is below the best found. Sound for the
  /// same reason, and much sharper near the top of the lattice (the default).
  containment_bounds,
  /// Lemma 3 as printed: the nine neighbours one layer down, and theirs in turn. Those
  /// neighbours are NOT all inside c (with d = 3 dz a frame one layer down and one lattice step
  /// over sticks out of c), so this can skip the optimum and break Theorem 1. Kept only to
  /// reproduce that analysis (docs/frame-selection.md); never use it to point a camera.
  paper_lemma3_unsound,
};

/// Most threads a FrameSelector starts (SearchOptions::threads, `rapteam frame --threads`, a
/// director's `threads`): more than a search can use, few enough that starting them all is
/// possible on an ordinary machine.
inline constexpr unsigned kMaxSearchThreads = 256;

struct SearchOptions {
  double epsilon = 0.1;  // approximation bound; the seed's field deployments used 0.1
  Algorithm algorithm = Algorithm::branch_and_bound;
  Evaluation evaluation = Evaluation::raster;
  Pruning pruning = Pruning::containment_bounds;
  /// Algorithm 2 with Pruning::containment_bounds on a large lattice (2^17 frames or more, and
  /// 4 epsilon <= 0.5): first search a lattice for 4 epsilon (about 64 times fewer frames), and
  /// start the pruning from the best of this lattice's frames around that search's answer. The
  /// answer is the same lattice optimum either way (that start is the value of one of its frames);
  /// only fewer frames are evaluated. false is the search as before (issue 16's baseline).
  bool coarse_start = true;
  /// Threads to use, the caller's included; 0 = hardware concurrency. At most kMaxSearchThreads.
  unsigned threads = 0;
  LatticeLimits limits;
  /// A frame expected to be good, such as the previous period's. Algorithm 2 starts with its
  /// exact s as the best known value (the paper starts from "an arbitrary feasible frame"), so
  /// that pruning starts at the top layer. The answer is the lattice optimum as without a hint,
  /// or the hint itself if it is better (it need not be a lattice frame). Moved into the camera's
  /// ranges if outside them.
  std::optional<Frame> hint;
};

struct SearchResult {
  Frame frame;                  // within the camera's ranges
  double satisfaction = 0;      // s(frame) of eq. (4), computed exactly for this frame
  std::uint64_t evaluated = 0;  // lattice frames whose s(c) was computed
  std::uint64_t lattice_points = 0;
  std::uint64_t layers_evaluated = 0;  // zoom layers with at least one frame evaluated
  /// Frames evaluated by SearchOptions::coarse_start (on the coarser lattices, and this lattice's
  /// frames around their answer); not in `evaluated`.
  std::uint64_t coarse_evaluated = 0;
  /// Theorem 1 for this lattice: satisfaction >= (1 - guaranteed_bound) s(c) for every frame c
  /// with c.z <= guaranteed_zmax (see Lattice). With Pruning::contained_frames, also
  /// satisfaction >= every lattice frame's s(c), up to rounding.
  double guaranteed_bound = 0;
  double guaranteed_zmax = 0;
};

/// Searches a problem, keeping its worker threads and buffers between calls (a camera director
/// asks once per period). Not thread-safe: one search at a time per selector.
class FrameSelector {
 public:
  /// Starts the search threads. Throws InputError when options.threads exceeds
  /// kMaxSearchThreads, and std::system_error when the system cannot start them (none is left
  /// running).
  explicit FrameSelector(SearchOptions options = {});
  ~FrameSelector();
  FrameSelector(const FrameSelector&) = delete;
  FrameSelector& operator=(const FrameSelector&) = delete;

  const SearchOptions& options() const { return options_; }
  /// Replaces SearchOptions::hint for later searches (a camera director's previous frame).
  void set_hint(std::optional<Frame> hint) { options_.hint = hint; }

  /// The best lattice frame for `problem` (ties: the first in search order, which is layers from
  /// the largest frame size down, then x, then y). With no requests, every frame scores 0 and
  /// the answer is the widest frame at the centre, [w/2, h/2, zmax], with nothing evaluated.
  /// Throws InputError when check_problem(problem) fails, epsilon is outside (0, 1), or the
  /// lattice exceeds options().limits.
  SearchResult select(const Problem& problem);

 private:
  struct Workspace;
  SearchOptions options_;
  std::unique_ptr<Workspace> workspace_;
};

/// s(c) of every frame in one layer of `lattice` (built for problem.camera; the layer is an index
/// into lattice.zs()), computed the way the
/// search does (Evaluation::raster): entry p * ys().size() + q is the frame centred at
/// (xs()[p], ys()[q]). For heat maps, and to check the fast evaluation against satisfaction().
std::vector<double> layer_satisfaction(const Problem& problem, const Lattice& lattice,
                                       std::size_t layer);

/// One-off search; see FrameSelector::select.
SearchResult select_frame(const Problem& problem, const SearchOptions& options = {});

}  // namespace rapteam::camera
