// `gnp config default | validate FILE` and `gnp list`.

#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "cli/run_support.hpp"
#include "core/experiment.hpp"
#include "core/json_io.hpp"
#include "core/registry.hpp"

namespace gnp::cli {
namespace {

struct config_options {
  std::string file;
  bool plain = false;
  bool resolved = false;
};

int print_default(const config_options& o) {
  const nlohmann::json resolved =
      resolve_config_from(load_config(""), embedded_default_config_name());
  std::cout << (o.plain ? dump_pretty(resolved) : annotate_config(resolved));
  return exit_ok;
}

int validate(const config_options& o) {
  const nlohmann::json resolved = resolve_config_from(load_config(o.file), o.file);
  make_experiment(resolved);
  if (o.resolved) {
    std::cout << dump_pretty(resolved);
  } else {
    std::cout << o.file << ": valid (" << resolved.at("genome").at("id").get<std::string>() << " / "
              << resolved.at("problem").at("id").get<std::string>() << ", identity sha256 "
              << config_identity_hash(resolved) << ")\n";
  }
  return exit_ok;
}

struct list_options {
  bool json = false;
  std::string kind;
};

int list(const list_options& o) {
  nlohmann::json all = nlohmann::json::object();
  for (const auto* reg : registry_catalog())
    if (o.kind.empty() || reg->kind().find(o.kind) != std::string::npos)
      all[reg->kind()] = reg->describe();
  if (o.json) {
    std::cout << dump_pretty(all);
    return exit_ok;
  }
  for (const auto& [kind, entries] : all.items()) {
    std::cout << kind << ":\n";
    for (const auto& e : entries) {
      std::cout << "  " << e.at("id").get<std::string>() << "  " << e.at("doc").get<std::string>()
                << "\n";
      for (const auto& p : e.at("params")) {
        std::cout << "      " << p.at("name").get<std::string>() << " ("
                  << p.at("type").get<std::string>();
        if (p.contains("default")) std::cout << ", default " << p.at("default").dump();
        if (p.contains("min")) std::cout << ", >= " << p.at("min").dump();
        if (p.contains("max")) std::cout << ", <= " << p.at("max").dump();
        if (p.contains("choices")) std::cout << ", one of " << p.at("choices").dump();
        std::cout << ")  " << p.at("doc").get<std::string>() << "\n";
      }
    }
  }
  return exit_ok;
}

[[maybe_unused]] const bool config_registered = [] {
  add_command({"config", "Print the default config, or validate a config file", 80,
               [](CLI::App& app) -> action {
                 app.require_subcommand(1);
                 auto o = std::make_shared<config_options>();
                 auto* def = app.add_subcommand("default", "print the default config, documented");
                 def->add_flag("--plain", o->plain, "JSON without comments");
                 auto* val = app.add_subcommand("validate", "check a config file");
                 val->add_option("file", o->file, "config file")->required();
                 val->add_flag("--resolved", o->resolved, "print the resolved config");
                 return [o, def] { return def->parsed() ? print_default(*o) : validate(*o); };
               }});
  add_command(
      {"list", "List registered plug-ins with their parameters", 90, [](CLI::App& app) -> action {
         auto o = std::make_shared<list_options>();
         app.add_flag("--json", o->json, "machine-readable output");
         app.add_option("--kind", o->kind, "only registries whose kind contains this");
         return [o] { return list(*o); };
       }});
  return true;
}();

}  // namespace
}  // namespace gnp::cli
