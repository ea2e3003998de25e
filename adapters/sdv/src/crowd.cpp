#include <stdexcept>

#include <rapteam/sdv/crowd.hpp>

namespace rapteam::sdv {

Crowd::Crowd(std::string name, CrowdOptions options, SdvStore* store)
    : name_(std::move(name)),
      options_(options),
      store_(store),
      board_(store ? store->load_leadership(name_, options_.leadership)
                   : LeadershipBoard(options_.leadership)) {
  validate(options_.session.grid);
  validate(options_.session.consensus);
  if (options_.store_batch == 0) {
    options_.store_batch = 1;
  }
  if (store_) {
    store_->abandon_open_images(name_);
  }
}

VotingSession& Crowd::open(double now, double duration) {
  if (session_) {
    throw std::logic_error("crowd '" + name_ + "' already has an open voting period");
  }
  auto session = std::make_unique<VotingSession>(options_.session, now, duration);
  if (store_) {
    image_ = store_->open_image(name_, options_.session, now, duration);
  }
  written_ = 0;
  session_ = std::move(session);
  return *session_;
}

const Votel& Crowd::cast(std::string_view voter, Point at, double now,
                         std::optional<Covariance> covariance) {
  if (!session_) {
    throw VotingClosed("crowd '" + name_ + "' has no open voting period");
  }
  const Votel& votel = session_->cast(voter, at, now, covariance);
  if (store_ && session_->votels().size() - written_ >= options_.store_batch) {
    flush();
  }
  return votel;
}

void Crowd::flush() {
  if (!store_ || !session_) {
    return;
  }
  const std::vector<Votel>& all = session_->votels();
  store_->record_votels(image_, std::span<const Votel>(all).subspan(written_));
  written_ = all.size();
}

ImageOutcome Crowd::close(double now) {
  if (!session_) {
    throw VotingClosed("crowd '" + name_ + "' has no open voting period");
  }
  flush();
  ImageOutcome outcome = session_->close(now);
  // The board and the store move together: if the store refuses, the board is rebuilt from it
  // so that memory never runs ahead of what a restart would see.
  board_.record(outcome);
  if (store_) {
    try {
      store_->close_image(image_, name_, outcome, board_);
    } catch (...) {
      board_ = store_->load_leadership(name_, options_.leadership);
      session_.reset();
      throw;
    }
  }
  session_.reset();
  return outcome;
}

void Crowd::abandon() {
  if (!session_) {
    return;
  }
  // The period is gone from memory before the store is touched, so that a store failure leaves
  // no half-abandoned period behind (the image stays open in the file and is marked abandoned
  // when a crowd is next constructed on it).
  const std::unique_ptr<VotingSession> session = std::move(session_);
  if (store_) {
    // Its votels stay in the store with the image, so the record explains itself later.
    const std::vector<Votel>& all = session->votels();
    store_->record_votels(image_, std::span<const Votel>(all).subspan(written_));
    store_->abandon_open_images(name_);
  }
}

}  // namespace rapteam::sdv
