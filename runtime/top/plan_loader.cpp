// load_plans: parse and validate each file (schema, then the template's own checks), then check
// the templates of every file together. A file with any error contributes no template.
#include <algorithm>
#include <map>
#include <set>

#include <rapteam/top/loader.hpp>
#include <rapteam/xml/parser.hpp>

#include "plan_library_checks.hpp"
#include "plan_reader.hpp"
#include "schemas.hpp"

namespace rapteam::top {

namespace {

struct FileResult {
  std::string file;
  std::vector<PlanTemplate> templates;
  std::vector<Diagnostic> errors;
};

FileResult read_file(Loaded<xml::Document> document, std::string file) {
  FileResult r{std::move(file), {}, std::move(document.errors)};
  if (!document.value) {
    return r;
  }
  r.templates = detail::read_plans(*document.value, r.errors);
  if (!r.errors.empty()) {
    r.templates.clear();  // the file is rejected whole
  }
  return r;
}

Loaded<PlanLibrary> assemble(std::vector<FileResult> files) {
  std::vector<Diagnostic> errors;
  std::vector<PlanTemplate> templates;
  bool complete = true;
  for (auto& f : files) {
    if (!f.errors.empty()) {
      complete = false;
      errors.insert(errors.end(), f.errors.begin(), f.errors.end());
    }
    for (auto& t : f.templates) {
      templates.push_back(std::move(t));
    }
  }
  detail::check_library(templates, complete, errors);
  Loaded<PlanLibrary> result;
  if (!errors.empty()) {
    std::vector<std::string> order;
    for (const auto& f : files) {
      order.push_back(f.file);
    }
    sort_diagnostics(errors, order);
    result.errors = std::move(errors);
    return result;
  }
  result.value = PlanLibrary(std::move(templates));
  return result;
}

}  // namespace

Loaded<PlanLibrary> load_plans(const std::vector<std::filesystem::path>& files) {
  const xml::ParseOptions options{.schema = &team_plans_schema()};
  std::vector<FileResult> results;
  // The same file named twice (a shell glob and an explicit name) is loaded once, rather than
  // reported as duplicating every plan in it.
  std::set<std::filesystem::path> seen;
  for (const auto& file : files) {
    std::error_code ec;
    auto canonical = std::filesystem::weakly_canonical(file, ec);
    if (!seen.insert(ec ? file : canonical).second) {
      continue;
    }
    results.push_back(read_file(xml::parse_file(file, options), file.string()));
  }
  return assemble(std::move(results));
}

Loaded<PlanLibrary> load_plans_from_text(std::string_view xml, std::string_view name) {
  const xml::ParseOptions options{.schema = &team_plans_schema()};
  std::vector<FileResult> results;
  results.push_back(read_file(xml::parse_text(xml, name, options), std::string(name)));
  return assemble(std::move(results));
}

}  // namespace rapteam::top
