#include "core/registry.hpp"

namespace gnp {

bool same_but_separators(const std::string& a, const std::string& b) noexcept {
  if (a.size() != b.size() || a == b) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] == '_' ? '-' : a[i];
    const char y = b[i] == '_' ? '-' : b[i];
    if (x != y) return false;
  }
  return true;
}

bool is_plugin_id(std::string_view id) noexcept {
  if (id.empty() || id.front() == '-' || id.back() == '-') return false;
  char previous = ' ';
  for (const char c : id) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (!word && (c != '-' || previous == '-')) return false;
    previous = c;
  }
  return true;
}

void require_plugin_id(const std::string& kind, const std::string& id) {
  if (!is_plugin_id(id))
    throw std::logic_error(kind + " id '" + id +
                           "' is not kebab case (lower-case letters and digits joined by '-')");
}

std::vector<const registry_base*>& registry_catalog() {
  static std::vector<const registry_base*> catalog;
  return catalog;
}

registry_base::registry_base(std::string kind) : m_kind(std::move(kind)) {
  registry_catalog().push_back(this);
}

plugin_ref parse_plugin_ref(const nlohmann::json& spec, const std::string& path) {
  if (spec.is_string()) return {spec.get<std::string>(), nullptr};
  if (!spec.is_object())
    throw input_error(path, "must be a plug-in id or {\"id\": ..., \"params\": {...}}, got " +
                                std::string(spec.type_name()));
  for (const auto& [key, value] : spec.items())
    if (key != "id" && key != "params")
      throw input_error(join_path(path, key), "unknown key; known keys: id, params");
  if (!spec.contains("id")) throw input_error(join_path(path, "id"), "is required");
  if (!spec.at("id").is_string()) throw input_error(join_path(path, "id"), "must be a string");
  return {spec.at("id").get<std::string>(), spec.contains("params") ? spec.at("params") : nullptr};
}

}  // namespace gnp
