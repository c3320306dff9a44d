#include "planner/symbols.h"

#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

/// Every key of `maps`, map after map.
template <class... Maps>
std::vector<std::string> names_of(const Maps&... maps) {
  std::vector<std::string> out;
  auto append = [&](const auto& map) {
    for (const auto& [name, _] : map) out.push_back(name);
  };
  (append(maps), ...);
  return out;
}

}  // namespace

const char* SymbolTable::declared_as(const std::string& name) const {
  if (types.count(name)) return "a type";
  if (objects.count(name)) return "an object";
  if (functions.count(name)) return "a state variable";
  if (definitions.count(name)) return "a definition";
  return nullptr;
}

std::optional<TypeId> SymbolTable::type_named(const std::string& name, const SourceLoc& loc, Diagnostics& diags) const {
  auto it = types.find(name);
  if (it != types.end()) return it->second;
  diags.error(loc, "unknown type '" + name + "'" + did_you_mean(name, type_names()));
  return std::nullopt;
}

std::vector<std::string> SymbolTable::type_names() const { return names_of(types); }
std::vector<std::string> SymbolTable::object_names() const { return names_of(objects); }
std::vector<std::string> SymbolTable::function_names() const { return names_of(functions); }
std::vector<std::string> SymbolTable::callable_names() const { return names_of(functions, definitions); }
std::vector<std::string> SymbolTable::value_names() const { return names_of(objects, functions, definitions); }

}  // namespace cohabit::planner
