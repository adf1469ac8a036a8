#include "core/experiment.hpp"

#include <sstream>
#include <vector>

#include "core/after_run.hpp"
#include "core/error.hpp"
#include "core/islands/island_config.hpp"
#include "core/schema.hpp"
#include "core/sha256.hpp"

namespace gnp {

std::map<std::string, const experiment_kind*>& experiment_kinds() {
  static std::map<std::string, const experiment_kind*> kinds;
  return kinds;
}

void add_experiment_kind(const std::string& genome_id, const experiment_kind* kind) {
  require_plugin_id("genome kind", genome_id);
  if (!experiment_kinds().emplace(genome_id, kind).second)
    throw std::logic_error("genome kind '" + genome_id + "' registered twice");
}

namespace {

std::map<std::string, std::vector<config_preparer>>& config_preparers() {
  static std::map<std::string, std::vector<config_preparer>> preparers;
  return preparers;
}

}  // namespace

void add_config_preparer(const std::string& genome_id, config_preparer prepare) {
  config_preparers()[genome_id].push_back(prepare);
}

namespace {

const schema& top_schema() {
  static const schema s = [] {
    schema t;
    t.string("description", "", {}, "free text describing the experiment");
    t.integer("seed", 1, 0, std::nullopt, "the run seed; every random stream derives from it");
    t.integer("population_size", 100, 2, 1000000, "individuals per generation");
    t.any("genome", nullptr, "genome kind and space: {id, params}");
    t.any("problem", nullptr, "what is evaluated: {id, params} (see gnp list)");
    t.any("pipeline", nullptr, "stages of one generation: [{id, params}, ...]");
    t.any("stop", nullptr, "stop criteria (not part of the experiment's identity)");
    t.any("checkpoint", nullptr, "checkpoint retention and encoding");
    t.any("islands", nullptr, "island model settings (optional)");
    t.any("after_run", nlohmann::json::array(),
          "steps run once the run has finished: [{id, params}, ...] (not part of the identity)");
    return t;
  }();
  return s;
}

const schema& stop_schema() {
  static const schema s = [] {
    schema t;
    t.integer("generations", 100, 1, std::nullopt, "number of generations to run");
    t.integer("max_evaluations", 0, 0, std::nullopt,
              "stop once this many evaluations are done; 0: no budget");
    t.add({"target_fitness",
           param_type::number,
           nullptr,
           {},
           {},
           {},
           "stop once the best fitness reaches this; null: none",
           false,
           true});
    t.number("max_seconds", 0, 0, std::nullopt, "stop after this wall time; 0: no limit");
    return t;
  }();
  return s;
}

const schema& checkpoint_schema() {
  static const schema s = [] {
    schema t;
    t.integer("keep_last", 3, 1, std::nullopt, "newest checkpoints kept");
    t.integer("keep_every", 10, 0, std::nullopt,
              "also keep every generation divisible by this; 0: none");
    t.string("format", "json", {"json", "cbor"}, "checkpoint encoding");
    t.integer("every", 1, 1, std::nullopt,
              "write the checkpoint of every generation divisible by this, and always the last "
              "one (at a stop or a signal); not part of the identity");
    t.boolean("coalesce", true,
              "when the previous checkpoint is still being written, go on and write a later "
              "generation instead of waiting (generations divisible by keep_every and the last "
              "one are always written); not part of the identity; island runs always wait");
    t.number("min_interval", 1.0, 0.0, 86400.0,
             "with coalesce, seconds from one written generation to the next one that is neither "
             "kept by keep_every nor the last (0: as often as the writer keeps up), so that the "
             "writer's work stays small beside fast generations; not part of the identity");
    return t;
  }();
  return s;
}

}  // namespace

nlohmann::json resolve_common_fields(const nlohmann::json& config) {
  nlohmann::json out = top_schema().resolve(config, "");
  out["stop"] = stop_schema().resolve(out.at("stop"), "stop");
  out["checkpoint"] = checkpoint_schema().resolve(out.at("checkpoint"), "checkpoint");
  if (out.at("genome").is_null()) throw input_error("genome", "is required");
  if (out.at("problem").is_null()) throw input_error("problem", "is required");
  const auto& after = out.at("after_run");
  if (!after.is_array()) throw input_error("after_run", "must be an array of steps");
  for (std::size_t i = 0; i < after.size(); ++i)
    out["after_run"][i] = after_run_registry().resolve(after[i], join_path("after_run", i));
  if (out.at("islands").is_null()) {
    out.erase("islands");
  } else {
    const auto every = out.at("checkpoint").at("every").get<long long>();
    // Each manifest names every island's checkpoint of one generation (core/islands/manifest.hpp).
    if (every != 1)
      throw input_error(
          "checkpoint.every",
          "an island run writes a checkpoint every generation, got " + std::to_string(every));
    out["islands"] =
        resolve_islands(out.at("islands"), out.at("population_size").get<std::size_t>(),
                        out.at("checkpoint").at("keep_last").get<long long>());
  }
  return out;
}

namespace {

// JSON text cannot hold a string that is not UTF-8, but a document decoded from CBOR (a
// checkpoint's config) can; such a config would resolve and then fail wherever it is written or
// hashed, so it is refused here, at the field.
void check_utf8(const nlohmann::json& j, const std::string& path) {
  const auto valid = [](const std::string& text) {
    try {
      (void)nlohmann::json(text).dump();
      return true;
    } catch (const nlohmann::json::type_error&) {
      return false;
    }
  };
  if (j.is_string()) {
    if (!valid(j.get_ref<const std::string&>())) throw input_error(path, "is not valid UTF-8 text");
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (!valid(key)) throw input_error(path, "holds a key that is not valid UTF-8 text");
      check_utf8(value, join_path(path, key));
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      check_utf8(j[i], join_path(path, i));
  }
}

}  // namespace

nlohmann::json resolve_config(const nlohmann::json& config) {
  if (!config.is_object()) throw input_error("", "a config must be a JSON object");
  check_utf8(config, "");
  if (!config.contains("genome")) throw input_error("genome", "is required");
  const plugin_ref genome = parse_plugin_ref(config.at("genome"), "genome");
  const auto it = experiment_kinds().find(genome.id);
  if (it == experiment_kinds().end()) {
    std::string known;
    for (const auto& [id, k] : experiment_kinds()) {
      if (same_but_separators(id, genome.id))
        throw input_error("genome.id",
                          "unknown genome kind '" + genome.id + "'; did you mean '" + id + "'?");
      known += (known.empty() ? "" : ", ") + id;
    }
    throw input_error("genome.id", "unknown genome kind '" + genome.id + "'; known: " + known);
  }
  const auto prep = config_preparers().find(genome.id);
  if (prep == config_preparers().end()) return it->second->resolve(config);
  const nlohmann::json& seed =
      config.contains("seed") ? config.at("seed") : top_schema().find("seed")->default_value;
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0))
    return it->second->resolve(config);
  nlohmann::json prepared = config;
  for (const config_preparer p : prep->second)
    prepared = p(std::move(prepared), seed.get<std::uint64_t>());
  return it->second->resolve(prepared);
}

