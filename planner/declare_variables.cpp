// Grounding phase 1b: state variables (each with one slot per argument tuple) and definitions.
#include <cstdio>

#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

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
    long long lo = 0, hi = 0;
    char dots[3] = {0};
    int used = -1;  // characters read: the whole text must be the range
    if (std::sscanf(s.c_str(), "int %lld %2[.] %lld %n", &lo, dots, &hi, &used) == 3 && used >= 0 &&
        static_cast<std::size_t>(used) == s.size() && std::string(dots) == "..") {
      if (lo > hi) {
        diags.error(t.loc, "empty integer range '" + s + "': the lower bound is above the upper");
        return std::nullopt;
      }
      r.kind = Range::Kind::Int;
      r.lo = static_cast<Value>(lo);
      r.hi = static_cast<Value>(hi);
      return r;
    }
    diags.error(t.loc, "expected a range 'int LO..HI' (for example 'int 0..9'), got '" + s + "'");
    return std::nullopt;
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

void declare_functions(const ProblemSpec& spec, Problem& p, SymbolTable& symbols, Diagnostics& diags) {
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
    f.range = *range;
    f.first_slot = static_cast<SlotId>(p.slots.size());
    const auto fn = static_cast<std::int32_t>(p.functions.size());
    for_each_tuple(p, f.params, [&](const std::vector<ObjectId>& args) {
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
