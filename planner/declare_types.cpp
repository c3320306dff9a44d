// Grounding phase 1a: types and objects, and which objects each type holds through its includes.
#include <algorithm>
#include <set>

#include "planner/grounding_phases.h"
#include "planner/suggest.h"

namespace cohabit::planner {
namespace {

/// Declares the types by name; returns each declared type's spec, by type id.
std::vector<const TypeSpec*> declare_type_names(const ProblemSpec& spec, Problem& p, SymbolTable& symbols,
                                                Diagnostics& diags) {
  std::vector<const TypeSpec*> specs;
  for (const TypeSpec& t : spec.types) {
    if (symbols.types.count(t.name.text)) {
      diags.error(t.name.loc, "type '" + t.name.text + "' is declared twice");
      continue;
    }
    if (is_keyword(t.name.text) || t.name.text == "bool" || t.name.text == "int") {
      diags.error(t.name.loc, "'" + t.name.text + "' is a reserved word, not a type name");
      continue;
    }
    symbols.types[t.name.text] = static_cast<TypeId>(p.types.size());
    p.types.push_back(Type{t.name.text, {}, {}});
    specs.push_back(&t);
  }
  return specs;
}

/// Declares the objects in declaration order; returns each type's own objects.
std::vector<std::vector<ObjectId>> declare_objects(const ProblemSpec& spec, Problem& p, SymbolTable& symbols,
                                                   Diagnostics& diags) {
  std::vector<std::vector<ObjectId>> own(p.types.size());
  for (const ObjectsSpec& os : spec.objects) {
    auto ty = symbols.type_named(os.type.text, os.type.loc, diags);
    for (const Text& n : os.names) {
      if (symbols.objects.count(n.text)) {
        diags.error(n.loc, "object '" + n.text + "' is declared twice");
        continue;
      }
      if (is_keyword(n.text)) {
        diags.error(n.loc, "'" + n.text + "' is a reserved word, not an object name");
        continue;
      }
      if (!ty) continue;
      const auto id = static_cast<ObjectId>(p.objects.size());
      symbols.objects[n.text] = id;
      p.objects.push_back(n.text);
      p.object_type.push_back(*ty);
      own[static_cast<std::size_t>(*ty)].push_back(id);
    }
  }
  return own;
}

/// Collects every type's objects through its includes, depth first with an explicit stack (an
/// include chain is as long as the file makes it). Each bad include and each cycle is reported
/// only the first time it is met.
class IncludeClosure {
 public:
  IncludeClosure(const Problem& p, const SymbolTable& symbols, std::vector<const TypeSpec*> specs,
                 std::vector<std::vector<ObjectId>> own, Diagnostics& diags)
      : p_(p), symbols_(symbols), specs_(std::move(specs)), own_(std::move(own)), diags_(diags),
        state_(p.types.size(), 0) {}

  /// The objects of `root`: its own and those of every type it includes, transitively.
  std::set<ObjectId> objects_of(TypeId root) {
    std::fill(state_.begin(), state_.end(), 0);
    enter(root);
    std::set<ObjectId> result;
    while (!frames_.empty()) {
      Frame& f = frames_.back();
      const std::vector<Text>& includes = specs_[static_cast<std::size_t>(f.type)]->includes;
      if (f.next == includes.size()) {
        state_[static_cast<std::size_t>(f.type)] = 2;
        std::set<ObjectId> done = std::move(f.objects);
        frames_.pop_back();
        if (frames_.empty()) result = std::move(done);
        else frames_.back().objects.insert(done.begin(), done.end());
        continue;
      }
      const Text& inc = includes[f.next++];
      auto it = symbols_.types.find(inc.text);
      if (it == symbols_.types.end()) {
        if (reported_unknown_.insert(&inc).second)
          diags_.error(inc.loc, "unknown type '" + inc.text + "'" + did_you_mean(inc.text, symbols_.type_names()));
        continue;
      }
      if (state_[static_cast<std::size_t>(it->second)] == 1) {
        report_cycle(inc, it->second);
        continue;
      }
      enter(it->second);
    }
    return result;
  }

 private:
  struct Frame {
    TypeId type;
    std::size_t next = 0;  ///< the next include to follow
    std::set<ObjectId> objects;
  };

  void enter(TypeId t) {
    const auto& own = own_[static_cast<std::size_t>(t)];
    frames_.push_back({t, 0, std::set<ObjectId>(own.begin(), own.end())});
    state_[static_cast<std::size_t>(t)] = 1;
  }

  void report_cycle(const Text& inc, TypeId back_to) {
    if (in_reported_cycle_.count(back_to)) return;
    std::string path;
    auto k = std::find_if(frames_.begin(), frames_.end(), [&](const Frame& f) { return f.type == back_to; });
    for (; k != frames_.end(); ++k) {
      path += p_.types[static_cast<std::size_t>(k->type)].name + " -> ";
      in_reported_cycle_.insert(k->type);
    }
    diags_.error(inc.loc, "type include cycle: " + path + inc.text);
  }

  const Problem& p_;
  const SymbolTable& symbols_;
  std::vector<const TypeSpec*> specs_;
  std::vector<std::vector<ObjectId>> own_;
  Diagnostics& diags_;
  std::vector<int> state_;  // per type: 0 unseen, 1 on the stack, 2 done (in this closure)
  std::vector<Frame> frames_;
  std::set<TypeId> in_reported_cycle_;
  std::set<const Text*> reported_unknown_;
};

}  // namespace

void declare_types(const ProblemSpec& spec, Problem& p, SymbolTable& symbols, Diagnostics& diags,
                   GroundingBudget& budget) {
  std::vector<const TypeSpec*> specs = declare_type_names(spec, p, symbols, diags);
  std::vector<std::vector<ObjectId>> own = declare_objects(spec, p, symbols, diags);
  IncludeClosure closure(p, symbols, std::move(specs), std::move(own), diags);
  for (TypeId t = 0; t < static_cast<TypeId>(p.types.size()); ++t) {
    // Every type gets an index over every object: types times objects, counted before it is made.
    budget.at("declaring type '" + p.types[static_cast<std::size_t>(t)].name + "'",
              static_cast<std::size_t>(t) < spec.types.size() ? spec.types[static_cast<std::size_t>(t)].name.loc : spec.loc);
    budget.check();
    const std::set<ObjectId> objs = closure.objects_of(t);
    Type& type = p.types[static_cast<std::size_t>(t)];
    type.objects.assign(objs.begin(), objs.end());
    type.index.assign(p.objects.size(), -1);
    for (std::size_t i = 0; i < type.objects.size(); ++i)
      type.index[static_cast<std::size_t>(type.objects[i])] = static_cast<std::int32_t>(i);
  }
}

}  // namespace cohabit::planner
