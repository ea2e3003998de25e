# rapteam::core_sqlite, in layer core: the one RAII wrapper of the sqlite3 C API the stores share
# (rapteam/core/sqlite.hpp). Its own target so that only the components that keep a SQLite file
# (sdv, camera, rescue) need SQLite; the installed package config finds SQLite3 when it is built.
find_package(SQLite3 REQUIRED GLOBAL)

rapteam_add_library(rapteam_core_sqlite ALIAS rapteam::core_sqlite INSTALL SOURCES sqlite.cpp)
# The header names no sqlite3 symbol (it declares the two handle types), so SQLite is private; a
# static library still carries it to the final link.
target_link_libraries(rapteam_core_sqlite PUBLIC rapteam::core PRIVATE SQLite::SQLite3 fmt::fmt)
