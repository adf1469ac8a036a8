#pragma once
// Plug-in registries: fitness functions, stages, operators, node functions, scenarios and
// controllers register under a string id with a parameter schema, so configs and checkpoints
// name plug-ins as data and `gnp list` can show them all.
//
// A registry for one kind of product is declared once, in the header of its interface:
//
//   inline gnp::registry<std::unique_ptr<scenario>>& scenario_registry() {
//     static gnp::registry<std::unique_ptr<scenario>> r("scenario");
//     return r;
//   }
//
// and a plug-in's source file registers itself at load time:
//
//   [[maybe_unused]] const bool registered = [] {
//     scenario_registry().add({"centre", "doc", schema, [](const json& p) { ... }});
//     return true;
//   }();
//
// Plug-in sources are compiled into OBJECT libraries, so the linker keeps these objects.

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/schema.hpp"

namespace gnp {

/// What every registry shows to `gnp list`, whatever it produces.
class registry_base {
 public:
  explicit registry_base(std::string kind);
  virtual ~registry_base() = default;
  registry_base(const registry_base&) = delete;
  registry_base& operator=(const registry_base&) = delete;

  const std::string& kind() const noexcept { return m_kind; }
  /// [{id, doc, params: schema.describe()}] sorted by id.
  virtual nlohmann::json describe() const = 0;
  virtual std::vector<std::string> ids() const = 0;
  /// Throws the `input_error` a config naming `id` at `path` gets when `id` is not registered.
  virtual void require(const std::string& id, const std::string& path) const = 0;

 private:
  std::string m_kind;
};

/// True when `a` and `b` differ only in '-' against '_' (`wall-avoidance`, `wall-avoidance`).
bool same_but_separators(const std::string& a, const std::string& b) noexcept;

/// Plug-in ids are kebab case: lower-case words of letters and digits joined by single '-'
/// (`fuzzy-rl`, `close-to-wall-1`). One style lets a user guess an id, and lets a miss written
/// in the other style get a "did you mean" (config keys stay snake case: they are field names,
/// not values).
bool is_plugin_id(std::string_view id) noexcept;

/// Throws `std::logic_error` unless `is_plugin_id(id)`: a plug-in with an id of another style
/// fails when it registers, before any config can name it.
void require_plugin_id(const std::string& kind, const std::string& id);

/// Every registry created so far, in creation order.
std::vector<const registry_base*>& registry_catalog();

/// A plug-in reference as written in a config: `"id"` or `{"id": "...", "params": {...}}`.
struct plugin_ref {
  std::string id;
  nlohmann::json params;  ///< unresolved; null when absent
};
plugin_ref parse_plugin_ref(const nlohmann::json& spec, const std::string& path);

template <class Product, class... Args>
class registry final : public registry_base {
 public:
  using factory = std::function<Product(const nlohmann::json& params, Args... args)>;
  struct entry {
    std::string id;
    std::string doc;
    gnp::schema schema;
    factory make;
    /// Optional: resolves plug-in references nested inside the (already schema-resolved)
    /// parameters, so a resolved config names every nested default too.
    std::function<nlohmann::json(nlohmann::json params, const std::string& path)> refine = {};
  };

  explicit registry(std::string kind) : registry_base(std::move(kind)) {}

  void add(entry e) {
    require_plugin_id(kind(), e.id);
    if (m_entries.count(e.id) != 0)
      throw std::logic_error(kind() + " '" + e.id + "' registered twice");
    m_entries.emplace(e.id, std::move(e));
  }

  /// `old_id` names what is now `now`: asked for, it is refused with a message naming `now`.
  void retire(std::string old_id, std::string now) {
    m_retired.emplace(std::move(old_id), std::move(now));
  }

  const entry* find(const std::string& id) const {
    const auto it = m_entries.find(id);
    return it == m_entries.end() ? nullptr : &it->second;
  }

  /// The entry for `id`, or an `input_error` at `path` listing the known ids.
  const entry& at(const std::string& id, const std::string& path) const {
    if (const entry* e = find(id)) return *e;
    const std::string unknown = "unknown " + kind() + " '" + id + "'";
    if (const auto r = m_retired.find(id); r != m_retired.end())
      throw input_error(
          path, unknown + "; did you mean '" + r->second + "'? (its id in earlier versions)");
    std::string known;
    for (const auto& [k, v] : m_entries) {
      known += (known.empty() ? "" : ", ") + k;
      if (same_but_separators(k, id))
        throw input_error(path, unknown + "; did you mean '" + k + "'?");
    }
    throw input_error(path, unknown + "; known: " + known);
  }

  /// `{"id": id, "params": resolved}` for a plug-in reference, validated against its schema.
  nlohmann::json resolve(const nlohmann::json& spec, const std::string& path) const {
    const plugin_ref ref = parse_plugin_ref(spec, path);
    const entry& e = at(ref.id, join_path(path, "id"));
    const std::string params_path = join_path(path, "params");
    nlohmann::json params = e.schema.resolve(ref.params, params_path);
    if (e.refine) params = e.refine(std::move(params), params_path);
    return {{"id", ref.id}, {"params", std::move(params)}};
  }

  /// Builds the product a (possibly unresolved) plug-in reference names.
  Product create(const nlohmann::json& spec, const std::string& path, Args... args) const {
    const nlohmann::json resolved = resolve(spec, path);
    const entry& e = at(resolved.at("id").get<std::string>(), join_path(path, "id"));
    try {
      return e.make(resolved.at("params"), std::forward<Args>(args)...);
    } catch (const input_error& err) {
      // Factories check relations between parameters and report them relative to params.
      throw err.nested(join_path(path, "params"));
    }
  }

  nlohmann::json describe() const override {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [id, e] : m_entries)
      out.push_back({{"id", id}, {"doc", e.doc}, {"params", e.schema.describe()}});
    return out;
  }

  void require(const std::string& id, const std::string& path) const override {
    (void)at(id, path);
  }

  std::vector<std::string> ids() const override {
    std::vector<std::string> out;
    for (const auto& [id, e] : m_entries)
      out.push_back(id);
    return out;
  }

 private:
  std::map<std::string, entry> m_entries;
  std::map<std::string, std::string> m_retired;
};

}  // namespace gnp
