#include "core/document_seal.hpp"

#include "core/error.hpp"
#include "core/sha256.hpp"

namespace gnp {

std::string document_checksum(const nlohmann::json& doc) {
  if (!doc.is_object() || !doc.contains(document_checksum_key)) return sha256_hex(doc.dump());
  nlohmann::json rest = doc;
  rest.erase(document_checksum_key);
  return sha256_hex(rest.dump());
}

void seal_document(nlohmann::json& doc) {
  doc.erase(document_checksum_key);
  doc[document_checksum_key] = sha256_hex(doc.dump());
}

void check_document_seal(const nlohmann::json& doc, const std::string& where) {
  const std::string field = where + ": " + document_checksum_key;
  if (!doc.is_object() || !doc.contains(document_checksum_key) ||
      !doc.at(document_checksum_key).is_string())
    throw input_error(field, "missing (the file was not written by gnp, or was cut)");
  if (doc.at(document_checksum_key).get<std::string>() != document_checksum(doc))
    throw input_error(field,
                      "the content does not match its checksum (the file was changed after it "
                      "was written)");
}

}  // namespace gnp
