#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>
#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/framework/XMLGrammarPoolImpl.hpp>
#include <xercesc/framework/XMLValidator.hpp>
#include <xercesc/internal/ValidationContextImpl.hpp>
#include <xercesc/sax/ErrorHandler.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/KVStringPair.hpp>
#include <xercesc/util/OutOfMemoryException.hpp>
#include <xercesc/util/RefHashTableOf.hpp>
#include <xercesc/util/XMLNumber.hpp>
#include <xercesc/util/XMLUni.hpp>
#include <xercesc/validators/common/Grammar.hpp>
#include <xercesc/validators/datatype/AbstractNumericFacetValidator.hpp>
#include <xercesc/validators/schema/SchemaAttDef.hpp>
#include <xercesc/validators/schema/SchemaGrammar.hpp>

#include <rapteam/xml/parser.hpp>
#include <rapteam/xml/schema.hpp>

#include "schema_rules.hpp"
#include "xerces_platform.hpp"

namespace rapteam::xml {

using detail::AttributeRule;
using detail::ElementRule;
using detail::to_utf8;

namespace detail {

const ElementRule* ElementRule::child(std::string_view child_name) const {
  for (const auto& [n, rule] : children) {
    if (n == child_name) {
      return rule;
    }
  }
  return nullptr;
}

const AttributeRule* ElementRule::attribute(std::string_view attribute_name) const {
  for (const auto& a : attributes) {
    if (a.name == attribute_name) {
      return &a;
    }
  }
  return nullptr;
}

std::vector<std::string> ElementRule::child_names() const {
  std::vector<std::string> names;
  for (const auto& c : children) {
    names.push_back(c.first);
  }
  return names;
}

std::vector<std::string> ElementRule::attribute_names() const {
  std::vector<std::string> names;
  for (const auto& a : attributes) {
    names.push_back(a.name);
  }
  return names;
}

}  // namespace detail

namespace {

namespace x = xercesc;

class CollectingErrorHandler : public x::ErrorHandler {
 public:
  void warning(const x::SAXParseException&) override {}
  void error(const x::SAXParseException& e) override { add(e); }
  void fatalError(const x::SAXParseException& e) override { add(e); }
  void resetErrors() override {}
  std::vector<std::string> messages;

