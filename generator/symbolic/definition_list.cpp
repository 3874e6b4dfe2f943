#include "symbolic/definition_list.hpp"

namespace kinsynth::symbolic {

bool is_trivial(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return true;
  if (GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2) {
    const bool first_number = GiNaC::is_a<GiNaC::numeric>(e.op(0));
    const bool second_number = GiNaC::is_a<GiNaC::numeric>(e.op(1));
    return (first_number && GiNaC::is_a<GiNaC::symbol>(e.op(1))) ||
           (second_number && GiNaC::is_a<GiNaC::symbol>(e.op(0)));
  }
  return false;
}

std::string DefinitionList::unique_name(const std::string& name) {
  const int uses = name_uses_[name]++;
  if (uses == 0) return name;
  // A suffix that no model name produces by itself ends the clash.
  std::string candidate = name + "_" + std::to_string(uses);
  while (name_uses_.count(candidate)) candidate += "_";
  name_uses_[candidate] = 1;
  return candidate;
}

void DefinitionList::reserve_name(const std::string& name) { ++name_uses_[name]; }

GiNaC::symbol DefinitionList::bind_always(const std::string& name, const GiNaC::ex& value,
                                          const std::string& origin) {
  GiNaC::symbol s(unique_name(name));
  index_[s] = static_cast<int>(definitions_.size());
  definitions_.push_back({s, value, origin});
  return s;
}

GiNaC::ex DefinitionList::bind(const std::string& name, const GiNaC::ex& value, const std::string& origin) {
  if (is_trivial(value)) return value;
  return bind_always(name, value, origin);
}

int DefinitionList::index_of(const GiNaC::symbol& s) const {
  const auto it = index_.find(s);
  return it == index_.end() ? -1 : it->second;
}

namespace {
void collect_symbols(const GiNaC::ex& e, std::vector<GiNaC::symbol>& out,
                     std::map<GiNaC::ex, bool, GiNaC::ex_is_less>& seen) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    if (seen.emplace(e, true).second) out.push_back(GiNaC::ex_to<GiNaC::symbol>(e));
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out, seen);
}
}  // namespace

std::vector<GiNaC::symbol> symbols_of(const GiNaC::ex& e) {
  std::vector<GiNaC::symbol> out;
  std::map<GiNaC::ex, bool, GiNaC::ex_is_less> seen;
  collect_symbols(e, out, seen);
  return out;
}

}  // namespace kinsynth::symbolic
