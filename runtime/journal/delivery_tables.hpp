// The transport's delivery state in a proxy's journal (docs/journal.md, "The transport's delivery
// state"): the `links` and `outgoing` tables, and what the transport told since they were last
// written. Internal to the journal: SqliteJournal writes it inside the transactions of its inputs.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/net/delivery_store.hpp>

namespace rapteam::journal {

class DeliveryTables {
 public:
  explicit DeliveryTables(const sqlite::Database& db);

  /// net::DeliveryStore::open, in a transaction of its own.
  net::DeliveryState open(std::uint64_t incarnation);
  /// The incarnation the transport last ran as (the `journal` table's row), if any.
  std::optional<std::uint64_t> incarnation() const;

  // Told by the transport; kept in memory until written.
  void sending(const RapId& peer, std::uint64_t seq, const Message& message);
  void delivering(const RapId& peer, std::uint64_t incarnation, std::uint64_t seq);
  void acknowledged(const RapId& peer, std::uint64_t seq);

  bool has_incoming() const { return !incoming_.empty(); }
  bool has_outgoing() const { return !outgoing_.empty(); }
  /// Writes, inside the caller's transaction, what was delivered and acknowledged.
  void write_incoming();
  /// Writes, inside the caller's transaction, the messages numbered (and what was acknowledged).
  void write_outgoing();

 private:
  void write_acks();

  const sqlite::Database& db_;
  std::unique_ptr<sqlite::Statement> deliver_, number_, store_, ack_, forget_;
  std::map<RapId, std::pair<std::uint64_t, std::uint64_t>> incoming_;  // incarnation, expected
  std::vector<std::tuple<RapId, std::uint64_t, Message>> outgoing_;
  std::map<RapId, std::uint64_t> acks_;
};

}  // namespace rapteam::journal
