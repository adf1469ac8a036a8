#include "core/checkpoint.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/sha256.hpp"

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
    if (ext == e) {
      // More digits than a generation count holds is no checkpoint name.
      std::uint64_t g = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), g);
      if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
      return g;
    }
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
  write_checkpoint_files(dir, {{generation, &bytes}}, policy);
}

void write_checkpoint_files(const std::filesystem::path& dir,
                            const std::vector<std::pair<std::uint64_t, const std::string*>>& files,
                            const checkpoint_policy& policy) {
  if (files.empty()) return;
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, const std::string*>> named;
  named.reserve(files.size());
  for (const auto& [gen, bytes] : files)
    named.emplace_back(checkpoint_file_name(gen, policy.format), bytes);
  write_files_atomic(dir, named);
  const std::uint64_t generation = files.back().first;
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
  nlohmann::json sealed = doc;
  sealed[checkpoint_checksum_key] = checkpoint_checksum_placeholder();
  std::string bytes;
  if (policy.format == "cbor") {
    const std::vector<std::uint8_t> cbor = nlohmann::json::to_cbor(sealed);
    bytes.assign(cbor.begin(), cbor.end());
  } else {
    // Compact: a population of graphs pretty-printed is several times larger and slower.
    bytes = sealed.dump() + "\n";
  }
  seal_checkpoint(bytes, policy.format);
  write_checkpoint_file(dir, generation, bytes, policy);
}

namespace {

/// The bytes of the top-level `content_sha256` with value `value`, as each format encodes them.
std::string checksum_field(const std::string& format, const std::string& value) {
  const std::string key = checkpoint_checksum_key;
  if (format == "cbor") {
    // A text string of 14 bytes (major type 3, length in the initial byte), then one of 64
    // (major type 3, one length byte).
    std::string out(1, static_cast<char>(0x60 + key.size()));
    out += key;
    out += static_cast<char>(0x78);
    out += static_cast<char>(value.size());
    return out + value;
  }
  return "\"" + key + "\":\"" + value + "\"";
}

/// The checksum of a checkpoint's bytes, less the value of its top-level `timing`: timing differs
/// between two runs that computed the same, and their checkpoints, checksum included, should
/// then differ in timing alone. The keys are written in sorted order, so `timing` is the last
/// key but `version`, and the last occurrences of the two keys are the top-level ones.
std::string content_hash(const std::string& bytes, const std::string& format) {
  const bool cbor = format == "cbor";
  const std::string timing =
      cbor ? std::string(1, static_cast<char>(0x66)) + "timing" : std::string(",\"timing\":");
  const std::string version =
      cbor ? std::string(1, static_cast<char>(0x67)) + "version" : std::string(",\"version\":");
  const std::size_t t = bytes.rfind(timing);
  const std::size_t v = bytes.rfind(version);
  if (t == std::string::npos || v == std::string::npos || v < t) return sha256_hex(bytes);
  const std::size_t value = t + timing.size();
  const std::string_view all(bytes);
  sha256_hasher h;
  h.update(all.substr(0, value));
  h.update(all.substr(v));
  return h.hex_digest();
}

}  // namespace

void seal_checkpoint(std::string& bytes, const std::string& format) {
  const std::string field = checksum_field(format, checkpoint_checksum_placeholder());
  const std::size_t at = bytes.find(field);
  if (at == std::string::npos)
    throw std::logic_error("seal_checkpoint: no content_sha256 placeholder in the checkpoint");
  const std::string hash = content_hash(bytes, format);
  bytes.replace(at + field.size() - hash.size() - (format == "cbor" ? 0 : 1), hash.size(), hash);
}

void check_checkpoint_seal(const std::string& bytes, const std::string& format,
                           const nlohmann::json& doc) {
  if (doc.at("version").get<int>() < 3) return;
  const auto it = doc.find(checkpoint_checksum_key);
  if (it == doc.end() || !it->is_string() || it->get<std::string>().size() != 64)
    throw corrupt_checkpoint(std::string(checkpoint_checksum_key) + ": missing");
  const std::string value = it->get<std::string>();
  const std::string field = checksum_field(format, value);
  const std::size_t at = bytes.find(field);
  if (at == std::string::npos)
    throw corrupt_checkpoint(std::string(checkpoint_checksum_key) + ": not found in the file");
  std::string zeroed = bytes;
  zeroed.replace(at, field.size(), checksum_field(format, checkpoint_checksum_placeholder()));
  if (content_hash(zeroed, format) != value)
    throw corrupt_checkpoint(std::string(checkpoint_checksum_key) +
                             ": the content does not match its checksum (the file was changed "
                             "after it was written)");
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
                                        const std::string& expected_config_hash,
                                        const std::string& also_accepted) {
  nlohmann::json doc;
  std::string bytes;
  const std::string format = file.extension() == ".cbor" ? "cbor" : "json";
  try {
    // The bytes too: the checksum is over them.
    bytes = read_text_file(file);
    doc = parse_document(bytes, file);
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
  const std::string& written = doc.at("config_sha256").get_ref<const std::string&>();
  if (written != expected_config_hash && (also_accepted.empty() || written != also_accepted))
    throw input_error(where + ": config_sha256",
                      "the checkpoint was written with a different config (" +
                          doc.at("config_sha256").get<std::string>().substr(0, 12) +
                          "...) than the run's config.json (" + expected_config_hash.substr(0, 12) +
                          "...)");
  check_checkpoint_seal(bytes, format, doc);
  // A file renamed, or a generation edited in a checkpoint without a checksum.
  const auto named = generation_of_file_name(file.filename().string(), "gen-", {"json", "cbor"});
  if (named && (!doc.contains("generation") || !doc.at("generation").is_number_unsigned() ||
                doc.at("generation").get<std::uint64_t>() != *named))
    throw corrupt_checkpoint(
        "generation: " +
        (doc.contains("generation") ? doc.at("generation").dump() : std::string("missing")) +
        " does not match the file name");
  return doc;
}

}  // namespace gnp
