#include "core/islands/manifest.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

#include "core/checkpoint.hpp"
#include "core/document_seal.hpp"
#include "core/error.hpp"
#include "core/json_io.hpp"

namespace gnp {

std::filesystem::path island_directory(const std::filesystem::path& run, std::size_t index) {
  return run / ("island-" + std::to_string(index));
}

std::string manifest_file_name(std::uint64_t generation) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "manifest-%06llu.json",
                static_cast<unsigned long long>(generation));
  return buf;
}

std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_manifests(
    const std::filesystem::path& run) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> out;
  const auto dir = run / "checkpoints";
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const auto gen =
        generation_of_file_name(entry.path().filename().string(), "manifest-", {"json"});
    if (gen) out.emplace_back(*gen, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

std::filesystem::path island_file(const std::filesystem::path& run, std::size_t i,
                                  std::uint64_t generation, const std::string& format) {
  return island_directory(run, i) / "checkpoints" / checkpoint_file_name(generation, format);
}

}  // namespace

void write_manifest(const std::filesystem::path& run, std::uint64_t generation, std::size_t islands,
                    const std::string& config_hash, const std::string& checkpoint_format,
                    const nlohmann::json& migrations) {
  nlohmann::json files = nlohmann::json::array();
  for (std::size_t i = 0; i < islands; ++i)
    files.push_back(
        std::filesystem::relative(island_file(run, i, generation, checkpoint_format), run)
            .generic_string());
  nlohmann::json doc = {{"format", island_manifest_format}, {"version", island_manifest_version},
                        {"generation", generation},         {"islands", islands},
                        {"config_sha256", config_hash},     {"files", files},
                        {"migrations", migrations}};
  seal_document(doc);
  std::filesystem::create_directories(run / "checkpoints");
  write_file_atomic(run / "checkpoints" / manifest_file_name(generation), dump_pretty(doc));
  for (const auto& [g, path] : list_manifests(run)) {
    if (g >= generation) continue;
    bool complete = true;
    for (std::size_t i = 0; i < islands && complete; ++i)
      complete = std::filesystem::exists(island_file(run, i, g, checkpoint_format));
    if (!complete) std::filesystem::remove(path);
  }
}

bool manifest_is_sealed(const std::filesystem::path& file) {
  try {
    const nlohmann::json m = read_document(file);
    if (m.value("version", 0) < 2) return true;
    check_document_seal(m, file.string());
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

island_resume_point find_resume_point(const std::filesystem::path& run, std::size_t islands,
                                      const std::string& config_hash, std::ostream* log) {
  const auto manifests = list_manifests(run);
  for (auto it = manifests.rbegin(); it != manifests.rend(); ++it) {
    const auto& path = it->second;
    nlohmann::json m;
    try {
      m = read_document(path);
      (void)m.at("islands").get<std::size_t>();
      (void)m.at("generation").get<std::uint64_t>();
    } catch (const std::exception& e) {
      if (log) *log << "gnp: skipping " << path.string() << ": " << e.what() << "\n";
      continue;
    }
    if (!m.contains("format") || m.at("format") != island_manifest_format)
      throw input_error(path.string() + ": format",
                        std::string("expected \"") + island_manifest_format + "\"");
    const bool known_version = m.contains("version") && m.at("version").is_number_integer() &&
                               m.at("version").get<int>() >= 1 &&
                               m.at("version").get<int>() <= island_manifest_version;
    if (!known_version)
      throw input_error(path.string() + ": version",
                        "this gnp reads manifest versions 1 to " +
                            std::to_string(island_manifest_version) + ", got " +
                            (m.contains("version") ? m.at("version").dump() : "nothing"));
    // Version 2 carries a checksum: a manifest changed after it was written is passed over, as
    // one naming a corrupt checkpoint is.
    if (m.at("version").get<int>() >= 2) {
      try {
        check_document_seal(m, path.filename().string());
      } catch (const input_error& e) {
        if (log) *log << "gnp: skipping " << path.string() << ": " << e.detail() << "\n";
        continue;
      }
    }
    const auto count = m.at("islands").get<std::size_t>();
    if (count != islands)
      throw input_error(path.string() + ": islands",
                        "the run has " + std::to_string(count) +
                            " islands and cannot resume with " + std::to_string(islands) +
                            " (resume with the same number of islands)");
    island_resume_point point;
    point.generation = m.at("generation").get<std::uint64_t>();
    point.manifest = path;
    try {
      for (const auto& f : m.at("files"))
        point.documents.push_back(
            read_checkpoint_document(run / f.get<std::string>(), config_hash));
    } catch (const corrupt_checkpoint& e) {
      if (log)
        *log << "gnp: skipping " << path.filename().string() << ": an island checkpoint is "
             << "missing or corrupt (" << e.what() << ")\n";
      continue;
    }
    if (point.documents.size() != islands) {
      if (log) *log << "gnp: skipping " << path.string() << ": it names too few files\n";
      continue;
    }
    return point;
  }
  throw input_error((run / "checkpoints").string(), "no complete island manifest to resume from");
}

void merge_island_results(const std::filesystem::path& run, std::size_t islands) {
  struct row {
    std::uint64_t generation;
    std::size_t island;
    std::string text;
  };
  std::vector<row> rows;
  std::string header;
  for (std::size_t i = 0; i < islands; ++i) {
    std::ifstream in(island_directory(run, i) / "stats.csv");
    std::string line;
    if (!std::getline(in, line)) continue;
    header = "island," + line;
    while (std::getline(in, line))
      if (!line.empty()) rows.push_back({std::stoull(line.substr(0, line.find(','))), i, line});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const row& a, const row& b) {
    return a.generation != b.generation ? a.generation < b.generation : a.island < b.island;
  });
  std::string csv = header + "\n";
  for (const auto& r : rows)
    csv += std::to_string(r.island) + "," + r.text + "\n";
  write_file_atomic(run / "stats.csv", csv);

  nlohmann::json best;
  double best_fitness = 0;
  for (std::size_t i = 0; i < islands; ++i) {
    const auto file = island_directory(run, i) / "best.json";
    if (!std::filesystem::exists(file)) continue;
    nlohmann::json b = read_document(file);
    const auto& f = b.at("individual").at("fitness");
    if (f.is_null()) continue;
    if (best.is_null() || f.get<double>() > best_fitness) {
      best_fitness = f.get<double>();
      b["island"] = i;
      best = std::move(b);
    }
  }
  if (!best.is_null()) write_file_atomic(run / "best.json", dump_pretty(best));
}

}  // namespace gnp
