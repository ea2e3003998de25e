#include "delivery_tables.hpp"

#include <string>

#include <rapteam/journal/journal.hpp>

#include "event_codec.hpp"
#include "schema.hpp"

namespace rapteam::journal {

DeliveryTables::DeliveryTables(const sqlite::Database& db) : db_(db) {
  deliver_ = std::make_unique<sqlite::Statement>(
      db,
      "INSERT INTO links (peer, incarnation, expected) VALUES (?1, ?2, ?3) "
      "ON CONFLICT (peer) DO UPDATE SET incarnation = excluded.incarnation, "
      "expected = excluded.expected");
  number_ = std::make_unique<sqlite::Statement>(
      db,
      "INSERT INTO links (peer, next_seq) VALUES (?1, ?2) "
      "ON CONFLICT (peer) DO UPDATE SET next_seq = MAX(next_seq, excluded.next_seq)");
  store_ = std::make_unique<sqlite::Statement>(
      db, "INSERT OR REPLACE INTO outgoing (peer, seq, message) VALUES (?1, ?2, ?3)");
  ack_ = std::make_unique<sqlite::Statement>(
      db, "UPDATE links SET acked = MAX(acked, ?2) WHERE peer = ?1");
  forget_ =
      std::make_unique<sqlite::Statement>(db, "DELETE FROM outgoing WHERE peer = ?1 AND seq <= ?2");
}

std::optional<std::uint64_t> DeliveryTables::incarnation() const {
  const std::string text = meta(db_, "incarnation");
  if (text.empty()) {
    return std::nullopt;
  }
  return std::stoull(text);
}

net::DeliveryState DeliveryTables::open(std::uint64_t incarnation) {
  incoming_.clear();
  outgoing_.clear();
  acks_.clear();
  {
    sqlite::Transaction t(db_);
    const auto stored = this->incarnation();
    if (stored && *stored != incarnation) {
      // Another run's numbers: its peers will take this run for a restart and number afresh.
      db_.exec("DELETE FROM outgoing; UPDATE links SET next_seq = 1, acked = 0");
    }
    sqlite::Statement put(db_, "INSERT OR REPLACE INTO journal (key, value) VALUES (?1, ?2)");
    put.bind(1, "incarnation").bind(2, std::to_string(incarnation)).run();
    t.commit();
  }
  net::DeliveryState out;
  std::map<RapId, std::size_t> index;
  sqlite::Statement links(db_,
                          "SELECT peer, next_seq, incarnation, expected FROM links "
                          "ORDER BY peer");
  while (links.step()) {
    net::DeliveryState::Link link;
    link.peer = links.column_text(0);
    link.next_seq = static_cast<std::uint64_t>(links.column_int(1));
    link.incarnation = static_cast<std::uint64_t>(links.column_int(2));
    link.expected = static_cast<std::uint64_t>(links.column_int(3));
    index[link.peer] = out.links.size();
    out.links.push_back(std::move(link));
  }
  links.reset();
  sqlite::Statement rows(db_, "SELECT peer, seq, message FROM outgoing ORDER BY peer, seq");
  while (rows.step()) {
    auto it = index.find(rows.column_text(0));
    if (it == index.end()) {
      continue;
    }
    std::vector<Message> m = decode_messages(rows.column_text(2));
    if (m.size() == 1) {
      out.links[it->second].unacked.emplace_back(static_cast<std::uint64_t>(rows.column_int(1)),
                                                 std::move(m.front()));
    }
  }
  rows.reset();
  // What the proxy last heard of each peer's liveness, from its inputs: a peer it believes failed
  // is reported Back by the transport when heard again (without this the new transport, which
  // believes everyone alive, would never say so).
  std::map<RapId, bool> failed;
  sqlite::Statement liveness(db_,
                             "SELECT kind, payload FROM events "
                             "WHERE kind IN ('peer-failed', 'peer-back') ORDER BY seq");
  while (liveness.step()) {
    const proxy::Event e = decode_event(liveness.column_text(0), 0, liveness.column_text(1));
    failed[e.peer] = e.kind == proxy::Event::Kind::PeerFailed;
  }
  liveness.reset();
  for (const auto& [peer, is_failed] : failed) {
    auto it = index.find(peer);
    if (it == index.end()) {
      index[peer] = out.links.size();
      out.links.push_back(net::DeliveryState::Link{peer, 1, {}, 0, 1, is_failed});
    } else {
      out.links[it->second].failed = is_failed;
    }
  }
  return out;
}

void DeliveryTables::sending(const RapId& peer, std::uint64_t seq, const Message& message) {
  outgoing_.emplace_back(peer, seq, message);
}

void DeliveryTables::delivering(const RapId& peer, std::uint64_t incarnation, std::uint64_t seq) {
  incoming_[peer] = {incarnation, seq + 1};
}

void DeliveryTables::acknowledged(const RapId& peer, std::uint64_t seq) {
  std::uint64_t& ack = acks_[peer];
  ack = std::max(ack, seq);
}

void DeliveryTables::write_incoming() {
  for (const auto& [peer, state] : incoming_) {
    deliver_->bind(1, peer).bind(2, state.first).bind(3, state.second).run();
  }
  incoming_.clear();
  write_acks();
}

void DeliveryTables::write_outgoing() {
  std::map<RapId, std::uint64_t> next;
  for (const auto& [peer, seq, message] : outgoing_) {
    store_->bind(1, peer).bind(2, seq).bind(3, encode_messages({message})).run();
    std::uint64_t& n = next[peer];
    n = std::max(n, seq + 1);
  }
  for (const auto& [peer, n] : next) {
    number_->bind(1, peer).bind(2, n).run();
  }
  outgoing_.clear();
  write_acks();
}

void DeliveryTables::write_acks() {
  for (const auto& [peer, seq] : acks_) {
    ack_->bind(1, peer).bind(2, seq).run();
    forget_->bind(1, peer).bind(2, seq).run();
  }
  acks_.clear();
}

}  // namespace rapteam::journal
