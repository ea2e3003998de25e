// sniff_document_kind: which loader a file is for, from its root element alone.
#include <algorithm>

#include <rapteam/top/loader.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::top {

DocumentKind sniff_document_kind(const std::filesystem::path& file) {
  const auto root = xml::peek_root_element(file);
  if (!root) {
    return DocumentKind::Unknown;
  }
  if (root->name == "TeamPlanTemplate" || root->name == "TeamPlans") {
    return DocumentKind::Plans;
  }
  if (root->name == "Roster") {
    return DocumentKind::Roster;
  }
  if (root->name == "PlanTests") {
    return DocumentKind::PlanTests;
  }
  return DocumentKind::Other;
}

std::vector<std::filesystem::path> plan_files(const std::vector<std::filesystem::path>& named) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& path : named) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
      files.push_back(path);
      continue;
    }
    std::vector<fs::path> inside;
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.path().extension() == ".xml" &&
          sniff_document_kind(entry.path()) == DocumentKind::Plans) {
        inside.push_back(entry.path());
      }
    }
    std::sort(inside.begin(), inside.end());
    files.insert(files.end(), inside.begin(), inside.end());
  }
  return files;
}

}  // namespace rapteam::top
