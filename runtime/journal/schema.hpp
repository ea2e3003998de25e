// The journal's schema and its migrations (docs/journal.md, "Schema"). Internal to the journal.
#pragma once

#include <string>

#include <rapteam/core/sqlite.hpp>

namespace rapteam::journal {

/// What the `journal` table's 'format' row says of every journal.
inline constexpr const char* kFormat = "rapteam proxy journal";

/// The schema of a new journal (version kSchemaVersion).
const sqlite::Schema& schema();

/// Checks, reading only, that `db` is a journal or empty: returns its schema version (0: an empty
/// file). Throws JournalError for a corrupt file, another program's database or a newer schema.
int look_at(const sqlite::Database& db);

/// Brings a journal of `version` up to kSchemaVersion, one step per version, in one transaction.
void migrate(const sqlite::Database& db, int version);

/// The value of a row of the `journal` table, or empty.
std::string meta(const sqlite::Database& db, const std::string& key);

}  // namespace rapteam::journal
