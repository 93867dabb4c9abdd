// BA_DEF_, BA_DEF_DEF_ and BA_: attribute definitions, defaults and values.
// Message (BO_) attributes are kept: kingpin reads VFrameFormat, KingpinE2E
// and SystemMessageLongSymbol from them; of the signal (SG_) attributes only
// SystemSignalLongSymbol, the names of more than 32 characters that
// Vector's tools keep there.
#include <cstdlib>

#include "canlog/dbc_build.hpp"
#include "canlog/digits.hpp"
#include "common/printable.hpp"

namespace kingpin::host {
namespace {

AttributeValue read_value(StatementCursor& c) {
  AttributeValue v;
  v.line = c.line();
  if (!c.done() && c.peek().kind == TokenKind::string) {
    v.text = c.string("the value");
    v.quoted = true;
  } else {
    v.text = std::string(c.word("the attribute's value"));
  }
  return v;
}

}  // namespace

void read_attribute_definition(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  bool message = false;
  if (c.next_is_word()) {
    const std::string_view object = c.word("the object kind");
    if (object != "BU_" && object != "BO_" && object != "SG_" && object != "EV_")
      c.fail("object kind '" + printable(object) + "': expected BU_, BO_, SG_ or EV_");
    message = object == "BO_";
  }
  const std::string name = c.string("the attribute name");
  AttributeDefinition def;
  def.type = std::string(c.word("the attribute type"));
  if (def.type == "ENUM") {
    while (!c.done()) {
      if (c.accept(',')) continue;
      def.labels.push_back(c.string("an ENUM label"));
    }
  }
  if (message) b.message_attribute_defs[name] = def;
}

void read_attribute_default(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  const std::string name = c.string("the attribute name");
  b.attribute_defaults[name] = read_value(c);
}

void read_attribute(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  const std::string name = c.string("the attribute name");
  if (c.next_is_word() && c.peek().text == "SG_" && name == kSignalLongName) {
    c.skip();
    PendingLongName p;
    p.line = s.line;
    p.raw_id = read_raw_id(c);
    p.signal = std::string(c.word("the signal name"));
    p.long_name = read_value(c).text;
    b.signal_long_names.push_back(std::move(p));
    return;
  }
  if (!c.next_is_word() || c.peek().text != "BO_")
    return;  // network, node, other signal attributes: not used
  c.skip();
  const uint32_t raw_id = read_raw_id(c);
  b.message_attributes[raw_id][name] = read_value(c);
}

std::optional<std::string> message_attribute(const DbcBuild& b, uint32_t raw_id,
                                             const std::string& name) {
  const AttributeValue* v = nullptr;
  const auto m = b.message_attributes.find(raw_id);
  if (m != b.message_attributes.end()) {
    const auto it = m->second.find(name);
    if (it != m->second.end()) v = &it->second;
  }
  if (v == nullptr) {
    const auto d = b.attribute_defaults.find(name);
    if (d == b.attribute_defaults.end()) return std::nullopt;
    v = &d->second;
  }
  const auto def = b.message_attribute_defs.find(name);
  if (def != b.message_attribute_defs.end() && def->second.type == "ENUM" && !v->quoted) {
    // BA_ gives an ENUM as the label's index.
    const std::string& t = v->text;
    if (!all_digits(t) || t.size() > 4) return std::nullopt;
    const size_t index = std::strtoul(t.c_str(), nullptr, 10);
    if (index >= def->second.labels.size()) return std::nullopt;
    return def->second.labels[index];
  }
  return v->text;
}

}  // namespace kingpin::host
