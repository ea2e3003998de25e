// sniff_document_kind: which loader a file is for, from its root element alone.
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

}  // namespace rapteam::top