 private:
  void add(const x::SAXParseException& e) {
    messages.push_back(
        fmt::format("{}:{}: {}", e.getLineNumber(), e.getColumnNumber(), to_utf8(e.getMessage())));
  }
};

// A facet as written in the schema, from the type or the nearest base that sets it.
std::string facet(const x::DatatypeValidator* dv, const XMLCh* name) {
  for (; dv != nullptr; dv = dv->getBaseValidator()) {
    if (const auto* facets = dv->getFacets(); facets != nullptr) {
      if (const x::KVStringPair* pair = facets->get(name); pair != nullptr) {
        return to_utf8(pair->getValue());
      }
    }
  }
  return {};
}

bool is_integer_type(const x::DatatypeValidator* dv) {
  static const std::set<std::string, std::less<>> integers = {"integer",
                                                              "nonNegativeInteger",
                                                              "positiveInteger",
                                                              "nonPositiveInteger",
                                                              "negativeInteger",
                                                              "long",
                                                              "int",
                                                              "short",
                                                              "byte",
                                                              "unsignedLong",
                                                              "unsignedInt",
                                                              "unsignedShort",
                                                              "unsignedByte"};
  for (; dv != nullptr; dv = dv->getBaseValidator()) {
    if (integers.count(to_utf8(dv->getTypeLocalName())) != 0 &&
        to_utf8(dv->getTypeUri()) == "http://www.w3.org/2001/XMLSchema") {
      return true;
    }
  }
  return false;
}

// xs:decimal and the types restricted from it (its integers included): numbers without exponent.
bool is_decimal_type(const x::DatatypeValidator* dv) {
  for (; dv != nullptr; dv = dv->getBaseValidator()) {
    if (to_utf8(dv->getTypeLocalName()) == "decimal" &&
        to_utf8(dv->getTypeUri()) == "http://www.w3.org/2001/XMLSchema") {
      return true;
    }
  }
  return false;
}

// Whether `value` is a number in exponent notation ("1e3", "2.5E-1"): what xs:decimal refuses
// although it is a number, so that the message can say why.
bool has_exponent(std::string_view value) {
  const auto e = value.find_first_of("eE");
  if (e == std::string_view::npos) {
    return false;
  }
  const auto digits = [](std::string_view t) {
    return !t.empty() && t.find_first_not_of("0123456789.+- \t\r\n") == std::string_view::npos &&
           t.find_first_of("0123456789") != std::string_view::npos;
  };
  return digits(value.substr(0, e)) && digits(value.substr(e + 1));
}

std::string number_text(const x::XMLNumber* n) {
  return n == nullptr ? std::string() : to_utf8(n->getFormattedString());
}

// "a number from 0 to 1", "a whole number of at least 1", "a number greater than 0".
std::string describe_number(const x::DatatypeValidator* dv) {
  const std::string kind = is_integer_type(dv) ? "a whole number" : "a number";
  const auto* numeric = dynamic_cast<const x::AbstractNumericFacetValidator*>(dv);
  if (numeric == nullptr) {
    return kind;
  }
  // Facets a type does not set itself are inherited from its base, so these are the bounds.
  std::string low = number_text(numeric->getMinInclusive());
  std::string high = number_text(numeric->getMaxInclusive());
  bool low_inclusive = true;
  bool high_inclusive = true;
  if (low.empty() && numeric->getMinExclusive() != nullptr) {
    low = number_text(numeric->getMinExclusive());
    low_inclusive = false;
  }
  if (high.empty() && numeric->getMaxExclusive() != nullptr) {
    high = number_text(numeric->getMaxExclusive());
    high_inclusive = false;
  }
  if (!low.empty() && !high.empty() && low_inclusive && high_inclusive) {
    return fmt::format("{} from {} to {}", kind, low, high);
  }
  std::vector<std::string> parts;
  if (!low.empty()) {
    parts.push_back(low_inclusive ? "of at least " + low : "greater than " + low);
  }
  if (!high.empty()) {
    parts.push_back(high_inclusive ? "of at most " + high : "less than " + high);
  }
  if (parts.empty()) {
    return kind;
  }
  if (parts.size() == 1) {
    return kind + " " + parts[0];
  }
  // "greater than 0 and of at most 10" reads badly: drop the second "of".
  std::string second = parts[1].rfind("of ", 0) == 0 ? parts[1].substr(3) : parts[1];
  return fmt::format("{} {} and {}", kind, parts[0], second);
}

std::string describe(const x::DatatypeValidator* dv, std::vector<std::string>& enumeration) {
  if (dv == nullptr) {
    return "text";
  }
  if (const auto* values = dv->getEnumString(); values != nullptr && values->size() > 0) {
    for (XMLSize_t i = 0; i < values->size(); ++i) {
      enumeration.push_back(to_utf8(values->elementAt(i)));
    }
    return "one of " + fmt::format("{}", fmt::join(enumeration, ", "));
  }
  switch (dv->getType()) {
    case x::DatatypeValidator::Boolean:
      return "true or false";
    case x::DatatypeValidator::Decimal:
    case x::DatatypeValidator::Double:
    case x::DatatypeValidator::Float:
      return describe_number(dv);
    default:
      break;
  }
  if (const std::string pattern = facet(dv, u"pattern"); !pattern.empty()) {
    return fmt::format("text matching the pattern '{}'", pattern);
  }
  const std::string type = to_utf8(dv->getTypeLocalName());
  return type.empty() || type == "string" ? "text" : "a valid " + type;
}

class RuleBuilder {
 public:
  explicit RuleBuilder(Schema::Impl& impl) : impl_(impl) {}

