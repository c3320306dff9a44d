// Grounding phase 1b: state variables (each with one slot per argument tuple) and definitions.
#include <charconv>
#include <cstdint>
#include <string_view>

#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

/// Reads `int LO..HI` (spaces allowed around the numbers and the dots) into lo and hi; false when
/// the text is not of that form. A bound too large for 64 bits reads as out of range.
bool read_int_range(std::string_view s, std::int64_t& lo, std::int64_t& hi, bool& huge) {
  std::size_t i = 3;  // after "int"
  auto spaces = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  };
  auto number = [&](std::int64_t& out) {
    spaces();
    if (i < s.size() && s[i] == '+') ++i;
    const char* begin = s.data() + i;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), out);
    if (end == begin) return false;
    if (ec == std::errc::result_out_of_range) huge = true;
    i += static_cast<std::size_t>(end - begin);
    return true;
  };
  if (!number(lo)) return false;
  spaces();
  if (s.compare(i, 2, "..") != 0) return false;
  i += 2;
  if (!number(hi)) return false;
  spaces();
  return i == s.size();
}

/// `bool`, `int LO..HI` or a type name.
std::optional<Range> parse_range(const Text& t, const SymbolTable& symbols, Diagnostics& diags) {
  const std::string& s = t.text;
  Range r;
  if (s == "bool") {
    r.kind = Range::Kind::Bool;
    r.lo = 0;
    r.hi = 1;
    return r;
  }
  if (s.rfind("int", 0) == 0) {
    std::int64_t lo = 0, hi = 0;
    bool huge = false;
    if (!read_int_range(s, lo, hi, huge)) {
      diags.error(t.loc, "expected a range 'int LO..HI' (for example 'int 0..9'), got '" + s + "'");
      return std::nullopt;
    }
    // Bounds as large as integer literals: then any two values add up without overflow, and the
    // binder can check longer sums from the bounds.
    if (huge || lo < -kMaxInteger || hi > kMaxInteger || lo > kMaxInteger || hi < -kMaxInteger) {
      diags.error(t.loc, "range '" + s + "' is too large: the bounds must be within -" + std::to_string(kMaxInteger) +
                             ".." + std::to_string(kMaxInteger));
      return std::nullopt;
    }
    if (lo > hi) {
      diags.error(t.loc, "empty integer range '" + s + "': the lower bound is above the upper");
      return std::nullopt;
    }
    r.kind = Range::Kind::Int;
    r.lo = static_cast<Value>(lo);
    r.hi = static_cast<Value>(hi);
    return r;
  }
  auto ty = symbols.types.find(s);
  if (ty == symbols.types.end()) {
    std::vector<std::string> c = symbols.type_names();
    c.push_back("bool");
    diags.error(t.loc, "expected a range: a type, 'bool' or 'int LO..HI', got '" + s + "'" + did_you_mean(s, c));
    return std::nullopt;
  }
  r.kind = Range::Kind::Object;
  r.type = ty->second;
  return r;
}

/// `f` or `f(a,b)`: how a slot is named in plans and messages.
std::string slot_name(const Problem& p, const std::string& function, const std::vector<ObjectId>& args) {
  std::string name = function;
  if (args.empty()) return name;
  name += "(";
  for (std::size_t k = 0; k < args.size(); ++k) name += (k ? "," : "") + p.objects[static_cast<std::size_t>(args[k])];
  return name + ")";
}

/// A declaration's signature, when it parses and its name is new; std::nullopt after reporting.
std::optional<SignatureSyntax> new_signature(const Text& t, const SymbolTable& symbols, Diagnostics& diags) {
  SignatureSyntax sig;
  if (!parse_signature_reported(t, sig, diags)) return std::nullopt;
  if (const char* what = symbols.declared_as(sig.name)) {
    diags.error(t.loc, "'" + sig.name + "' is already declared as " + what);
    return std::nullopt;
  }
  return sig;
}

}  // namespace

void declare_functions(const ProblemSpec& spec, Problem& p, SymbolTable& symbols, Diagnostics& diags,
                       GroundingBudget& budget) {
  for (const FunctionSpec& fs : spec.functions) {
    const auto sig = new_signature(fs.signature, symbols, diags);
    if (!sig) continue;
    Function f;
    f.name = sig->name;
    bool ok = true;
    for (const auto& prm : sig->params) {
      auto ty = symbols.type_named(prm.type, fs.signature.at(prm.offset), diags);
      if (!ty) ok = false;
      else f.params.push_back(*ty);
    }
    auto range = parse_range(fs.range, symbols, diags);
    if (!ok || !range) continue;
    const std::string what = "state variable '" + f.name + "'";
    if (!tuples_fit(tuple_count(p, f.params), what, fs.signature.loc, budget, diags)) continue;
    budget.at("declaring " + what, fs.signature.loc);
    f.range = *range;
    f.first_slot = static_cast<SlotId>(p.slots.size());
    const auto fn = static_cast<std::int32_t>(p.functions.size());
    for_each_tuple(p, f.params, [&](const std::vector<ObjectId>& args) {
      budget.step();
      p.slots.push_back(Slot{fn, args, slot_name(p, f.name, args)});
      return true;
    });
    f.slot_count = p.slots.size() - static_cast<std::size_t>(f.first_slot);
    symbols.functions[f.name] = fn;
    p.functions.push_back(std::move(f));
  }
}

void declare_definitions(const ProblemSpec& spec, SymbolTable& symbols, Diagnostics& diags) {
  for (const DefinitionSpec& ds : spec.definitions) {
    const auto sig = new_signature(ds.name, symbols, diags);
    if (!sig) continue;
    Definition d;
    d.name = sig->name;
    d.body = ds.body;
    bool ok = true;
    for (const auto& prm : sig->params) {
      if (prm.name.empty()) {
        diags.error(ds.name.at(prm.offset), "definition parameters need a name and a type: 'x: " + prm.type + "'");
        ok = false;
        continue;
      }
      auto ty = symbols.type_named(prm.type, ds.name.at(prm.offset), diags);
      if (!ty) ok = false;
      d.params.push_back(prm.name);
      d.param_types.push_back(ty.value_or(0));
    }
    ParseResult r = parse_expression(ds.body.text);
    if (r.error) diags.error(ds.body.at(r.error->offset), "syntax error: " + r.error->message);
    else if (ok) d.tree = std::move(r.tree);
    symbols.definitions[d.name] = std::move(d);
  }
}

}  // namespace cohabit::planner