std::unique_ptr<experiment> make_experiment(const nlohmann::json& resolved) {
  const std::string id = resolved.at("genome").at("id").get<std::string>();
  return experiment_kinds().at(id)->create(resolved);
}

void run_after_run_steps(const after_run_context& ctx) {
  if (!ctx.config.contains("after_run")) return;
  const auto& steps = ctx.config.at("after_run");
  for (std::size_t i = 0; i < steps.size(); ++i)
    after_run_registry().create(steps[i], join_path("after_run", i))->run(ctx);
}

std::string config_identity_hash(const nlohmann::json& resolved) {
  nlohmann::json identity = resolved;
  identity.erase("stop");
  identity.erase("after_run");
  // How often the state is saved does not change what the run computes.
  if (identity.contains("checkpoint")) {
    identity["checkpoint"].erase("every");
    identity["checkpoint"].erase("coalesce");
    identity["checkpoint"].erase("min_interval");
  }
  // How long islands wait for each other is a property of the machine, not of the experiment.
  if (identity.contains("islands")) identity["islands"].erase("timeout_seconds");
  return sha256_hex(identity.dump());
}

namespace {

void emit(std::ostringstream& os, const nlohmann::json& v, const std::string& pointer, int indent,
          const std::map<std::string, std::string>& docs) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (v.is_object() && !v.empty()) {
    os << "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      const std::string child = pointer + "/" + key;
      const auto doc = docs.find(child);
      if (doc != docs.end() && !doc->second.empty()) os << pad << "  // " << doc->second << "\n";
      os << pad << "  " << nlohmann::json(key).dump() << ": ";
      emit(os, value, child, indent + 2, docs);
      os << (++i < v.size() ? ",\n" : "\n");
    }
    os << pad << "}";
  } else if (v.is_array() && !v.empty()) {
    os << "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      os << pad << "  ";
      emit(os, v[i], pointer + "/" + std::to_string(i), indent + 2, docs);
      os << (i + 1 < v.size() ? ",\n" : "\n");
    }
    os << pad << "]";
  } else {
    os << v.dump();
  }
}

void add_schema_docs(const schema& s, const std::string& prefix,
                     std::map<std::string, std::string>& docs) {
  for (const auto& p : s.params())
    docs[prefix + "/" + p.name] = p.doc;
}

}  // namespace

std::string annotate_config(const nlohmann::json& resolved) {
  std::map<std::string, std::string> docs;
  add_schema_docs(top_schema(), "", docs);
  add_schema_docs(stop_schema(), "/stop", docs);
  add_schema_docs(checkpoint_schema(), "/checkpoint", docs);
  for (const auto& [pointer, doc] : island_field_docs())
    docs[pointer] = doc;
  const auto it = experiment_kinds().find(resolved.at("genome").at("id").get<std::string>());
  if (it != experiment_kinds().end())
    for (auto& [k, v] : it->second->field_docs(resolved))
      docs[k] = v;
  std::ostringstream os;
  os << "// gnp experiment config. Comments are allowed; every field is listed with its\n"
     << "// default. Plug-in parameters: `gnp list` shows each plug-in's schema.\n";
  emit(os, resolved, "", 0, docs);
  os << "\n";
  return os.str();
}

}  // namespace gnp