  const ElementRule* build(x::SchemaElementDecl* decl) {
    if (auto it = memo_.find(decl); it != memo_.end()) {
      return it->second;
    }
    auto owned = std::make_unique<ElementRule>();
    ElementRule* rule = owned.get();
    impl_.rules.push_back(std::move(owned));
    memo_.emplace(decl, rule);  // before the children: element declarations may be recursive

    rule->name = to_utf8(decl->getBaseName());
    rule->decl = decl;
    rule->type = decl->getComplexTypeInfo();
    const auto model = decl->getModelType();
    rule->text_allowed = model == x::SchemaElementDecl::Mixed_Simple ||
                         model == x::SchemaElementDecl::Mixed_Complex ||
                         model == x::SchemaElementDecl::Simple ||
                         model == x::SchemaElementDecl::Any;
    if (rule->type == nullptr) {
      return rule;
    }
    x::ComplexTypeInfo* type = rule->type;
    rule->any_attribute = type->getAttWildCard() != nullptr;
    if (type->hasAttDefs()) {
      x::XMLAttDefList& list = type->getAttDefList();
      for (XMLSize_t i = 0; i < list.getAttDefCount(); ++i) {
        auto& def = static_cast<x::SchemaAttDef&>(list.getAttDef(i));
        if (def.getDefaultType() == x::XMLAttDef::Prohibited) {
          continue;
        }
        AttributeRule a;
        a.name = to_utf8(def.getAttName()->getLocalPart());
        a.required = def.getDefaultType() == x::XMLAttDef::Required ||
                     def.getDefaultType() == x::XMLAttDef::Required_And_Fixed;
        a.type = def.getDatatypeValidator();
        a.expected = describe(a.type, a.enumeration);
        rule->attributes.push_back(std::move(a));
      }
      std::sort(rule->attributes.begin(), rule->attributes.end(),
                [](const AttributeRule& l, const AttributeRule& r) { return l.name < r.name; });
    }
    for (XMLSize_t i = 0; i < type->elementCount(); ++i) {
      x::SchemaElementDecl* child = type->elementAt(i);
      const std::string child_name = to_utf8(child->getBaseName());
      if (rule->child(child_name) == nullptr) {
        rule->children.emplace_back(child_name, build(child));
      }
    }
    // Build the content model now, while the schema is private to this thread: Xerces builds it
    // lazily otherwise, which would be a write to a grammar that parsers share.
    type->getContentModel();
    return rule;
  }

 private:
  Schema::Impl& impl_;
  std::map<const x::SchemaElementDecl*, const ElementRule*> memo_;
};

}  // namespace

Schema::Schema(std::string name, std::string_view xsd) : impl_(std::make_unique<Impl>()) {
  detail::ensure_xerces();
  impl_->name = std::move(name);
  impl_->pool = std::make_unique<x::XMLGrammarPoolImpl>(x::XMLPlatformUtils::fgMemoryManager);
  x::SchemaGrammar* grammar = nullptr;
  try {
    std::unique_ptr<x::SAX2XMLReader> reader(x::XMLReaderFactory::createXMLReader(
        x::XMLPlatformUtils::fgMemoryManager, impl_->pool.get()));
    reader->setFeature(x::XMLUni::fgSAX2CoreNameSpaces, true);
    reader->setFeature(x::XMLUni::fgXercesSchema, true);
    reader->setFeature(x::XMLUni::fgXercesSchemaFullChecking, true);
    reader->setFeature(x::XMLUni::fgXercesLoadExternalDTD, false);
    reader->setFeature(x::XMLUni::fgXercesDisableDefaultEntityResolution, true);
    CollectingErrorHandler errors;
    reader->setErrorHandler(&errors);
    const std::u16string id = detail::to_xml(impl_->name);
    x::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xsd.data()), xsd.size(),
                                id.c_str());
    x::Grammar* loaded = reader->loadGrammar(source, x::Grammar::SchemaGrammarType, true);
    if (!errors.messages.empty() || loaded == nullptr) {
      throw SchemaError(fmt::format("schema {} is invalid: {}", impl_->name,
                                    errors.messages.empty()
                                        ? std::string("not loaded")
                                        : fmt::format("{}", fmt::join(errors.messages, "; "))));
    }
    grammar = static_cast<x::SchemaGrammar*>(loaded);
  } catch (const x::XMLException& e) {
    throw SchemaError(fmt::format("schema {}: {}", impl_->name, to_utf8(e.getMessage())));
  } catch (const x::SAXException& e) {
    throw SchemaError(fmt::format("schema {}: {}", impl_->name, to_utf8(e.getMessage())));
  } catch (const x::OutOfMemoryException&) {
    throw SchemaError(fmt::format("schema {}: out of memory", impl_->name));
  }
  if (!to_utf8(grammar->getTargetNamespace()).empty()) {
    throw SchemaError(
        fmt::format("schema {} has a target namespace; rapteam's schemas have none", impl_->name));
  }

  RuleBuilder builder(*impl_);
  auto declarations = grammar->getElemEnumerator();
  while (declarations.hasMoreElements()) {
    x::SchemaElementDecl& decl = declarations.nextElement();
    if (decl.getEnclosingScope() == x::Grammar::TOP_LEVEL_SCOPE) {
      impl_->empty_uri_id = decl.getElementName()->getURI();
      impl_->roots.emplace(to_utf8(decl.getBaseName()), builder.build(&decl));
    }
  }
  if (impl_->roots.empty()) {
    throw SchemaError(fmt::format("schema {} declares no global element", impl_->name));
  }
  impl_->pool->lockPool();
  // Xerces-C sets up some of its shared state on the first validating parse that uses a grammar
  // pool (the ASan build caught two threads doing it at once, leaking one copy). One parse here,
  // on the constructing thread, does it before the schema can be shared; its result is not used.
  const std::string& root = impl_->roots.begin()->first;
  (void)parse_text("<" + root + "/>", "(schema warm-up)", {.schema = this});
}

