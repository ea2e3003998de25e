// Where something came from in a plan, roster or scenario file: every load error and every model
// element carries one, so that messages can say FILE:LINE:COL.
#pragma once

#include <string>

namespace rapteam {

struct SourceLocation {
  std::string file;  ///< as given to the loader ("<inline>" for text loaded from memory)
  int line = 0;      ///< 1-based; 0 when unknown
  int column = 0;    ///< 1-based; 0 when unknown

  /// "file:line:col", the prefix of every diagnostic.
  std::string str() const;
};

}  // namespace rapteam
