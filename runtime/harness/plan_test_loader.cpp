#include <algorithm>
#include <charconv>
#include <map>
#include <string>

#include <fmt/format.h>

#include <rapteam/testing/plan_test_loader.hpp>
#include <rapteam/top/roster_model.hpp>
#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::testing {

namespace embedded {
std::string_view plan_tests_xsd();  // generated from plans/schema/plan-tests.xsd
}  // namespace embedded

namespace {

using xml::Element;

const xml::Schema& plan_tests_schema() {
  static const xml::Schema schema("plan-tests.xsd", embedded::plan_tests_xsd());
  return schema;
}

Written written(const xml::Attribute& a) {
  return Written{a.value, a.where};
}

/// Splits a list attribute ("brigade-1 brigade-2", commas allowed too) into its names, each
/// located at its own column (the value's column plus its offset, for a value on one line).
std::vector<Written> list_of(const xml::Attribute& a) {
  std::vector<Written> out;
  std::size_t i = 0;
  const std::string& v = a.value;
  while (i < v.size()) {
    while (i < v.size() && (v[i] == ' ' || v[i] == ',' || v[i] == '\t' || v[i] == '\n')) {
      ++i;
    }
    std::size_t end = i;
    while (end < v.size() && v[end] != ' ' && v[end] != ',' && v[end] != '\t' && v[end] != '\n') {
      ++end;
    }
    if (end > i) {
      SourceLocation at = a.value_where;
      at.column += static_cast<int>(i);
      out.push_back(Written{v.substr(i, end - i), at});
    }
    i = end;
  }
  return out;
}

class Loader {
 public:
  explicit Loader(std::vector<Diagnostic>& errors) : errors_(errors) {}

  PlanTestSuite suite(const xml::Document& document) {
    PlanTestSuite out;
    out.file = document.file;
    std::map<std::string, SourceLocation, std::less<>> names;
    for (const Element& child : document.root.children) {
      if (child.name == "Roster") {
        out.roster = written(*child.attribute("File"));
      } else if (child.name == "Plans") {
        out.plans.push_back(written(*child.attribute("File")));
      } else if (child.name == "Test") {
        PlanTestCase test = test_case(child);
        auto [it, fresh] = names.emplace(test.name.text, test.name.where);
        if (!fresh) {
          error(test.name.where, fmt::format("a second test named '{}' (the first is at {}): "
                                             "test names must be unique",
                                             test.name.text, it->second.str()));
        }
        out.tests.push_back(std::move(test));
      }
    }
    return out;
  }

 private:
  void error(const SourceLocation& where, std::string message) {
    errors_.push_back({where, std::move(message)});
  }

  PlanTestCase test_case(const Element& e) {
    PlanTestCase test;
    test.name = written(*e.attribute("Name"));
    test.where = e.where;
    for (const Element& child : e.children) {
      if (child.name == "Setup") {
        test.setup = setup(child);
      } else {
        test.steps.push_back(step(child));
      }
    }
    if (test.steps.empty()) {
      error(e.where, fmt::format("test '{}' has no steps: say what happens and what to expect",
                                 test.name.text));
    }
    return test;
  }

  PlanTestSetup setup(const Element& e) {
    PlanTestSetup s;
    s.where = e.where;
    xml::AttributeReader read(e, errors_);
    if (const auto* a = e.attribute("MaxAsked")) {
      s.max_asked = written(*a);
      if (!top::MaxAsked::parse(a->value)) {
        error(a->where, fmt::format("MaxAsked '{}' is not a count, a percentage from 0% to 100% or "
                                    "'infinite' "
                                    "(\"3\", \"50%\", \"infinite\")",
                                    a->value));
      }
    }
    if (const auto seed = read.integer("Seed", {.min = 0})) {
      s.seed = static_cast<std::uint64_t>(*seed);
    }
    s.latency = read.seconds("Latency");
    s.loss = read.real("Loss", {.min = 0, .max = 1});
    if (const auto* a = e.attribute("Instantiation")) {
      s.instantiation = written(*a);
      (void)read.one_of<int>("Instantiation", {{"AnyProxy", 0}, {"SensedOnly", 1}});
    }
    return s;
  }