Schema::~Schema() = default;

const std::string& Schema::name() const {
  return impl_->name;
}

std::vector<std::string> Schema::root_elements() const {
  std::vector<std::string> names;
  for (const auto& [n, rule] : impl_->roots) {
    names.push_back(n);
  }
  return names;
}

std::optional<std::size_t> Schema::Impl::first_invalid_child(
    const ElementRule& rule, const std::vector<std::string>& names) const {
  x::XMLContentModel* model = rule.type == nullptr ? nullptr : rule.type->getContentModel();
  if (model == nullptr) {
    // Empty or simple content: no child element is allowed.
    return names.empty() ? std::nullopt : std::optional<std::size_t>(0);
  }
  std::vector<std::unique_ptr<x::QName>> unknown;
  std::vector<x::QName*> children;
  children.reserve(names.size());
  for (const auto& n : names) {
    if (const ElementRule* c = rule.child(n); c != nullptr) {
      // validateContent only reads the names; the declaration's own QName serves.
      children.push_back(const_cast<x::QName*>(c->decl->getElementName()));
    } else {
      const std::u16string local = detail::to_xml(n);
      unknown.push_back(std::make_unique<x::QName>(u"", local.c_str(), empty_uri_id,
                                                   x::XMLPlatformUtils::fgMemoryManager));
      children.push_back(unknown.back().get());
    }
  }
  XMLSize_t failing = 0;
  if (model->validateContent(children.data(), children.size(), empty_uri_id, &failing,
                             x::XMLPlatformUtils::fgMemoryManager)) {
    return std::nullopt;
  }
  return std::min<std::size_t>(failing, names.size());
}

std::vector<std::string> Schema::Impl::allowed_after(const ElementRule& rule,
                                                     const std::vector<std::string>& prefix) const {
  std::vector<std::string> allowed;
  std::vector<std::string> names = prefix;
  names.emplace_back();
  for (const auto& [candidate, child] : rule.children) {
    names.back() = candidate;
    const auto failing = first_invalid_child(rule, names);
    if (!failing || *failing == names.size()) {
      allowed.push_back(candidate);
    }
  }
  return allowed;
}

std::optional<std::string> Schema::Impl::check_value(const AttributeRule& rule,
                                                     std::string_view value) const {
  if (rule.type == nullptr) {
    return std::nullopt;
  }
  const std::u16string text = detail::to_xml(value);
  try {
    x::ValidationContextImpl context(x::XMLPlatformUtils::fgMemoryManager);
    rule.type->validate(text.c_str(), &context, x::XMLPlatformUtils::fgMemoryManager);
  } catch (const x::XMLException&) {
    if (!is_integer_type(rule.type) && is_decimal_type(rule.type) && has_exponent(value)) {
      return rule.expected + ", written without an exponent (xs:decimal)";
    }
    return rule.expected;
  } catch (const x::OutOfMemoryException&) {
    return rule.expected;
  }
  return std::nullopt;
}

}  // namespace rapteam::xml
