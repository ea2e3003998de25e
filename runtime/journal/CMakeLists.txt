# Layer journal: a proxy's journal in SQLite (issue 14, docs/journal.md), the EventJournal of the
# proxy layer made durable. Above net: a journaled message is stored in the wire format's terms.
rapteam_add_library(rapteam_journal ALIAS rapteam::journal INSTALL SOURCES
  delivery_tables.cpp
  event_codec.cpp
  inspect.cpp
  journal.cpp
  schema.cpp)
target_link_libraries(rapteam_journal PUBLIC rapteam::proxy rapteam::net rapteam::core_sqlite
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
