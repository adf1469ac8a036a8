#include "core/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace gnp {

std::string checkpoint_file_name(std::uint64_t generation, const std::string& format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "gen-%06llu.", static_cast<unsigned long long>(generation));
  return buf + format;
}

std::optional<std::uint64_t> generation_of_file_name(
    const std::string& file, const std::string& prefix,
    std::initializer_list<const char*> extensions) {
  const std::size_t dot = file.rfind('.');
  if (file.rfind(prefix, 0) != 0 || dot == std::string::npos || dot < prefix.size() + 6)
    return std::nullopt;
  const std::string digits = file.substr(prefix.size(), dot - prefix.size());
  if (digits.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const std::string ext = file.substr(dot + 1);
  for (const char* e : extensions)
    if (ext == e) return std::stoull(digits);
  return std::nullopt;
}

std::vector<std::pair<std::uint64_t, std::filesystem::path>> list_checkpoints(
    const std::filesystem::path& dir) {
  std::vector<std::pair<std::uint64_t, std::filesystem::path>> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const auto gen =
        generation_of_file_name(entry.path().filename().string(), "gen-", {"json", "cbor"});
    if (gen) out.emplace_back(*gen, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void write_checkpoint_file(const std::filesystem::path& dir, std::uint64_t generation,
                           const std::string& bytes, const checkpoint_policy& policy) {
  std::filesystem::create_directories(dir);
  write_file_atomic(dir / checkpoint_file_name(generation, policy.format), bytes);
  // Retention runs only after the new file is safely in place, so the folder always holds a
  // valid checkpoint.
  const auto all = list_checkpoints(dir);
  const std::size_t n = all.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto [gen, path] = all[i];
    const bool recent = i + static_cast<std::size_t>(std::max(policy.keep_last, 1)) >= n;
    const bool milestone =
        policy.keep_every > 0 && gen % static_cast<std::uint64_t>(policy.keep_every) == 0;
    if (!recent && !milestone && gen <= generation) std::filesystem::remove(path);
  }
}

void write_checkpoint_document(const std::filesystem::path& dir, std::uint64_t generation,
                               const nlohmann::json& doc, const checkpoint_policy& policy) {
  if (policy.format == "cbor") {
    const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(doc);
    write_checkpoint_file(dir, generation, std::string(bytes.begin(), bytes.end()), policy);
  } else {
    // Compact: a population of graphs pretty-printed is several times larger and slower.
    write_checkpoint_file(dir, generation, doc.dump() + "\n", policy);
  }
}

void cut_stats_csv(const std::filesystem::path& file, std::uint64_t bytes, std::uint64_t generation,
                   const std::string& last_row) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size < bytes)
    throw input_error(
        file.string(),
        (ec ? std::string("is missing") : "holds " + std::to_string(size) + " bytes") +
            "; the checkpoint of generation " + std::to_string(generation) + " needs its first " +
            std::to_string(bytes) + " bytes (the run directory was changed)");
  std::string tail(std::min<std::uint64_t>(last_row.size(), bytes), '\0');
  {
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(bytes - tail.size()));
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    if (!in || tail != last_row)
      throw input_error(file.string(), "its row of generation " + std::to_string(generation) +
                                           " is not the checkpoint's (the run directory was "
                                           "changed)");
  }
  if (size > bytes) {
    std::filesystem::resize_file(file, bytes);
    sync_file(file);
  }
}

nlohmann::json read_checkpoint_document(const std::filesystem::path& file,
                                        const std::string& expected_config_hash) {
  nlohmann::json doc;
  try {
    doc = read_document(file);
  } catch (const input_error& e) {
    throw corrupt_checkpoint(e.detail());
  }
  if (!doc.is_object()) throw corrupt_checkpoint("not a JSON object");
  const std::string where = file.string();
  if (!doc.contains("format") || doc.at("format") != checkpoint_format_name)
    throw input_error(
        where + ": format",
        std::string("expected \"") + checkpoint_format_name + "\", got " +
            (doc.contains("format") ? doc.at("format").dump() : std::string("nothing")));
  if (!doc.contains("version") || !doc.at("version").is_number_integer() ||
      doc.at("version").get<int>() < checkpoint_oldest_readable_version ||
      doc.at("version").get<int>() > checkpoint_format_version)
    throw input_error(where + ": version",
                      "this gnp reads checkpoint format versions " +
                          std::to_string(checkpoint_oldest_readable_version) + " to " +
                          std::to_string(checkpoint_format_version) + ", got " +
                          (doc.contains("version") ? doc.at("version").dump() : "nothing"));
  if (!doc.contains("config_sha256") || !doc.at("config_sha256").is_string())
    throw corrupt_checkpoint("config_sha256: missing");
  if (doc.at("config_sha256").get<std::string>() != expected_config_hash)
    throw input_error(where + ": config_sha256",
                      "the checkpoint was written with a different config (" +
                          doc.at("config_sha256").get<std::string>().substr(0, 12) +
                          "...) than the run's config.json (" + expected_config_hash.substr(0, 12) +
                          "...)");
  return doc;
}

}  // namespace gnp