  void fields(const Element& e, PlanTestStep& s) {
    for (const Element& field : e.children) {
      const auto* value = field.attribute("Value");
      const auto* type = field.attribute("Type");
      const auto* name = field.attribute("Name");
      if (value == nullptr || name == nullptr) {
        continue;  // the schema said so already
      }
      auto typed = field_value(value->value, type != nullptr ? type->value : std::string());
      if (!typed) {
        error(value->where, fmt::format("field '{}': '{}' is not a {}", name->value, value->value,
                                        type != nullptr ? type->value : "value"));
        continue;
      }
      s.fields.push_back(Field{name->value, std::move(*typed)});
    }
  }

  void bounds(const Element& e, PlanTestStep& s, std::string_view exact_name) {
    xml::AttributeReader read(e, errors_);
    auto as_count = [](std::optional<std::int64_t> n) -> std::optional<std::uint64_t> {
      return n ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(*n)) : std::nullopt;
    };
    s.count.exact = as_count(read.integer(exact_name, {.min = 0}));
    s.count.min = as_count(read.integer("Min", {.min = 0}));
    s.count.max = as_count(read.integer("Max", {.min = 0}));
    if (s.count.exact && (s.count.min || s.count.max)) {
      error(e.attribute(s.count.min ? "Min" : "Max")->where,
            fmt::format("<{}> takes {} or Min/Max, not both", e.name, exact_name));
    } else if (!s.count.exact && !s.count.min && !s.count.max) {
      error(e.where, fmt::format("<{}> needs {}, Min or Max", e.name, exact_name));
    } else if (s.count.min && s.count.max && *s.count.min > *s.count.max) {
      error(e.attribute("Max")->where,
            fmt::format("Max {} is less than Min {}", *s.count.max, *s.count.min));
    }
  }

  PlanTestStep step(const Element& e) {
    PlanTestStep s;
    s.element = e.name;
    s.where = e.where;
    for (const auto& a : e.attributes) {
      s.attributes.emplace(a.name, written(a));
    }
    xml::AttributeReader read(e, errors_);
    const std::string& n = e.name;
    if (n == "Sense" || n == "ReportState") {
      fields(e, s);
    } else if (n == "Advance") {
      s.seconds = read.seconds("Seconds");
    } else if (n == "Rap") {
      s.seconds = read.seconds("Delay");
    } else if (n == "Progress") {
      s.number = read.real("Fraction", {.min = 0, .max = 1});
    } else if (n == "ReportCapability") {
      s.number = read.real("Value", {.min = 0, .max = 1});
    } else if (n == "Link") {
      s.seconds = read.seconds("Latency");
      s.number = read.real("Loss", {.min = 0, .max = 1});
    } else if (n == "Partition") {
      if (const auto* a = e.attribute("Raps")) {
        s.list = list_of(*a);
      }
      if (s.list.empty()) {
        error(e.where, "<Partition> names no RAP: Raps=\"a b\" puts a and b on one side");
      }
    } else if (n == "ExpectExactlyOne") {
      if (const auto* a = e.attribute("Roles")) {
        s.list = list_of(*a);
      }
      if (s.list.size() < 2) {
        error(e.where, "<ExpectExactlyOne> lists at least two role labels in Roles=\"A B\"");
      }
    } else if (n == "ExpectOrder") {
      for (const Element& message : e.children) {
        if (const auto* type = message.attribute("Type")) {
          s.list.push_back(written(*type));
        }
      }
    } else if (n == "ExpectMessages" || n == "ExpectOffers" || n == "ExpectAllocationRoles") {
      bounds(e, s, "Count");
    } else if (n == "ExpectHolders") {
      bounds(e, s, "Count");
    } else if (n == "ExpectPlans") {
      bounds(e, s, "Active");
    }
    return s;
  }

  std::vector<Diagnostic>& errors_;
};

Loaded<PlanTestSuite> load(Loaded<xml::Document> document) {
  Loaded<PlanTestSuite> out;
  if (!document.ok()) {
    out.errors = std::move(document.errors);
    return out;
  }
  PlanTestSuite suite = Loader(out.errors).suite(*document.value);
  if (out.errors.empty()) {
    out.value = std::move(suite);
  }
  return out;
}

xml::ParseOptions options() {
  xml::ParseOptions o;
  o.schema = &plan_tests_schema();
  return o;
}

}  // namespace

Loaded<PlanTestSuite> load_plan_tests(const std::filesystem::path& file) {
  return load(xml::parse_file(file, options()));
}

Loaded<PlanTestSuite> load_plan_tests_from_text(std::string_view xml, std::string_view name) {
  return load(xml::parse_text(xml, name, options()));
}

}  // namespace rapteam::testing
