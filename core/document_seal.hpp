#pragma once
// Checksums of small JSON documents (island manifests, trained models): `content_sha256`, the
// SHA-256 of the document's compact dump without that key. It is computed from the parsed
// document, not the file's bytes, so it does not depend on how the file is indented; any change
// of a value (a flipped digit, an edited count) changes it. Like a checkpoint's, it guards
// against accidents and edits by hand, not against someone who recomputes it.

#include <string>

#include <nlohmann/json.hpp>

namespace gnp {

inline constexpr const char* document_checksum_key = "content_sha256";

/// The checksum `doc` should carry (over everything but its `content_sha256`).
std::string document_checksum(const nlohmann::json& doc);

/// Sets doc's `content_sha256` (doc must be an object).
void seal_document(nlohmann::json& doc);

/// Throws input_error naming `where` and the field when `doc` has no `content_sha256` or its
/// content does not match it.
void check_document_seal(const nlohmann::json& doc, const std::string& where);

}  // namespace gnp
