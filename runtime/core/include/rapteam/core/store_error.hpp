// The one error of rapteam's persistent stores (the SDV, camera and rescue SQLite files): a file
// that cannot be opened, is not the store expected, has a newer schema, or failed a statement.
#pragma once

#include <stdexcept>

namespace rapteam {

/// A store could not be opened, read or written. The message names the file when the failure is
/// the database's (rapteam::sqlite), and what the store was doing.
class StoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rapteam
