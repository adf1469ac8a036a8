#pragma once
// Reading and writing the JSON (and CBOR) files of a run.
//
// Configs may carry // and /* */ comments (`gnp config default` writes them). Everything gnp
// writes is canonical: object keys sorted, numbers in shortest round-trip form, so equal
// content gives equal bytes. Files are written atomically: a temporary file in the same folder,
// fsync, rename, fsync of the folder, so a crash leaves either the old file or the new one.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace gnp {

/// Parses a JSON file (comments allowed); a missing file or a syntax error is an `input_error`
/// naming the file (and the byte offset of a syntax error).
nlohmann::json read_json_file(const std::filesystem::path& file);

/// Parses a JSON or CBOR file by extension (.cbor is binary); errors as `read_json_file`.
nlohmann::json read_document(const std::filesystem::path& file);

/// Writes `content` to `file` atomically; throws std::runtime_error on an I/O failure.
void write_file_atomic(const std::filesystem::path& file, const std::string& content);

/// Pretty-printed canonical JSON with a trailing newline.
std::string dump_pretty(const nlohmann::json& j);

/// Reads a whole file; `input_error` naming the file if it cannot be opened.
std::string read_text_file(const std::filesystem::path& file);

/// Shortest decimal text that parses back to the same double ("nan", "inf", "-inf" for the
/// non-finite ones), for CSV files that must compare byte for byte.
std::string format_double(double x);

}  // namespace gnp
